#include "ISPH/boundaries/FreeSurface.hpp"

#include "ISPH/boundaries/FreeSurfaceMirror.hpp"

#include <algorithm>

#include <cmath>

namespace ISPH
{

FreeSurface::FreeSurface(const Dictionary& dict, scalar sigma0, vector g, scalar dp)
    : gamma_(dict.getOrDefault<scalar>("densityRatio", 0.95)), sigma0_(sigma0), g_(g),
      surfaceDepth_(dict.getWordOrDefault("surfacePressure", {"halfSpacing", "zero"},
                                          "halfSpacing") == "halfSpacing"
                        ? 0.5 * dp
                        : 0.0),
      mirrorParticles_(dict.getOrDefault<bool>("mirrorParticles", true)),
      clampNegativePressure_(dict.getOrDefault<bool>("clampNegativePressure", true)),
      curvatureFactor_(dict.getOrDefault<bool>("curvatureFactor", false))
{
    if (!(gamma_ > 0 && gamma_ < 1))
    {
        dict.error("densityRatio",
                   "gamma of eq. 15 must lie between 0 and 1 (0.9 to 0.98 in the paper)");
    }
}

std::size_t FreeSurface::detect(const NeighbourList& list, const ParticleSet& particles,
                                ParticleFields& fields) const
{
    const std::vector<scalar>& sigma = fields.sigma;
    std::vector<std::uint8_t>& flag = fields.freeSurface;
    std::vector<scalar>& normalX = fields.surfaceNormalX;
    std::vector<scalar>& normalZ = fields.surfaceNormalZ;
    std::vector<scalar>& surfacePressure = fields.surfacePressure;
    const auto n = static_cast<long>(particles.size());
    const scalar threshold = gamma_ * sigma0_;
    std::size_t flagged = 0;
#pragma omp parallel for schedule(static) reduction(+ : flagged)
    for (long i = 0; i < n; ++i)
    {
        const bool surface = particles.kind[i] == ParticleKind::fluid && sigma[i] <= threshold;
        flag[i] = surface ? 1 : 0;
        normalX[i] = 0;
        normalZ[i] = 0;
        surfacePressure[i] = 0;
        if (!surface)
        {
            continue;
        }
        ++flagged;
        // From the fluid and, where a wall cuts the support, the fluid reflected through the
        // wall surface of the nearest boundary particle (the wall particles themselves stand
        // above the water line too and would tilt the normal at a contact line).
        scalar gx = 0;
        scalar gz = 0;
        int wall = -1;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] == ParticleKind::fluid)
            {
                const scalar c = list.dWdr[k] / list.r[k];
                gx += c * list.dx[k];
                gz += c * list.dz[k];
            }
            else if (wall < 0 || list.r[k] < list.r[wall])
            {
                wall = k;
            }
        }
        if (wall >= 0)
        {
            const int b = list.neighbour[wall];
            const scalar nx = particles.wallNormalX[b];
            const scalar nz = particles.wallNormalZ[b];
            // Distance of i in front of the wall surface; that of j is di - r_ij . n.
            const scalar di = list.dx[wall] * nx + list.dz[wall] * nz - particles.wallDistance[b];
            const scalar support = list.kernel().supportRadius();
            auto reflect = [&](scalar rx, scalar rz) { // r_ij of a fluid particle j (0 for i)
                const scalar dj = di - (rx * nx + rz * nz);
                const scalar ex = rx + 2 * dj * nx; // r_i - r_j'' with r_j'' = r_j - 2 dj n
                const scalar ez = rz + 2 * dj * nz;
                const scalar d = std::sqrt(ex * ex + ez * ez);
                if (dj > 0 && d < support && d > 0)
                {
                    scalar W, dWdr;
                    list.kernel().evaluate(d, W, dWdr);
                    gx += dWdr * ex / d;
                    gz += dWdr * ez / d;
                }
            };
            reflect(0, 0);
            for (int k = list.start[i]; k < list.start[i + 1]; ++k)
            {
                if (particles.kind[list.neighbour[k]] == ParticleKind::fluid)
                {
                    reflect(list.dx[k], list.dz[k]);
                }
            }
        }
        const scalar length = std::sqrt(gx * gx + gz * gz);
        if (length > 0)
        {
            normalX[i] = -gx / length;
            normalZ[i] = -gz / length;
        }
        // The particle's centre lies surfaceDepth below the free surface (half a spacing on
        // the lattice): P_s = rho0 (-g . n) surfaceDepth, the hydrostatic pressure of that
        // column (rho0 = m sigma0, the phase's density; 0 where the normal points down).
        const scalar rho0 = particles.mass[i] * sigma0_;
        surfacePressure[i] =
            rho0 * std::max(0.0, -(g_.x * normalX[i] + g_.z * normalZ[i])) * surfaceDepth_;
    }
    return flagged;
}

void FreeSurface::completeSupport(const NeighbourList& list, ParticleSet& particles,
                                  ParticleFields& fields)
{
    const auto n = static_cast<long>(particles.size());
    completedSigma_.resize(particles.size());
    // The mirrors' densities need the raw sigma of the neighbours: collect first.
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        completedSigma_[i] = fields.sigma[i];
        if (mirrorParticles_)
        {
            forEachMirror(list, particles, fields, static_cast<std::size_t>(i),
                          [&](std::size_t, scalar, scalar, scalar, scalar W, scalar, std::size_t)
                          { completedSigma_[i] += W; });
        }
        fields.curvature[i] = fields.freeSurface[i] && curvatureFactor_
                                  ? std::clamp(sigma0_ / completedSigma_[i], 0.5, 2.0)
                                  : 1.0;
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        fields.sigma[i] = completedSigma_[i];
        particles.rho[i] = particles.mass[i] * fields.sigma[i];
    }
}

} // namespace ISPH
