#include "ISPH/viscous/LaminarViscosity.hpp"

#include "ISPH/sph/InterParticleAverage.hpp"

#include <algorithm>

namespace ISPH
{

void addViscousAcceleration(const NeighbourList& list, const ParticleSet& particles,
                            const std::vector<scalar>& sigma, const std::vector<scalar>& mu,
                            scalar dp, std::vector<scalar>& ax, std::vector<scalar>& az)
{
    const auto n = static_cast<long>(particles.size());
    const scalar nearest = 0.5 * dp;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        scalar sumX = 0;
        scalar sumZ = 0;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            const scalar rij = std::max(list.r[k], 1e-9 * dp);
            scalar du = particles.u[i] - particles.u[j];
            scalar dw = particles.w[i] - particles.w[j];
            scalar muij;
            if (particles.kind[j] == ParticleKind::fluid)
            {
                muij = 2 * mu[i] * mu[j] / std::max(mu[i] + mu[j], 1e-300);
            }
            else
            {
                // Distance of i in front of the wall surface, seen from boundary particle j.
                const scalar di = std::max(nearest, list.dx[k] * particles.wallNormalX[j] +
                                                        list.dz[k] * particles.wallNormalZ[j] -
                                                        particles.wallDistance[j]);
                const scalar beta = 1 + particles.wallDistance[j] / di;
                du *= beta;
                dw *= beta;
                muij = mu[i];
            }
            const scalar c = muij * pairCoefficient(sigma[i], sigma[j], list.dWdr[k]) / rij;
            sumX += c * du;
            sumZ += c * dw;
        }
        ax[i] += sumX / particles.mass[i];
        az[i] += sumZ / particles.mass[i];
    }
}

} // namespace ISPH
