#include "ISPH/corrections/Corrections.hpp"

#include <algorithm>
#include <cmath>

namespace ISPH
{

XSPHCorrection::XSPHCorrection(const Dictionary& dict)
    : coefficient_(dict.getOrDefault<scalar>("coefficient", 0.05))
{
    if (!(coefficient_ >= 0 && coefficient_ <= 1))
    {
        dict.error("coefficient", "XSPH coefficient must lie in [0, 1]");
    }
}

void XSPHCorrection::apply(const NeighbourList& list, ParticleSet& particles,
                           FlowFields& fields) const
{
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        fields.ax[i] = 0;
        fields.az[i] = 0;
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] != ParticleKind::fluid)
            {
                continue;
            }
            const scalar c =
                2 * particles.mass[j] / (particles.rho[i] + particles.rho[j]) * list.W[k];
            fields.ax[i] += c * (particles.u[j] - particles.u[i]);
            fields.az[i] += c * (particles.w[j] - particles.w[i]);
        }
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles.u[i] += coefficient_ * fields.ax[i];
        particles.w[i] += coefficient_ * fields.az[i];
    }
}

CollisionCorrection::CollisionCorrection(const Dictionary& dict, scalar dp)
    : restitution_(dict.getOrDefault<scalar>("restitution", 0.5)),
      distance_(dict.getOrDefault<scalar>("distance", 0.75) * dp)
{
    if (!(restitution_ >= 0 && restitution_ <= 1))
    {
        dict.error("restitution", "C_R of eq. 13 must lie in [0, 1] (0 inelastic, 1 elastic)");
    }
    if (!(distance_ > 0))
    {
        dict.error("distance", "the collision distance (in units of dp) must be positive");
    }
}

void CollisionCorrection::apply(const NeighbourList& list, ParticleSet& particles,
                                FlowFields& fields) const
{
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        fields.ax[i] = 0;
        fields.az[i] = 0;
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            if (list.r[k] >= distance_ || list.r[k] <= 0)
            {
                continue;
            }
            const int j = list.neighbour[k];
            const scalar approach = (particles.u[i] - particles.u[j]) * list.dx[k] +
                                    (particles.w[i] - particles.w[j]) * list.dz[k];
            if (approach >= 0)
            {
                continue;
            }
            const scalar ratio = particles.kind[j] == ParticleKind::fluid
                                     ? particles.mass[j] / (particles.mass[i] + particles.mass[j])
                                     : 1.0;
            const scalar c = ratio * (1 + restitution_) * approach / (list.r[k] * list.r[k]);
            fields.ax[i] -= c * list.dx[k];
            fields.az[i] -= c * list.dz[k];
        }
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles.u[i] += fields.ax[i];
        particles.w[i] += fields.az[i];
    }
}

ParticleShifting::ParticleShifting(const Dictionary& dict, scalar h, scalar dp, scalar W_dp)
    : coefficient_(dict.getOrDefault<scalar>("coefficient", 4.0)),
      maxShift_(dict.getOrDefault<scalar>("maxShift", 0.1)), h_(h), dp_(dp), Wdp_(W_dp)
{
    if (!(coefficient_ >= 0))
    {
        dict.error("coefficient", "the shifting coefficient A must not be negative");
    }
    if (!(maxShift_ > 0 && maxShift_ <= 0.5))
    {
        dict.error("maxShift", "the largest shift (in units of dp) must lie in (0, 0.5]");
    }
}

void ParticleShifting::apply(const NeighbourList& list, ParticleSet& particles, FlowFields& fields,
                             scalar dt) const
{
    const auto n = static_cast<long>(particles.size());
    // D = A h U dt with U the largest fluid speed (Xu et al. 2009): a local speed would leave
    // slow regions, where clusters form, unshifted.
    scalar speed2 = 0;
#pragma omp parallel for schedule(static) reduction(max : speed2)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid)
        {
            speed2 =
                std::max(speed2, particles.u[i] * particles.u[i] + particles.w[i] * particles.w[i]);
        }
    }
    const scalar D = coefficient_ * h_ * std::sqrt(speed2) * dt;
    // Concentration gradient, and the surface normal from it (into ax/az for the surface
    // particles: the outward normal).
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        fields.shiftX[i] = 0;
        fields.shiftZ[i] = 0;
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        scalar gradX = 0;
        scalar gradZ = 0;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            const scalar volume = particles.mass[j] / particles.rho[j];
            const scalar ratio = list.W[k] / Wdp_;
            const scalar c = volume * (1 + 0.2 * ratio * ratio * ratio * ratio) * list.dWdr[k] /
                             std::max(list.r[k], 1e-12);
            gradX += c * list.dx[k];
            gradZ += c * list.dz[k];
        }
        fields.shiftX[i] = -D * gradX;
        fields.shiftZ[i] = -D * gradZ;
        const scalar g = std::sqrt(gradX * gradX + gradZ * gradZ);
        fields.ax[i] = g > 0 ? -gradX / g : 0.0;
        fields.az[i] = g > 0 ? -gradZ / g : 0.0;
    }
    // Free-surface adjustment, limit, and the Taylor correction of the velocity.
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        scalar sx = fields.shiftX[i];
        scalar sz = fields.shiftZ[i];
        long surface = fields.freeSurface[i] ? i : -1;
        for (int k = list.start[i]; k < list.start[i + 1] && surface < 0; ++k)
        {
            if (fields.freeSurface[list.neighbour[k]] &&
                particles.kind[list.neighbour[k]] == ParticleKind::fluid)
            {
                surface = list.neighbour[k];
            }
        }
        if (surface >= 0)
        {
            const scalar nx = fields.ax[surface];
            const scalar nz = fields.az[surface];
            const scalar normal = sx * nx + sz * nz;
            sx -= normal * nx;
            sz -= normal * nz;
        }
        const scalar length = std::sqrt(sx * sx + sz * sz);
        const scalar limit = maxShift_ * dp_;
        if (length > limit)
        {
            sx *= limit / length;
            sz *= limit / length;
        }
        scalar dudx = 0, dudz = 0, dwdx = 0, dwdz = 0;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            const scalar volume = particles.mass[j] / particles.rho[j];
            const scalar c = volume * list.dWdr[k] / std::max(list.r[k], 1e-12);
            const scalar du = particles.u[j] - particles.u[i];
            const scalar dw = particles.w[j] - particles.w[i];
            dudx += c * du * list.dx[k];
            dudz += c * du * list.dz[k];
            dwdx += c * dw * list.dx[k];
            dwdz += c * dw * list.dz[k];
        }
        fields.shiftX[i] = sx;
        fields.shiftZ[i] = sz;
        fields.uOld[i] = particles.u[i] + sx * dudx + sz * dudz;
        fields.wOld[i] = particles.w[i] + sx * dwdx + sz * dwdz;
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid)
        {
            particles.x[i] += fields.shiftX[i];
            particles.z[i] += fields.shiftZ[i];
            particles.u[i] = fields.uOld[i];
            particles.w[i] = fields.wOld[i];
        }
    }
}

} // namespace ISPH
