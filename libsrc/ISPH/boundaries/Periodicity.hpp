#pragma once
// Periodic directions of constant/domain: a particle that leaves the box through a periodic
// side re-enters through the opposite one.

#include "ISPH/case/Domain.hpp"
#include "ISPH/particles/ParticleSet.hpp"

namespace ISPH
{

/// Maps every particle back into [min, max) along the periodic directions (nothing to do
/// without one).
void wrapPeriodic(const Domain& domain, ParticleSet& particles);

} // namespace ISPH
