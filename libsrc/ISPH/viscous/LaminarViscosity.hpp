#pragma once
// The laminar viscous acceleration (1/rho) div(tau) in inter-particle-average form.
//
// Eq. 33 of the paper writes it with the pairwise strain-rate tensor D_ij dotted with e_ij:
//   (1/rho div tau)_i = sum_j (2 mu_ij A_ij / m_i) D_ij . e_ij .
// For incompressible flow div(2 mu D) = mu lap(u); evaluating the pairwise tensor form on a
// shear flow u = (z^2/2, 0) gives 5/4 of mu lap(u) (the angular average of e_z^2 (e_x^2 +
// e_z^2/2) is 5/16 instead of 1/4), so this library keeps the consistent reduction of
// eq. 33, the Laplacian of eq. 5 with the inter-particle viscosity:
//   (1/rho div tau)_i = (1/m_i) sum_j mu_ij A_ij (u_i - u_j) / r_ij ,
// which is Hu & Adams' (2006) viscous term and Morris et al.'s (1997) for one phase. The
// viscosity is the particle's own: water neighbours bring the constant viscosity, mud
// neighbours the apparent Bingham-Papanastasiou one of eq. 40 (rheology/), as the paper says
// after eq. 40 (fields.mu holds both).
//
// The pair viscosity mu_ij (isphSchemes `viscosityAverage`), with the interface coefficient
// k of eq. 33, the distance ratio k_ij = d_i / d_j of sph/InterfaceColour.hpp (k/(1 + k) is
// the part of the gap on i's side; k = 1 within a phase, and for every pair unless
// ViscousTerm::distanceRatio is set):
//   harmonic (default):  mu_ij = (1 + k) mu_i mu_j / (mu_i + k mu_j), 2 mu_i mu_j/(mu_i + mu_j)
//                        at k = 1. The conductances of the two parts of the gap in series:
//                        the shear flux mu_ij (u_i - u_j)/r_ij through an interface between i
//                        and j is then the flux of the exact piecewise-linear profile, i.e.
//                        it is continuous (two-layer Couette flow; eq. 8's inter-particle
//                        velocity gives the same mean).
//   arithmetic (eq. 33 as printed):  mu_ij = (k mu_i + mu_j) / (1 + k), (mu_i + mu_j)/2 at
//                        k = 1. Across a viscosity jump it overstates the pair's conductance
//                        (a layer of the stiffer fluid's viscosity around the interface).
// Both are mu for one Newtonian fluid.
//
// Walls are no-slip at their surface (NoSlipWall.hpp); a wall pair takes mu_i.

#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/sph/InterParticleAverage.hpp"
#include "ISPH/sph/InterfaceColour.hpp"
#include "ISPH/viscous/NoSlipWall.hpp"

#include <algorithm>
#include <vector>

namespace ISPH
{

class Dictionary;

/// How the viscous term averages the viscosity of a pair, and the interface coefficient.
struct ViscousTerm
{
    enum class Average
    {
        harmonic,
        arithmetic
    };
    Average average = Average::harmonic;
    /// Pairs of different phases take k = k_ij of the colour (fields.colour; k_ji = 1/k_ij,
    /// so mu_ij stays symmetric); false: k = 1 everywhere (Hu & Adams).
    bool distanceRatio = false;
    scalar dp = 0; // particle spacing (the nearest distance of the wall image)

    /// Reads `viscosityAverage` (harmonic | arithmetic, default harmonic) of
    /// system/isphSchemes.
    static ViscousTerm read(const Dictionary& schemes, scalar dp);

    /// mu_ij for the viscosities of i and j and the interface coefficient k.
    scalar pairViscosity(scalar muI, scalar muJ, scalar k) const
    {
        if (average == Average::arithmetic)
        {
            return (k * muI + muJ) / (1 + k);
        }
        return (1 + k) * muI * muJ / std::max(muI + k * muJ, 1e-300);
    }

    /// Calls visit(j, c, beta) for every neighbour j of fluid particle i, with the pair's
    /// coefficient c = mu_ij A_ij / r_ij (<= 0) and its velocity factor beta (1 for a fluid
    /// neighbour, the no-slip factor for a boundary one): the viscous force on i is
    /// sum_j c beta (u_i - u_j). Reads fields.sigma, fields.mu (and fields.colour).
    template <class Visit>
    void forEachPair(const NeighbourList& list, const ParticleSet& particles,
                     const ParticleFields& fields, long i, Visit visit) const
    {
        const std::vector<scalar>& sigma = fields.sigma;
        const std::vector<scalar>& mu = fields.mu;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            const scalar rij = std::max(list.r[k], 1e-9 * dp);
            scalar beta = 1;
            scalar muij = mu[i];
            if (particles.kind[j] != ParticleKind::fluid)
            {
                beta = noSlipFactor(list, particles, k, dp);
            }
            else
            {
                const scalar ratio =
                    distanceRatio ? interfaceDistanceRatio(particles, fields, i, j) : 1.0;
                muij = pairViscosity(mu[i], mu[j], ratio);
            }
            visit(j, muij * pairCoefficient(sigma[i], sigma[j], list.dWdr[k]) / rij, beta);
        }
    }
};

/// Adds the viscous acceleration of every fluid particle to (ax, az).
void addViscousAcceleration(const NeighbourList& list, const ParticleSet& particles,
                            const ParticleFields& fields, const ViscousTerm& term,
                            std::vector<scalar>& ax, std::vector<scalar>& az);

} // namespace ISPH
