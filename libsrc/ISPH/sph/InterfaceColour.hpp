#pragma once
// The modified interface treatment of the paper (section 3.2, eqs. 20-26): the colour
// function locates the water-mud interface between two particles of different phases, and
// the distance ratio k weights the inter-particle averages by where the interface lies
// between them instead of taking it half-way (Hu & Adams, eqs. 6-10, which is k = 1).
//
// Colour (eqs. 20-21): C^_j = 1 in the first phase of the case (fluid A), 0 in the other,
// and C_i = sum_j C^_j W_ij / sum_j W_ij over the fluid support (i itself included; walls and
// the free surface do not count, so that neither biases it).
//
// Distance ratio (eq. 22, garbled in the extraction as (0.5 - C_i)/(C_i - 0.5) = -1; derived
// here from Fig. 3's geometry). Near a flat interface the colour is a smoothed step whose
// middle, C = 1/2, is the interface, and it varies linearly with the signed distance there:
// C - 1/2 is proportional to the distance from the interface. For i and j on either side, at
// distances d_i and d_j,
//   k_ij = d_i / d_j = (C_i - 1/2) / (1/2 - C_j) .
// With this k the interface values follow from continuity across the interface, each side
// contributing with conductance c/d (c = 1/rho for the pressure flux, c = mu for the stress):
//   pressure  P_m = (k rho_i P_j + rho_j P_i) / (k rho_i + rho_j)            (eqs. 23, 25)
//   Poisson   (P_i - P_j) / (rho_i d_i + rho_j d_j) * r_ij
//             = (1 + k) (P_i - P_j) / (k rho_i + rho_j)                       (eq. 24)
//   velocity  v_m = (mu_i v_i + k mu_j v_j) / (mu_i + k mu_j)                 (eq. 26)
// Eqs. 23-25 read so as printed; eq. 26 is printed with k on mu_i v_i, which with the same k
// would put the interface velocity on the wrong side (v_m -> v_j as i reaches the
// interface), so the derived form is used. For k = 1 all reduce to Hu & Adams' eqs. 7-9.
// A pair whose colours are not on their own phases' sides (a particle surrounded by the
// other phase: no flat interface between them) keeps k = 1, as do pairs of one phase.

#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

namespace ISPH
{

/// Fills `colour` with eq. 21's colour of every fluid particle (phase 0 is fluid A; 0 for
/// boundary particles).
void computeInterfaceColour(const NeighbourList& list, const ParticleSet& particles,
                            std::vector<scalar>& colour);

/// k_ij of fluid particles i and j: 1 for a pair of one phase or without a colour (a
/// single-phase case, or `interfaceTreatment HuAdams`), else the distance ratio above.
inline scalar interfaceDistanceRatio(const ParticleSet& particles, const ParticleFields& fields,
                                     std::size_t i, std::size_t j)
{
    if (fields.colour.empty() || particles.phase[i] == particles.phase[j])
    {
        return 1;
    }
    const scalar fromI = fields.colour[i] - 0.5; // > 0 when i is in fluid A
    const scalar toJ = 0.5 - fields.colour[j];   // > 0 when j is in fluid B
    const bool iInA = particles.phase[i] == 0;
    const bool onSides = iInA ? (fromI > 0 && toJ > 0) : (fromI < 0 && toJ < 0);
    return onSides ? fromI / toJ : 1.0;
}

/// The interface pressure of eqs. 7 and 25, (k rho_i P_j + rho_j P_i) / (k rho_i + rho_j).
inline scalar interfacePressure(scalar k, scalar rhoI, scalar rhoJ, scalar pI, scalar pJ)
{
    return (k * rhoI * pJ + rhoJ * pI) / (k * rhoI + rhoJ);
}

/// The density factor of the Poisson operator, eqs. 9 and 24: (1 + k) / (k rho_i + rho_j).
inline scalar interfaceInverseDensity(scalar k, scalar rhoI, scalar rhoJ)
{
    return (1 + k) / (k * rhoI + rhoJ);
}

/// 2 (v_m - v_i) / (v_j - v_i) of eqs. 8 and 26: 2 k mu_j / (mu_i + k mu_j); an inviscid pair
/// (mu = 0) takes the plain average (1).
inline scalar interfaceVelocityShare(scalar k, scalar muI, scalar muJ)
{
    const scalar sum = muI + k * muJ;
    return sum > 0 ? 2 * k * muJ / sum : 1.0;
}

} // namespace ISPH
