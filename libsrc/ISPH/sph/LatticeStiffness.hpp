#pragma once
// The stiffness of the square particle lattice under the pressure gradient of eq. 7, the
// diagnosis of the standing-wave study (README "Lattice stiffness").
//
// At a uniform pressure P the inter-particle-average gradient -sum_j A_ij Pbar_ij e_ij is the
// pair force P (2 / sigma0^2) W'(r_ij) e_ij, which cancels on the lattice. Displace the
// particles by the mode u_j = d e cos(k . r_j): particle 0 is then pushed back along e by
//   a = -K(k, e) (P / rho) d / dp^2,
//   K = (2 / (sigma0 M2)) (sum_j (1 - cos k . r_j) [W''(r_j) (e . e_j)^2
//                                                  + W'(r_j) / r_j (1 - (e . e_j)^2)]
//                          - S^2 / sigma0),   S = sum_j W'(r_j) (e . e_j) sin k . r_j,
// in units of dp (M2: the gradient's lattice moment, Discretisation::gradientScale; S is the
// number-density change sigma_j of a compressive mode, which acts through A_ij). The
// transverse part (W' / r < 0) works against the longitudinal part (W'' > 0 beyond the kernel's
// inflection point). Where K < 0 for some mode the lattice is unstable wherever P > 0: the mode
// grows e-fold at the rate sqrt(-K P / rho) / dp, at rest and without any free surface (for
// the Wendland C2 kernel at h = 1.5 dp, columns sliding against the second column over). Where
// K > 0 for every mode its long-wave limit K ~ S |k|^2 is an elastic shear modulus S P of the
// particle arrangement, which stiffens slow motions: the standing wave's period is short by
// about 9% with the hybrid kernel at h = 1.3 dp (S = 0.04 along the lattice, 0.11 diagonally).
// The pressure's own gradient adds nothing at first order (a linear P gives K = 0).

#include "ISPH/core/Types.hpp"
#include "ISPH/sph/Discretisation.hpp"

#include <string>

namespace ISPH
{

/// K(k, e) for the wave vector k (radians per dp) and the displacement direction e (unit).
scalar latticeStiffness(const Discretisation& discretisation, vector waveNumber, vector direction);

/// The least stiff transverse mode (e perpendicular to k: no divergence, so the projection
/// does not hold it) over the wave vectors k in [0, pi]^2 per dp, and the long-wave shear
/// moduli K / |k|^2 at |k| = 0.05 per dp.
struct LatticeStiffness
{
    scalar maximum = 0; // the stiffest shear mode: the lattice's time-step limit
    scalar minimum = 0;
    vector minimumWaveNumber; // radians per dp
    vector minimumDirection;
    scalar shear = 0;         // k along x, e along z
    scalar diagonalShear = 0; // k along (1, 1), e along (-1, 1)
};

LatticeStiffness latticeStiffnessSummary(const Discretisation& discretisation);

/// The e-folding rate (1/s) of the least stiff mode at the pressure P = rho * pressureOverRho,
/// 0 when the lattice is stable (minimum >= 0).
scalar latticeGrowthRate(const LatticeStiffness& stiffness, scalar pressureOverRho, scalar dp);

/// The frequency (1/s) of the stiffest shear mode at the pressure P = rho * pressureOverRho,
/// sqrt(maximum P / rho) / dp: the solver's step keeps dt times it below controlDict's
/// maxLatticeNumber (TimeStepControl).
scalar latticeFrequency(const LatticeStiffness& stiffness, scalar pressureOverRho, scalar dp);

/// For a kernel whose lattice is unstable (`stiffness` its latticeStiffnessSummary), the
/// start-up warning: the kernel, its least stiff mode, and the e-folding time at the pressure
/// rho * pressureOverRho when that is > 0; empty for a stable one.
std::string latticeStabilityWarning(const Discretisation& discretisation,
                                    const LatticeStiffness& stiffness, scalar pressureOverRho);

} // namespace ISPH
