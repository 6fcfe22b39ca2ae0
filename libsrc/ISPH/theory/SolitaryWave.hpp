#pragma once
// The solitary wave of amplitude a on still water of depth d, and Goring's piston wave maker.
//
// Boussinesq (1872) profile, the crest at x = c t:
//   eta(x, t) = a sech^2[ sqrt(3 a / (4 d^3)) (x - c t) ],   c = sqrt(g (d + a)).
// Laitone (1960), J. Fluid Mech. 9, second-order celerity with eps = a / d:
//   c = sqrt(g d) (1 + eps / 2 - 3 eps^2 / 20).
// Goring (1978), Caltech report KH-R-38, piston paddle at X(t) generating the Boussinesq wave:
//   dX/dt = c eta(X, t) / (d + eta(X, t)).

#include "ISPH/core/Types.hpp"

namespace ISPH
{

/// The Boussinesq celerity sqrt(g (d + a)). Throws FatalError unless a >= 0, d > 0 and g > 0.
scalar solitaryWaveCelerity(scalar a, scalar d, scalar g);

/// Laitone's celerity sqrt(g d) (1 + eps / 2 - 3 eps^2 / 20), eps = a / d.
scalar laitoneCelerity(scalar a, scalar d, scalar g);

/// The Boussinesq surface elevation eta(x, t) (crest at x = c t).
scalar solitaryWaveElevation(scalar x, scalar t, scalar a, scalar d, scalar g);

/// Goring's paddle velocity dX/dt = c eta(X, t) / (d + eta(X, t)) at the paddle position X.
scalar goringPaddleVelocity(scalar X, scalar t, scalar a, scalar d, scalar g);

} // namespace ISPH
