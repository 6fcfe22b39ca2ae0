#pragma once
// Least-squares fit of a damped oscillation
//     y(t) = A exp(-delta t) cos(omega t + phi) + c
// to samples (t_i, y_i), for measuring the period 2 pi / omega and the decay of a sloshing mode
// (amplitude kept per period exp(-delta T)).
//
// Method: the model is linear in (A cos phi, A sin phi, c) for given (omega, delta) (variable
// projection). The start value of omega is the best of a scan of the undamped projection over
// the frequencies that the sampling resolves; then Levenberg-Marquardt on all five parameters.
// Times are shifted to the first sample internally, so exp(-delta t) stays bounded.

#include "ISPH/core/Types.hpp"

#include <vector>

namespace ISPH
{

struct DampedOscillationFit
{
    scalar amplitude = 0; ///< A at t = 0 (>= 0)
    scalar decayRate = 0; ///< delta (1/s); > 0 decays
    scalar omega = 0;     ///< angular frequency (rad/s)
    scalar phase = 0;     ///< phi (rad), in (-pi, pi]
    scalar offset = 0;    ///< c
    scalar rms = 0;       ///< RMS residual of the fit
    int iterations = 0;

    scalar period() const;
    /// exp(-delta T): the fraction of the amplitude kept over one period.
    scalar keptPerPeriod() const;
    scalar operator()(scalar t) const;
};

/// Fits the samples (at least 6, spanning at least about one period). `omegaGuess` > 0 skips
/// the frequency scan and starts from it. Throws FatalError on too few or mismatched samples.
DampedOscillationFit fitDampedOscillation(const std::vector<scalar>& t,
                                          const std::vector<scalar>& y, scalar omegaGuess = 0);

} // namespace ISPH
