#pragma once
// Plane Poiseuille flow of a Bingham fluid and the Papanastasiou regularisation.
//
// Channel -H <= y <= H driven by the pressure gradient (or rho times the body force) G > 0;
// yield stress tau_y, plastic viscosity mu_B (the classical solution, e.g. Bird, Dai & Yarusso
// 1983, "The rheology and flow of viscoplastic materials", Rev. Chem. Eng. 1):
//   plug half-width  y0 = tau_y / G (limited to H: no flow when tau_y >= G H),
//   yielded region   y0 <= |y| <= H:  u = G (H^2 - y^2) / (2 mu_B) - tau_y (H - |y|) / mu_B,
//   plug             |y| <= y0:       u_p = G (H - y0)^2 / (2 mu_B),
//   flow rate per unit width  Q = (2 G H^3 / (3 mu_B)) [1 - 1.5 (y0/H) + 0.5 (y0/H)^3].
//
// Papanastasiou (1987), "Flows of materials with yield", J. Rheol. 31:
//   mu_eff(gammaDot) = mu_B + tau_y (1 - exp(-m gammaDot)) / gammaDot,
// with gammaDot = sqrt(2 D:D) >= 0; it tends to mu_B + tau_y m as gammaDot -> 0.

#include "ISPH/core/Types.hpp"

namespace ISPH
{

/// y0 = min(tau_y / G, H). Throws FatalError unless H > 0, G > 0 and tau_y >= 0.
scalar binghamPlugHalfWidth(scalar H, scalar G, scalar tauY);

/// u_p = G (H - y0)^2 / (2 mu_B). Throws FatalError on the arguments above or mu_B <= 0.
scalar binghamPlugVelocity(scalar H, scalar G, scalar tauY, scalar muB);

/// The velocity u(y) across the channel. Throws FatalError for |y| > H or bad arguments.
scalar binghamVelocity(scalar y, scalar H, scalar G, scalar tauY, scalar muB);

/// The flow rate per unit width Q = integral of u over -H <= y <= H.
scalar binghamFlowRate(scalar H, scalar G, scalar tauY, scalar muB);

/// The Papanastasiou effective viscosity for the shear-rate magnitude gammaDot >= 0 and the
/// exponent m; exactly mu_B + tau_y m at gammaDot = 0.
scalar papanastasiouViscosity(scalar gammaDot, scalar muB, scalar tauY, scalar m);

} // namespace ISPH
