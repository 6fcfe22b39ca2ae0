// Martin & Moyce (1952) and Koshizuka & Oka (1996) surge-front data and the interpolation of
// Martin & Moyce's front.

#include "ISPH/theory/DamBreak.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace ISPH;

// The interpolation gives Z at each measured T (1e-12 relative).
TEST(TheoryDamBreak, InterpolationReproducesTheMeasuredPointsTo1e12)
{
    for (const auto& point : martinMoyce1952SurgeFront)
    {
        EXPECT_NEAR(martinMoyceSurgeFront(point.T), point.Z, 1e-12 * point.Z)
            << "Z at T = " << point.T;
    }
}

// Z(T) never decreases over the data range (1000 samples), nor do the data of either source.
TEST(TheoryDamBreak, SurgeFrontIsMonotone)
{
    const scalar first = martinMoyce1952SurgeFront.front().T;
    const scalar last = martinMoyce1952SurgeFront.back().T;
    scalar previous = martinMoyceSurgeFront(first);
    for (int i = 1; i <= 1000; ++i)
    {
        const scalar T = first + (last - first) * i / 1000;
        const scalar Z = martinMoyceSurgeFront(std::min(T, last));
        EXPECT_GE(Z, previous) << "Z at T = " << T;
        previous = Z;
    }
    for (std::size_t i = 1; i < koshizukaOka1996SurgeFront.size(); ++i)
    {
        EXPECT_GT(koshizukaOka1996SurgeFront[i].T, koshizukaOka1996SurgeFront[i - 1].T);
        EXPECT_GT(koshizukaOka1996SurgeFront[i].Z, koshizukaOka1996SurgeFront[i - 1].Z);
    }
    for (std::size_t i = 1; i < martinMoyce1952SurgeFront.size(); ++i)
    {
        EXPECT_GT(martinMoyce1952SurgeFront[i].T, martinMoyce1952SurgeFront[i - 1].T);
        EXPECT_GT(martinMoyce1952SurgeFront[i].Z, martinMoyce1952SurgeFront[i - 1].Z);
    }
}

// T outside [0.832, 6.306] is a FatalError (no extrapolation of measured data).
TEST(TheoryDamBreak, OutsideTheMeasuredRangeIsAnError)
{
    EXPECT_THROW(martinMoyceSurgeFront(0.5), FatalError);
    EXPECT_THROW(martinMoyceSurgeFront(6.4), FatalError);
}
