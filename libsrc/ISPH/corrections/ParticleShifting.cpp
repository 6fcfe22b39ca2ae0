#include "ISPH/corrections/ParticleShifting.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>

namespace ISPH
{

namespace
{
const bool registered = ParticleModelRegistry::add(
    "shifting",
    [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
    { return std::make_unique<ParticleShifting>(setup.dict, setup.discretisation); });

/// W(dp), the kernel at the lattice spacing (the reference of the anti-clustering term).
scalar kernelAtSpacing(const Discretisation& discretisation)
{
    scalar W, dWdr;
    discretisation.table().evaluate(discretisation.dp(), W, dWdr);
    return W;
}
} // namespace

ParticleShifting::ParticleShifting(const Dictionary& dict, const Discretisation& discretisation)
    : ParticleModel("shifting", constrainPositionsHook),
      coefficient_(dict.getOrDefault<scalar>("coefficient", 4.0)),
      maxShift_(dict.getOrDefault<scalar>("maxShift", 0.1)),
      maxDiffusionNumber_(dict.getOrDefault<scalar>("maxDiffusionNumber", 0.35)),
      h_(discretisation.kernel().h()), dp_(discretisation.dp()),
      Wdp_(kernelAtSpacing(discretisation))
{
    if (!(coefficient_ >= 0))
    {
        dict.error("coefficient", "the shifting coefficient A must not be negative");
    }
    if (!(maxShift_ > 0 && maxShift_ <= 0.5))
    {
        dict.error("maxShift", "the largest shift (in units of dp) must lie in (0, 0.5]");
    }
    if (!(maxDiffusionNumber_ > 0 && maxDiffusionNumber_ <= 1))
    {
        dict.error("maxDiffusionNumber",
                   "the largest diffusion number D / h^2 of a shift must lie in (0, 1]");
    }
}

void ParticleShifting::constrainPositions(StepContext& step)
{
    const NeighbourList& list = step.neighbours;
    ParticleSet& particles = step.particles;
    const ParticleFields& fields = step.fields;
    const scalar dt = step.dt;
    const auto n = static_cast<long>(particles.size());
    for (auto* array : {&shiftX_, &shiftZ_, &normalX_, &normalZ_, &shiftedU_, &shiftedW_})
    {
        array->resize(particles.size());
    }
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
    const scalar D =
        std::min(coefficient_ * h_ * std::sqrt(speed2) * dt, maxDiffusionNumber_ * h_ * h_);
    // Concentration gradient, and the outward normal from it.
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        shiftX_[i] = 0;
        shiftZ_[i] = 0;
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
        shiftX_[i] = -D * gradX;
        shiftZ_[i] = -D * gradZ;
        const scalar g = std::sqrt(gradX * gradX + gradZ * gradZ);
        normalX_[i] = g > 0 ? -gradX / g : 0.0;
        normalZ_[i] = g > 0 ? -gradZ / g : 0.0;
    }
    // Free-surface adjustment, limit, and the Taylor correction of the velocity.
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        scalar sx = shiftX_[i];
        scalar sz = shiftZ_[i];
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
            const scalar nx = normalX_[surface];
            const scalar nz = normalZ_[surface];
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
        shiftX_[i] = sx;
        shiftZ_[i] = sz;
        shiftedU_[i] = particles.u[i] + sx * dudx + sz * dudz;
        shiftedW_[i] = particles.w[i] + sx * dwdx + sz * dwdz;
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid)
        {
            particles.x[i] += shiftX_[i];
            particles.z[i] += shiftZ_[i];
            particles.u[i] = shiftedU_[i];
            particles.w[i] = shiftedW_[i];
        }
    }
}

} // namespace ISPH
