#pragma once
// The laminar viscous acceleration (1/rho) div(tau) in inter-particle-average form.
//
// Eq. 33 of the paper writes it with the pairwise strain-rate tensor D_ij dotted with e_ij:
//   (1/rho div tau)_i = sum_j (2 mu_ij A_ij / m_i) D_ij . e_ij .
// For incompressible flow div(2 mu D) = mu lap(u); evaluating the pairwise tensor form on a
// shear flow u = (z^2/2, 0) gives 5/4 of mu lap(u) (the angular average of e_z^2 (e_x^2 +
// e_z^2/2) is 5/16 instead of 1/4), so this library implements the consistent reduction of
// eq. 33, the Laplacian of eq. 5 with the inter-particle viscosity:
//   (1/rho div tau)_i = (1/m_i) sum_j mu_ij A_ij (u_i - u_j) / r_ij ,
// which is Hu & Adams' (2006) viscous term and Morris et al.'s (1997) for one phase.
// mu_ij = 2 mu_i mu_j / (mu_i + mu_j) (the inter-particle velocity of eq. 8 gives this
// harmonic mean across an interface; it equals mu for one fluid).
//
// Walls are no-slip at their surface: a boundary particle j at distance d_j behind it gives
// the fluid particle i (at d_i in front) the velocity extrapolated through the wall,
// u_i - u_j -> (1 + d_j / d_i)(u_i - u_wall) (Morris et al. 1997), with d_i >= dp/2.

#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <vector>

namespace ISPH
{

/// Adds the viscous acceleration of every fluid particle to (ax, az).
void addViscousAcceleration(const NeighbourList& list, const ParticleSet& particles,
                            const std::vector<scalar>& sigma, const std::vector<scalar>& mu,
                            scalar dp, std::vector<scalar>& ax, std::vector<scalar>& az);

} // namespace ISPH
