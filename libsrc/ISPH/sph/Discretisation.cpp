#include "ISPH/sph/Discretisation.hpp"

#include "ISPH/sph/InterParticleAverage.hpp"

namespace ISPH
{

Discretisation::Discretisation(const Dictionary& kernelDict, scalar dp)
    : dp_(dp), kernel_(Kernel::New(kernelDict, dp)),
      table_(std::make_unique<KernelTable>(*kernel_)), sigma0_(latticeNumberDensity(*table_, dp)),
      gradientScale_(1 / latticeGradientMoment(*table_, dp, sigma0_))
{
}

void Discretisation::setMasses(ParticleSet& particles, const Phases& phases) const
{
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        particles.mass[i] = phases[particles.phase[i]].rho / sigma0_;
    }
}

} // namespace ISPH
