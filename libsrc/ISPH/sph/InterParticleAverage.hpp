#pragma once
// The inter-particle-average operators of Hu & Adams (paper section 2, eqs. 4-5): the pair
// coefficient A_ij and the particle number density sigma_i = sum_j W_ij.

#include "ISPH/kernels/KernelTable.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <vector>

namespace ISPH
{

/// A_ij = (1/sigma_i^2 + 1/sigma_j^2) dW/dr (eq. 4).
inline scalar pairCoefficient(scalar sigmaI, scalar sigmaJ, scalar dWdr)
{
    return (1 / (sigmaI * sigmaI) + 1 / (sigmaJ * sigmaJ)) * dWdr;
}

/// The number density of a particle inside a full square lattice of spacing dp: the
/// reference sum_j W_ij,std of eqs. 15 and 18.
scalar latticeNumberDensity(const KernelTable& kernel, scalar dp);

/// The second moment of the inter-particle-average gradient on the square lattice,
/// M2 = sum_j (1/sigma0) (-dW/dr) x_j^2 / r_j: the gradient of eq. 4 (and the Laplacian of
/// eq. 5) of a linear (quadratic) field is M2 times the exact value. M2 is 0.92 for the hybrid
/// kernel at h = 1.3 dp (its cusp makes W(0) large), 1.01 for the cubic spline.
scalar latticeGradientMoment(const KernelTable& kernel, scalar dp, scalar sigma0);

/// sigma_i = W(0) + sum_j W_ij for fluid particles; boundary particles (wall and dummy) get
/// the lattice value sigma0 (their own support is cut by the domain's edge). rho_i = m_i sigma_i.
void computeNumberDensity(const NeighbourList& list, const KernelTable& kernel, scalar sigma0,
                          ParticleSet& particles, std::vector<scalar>& sigma);

} // namespace ISPH
