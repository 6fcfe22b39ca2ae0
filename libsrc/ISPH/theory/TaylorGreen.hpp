#pragma once
// The decaying Taylor-Green vortex in the doubly periodic box of side L (Taylor & Green 1937,
// Proc. R. Soc. A 158; the exact two-dimensional Navier-Stokes solution, as used for SPH by
// Adami, Hu & Adams 2013, J. Comput. Phys. 241), with k = 2 pi / L, in (x, z):
//   u = -U cos(kx) sin(kz) exp(-2 nu k^2 t),   w = U sin(kx) cos(kz) exp(-2 nu k^2 t),
//   p = -(rho U^2 / 4) (cos(2kx) + cos(2kz)) exp(-4 nu k^2 t).
// The kinetic energy decays as exp(-4 nu k^2 t), max |u| as exp(-2 nu k^2 t).

#include "ISPH/core/Types.hpp"

namespace ISPH
{

/// exp(-2 nu k^2 t): the decay of the velocity (max |u| = U times this).
scalar taylorGreenVelocityDecay(scalar t, scalar L, scalar nu);

/// exp(-4 nu k^2 t): the decay of the kinetic energy (and of the pressure).
scalar taylorGreenEnergyDecay(scalar t, scalar L, scalar nu);

/// The velocity (u, w) at `position` and time t for the amplitude U.
vector taylorGreenVelocity(const vector& position, scalar t, scalar U, scalar L, scalar nu);

/// The pressure at `position` and time t for the amplitude U and density rho.
scalar taylorGreenPressure(const vector& position, scalar t, scalar U, scalar L, scalar nu,
                           scalar rho);

} // namespace ISPH
