#include "ISPH/boundaries/BoundaryPressure.hpp"

namespace ISPH
{

void extrapolateBoundaryPressure(const NeighbourList& list, const ParticleSet& particles, vector g,
                                 std::vector<scalar>& pressure)
{
    const auto n = static_cast<long>(particles.size());
    const scalar gx = g.x;
    const scalar gz = g.z;
#pragma omp parallel for schedule(static)
    for (long d = 0; d < n; ++d)
    {
        if (particles.kind[d] == ParticleKind::fluid)
        {
            continue;
        }
        scalar weighted = 0;
        scalar weights = 0;
        for (int k = list.start[d]; k < list.start[d + 1]; ++k)
        {
            const int f = list.neighbour[k];
            if (particles.kind[f] != ParticleKind::fluid)
            {
                continue;
            }
            // list.dx = r_d - r_f
            weighted +=
                (pressure[f] + particles.rho[f] * (gx * list.dx[k] + gz * list.dz[k])) * list.W[k];
            weights += list.W[k];
        }
        pressure[d] = weights > 0 ? weighted / weights : 0.0;
    }
}

} // namespace ISPH
