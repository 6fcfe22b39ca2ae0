#include "ISPH/boundaries/Periodicity.hpp"

#include <cmath>

namespace ISPH
{

void wrapPeriodic(const Domain& domain, ParticleSet& particles)
{
    if (!domain.periodicX && !domain.periodicZ)
    {
        return;
    }
    const auto n = static_cast<long>(particles.size());
    const vector size = domain.size();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (domain.periodicX)
        {
            particles.x[i] -= size.x * std::floor((particles.x[i] - domain.min.x) / size.x);
        }
        if (domain.periodicZ)
        {
            particles.z[i] -= size.z * std::floor((particles.z[i] - domain.min.z) / size.z);
        }
    }
}

} // namespace ISPH
