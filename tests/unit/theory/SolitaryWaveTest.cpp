// The Boussinesq solitary wave, Laitone's celerity and Goring's paddle velocity (g = 9.81 m/s^2,
// a = 0.03 m on d = 0.1 m, the verification notes' case).

#include "ISPH/theory/SolitaryWave.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

using namespace ISPH;

namespace
{

const scalar g = 9.81;
const scalar a = 0.03;
const scalar d = 0.1;

} // namespace

// Boussinesq celerity c = sqrt(g (d + a)) = 1.1293 m/s to 1e-4 relative.
TEST(TheorySolitaryWave, BoussinesqCelerityTo1e4Relative)
{
    EXPECT_NEAR(solitaryWaveCelerity(a, d, g), 1.1293, 1e-4 * 1.1293) << "celerity";
}

// eta(c t, t) = a (1e-12 relative) and eta is symmetric about the crest (1e-12 of a).
TEST(TheorySolitaryWave, CrestHeightAndSymmetryTo1e12)
{
    const scalar c = solitaryWaveCelerity(a, d, g);
    for (const scalar t : {0.0, 0.5, 2.0})
    {
        EXPECT_NEAR(solitaryWaveElevation(c * t, t, a, d, g), a, 1e-12 * a)
            << "crest height at t = " << t;
        for (const scalar s : {0.01, 0.1, 0.3, 1.0})
        {
            EXPECT_NEAR(solitaryWaveElevation(c * t + s, t, a, d, g),
                        solitaryWaveElevation(c * t - s, t, a, d, g), 1e-12 * a)
                << "eta(ct + s) - eta(ct - s) at s = " << s << ", t = " << t;
        }
    }
}

// Laitone's and Boussinesq's celerities agree to first order in eps = a/d: their difference,
// over sqrt(g d) eps^2, tends to 3/20 - 1/8 = 1/40 (1e-2 relative at eps = 1e-3).
TEST(TheorySolitaryWave, LaitoneCelerityAgreesToFirstOrder)
{
    const scalar eps = 1e-3;
    const scalar difference =
        (solitaryWaveCelerity(eps * d, d, g) - laitoneCelerity(eps * d, d, g)) /
        (std::sqrt(g * d) * eps * eps);
    EXPECT_NEAR(difference, 1.0 / 40, 1e-2 / 40) << "(c_B - c_L) / (sqrt(g d) eps^2)";
}

// Goring's paddle moves at c a / (d + a) under the crest and at rest far from it (1e-12
// relative to c), symmetric in time about the crest's passage.
TEST(TheorySolitaryWave, GoringPaddleVelocity)
{
    const scalar c = solitaryWaveCelerity(a, d, g);
    EXPECT_NEAR(goringPaddleVelocity(0, 0, a, d, g), c * a / (d + a), 1e-12 * c)
        << "paddle velocity under the crest";
    EXPECT_NEAR(goringPaddleVelocity(0, 100, a, d, g), 0, 1e-12 * c)
        << "paddle velocity long after the crest";
    EXPECT_NEAR(goringPaddleVelocity(0, 0.3, a, d, g), goringPaddleVelocity(0, -0.3, a, d, g),
                1e-12 * c)
        << "paddle velocity symmetric in time";
    EXPECT_THROW(solitaryWaveCelerity(a, 0, g), FatalError);
}
