#pragma once
// Linear (Airy) waves over a flat bed of depth h and the piston wave maker.
//
// Dispersion relation: omega^2 = g k tanh(k h) (e.g. Dean & Dalrymple 1991, Water Wave Mechanics
// for Engineers and Scientists, ch. 3), solved for k by Newton's method on
// x tanh x = omega^2 h / g with x = k h, from x0 = y / sqrt(tanh y), y = omega^2 h / g (exact in
// both the deep-water limit x = y and the shallow-water limit x = sqrt(y)).
// Wavelength L = 2 pi / k, celerity c = L / T.
//
// Piston wave maker (Biesel & Suquet 1951, La Houille Blanche 6; Dean & Dalrymple ch. 6), wave
// height H for the full stroke S:  H / S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh), evaluated as 2
// tanh(kh) / (1 + 2kh / sinh 2kh), which does not overflow in deep water (H/S -> 2) and tends to kh
// in shallow water. It holds beyond the evanescent modes, about 3 h from the paddle.

#include "ISPH/core/Types.hpp"

namespace ISPH
{

/// The wave number k for the angular frequency omega, depth h and gravity g. Throws FatalError
/// unless omega, h and g are > 0.
scalar waveNumber(scalar omega, scalar h, scalar g);

/// The wavelength 2 pi / k for the period T.
scalar wavelength(scalar T, scalar h, scalar g);

/// The phase celerity L / T for the period T.
scalar waveCelerity(scalar T, scalar h, scalar g);

/// The group velocity c_g = (omega / 2k)(1 + 2kh / sinh 2kh) of the wave (omega, k) in depth h.
scalar groupVelocity(scalar omega, scalar k, scalar h);

/// Biesel's piston transfer function H / S for the wave number k and depth h (k h > 0).
scalar pistonHeightToStroke(scalar k, scalar h);

} // namespace ISPH
