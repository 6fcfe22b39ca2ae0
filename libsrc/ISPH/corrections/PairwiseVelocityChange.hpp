#pragma once
// What the pairwise velocity corrections (XSPH, collision) share: every fluid particle sums a
// change of velocity over its neighbours at the old velocities, then all particles take
// u += factor * change at once, so that the pairs' exchanges stay antisymmetric (momentum is
// conserved) and the result does not depend on the order of the particles.

#include "ISPH/models/ParticleModel.hpp"

#include <vector>

namespace ISPH
{

/// `pairChange(i, k, change)` adds neighbour pair k of fluid particle i to change (x, z).
template <class PairChange>
void applyPairwiseVelocityChange(StepContext& step, scalar factor, std::vector<scalar>& changeX,
                                 std::vector<scalar>& changeZ, PairChange pairChange)
{
    const NeighbourList& list = step.neighbours;
    ParticleSet& particles = step.particles;
    const auto n = static_cast<long>(particles.size());
    changeX.resize(particles.size());
    changeZ.resize(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        scalar change[2] = {0, 0};
        if (particles.kind[i] == ParticleKind::fluid)
        {
            for (int k = list.start[i]; k < list.start[i + 1]; ++k)
            {
                pairChange(static_cast<std::size_t>(i), k, change);
            }
        }
        changeX[i] = change[0];
        changeZ[i] = change[1];
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles.u[i] += factor * changeX[i];
        particles.w[i] += factor * changeZ[i];
    }
}

} // namespace ISPH
