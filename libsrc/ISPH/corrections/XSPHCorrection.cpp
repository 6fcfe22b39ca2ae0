#include "ISPH/corrections/XSPHCorrection.hpp"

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
    ParticleSet& particles = step.particles;
    const auto n = static_cast<long>(particles.size());
    changeX_.resize(particles.size());
    changeZ_.resize(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        changeX_[i] = 0;
        changeZ_[i] = 0;
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] != ParticleKind::fluid)
            {
                continue;
            }
            const scalar c =
                2 * particles.mass[j] / (particles.rho[i] + particles.rho[j]) * list.W[k];
            changeX_[i] += c * (particles.u[j] - particles.u[i]);
            changeZ_[i] += c * (particles.w[j] - particles.w[i]);
        }
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles.u[i] += coefficient_ * changeX_[i];
        particles.w[i] += coefficient_ * changeZ_[i];
    }
}

} // namespace ISPH
