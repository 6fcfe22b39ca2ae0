#pragma once
// Velocity and position corrections after the projection (paper section 2, after eq. 12),
// each switched on by its sub-dictionary in the `corrections` dictionary of
// system/isphSolution:
//   XSPH      { coefficient 0.05; }                  // Monaghan (2005)
//   collision { restitution 0.5; distance 0.75; }    // eqs. 13-14, Kruisbrink et al. (2018)
//   shifting  { coefficient 4; maxShift 0.1; }       // Lind et al. (2012), beyond the paper

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/solver/FlowFields.hpp"

#include <optional>

namespace ISPH
{

/// XSPH: u_i += eps sum_j (m_j / rho_ij) (u_j - u_i) W_ij over fluid neighbours, with
/// rho_ij = (rho_i + rho_j)/2; conserves linear and angular momentum.
class XSPHCorrection
{
public:
    explicit XSPHCorrection(const Dictionary& dict);
    /// Uses fields.ax/az as scratch.
    void apply(const NeighbourList& list, ParticleSet& particles, FlowFields& fields) const;

private:
    scalar coefficient_;
};

/// Particle collision (eq. 14): pairs closer than distance * dp that approach each other
/// exchange normal momentum, u_i -= sum_j m_j/(m_i + m_j) (1 + C_R) (u_ij . r_ij) r_ij / r_ij^2
/// (the mass ratio is m_j/(m_i + m_j) by momentum conservation; the paper's m_i is the same
/// for equal masses). A boundary neighbour acts as an infinite mass (ratio 1).
class CollisionCorrection
{
public:
    CollisionCorrection(const Dictionary& dict, scalar dp);
    void apply(const NeighbourList& list, ParticleSet& particles, FlowFields& fields) const;

private:
    scalar restitution_;
    scalar distance_;
};

/// Fickian particle shifting (Lind et al. 2012, with the velocity-scaled coefficient of Xu et
/// al. 2009): dr_i = -D grad C_i with D = A h U_max dt (U_max the largest fluid speed) and
///   grad C_i = sum_j V_j (1 + 0.2 (W_ij / W(dp))^4) grad_i W_ij ,
/// limited to maxShift * dp. At the free surface (and next to it) only the component
/// tangential to the surface is kept (normal n = -grad C / |grad C| of the surface particle).
/// Velocity is carried to the new position by a Taylor expansion, u += dr . grad u.
class ParticleShifting
{
public:
    ParticleShifting(const Dictionary& dict, scalar h, scalar dp, scalar W_dp);
    /// Computes the shift at the positions of `list` and adds it to the particle positions.
    void apply(const NeighbourList& list, ParticleSet& particles, FlowFields& fields,
               scalar dt) const;

private:
    scalar coefficient_;
    scalar maxShift_;
    scalar h_;
    scalar dp_;
    scalar Wdp_;
};

} // namespace ISPH
