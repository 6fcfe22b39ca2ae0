#pragma once
// Wave heights at gauges and the spatial damping k_i: what the waveProbes post-processor computes
// from the surfaceElevation function object's
// postProcessing/<name>/<startTime>/surfaceElevation.dat
// ("# time [s]  z(x=0.5) [m]  ..." header, then one row per execution).
//
// - Zero-crossing height: the mean over the whole waves in the window (between successive
//   up-crossings of the window's mean level) of crest minus trough.
// - First-harmonic height: eta = c + a cos(omega t) + b sin(omega t) fitted by least squares over
//   the window at the period T; H = 2 sqrt(a^2 + b^2).
// - k_i: the least-squares line ln H = ln H0 - k_i x (paper eq. 45) through the gauges, with the
//   standard error of the slope sqrt(s^2 / sum (x - xbar)^2), s^2 = residual sum of squares /
//   (n-2).

#include "ISPH/core/Types.hpp"

#include <string>
#include <vector>

namespace ISPH
{

/// Gauge records: time and, per gauge x, the elevation (NaN where the gauge saw no fluid).
struct GaugeRecords
{
    std::vector<scalar> x;
    std::vector<scalar> time;
    std::vector<std::vector<scalar>> eta; // eta[gauge][sample]
};

/// Reads one surfaceElevation.dat. Throws FatalError naming the file when it is missing,
/// has no gauge header or a row of the wrong length.
GaugeRecords readSurfaceElevation(const std::string& path);

/// Appends `later` (a restart's folder) to `records`, dropping the samples of `records` at or
/// after later's first time. The gauges must agree.
void appendRecords(GaugeRecords& records, const GaugeRecords& later);

/// The samples of one gauge with t0 <= t <= t1 and a finite elevation.
void windowSamples(const GaugeRecords& records, std::size_t gauge, scalar t0, scalar t1,
                   std::vector<scalar>& t, std::vector<scalar>& eta);

struct ZeroCrossingWaves
{
    scalar height = 0; // mean crest-to-trough height of the whole waves (m); 0 when none
    scalar period = 0; // mean up-crossing period (s); 0 when none
    int waves = 0;
};

ZeroCrossingWaves zeroCrossingWaves(const std::vector<scalar>& t, const std::vector<scalar>& eta);

/// 2 |first-harmonic amplitude| at angular frequency omega. Throws with fewer than 3 samples.
scalar firstHarmonicHeight(const std::vector<scalar>& t, const std::vector<scalar>& eta,
                           scalar omega);

/// The least-squares line y = intercept + slope x, with the standard error of the slope
/// sqrt(s^2 / sxx), s^2 the residual sum of squares over (n - 2) (0 with two points);
/// sxx = sum (x - xbar)^2 (0: all x equal, and slope 0).
struct LineFit
{
    scalar slope = 0;
    scalar intercept = 0;
    scalar slopeError = 0;
    scalar sxx = 0;
};

LineFit fitLine(const std::vector<scalar>& x, const std::vector<scalar>& y);

struct DecayFit
{
    scalar ki = 0;          // 1/m
    scalar kiError = 0;     // standard error of k_i (1/m); 0 with two points
    scalar H0 = 0;          // height at x = 0 (m)
    std::size_t points = 0; // gauges used
};

/// The fit of ln H = ln H0 - k_i x over the gauges with xMin <= x <= xMax and H > 0. Throws
/// FatalError with fewer than two such gauges.
DecayFit fitExponentialDecay(const std::vector<scalar>& x, const std::vector<scalar>& H,
                             scalar xMin, scalar xMax);

} // namespace ISPH
