#pragma once
// The shear-rate magnitude of eq. 29,
//   gammaDot = sqrt(2 (du/dx)^2 + 2 (dw/dz)^2 + (du/dz + dw/dx)^2) ,
// in the two ways the paper compares (section 5.1, Fig. 4b), chosen in system/isphSchemes:
//   strainRate pairwise;   approach I: the velocity derivatives of each pair (eqs. 30-31),
//                          du/dx|_ij = (u_i - u_j)/r_ij (x_i - x_j)/r_ij, ..., give a pair
//                          shear rate gammaDot_ij by eq. 29; the particle's gammaDot_i is their
//                          kernel-weighted mean sum_j W_ij gammaDot_ij / sum_j W_ij (the paper
//                          does not say how the pair values combine; this is the Shepard mean).
//                          A pair sees only the projection of the gradient on its direction:
//                          on a simple shear u = S z the mean is 0.73 S on an isotropic support
//                          (the angular mean of |e_z| sqrt(1 + e_x^2)) and 0.61 S on the square
//                          lattice at h = 1.3 dp: why the paper prefers approach II.
//   strainRate support;    approach II (the default): the velocity gradient of particle i from
//                          its whole support, eqs. 38-39,
//                          grad u_i = sum_j V_j (u_j - u_i) (x) grad W_ij ,  V_j = m_j/rho_j =
//                          1/sigma_j, with `strainRateCorrection yes` (the default) multiplied by
//                          the correction matrix of eq. 35, L_i = [sum_j V_j grad W_ij (x) (r_j -
//                          r_i)]^-1, which makes it exact for a linear velocity field where the
//                          support is cut (walls, free surface).
// Boundary neighbours take the no-slip velocity extrapolated through the wall
// (viscous/NoSlipWall.hpp), the same image the viscous force uses.

#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <cstdint>
#include <vector>

namespace ISPH
{

class Dictionary;

struct StrainRateScheme
{
    enum class Approach
    {
        pairwise, // approach I, eqs. 30-31
        support   // approach II, eqs. 36-39
    };
    Approach approach = Approach::support;
    bool correction = true; // eq. 35's L_i, approach II only

    /// Reads `strainRate` (pairwise | support, default support) and, for support,
    /// `strainRateCorrection` (bool, default yes) from system/isphSchemes.
    static StrainRateScheme read(const Dictionary& schemes);
};

/// gammaDot_i (1/s) of every fluid particle i with `selected[phase_i]` set; 0 for the others.
/// `sigma` is the number density; dp the particle spacing (for the wall image).
void computeStrainRate(const NeighbourList& list, const ParticleSet& particles,
                       const std::vector<scalar>& sigma, const StrainRateScheme& scheme, scalar dp,
                       const std::vector<std::uint8_t>& selected, std::vector<scalar>& gammaDot);

} // namespace ISPH
