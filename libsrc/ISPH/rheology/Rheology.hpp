#pragma once
// The apparent viscosity of the non-Newtonian phases, updated at the start of every step
// (the correctProperties hook, models/ParticleModel.hpp): the shear rate gammaDot_i of eq. 29
// from the velocity at the start of the step (StrainRate.hpp, approach I or II as
// isphSchemes chooses), then mu_i = mu(gammaDot_i) by the phase's viscosity model
// (ViscosityModel.hpp; e.g. mu_BP of eq. 40) into fields.mu, which the viscous term, its
// implicit step and eq. 8's inter-particle velocity read. Newtonian phases keep their
// constant mu = rho nu and get no shear rate. The solver builds this model only when a phase
// is non-Newtonian: a Newtonian case does no rheology update at all.

#include "ISPH/models/ParticleModel.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/rheology/StrainRate.hpp"

#include <cstdint>
#include <vector>

namespace ISPH
{

class Rheology final : public ParticleModel
{
public:
    /// `schemes` is system/isphSchemes (its strain-rate keywords); dp the particle spacing.
    Rheology(const Phases& phases, const Dictionary& schemes, scalar dp);

    void correctProperties(StepContext& step) override;

    /// gammaDot of the last update (1/s): fluid particles of non-Newtonian phases, else 0.
    const std::vector<scalar>& strainRate() const { return gammaDot_; }
    const StrainRateScheme& scheme() const { return scheme_; }

private:
    const Phases& phases_;
    StrainRateScheme scheme_;
    scalar dp_;
    std::vector<std::uint8_t> nonNewtonian_; // per phase
    std::vector<scalar> gammaDot_;
};

} // namespace ISPH
