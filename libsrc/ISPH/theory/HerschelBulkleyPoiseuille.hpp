#pragma once
// Plane Poiseuille flow of a Herschel-Bulkley fluid, tau = tau_y + K gammaDot^n where it
// yields (e.g. Chhabra & Richardson 2008, "Non-Newtonian flow and applied rheology", sec. 3.3).
//
// Channel -H <= y <= H driven by the pressure gradient (or rho times the body force) G > 0.
// The shear stress is G |y|; the plug |y| <= y0 = tau_y / G (limited to H) moves rigidly, and
// in the yielded region gammaDot = ((G |y| - tau_y) / K)^(1/n). Integrating from the wall
// (u(H) = 0), with a = (n + 1)/n:
//   u(y) = (1 / (a G K^(1/n))) [ (G H - tau_y)^a - (G |y| - tau_y)^a ]  for y0 <= |y| <= H,
//   u_p  = (G H - tau_y)^a / (a G K^(1/n))                              in the plug.
// n = 1, K = mu_B is the Bingham solution (BinghamPoiseuille.hpp); tau_y = 0 the power-law
// fluid.

#include "ISPH/core/Types.hpp"

namespace ISPH
{

/// u(y) across the channel. Throws FatalError unless H, G, K, n > 0, tau_y >= 0 and |y| <= H.
scalar herschelBulkleyVelocity(scalar y, scalar H, scalar G, scalar tauY, scalar K, scalar n);

/// The plug speed u_p (0 when tau_y >= G H: the channel does not flow).
scalar herschelBulkleyPlugVelocity(scalar H, scalar G, scalar tauY, scalar K, scalar n);

} // namespace ISPH
