#pragma once
// Incident and reflected regular waves from gauges in a flume: the two-gauge method of Goda &
// Suzuki (1976, "Estimation of incident and reflected waves in random wave experiments", Proc.
// 15th Coastal Eng. Conf., 828-845) at the wave frequency, and its least-squares extension to
// three or more gauges of Mansard & Funke (1980, "The measurement of incident and reflected
// spectra using a least squares method", Proc. 17th Coastal Eng. Conf., 154-172).
//
// At each gauge x_j the first harmonic of the record, eta = c + Re(Z_j e^{i omega t}) (fitted
// by least squares, absolute times so that the gauges' phases agree), is the sum of a wave
// travelling in +x and one in -x with the linear wave number k:
//   Z_j = A_I e^{-i k x_j} + A_R e^{+i k x_j}.
// Two gauges give A_I, A_R exactly (Goda & Suzuki); more give the least-squares pair
// (Mansard & Funke). H_I = 2|A_I|, H_R = 2|A_R|, K_r = H_R / H_I.
// With a spatial damping k_i of both waves (1/m; SPH's numerical damping, or a mud's), each
// decays along its own direction of travel about the gauges' mean position x_m:
//   Z_j = A_I e^{-(i k + k_i)(x_j - x_m)} + A_R e^{(i k + k_i)(x_j - x_m)},
// and K_r is the ratio at x_m. Without it (k_i = 0) a decay of the incident wave across the
// gauges reads as a reflection of about (1 - e^{-k_i dx}) / (2 |sin k dx|).
// The system is singular when the gauges lie a multiple of half a wavelength apart: the
// normal matrix has the eigenvalues n +- |sum_j e^{2 i k x_j}|, and the separation is refused
// when 1 - |sum_j e^{2 i k x_j}| / n < 1 - cos(0.1 pi) (for two gauges: Goda & Suzuki's
// 0.05 < dx / L < 0.45, modulo half wavelengths).

#include "ISPH/core/Types.hpp"

#include <complex>
#include <vector>

namespace ISPH
{

/// The complex first-harmonic amplitude Z of eta = c + Re(Z e^{i omega t}) over the samples.
/// Throws FatalError with fewer than 3 samples.
std::complex<scalar> firstHarmonicAmplitude(const std::vector<scalar>& t,
                                            const std::vector<scalar>& eta, scalar omega);

struct WaveSeparation
{
    scalar k = 0;               // wave number used (rad/m)
    scalar incidentHeight = 0;  // H_I (m)
    scalar reflectedHeight = 0; // H_R (m)
    scalar Kr = 0;              // H_R / H_I (at `reference` when ki > 0)
    scalar ki = 0;              // the spatial damping assumed (1/m)
    scalar reference = 0;       // the gauges' mean x (m)
    scalar residual = 0;        // rms |Z_j - fit| over the gauges (m); 0 for two gauges
    scalar conditioning = 0;    // 1 - |sum e^{2ikx}| / n, in [0, 1]: 1 - |cos k dx| for two
};

/// Separates the waves at the gauges x (m) with first-harmonic amplitudes Z (m) for the wave
/// number k and the spatial damping ki (>= 0). Throws FatalError with fewer than two gauges,
/// sizes that differ, k <= 0, ki < 0 or gauges too close to a multiple of half a wavelength
/// apart.
WaveSeparation separateIncidentReflected(const std::vector<scalar>& x,
                                         const std::vector<std::complex<scalar>>& Z, scalar k,
                                         scalar ki = 0);

} // namespace ISPH
