// Plane Bingham Poiseuille flow against the worked example of the verification notes, its flow
// rate against a quadrature of the profile, and the Papanastasiou viscosity's limits.

#include "ISPH/theory/BinghamPoiseuille.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

using namespace ISPH;

namespace
{

const scalar H = 0.05;
const scalar G = 100;
const scalar tauY = 2;
const scalar muB = 0.1;

/// Simpson's rule for the profile on [a, b] with n (even) intervals.
scalar integrateProfile(scalar a, scalar b, int n)
{
    const scalar step = (b - a) / n;
    scalar sum = binghamVelocity(a, H, G, tauY, muB) + binghamVelocity(b, H, G, tauY, muB);
    for (int i = 1; i < n; ++i)
    {
        sum += (i % 2 == 1 ? 4 : 2) * binghamVelocity(a + i * step, H, G, tauY, muB);
    }
    return sum * step / 3;
}

} // namespace

// y0 = 0.02 m, u_p = 0.45 m/s, Q = 0.036 m^2/s, each to 1e-12 relative.
TEST(TheoryBinghamPoiseuille, WorkedExampleTo1e12Relative)
{
    EXPECT_NEAR(binghamPlugHalfWidth(H, G, tauY), 0.02, 1e-12 * 0.02) << "plug half-width y0";
    EXPECT_NEAR(binghamPlugVelocity(H, G, tauY, muB), 0.45, 1e-12 * 0.45) << "plug velocity u_p";
    EXPECT_NEAR(binghamVelocity(0, H, G, tauY, muB), 0.45, 1e-12 * 0.45) << "u(0)";
    EXPECT_NEAR(binghamFlowRate(H, G, tauY, muB), 0.036, 1e-12 * 0.036) << "flow rate Q";
}

// Q equals Simpson's rule over the profile (on the plug and each yielded side separately, 1000
// intervals each) to 1e-8 relative; u = 0 at the walls (1e-12 of u_p).
TEST(TheoryBinghamPoiseuille, FlowRateIsTheIntegralOfTheProfileTo1e8Relative)
{
    const scalar y0 = binghamPlugHalfWidth(H, G, tauY);
    const scalar Q = integrateProfile(-H, -y0, 1000) + integrateProfile(-y0, y0, 1000) +
                     integrateProfile(y0, H, 1000);
    EXPECT_NEAR(binghamFlowRate(H, G, tauY, muB), Q, 1e-8 * Q) << "Q against quadrature";
    EXPECT_NEAR(binghamVelocity(H, H, G, tauY, muB), 0, 1e-12 * 0.45) << "u(H)";
    EXPECT_NEAR(binghamVelocity(-H, H, G, tauY, muB), 0, 1e-12 * 0.45) << "u(-H)";
}

// At y0 the yielded profile meets the plug velocity (1e-12 relative) with zero slope (the
// one-sided difference over 1e-7 m is below 1e-4 of u_p / H).
TEST(TheoryBinghamPoiseuille, ProfileIsContinuousAndFlatAtThePlugEdge)
{
    const scalar y0 = binghamPlugHalfWidth(H, G, tauY);
    const scalar up = binghamPlugVelocity(H, G, tauY, muB);
    const scalar dy = 1e-7;
    for (const scalar side : {-1.0, 1.0})
    {
        const scalar yielded = binghamVelocity(side * (y0 + dy), H, G, tauY, muB);
        EXPECT_NEAR(binghamVelocity(side * y0, H, G, tauY, muB), up, 1e-12 * up)
            << "u at the plug edge, side " << side;
        EXPECT_NEAR((yielded - up) / dy, 0, 1e-4 * up / H)
            << "du/dy at the plug edge, side " << side;
    }
}

// No flow when the yield stress exceeds the wall stress G H: y0 = H, u = 0, Q = 0 (exactly).
TEST(TheoryBinghamPoiseuille, UnyieldedChannelDoesNotFlow)
{
    const scalar strong = 1.5 * G * H;
    EXPECT_EQ(binghamPlugHalfWidth(H, G, strong), H) << "y0";
    EXPECT_EQ(binghamVelocity(0.01, H, G, strong, muB), 0) << "u";
    EXPECT_EQ(binghamFlowRate(H, G, strong, muB), 0) << "Q";
    EXPECT_THROW(binghamVelocity(1.01 * H, H, G, tauY, muB), FatalError);
}

// mu_eff(0) = mu_B + tau_y m exactly and mu_eff(1e-14) to 1e-12 relative (no cancellation in
// 1 - exp(-m gammaDot)); for m gammaDot = 1000
// the stress mu_eff gammaDot is tau_y + mu_B gammaDot (1e-12 relative: exp(-1000) underflows).
TEST(TheoryBinghamPoiseuille, PapanastasiouViscosityLimits)
{
    const scalar m = 100;
    const scalar zeroShearLimit = muB + tauY * m;
    EXPECT_EQ(papanastasiouViscosity(0, muB, tauY, m), zeroShearLimit) << "mu_eff(0)";
    EXPECT_NEAR(papanastasiouViscosity(1e-14, muB, tauY, m), zeroShearLimit, 1e-12 * zeroShearLimit)
        << "mu_eff(1e-14)";
    const scalar gammaDot = 1000 / m;
    EXPECT_NEAR(papanastasiouViscosity(gammaDot, muB, tauY, m) * gammaDot, tauY + muB * gammaDot,
                1e-12 * (tauY + muB * gammaDot))
        << "Papanastasiou stress at m gammaDot = 1000";
    EXPECT_THROW(papanastasiouViscosity(-1, muB, tauY, m), FatalError);
}
