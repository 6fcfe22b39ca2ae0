#include "ISPH/boundaries/WallGuard.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

namespace
{
const bool registered = ParticleModelRegistry::add(
    "wallGuard",
    [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
    { return std::make_unique<WallGuard>(setup.dict, setup.discretisation.dp()); });
} // namespace

WallGuard::WallGuard(const Dictionary& solution, scalar dp)
    : ParticleModel("wallGuard", constrainPositionsHook)
{
    const scalar distance = solution.getOrDefault<scalar>("minWallDistance", 0.25);
    if (!(distance >= 0 && distance < 0.5))
    {
        solution.error("minWallDistance",
                       "the closest approach to a wall surface (in dp) must lie in [0, 0.5)");
    }
    minDistance_ = distance * dp;
}

void WallGuard::constrainPositions(StepContext& step)
{
    keepOffWalls(step.neighbours, step.particles, minDistance_);
}

std::size_t keepOffWalls(const NeighbourList& list, ParticleSet& particles, scalar minDistance)
{
    const auto n = static_cast<long>(particles.size());
    std::size_t moved = 0;
#pragma omp parallel for schedule(static) reduction(+ : moved)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        bool pushed = false;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int b = list.neighbour[k];
            if (particles.kind[b] == ParticleKind::fluid)
            {
                continue;
            }
            const scalar nx = particles.wallNormalX[b];
            const scalar nz = particles.wallNormalZ[b];
            scalar dx, dz;
            list.separation(particles.x[i], particles.z[i], particles.x[b], particles.z[b], dx, dz);
            const scalar d = dx * nx + dz * nz - particles.wallDistance[b];
            if (d >= minDistance)
            {
                continue;
            }
            particles.x[i] += (minDistance - d) * nx;
            particles.z[i] += (minDistance - d) * nz;
            const scalar into =
                (particles.u[i] - particles.u[b]) * nx + (particles.w[i] - particles.w[b]) * nz;
            if (into < 0)
            {
                particles.u[i] -= into * nx;
                particles.w[i] -= into * nz;
            }
            pushed = true;
        }
        moved += pushed ? 1 : 0;
    }
    return moved;
}

} // namespace ISPH
