#pragma once
// Pressure of the wall and dummy rows for output. In the time step their pressure is the
// pairwise Neumann extrapolation of the Poisson equation (PressurePoissonEquation.hpp); what
// is written is its kernel-weighted average over the fluid neighbours, extrapolated
// hydrostatically (Adami, Hu & Adams 2012):
//   P_b = sum_f (P_f + rho_f g.(r_b - r_f)) W_bf / sum_f W_bf.

#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <vector>

namespace ISPH
{

/// Sets pressure[b] for every wall and dummy particle b (0 where no fluid is near).
void extrapolateBoundaryPressure(const NeighbourList& list, const ParticleSet& particles, vector g,
                                 std::vector<scalar>& pressure);

} // namespace ISPH
