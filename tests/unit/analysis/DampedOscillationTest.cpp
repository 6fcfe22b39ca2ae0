// The damped-oscillation fit on synthetic samples: exact recovery without noise, and within
// the expected scatter with noise.

#include "ISPH/analysis/DampedOscillation.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ISPH;

namespace
{
struct Samples
{
    std::vector<scalar> t, y;
};

Samples sample(scalar A, scalar delta, scalar omega, scalar phi, scalar c, scalar t0, scalar t1,
               scalar dt, scalar noise = 0, unsigned seed = 1)
{
    Samples s;
    std::mt19937 random(seed);
    std::normal_distribution<scalar> normal(0, 1);
    for (scalar t = t0; t <= t1 + 1e-12; t += dt)
    {
        s.t.push_back(t);
        s.y.push_back(A * std::exp(-delta * t) * std::cos(omega * t + phi) + c +
                      noise * normal(random));
    }
    return s;
}
} // namespace

TEST(DampedOscillation, RecoversExactParameters)
{
    // The first sloshing mode of the standing-wave tutorial: T = 1.977 s, 10% lost per period.
    const scalar omega = 2 * M_PI / 1.977, delta = -std::log(0.9) / 1.977;
    const Samples s = sample(0.01, delta, omega, 0.3, 0.5, 0, 8, 0.02);
    const DampedOscillationFit fit = fitDampedOscillation(s.t, s.y);
    EXPECT_NEAR(fit.omega, omega, 1e-9 * omega);
    EXPECT_NEAR(fit.decayRate, delta, 1e-8);
    EXPECT_NEAR(fit.amplitude, 0.01, 1e-10);
    EXPECT_NEAR(fit.phase, 0.3, 1e-8);
    EXPECT_NEAR(fit.offset, 0.5, 1e-10);
    EXPECT_NEAR(fit.period(), 1.977, 1e-8);
    EXPECT_NEAR(fit.keptPerPeriod(), 0.9, 1e-8);
    EXPECT_LT(fit.rms, 1e-12);
    EXPECT_NEAR(fit(1.234), 0.01 * std::exp(-delta * 1.234) * std::cos(omega * 1.234 + 0.3) + 0.5,
                1e-11);
}

TEST(DampedOscillation, RecoversGrowthAndLateStart)
{
    // Growth (delta < 0), a negative amplitude sign absorbed in the phase, samples from t = 3.
    const Samples s = sample(-2, -0.05, 5, -1, 0, 3, 12, 0.05);
    const DampedOscillationFit fit = fitDampedOscillation(s.t, s.y);
    EXPECT_NEAR(fit.omega, 5, 1e-9);
    EXPECT_NEAR(fit.decayRate, -0.05, 1e-9);
    EXPECT_NEAR(fit.amplitude, 2, 1e-8);
    EXPECT_NEAR(std::remainder(fit.phase - (-1 + M_PI), 2 * M_PI), 0, 1e-8);
}

TEST(DampedOscillation, WithNoise)
{
    // Noise of 5% of the amplitude over four periods: the period within 0.2%, the kept
    // fraction within 0.01, over several seeds.
    const scalar T = 1.977, omega = 2 * M_PI / T, delta = -std::log(0.98) / T;
    for (unsigned seed = 1; seed <= 5; ++seed)
    {
        const Samples s = sample(0.01, delta, omega, 1.0, 0.0, 0, 4 * T, 0.02, 5e-4, seed);
        const DampedOscillationFit fit = fitDampedOscillation(s.t, s.y);
        EXPECT_NEAR(fit.period(), T, 2e-3 * T) << "seed " << seed;
        EXPECT_NEAR(fit.keptPerPeriod(), 0.98, 0.01) << "seed " << seed;
        EXPECT_NEAR(fit.amplitude, 0.01, 5e-4) << "seed " << seed;
        EXPECT_NEAR(fit.rms, 5e-4, 1e-4) << "seed " << seed;
    }
}

TEST(DampedOscillation, StartsFromAGuess)
{
    const Samples s = sample(1, 0.1, 3, 0, 0, 0, 10, 0.1);
    EXPECT_NEAR(fitDampedOscillation(s.t, s.y, 3.1).omega, 3, 1e-9);
}

TEST(DampedOscillation, RejectsTooFewOrMismatchedSamples)
{
    EXPECT_THROW(fitDampedOscillation({0, 1, 2}, {0, 1, 0}), FatalError);
    EXPECT_THROW(fitDampedOscillation({0, 1, 2, 3, 4, 5, 6}, {0, 1, 0}), FatalError);
}
