#include "ISPH/sph/InterfaceColour.hpp"

namespace ISPH
{

void computeInterfaceColour(const NeighbourList& list, const ParticleSet& particles,
                            std::vector<scalar>& colour)
{
    const auto n = static_cast<long>(particles.size());
    colour.resize(particles.size());
    const scalar selfWeight = list.kernel().W0();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            colour[i] = 0;
            continue;
        }
        scalar inA = particles.phase[i] == 0 ? selfWeight : 0.0;
        scalar all = selfWeight;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] == ParticleKind::fluid)
            {
                inA += particles.phase[j] == 0 ? list.W[k] : 0.0;
                all += list.W[k];
            }
        }
        colour[i] = inA / all;
    }
}

} // namespace ISPH
