#include "ISPH/rheology/Rheology.hpp"

namespace ISPH
{

Rheology::Rheology(const Phases& phases, const Dictionary& schemes, scalar dp)
    : ParticleModel("rheology", correctPropertiesHook), phases_(phases),
      scheme_(StrainRateScheme::read(schemes)), dp_(dp)
{
    for (std::size_t p = 0; p < phases.size(); ++p)
    {
        nonNewtonian_.push_back(phases[p].viscosity->newtonian() ? 0 : 1);
    }
}

void Rheology::correctProperties(StepContext& step)
{
    const ParticleSet& particles = step.particles;
    computeStrainRate(step.neighbours, particles, step.fields.sigma, scheme_, dp_, nonNewtonian_,
                      gammaDot_);
    std::vector<scalar>& mu = step.fields.mu;
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid && nonNewtonian_[particles.phase[i]])
        {
            mu[i] = phases_[particles.phase[i]].viscosity->mu(gammaDot_[i]);
        }
    }
}

} // namespace ISPH
