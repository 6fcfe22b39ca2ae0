// Morris, Fox & Zhu (1997) start-up Poiseuille and Couette flows against the centreline values
// recomputed independently in the verification notes (5 digits), plus their boundary values,
// symmetry and steady limits.

#include "ISPH/theory/StartupFlows.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

using namespace ISPH;

namespace
{

const scalar L = 1e-3;
const scalar nu = 1e-6;
const scalar F = 1e-4;
const scalar v0 = 1.25e-5;

struct CentrelineValue
{
    scalar t;
    scalar poiseuille;
    scalar couette;
};

const CentrelineValue table[] = {{0.0225, 2.2327e-6, 2.3028e-7},
                                 {0.045, 4.2346e-6, 1.1948e-6},
                                 {0.1125, 8.2499e-6, 3.6284e-6},
                                 {0.225, 1.1100e-5, 5.3863e-6},
                                 {1.0, 1.2499e-5, 6.2496e-6}};

} // namespace

// u(L/2, t) of both flows to 5e-4 relative (the table has 5 significant digits).
TEST(TheoryStartupFlows, CentrelineVelocityMatchesTableTo5e4Relative)
{
    const scalar tolerance = 5e-4;
    for (const auto& row : table)
    {
        EXPECT_NEAR(poiseuilleStartupVelocity(L / 2, row.t, F, nu, L), row.poiseuille,
                    tolerance * row.poiseuille)
            << "Poiseuille u(L/2) at t = " << row.t;
        EXPECT_NEAR(couetteStartupVelocity(L / 2, row.t, v0, nu, L), row.couette,
                    tolerance * row.couette)
            << "Couette u(L/2) at t = " << row.t;
    }
}

// u = 0 at the plates at rest and u = v0 at the moving one, to 1e-12 of the velocity scale, at
// every time including t = 0 (where the series is cut at 1000 terms).
TEST(TheoryStartupFlows, BoundaryValuesTo1e12OfTheScale)
{
    const scalar uMax = F * L * L / (8 * nu);
    for (const scalar t : {0.0, 0.001, 0.0225, 0.225, 1.0})
    {
        EXPECT_NEAR(poiseuilleStartupVelocity(0, t, F, nu, L), 0, 1e-12 * uMax)
            << "Poiseuille u(0) at t = " << t;
        EXPECT_NEAR(poiseuilleStartupVelocity(L, t, F, nu, L), 0, 1e-12 * uMax)
            << "Poiseuille u(L) at t = " << t;
        EXPECT_NEAR(couetteStartupVelocity(0, t, v0, nu, L), 0, 1e-12 * v0)
            << "Couette u(0) at t = " << t;
        EXPECT_NEAR(couetteStartupVelocity(L, t, v0, nu, L), v0, 1e-12 * v0)
            << "Couette u(L) at t = " << t;
    }
}

// Poiseuille u(y) = u(L - y) to 1e-12 of the centreline velocity.
TEST(TheoryStartupFlows, PoiseuilleIsSymmetricAboutTheCentreTo1e12)
{
    const scalar uMax = F * L * L / (8 * nu);
    for (const scalar t : {0.0225, 0.1125, 1.0})
    {
        for (const scalar s : {0.05, 0.1, 0.25, 0.4})
        {
            EXPECT_NEAR(poiseuilleStartupVelocity(s * L, t, F, nu, L),
                        poiseuilleStartupVelocity((1 - s) * L, t, F, nu, L), 1e-12 * uMax)
                << "Poiseuille u(y) - u(L - y) at y/L = " << s << ", t = " << t;
        }
    }
}

// Steady centreline Poiseuille velocity F L^2 / (8 nu) = 1.25e-5 m/s (1e-12 relative); both
// start-up flows reach their steady profiles by t = 10 s (1e-12 of the scale) and are at rest
// at t = 0 for y <= 0.7 L (1e-3 of the scale: there the 1000 terms of the Couette series, which
// converges slowly at t = 0 and not uniformly near the moving plate, are cut).
TEST(TheoryStartupFlows, SteadyAndInitialLimits)
{
    EXPECT_NEAR(poiseuilleSteadyVelocity(L / 2, F, nu, L), 1.25e-5, 1e-12 * 1.25e-5)
        << "steady Poiseuille u(L/2)";
    const scalar uMax = F * L * L / (8 * nu);
    for (const scalar s : {0.1, 0.3, 0.5, 0.7})
    {
        EXPECT_NEAR(poiseuilleStartupVelocity(s * L, 10, F, nu, L),
                    poiseuilleSteadyVelocity(s * L, F, nu, L), 1e-12 * uMax)
            << "Poiseuille u at y/L = " << s << ", t = 10 s";
        EXPECT_NEAR(couetteStartupVelocity(s * L, 10, v0, nu, L),
                    couetteSteadyVelocity(s * L, v0, L), 1e-12 * v0)
            << "Couette u at y/L = " << s << ", t = 10 s";
        EXPECT_NEAR(poiseuilleStartupVelocity(s * L, 0, F, nu, L), 0, 1e-3 * uMax)
            << "Poiseuille u at y/L = " << s << ", t = 0";
        EXPECT_NEAR(couetteStartupVelocity(s * L, 0, v0, nu, L), 0, 1e-3 * v0)
            << "Couette u at y/L = " << s << ", t = 0";
    }
}

// y outside [0, L] and t < 0 are FatalErrors (where the series would diverge or mean nothing).
TEST(TheoryStartupFlows, PointsOutsideTheGapOrNegativeTimeAreErrors)
{
    EXPECT_THROW(poiseuilleStartupVelocity(-1e-6, 0.1, F, nu, L), FatalError);
    EXPECT_THROW(couetteStartupVelocity(1.1 * L, 0.1, v0, nu, L), FatalError);
    EXPECT_THROW(couetteStartupVelocity(L / 2, -0.1, v0, nu, L), FatalError);
}
