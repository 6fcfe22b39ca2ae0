// Herschel-Bulkley plane Poiseuille flow: the Bingham limit, the stress balance of its
// yielded region, no slip at the wall and the plug.

#include "ISPH/theory/HerschelBulkleyPoiseuille.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/theory/BinghamPoiseuille.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ISPH;

namespace
{
const scalar H = 0.05, G = 100, tauY = 2;
}

// n = 1, K = mu_B is the Bingham profile to 1e-12 relative (u_p = 0.45 m/s).
TEST(TheoryHerschelBulkleyPoiseuille, BinghamLimit)
{
    for (scalar y : {-0.05, -0.03, -0.01, 0.0, 0.015, 0.02, 0.025, 0.049})
    {
        const scalar expected = binghamVelocity(y, H, G, tauY, 0.1);
        EXPECT_NEAR(herschelBulkleyVelocity(y, H, G, tauY, 0.1, 1), expected, 1e-12 * 0.45)
            << "y = " << y;
    }
    EXPECT_NEAR(herschelBulkleyPlugVelocity(H, G, tauY, 0.1, 1), 0.45, 1e-12 * 0.45);
}

// n = 0.5, K = 0.5 Pa s^0.5: u(H) = 0; the plug |y| <= 0.02 m moves at u_p; in the yielded
// region tau_y + K |du/dy|^n = G |y| (central differences, 1e-6 relative); u_p by hand:
// (G H - tau_y)^3 / (3 G K^2) = 27 / 75 = 0.36 m/s.
TEST(TheoryHerschelBulkleyPoiseuille, StressBalanceAndPlug)
{
    const scalar K = 0.5, n = 0.5;
    EXPECT_NEAR(herschelBulkleyPlugVelocity(H, G, tauY, K, n), 0.36, 1e-12);
    EXPECT_EQ(herschelBulkleyVelocity(H, H, G, tauY, K, n), 0.0);
    EXPECT_EQ(herschelBulkleyVelocity(-0.01, H, G, tauY, K, n),
              herschelBulkleyPlugVelocity(H, G, tauY, K, n));
    const scalar step = 1e-7;
    for (scalar y : {0.022, 0.03, 0.04, 0.049})
    {
        const scalar slope = (herschelBulkleyVelocity(y + step, H, G, tauY, K, n) -
                              herschelBulkleyVelocity(y - step, H, G, tauY, K, n)) /
                             (2 * step);
        const scalar stress = tauY + K * std::pow(std::abs(slope), n);
        EXPECT_NEAR(stress, G * y, 1e-6 * G * y) << "y = " << y;
    }
}

// tau_y >= G H: no flow; bad arguments throw.
TEST(TheoryHerschelBulkleyPoiseuille, UnyieldedAndBadArguments)
{
    EXPECT_EQ(herschelBulkleyPlugVelocity(H, G, 6, 0.5, 0.5), 0.0);
    EXPECT_THROW(herschelBulkleyVelocity(0.06, H, G, tauY, 0.5, 0.5), FatalError);
    EXPECT_THROW(herschelBulkleyVelocity(0, H, G, tauY, 0.5, 0), FatalError);
    EXPECT_THROW(herschelBulkleyVelocity(0, H, -1, tauY, 0.5, 0.5), FatalError);
}
