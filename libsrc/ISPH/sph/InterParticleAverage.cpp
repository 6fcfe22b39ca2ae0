#include "ISPH/sph/InterParticleAverage.hpp"

#include <cmath>

namespace ISPH
{

scalar latticeNumberDensity(const KernelTable& kernel, scalar dp)
{
    const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / dp));
    scalar sum = 0;
    for (int a = -reach; a <= reach; ++a)
    {
        for (int b = -reach; b <= reach; ++b)
        {
            scalar W, dWdr;
            kernel.evaluate(dp * std::sqrt(scalar(a * a + b * b)), W, dWdr);
            sum += W;
        }
    }
    return sum;
}

scalar latticeGradientMoment(const KernelTable& kernel, scalar dp, scalar sigma0)
{
    const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / dp));
    scalar moment = 0;
    for (int a = -reach; a <= reach; ++a)
    {
        for (int b = -reach; b <= reach; ++b)
        {
            const scalar r = dp * std::sqrt(scalar(a * a + b * b));
            if (r > 0)
            {
                scalar W, dWdr;
                kernel.evaluate(r, W, dWdr);
                moment -= dWdr * (a * dp) * (a * dp) / r;
            }
        }
    }
    return moment / sigma0;
}

void computeNumberDensity(const NeighbourList& list, const KernelTable& kernel, scalar sigma0,
                          ParticleSet& particles, std::vector<scalar>& sigma)
{
    const auto n = static_cast<long>(particles.size());
    const scalar W0 = kernel.W0();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            sigma[i] = sigma0;
        }
        else
        {
            scalar sum = W0;
            for (int k = list.start[i]; k < list.start[i + 1]; ++k)
            {
                sum += list.W[k];
            }
            sigma[i] = sum;
        }
        particles.rho[i] = particles.mass[i] * sigma[i];
    }
}

} // namespace ISPH
