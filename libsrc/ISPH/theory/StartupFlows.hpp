#pragma once
// Start-up flows between two parallel plates at y = 0 and y = L, fluid at rest at t = 0, periodic
// in x: Morris, Fox & Zhu (1997), "Modeling low Reynolds number incompressible flows using SPH",
// J. Comput. Phys. 136 (the series solutions of the diffusion equation for u(y, t)).
//
// Poiseuille flow, driven from t = 0 by the body force F (both plates at rest):
//   u(y, t) = F y (L - y) / (2 nu)
//           - sum_{n>=0} 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L)
//                                                 exp(-(2n+1)^2 pi^2 nu t / L^2).
// Couette flow, the plate y = L set moving at v0 at t = 0 (no body force):
//   u(y, t) = v0 y / L + sum_{n>=1} (2 v0 / (n pi)) (-1)^n sin(n pi y / L) exp(-nu n^2 pi^2 t /
//   L^2).
//
// The series are summed until a term's bound (its amplitude, without the sine) is below 1e-16 of
// the velocity scale (the steady centreline velocity F L^2 / (8 nu), or v0), or for 1000 terms.

#include "ISPH/core/Types.hpp"

namespace ISPH
{

/// Start-up Poiseuille velocity u(y, t) for the body force F, kinematic viscosity nu and plate
/// spacing L. Throws FatalError for y outside [0, L], t < 0, or nu, L <= 0.
scalar poiseuilleStartupVelocity(scalar y, scalar t, scalar F, scalar nu, scalar L);

/// The steady limit t -> infinity: u = F y (L - y) / (2 nu).
scalar poiseuilleSteadyVelocity(scalar y, scalar F, scalar nu, scalar L);

/// Start-up Couette velocity u(y, t) for the moving plate's velocity v0 at y = L. Throws
/// FatalError for y outside [0, L], t < 0, or nu, L <= 0.
scalar couetteStartupVelocity(scalar y, scalar t, scalar v0, scalar nu, scalar L);

/// The steady limit t -> infinity: u = v0 y / L.
scalar couetteSteadyVelocity(scalar y, scalar v0, scalar L);

} // namespace ISPH
