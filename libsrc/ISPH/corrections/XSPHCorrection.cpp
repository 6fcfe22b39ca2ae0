#include "ISPH/corrections/XSPHCorrection.hpp"

#include "ISPH/corrections/PairwiseVelocityChange.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

namespace
{
const bool registered =
    ParticleModelRegistry::add("XSPH",
                               [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
                               { return std::make_unique<XSPHCorrection>(setup.dict); });
} // namespace

XSPHCorrection::XSPHCorrection(const Dictionary& dict)
    : ParticleModel("XSPH", correctVelocityHook),
      coefficient_(dict.getOrDefault<scalar>("coefficient", 0.05))
{
    if (!(coefficient_ >= 0 && coefficient_ <= 1))
    {
        dict.error("coefficient", "XSPH coefficient must lie in [0, 1]");
    }
}

void XSPHCorrection::correctVelocity(StepContext& step)
{
    const NeighbourList& list = step.neighbours;
    const ParticleSet& particles = step.particles;
    applyPairwiseVelocityChange(step, coefficient_, changeX_, changeZ_,
                                [&](std::size_t i, int k, scalar* change)
                                {
                                    const int j = list.neighbour[k];
                                    if (particles.kind[j] != ParticleKind::fluid)
                                    {
                                        return;
                                    }
                                    const scalar c = 2 * particles.mass[j] /
                                                     (particles.rho[i] + particles.rho[j]) *
                                                     list.W[k];
                                    change[0] += c * (particles.u[j] - particles.u[i]);
                                    change[1] += c * (particles.w[j] - particles.w[i]);
                                });
}

} // namespace ISPH
