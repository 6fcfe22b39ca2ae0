// blockParticles set-up: lattices, polygons, tank and plate walls and their patches, masses and
// phases, initial conditions, overlap handling and the errors of system/blockParticlesDict.

#include "../dictionary/DictionaryTestSupport.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/setup/BlockParticles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;

namespace
{

const char* const transportText = R"(phases (water mud);
water { rho 1000; nu 1e-6; }
mud   { rho 1300; nu 1e-2; }
)";

const scalar gravity = 9.81;

struct Generated
{
    ParticleSet particles;
    Domain domain;
};

/// Runs BlockParticles on `text` as system/blockParticlesDict with two phases (water, mud).
Generated generate(const std::string& text, vector g = {0, -gravity})
{
    const Dictionary transport =
        Dictionary::readString(transportText, "constant/transportProperties");
    const Phases phases(transport);
    const Dictionary dict = Dictionary::readString(text, "system/blockParticlesDict");
    BlockParticles builder(dict, phases, g);
    Generated result;
    result.particles = builder.generate();
    result.domain = builder.domain();
    return result;
}

std::string errorOf(const std::string& text)
{
    return fatalMessage([&] { generate(text); });
}

/// "system/blockParticlesDict:<line>: keyword '<keyword>'" for the first line holding `needle`.
std::string where(const std::string& text, const std::string& needle, const std::string& keyword)
{
    const auto at = text.find(needle);
    EXPECT_NE(at, std::string::npos) << needle;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    return "system/blockParticlesDict:" + std::to_string(line) + ": keyword '" + keyword + "'";
}

std::size_t countOf(const ParticleSet& p, ParticleKind kind, int phase = -1)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        n += p.kind[i] == kind && (phase < 0 || p.phase[i] == phase);
    }
    return n;
}

/// Expected wall and dummy counts of a tank of nx by nz cells, from buildWalls: each closed
/// side has `rows` = 1 + dummyRows rows; bottom and top run `rows` further at a closed left or
/// right side (the corner fill), where only the first extra column's first row is wall.
std::pair<std::size_t, std::size_t> tankCounts(long nx, long nz, int dummyRows, bool bottom,
                                               bool top, bool left, bool right)
{
    const long rows = 1 + dummyRows;
    long wall = 0;
    long all = 0;
    for (bool closed : {bottom, top})
    {
        if (closed)
        {
            wall += nx + left + right;
            all += (nx + rows * (left + right)) * rows;
        }
    }
    for (bool closed : {left, right})
    {
        if (closed)
        {
            wall += nz;
            all += nz * rows;
        }
    }
    return {static_cast<std::size_t>(wall), static_cast<std::size_t>(all - wall)};
}

std::string tankDict(int dummyRows, const std::string& open)
{
    return "dp 0.01;\n"
           "fluid { water { type box; min (0 0); max (0.2 0.1); phase water; } }\n"
           "walls { tank { type tank; min (0 0); max (0.2 0.3); open (" +
           open + "); dummyRows " + std::to_string(dummyRows) + "; } }\n";
}

/// Particles of the kind in the patch.
std::size_t countInPatch(const ParticleSet& p, ParticleKind kind, std::int32_t patch)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        n += p.kind[i] == kind && p.patch[i] == patch;
    }
    return n;
}

/// Water in an open-top tank of 20 x 30 cells (dummyRows 2) under a 10-cell plate 'baffle'
/// (dummyRows 1) whose surface is at z = 0.15, the water's top at `waterTop`.
std::string tankAndBaffleDict(const std::string& waterTop, const std::string& overlap = "error")
{
    return "dp 0.01;\noverlap " + overlap +
           ";\n"
           "fluid { water { type box; min (0 0); max (0.2 " +
           waterTop +
           "); phase water; } }\n"
           "walls\n{\n"
           "    tank   { type tank; min (0 0); max (0.2 0.3); dummyRows 2; }\n"
           "    baffle { type plate; start (0.05 0.15); end (0.15 0.15); normal (0 1); "
           "dummyRows 1; }\n"
           "}\n";
}

/// Patches of the tank-and-baffle case: names in the order of `walls { }`; the tank's three
/// sides (corner fill included) are patch 0 with the counts of tankCounts, the baffle's rows
/// patch 1 at z = 0.145 (wall) and 0.135 (dummy) over x in (0.05, 0.15); fluid has no patch.
void expectTankAndBafflePatches(const ParticleSet& p)
{
    ASSERT_EQ(p.patchNames, (std::vector<std::string>{"tank", "baffle"}));
    const std::int32_t tank = p.patchIndex("tank");
    const std::int32_t baffle = p.patchIndex("baffle");
    const auto [tankWall, tankDummy] = tankCounts(20, 30, 2, true, false, true, true);
    EXPECT_EQ(countInPatch(p, ParticleKind::wall, tank), tankWall);
    EXPECT_EQ(countInPatch(p, ParticleKind::dummy, tank), tankDummy);
    EXPECT_EQ(countInPatch(p, ParticleKind::wall, baffle), 10u);
    EXPECT_EQ(countInPatch(p, ParticleKind::dummy, baffle), 10u);
    EXPECT_EQ(p.countInPatch(tank) + p.countInPatch(baffle) + p.countInPatch(ParticleSet::noPatch),
              p.size());
    EXPECT_EQ(p.countInPatch(ParticleSet::noPatch), countOf(p, ParticleKind::fluid));
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const std::string at = "(" + std::to_string(p.x[i]) + " " + std::to_string(p.z[i]) + ")";
        if (p.kind[i] == ParticleKind::fluid)
        {
            EXPECT_EQ(p.patch[i], ParticleSet::noPatch) << at;
        }
        else if (p.patch[i] == baffle)
        {
            EXPECT_TRUE(p.x[i] > 0.05 && p.x[i] < 0.15) << at;
            EXPECT_NEAR(p.z[i], p.kind[i] == ParticleKind::wall ? 0.145 : 0.135, 1e-12) << at;
        }
        else
        {
            EXPECT_EQ(p.patch[i], tank) << at;
            EXPECT_TRUE(p.x[i] < 0 || p.x[i] > 0.2 || p.z[i] < 0) << at;
        }
    }
}

/// Smallest distance between two particles (brute force).
scalar minimumSpacing(const ParticleSet& p)
{
    scalar smallest = 1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            smallest = std::min(smallest, std::hypot(p.x[i] - p.x[j], p.z[i] - p.z[j]));
        }
    }
    return smallest;
}

} // namespace

// ---- lattices and regions ------------------------------------------------------------------

// Positions: x = min.x + (i + 1/2) dp, z = min.z + (k + 1/2) dp, row by row, to 1e-12 m;
// count nx nz exactly.
TEST(BlockParticles, BoxIsFilledWithACellCentredLattice)
{
    const scalar dp = 0.05;
    const auto result = generate(
        "dp 0.05;\nfluid { block { type box; min (0.1 0.2); max (0.5 0.4); phase water; } }\n");
    const ParticleSet& p = result.particles;
    const long nx = 8;
    const long nz = 4;
    ASSERT_EQ(p.size(), static_cast<std::size_t>(nx * nz));
    for (long k = 0; k < nz; ++k)
    {
        for (long i = 0; i < nx; ++i)
        {
            const std::size_t j = static_cast<std::size_t>(k * nx + i);
            EXPECT_NEAR(p.x[j], 0.1 + (i + 0.5) * dp, 1e-12) << "i " << i << " k " << k;
            EXPECT_NEAR(p.z[j], 0.2 + (k + 0.5) * dp, 1e-12) << "i " << i << " k " << k;
            EXPECT_EQ(p.kind[j], ParticleKind::fluid);
            EXPECT_EQ(p.id[j], static_cast<label>(j));
        }
    }
}

// Count n x n exactly for boxes whose size in dp is not exact in binary.
TEST(BlockParticles, BoxCountIsRobustToRoundOff)
{
    struct Box
    {
        const char *min, *max, *dp;
        std::size_t n;
    };
    for (const Box& b :
         {Box{"0", "0.3", "0.01", 30}, Box{"0", "0.1", "0.01", 10}, Box{"0", "0.7", "0.1", 7},
          Box{"0.1", "0.4", "0.01", 30}, Box{"0.3", "0.6", "0.1", 3}, Box{"0", "1", "0.02", 50},
          Box{"-0.29", "0", "0.01", 29}})
    {
        const auto result =
            generate(std::string("dp ") + b.dp + ";\nfluid { b { type box; min (" + b.min + " " +
                     b.min + "); max (" + b.max + " " + b.max + "); phase water; } }\n");
        EXPECT_EQ(result.particles.size(), b.n * b.n)
            << "min " << b.min << " max " << b.max << " dp " << b.dp;
    }
}

// Staggered: even rows at min + (i + 1/2) dp (nx particles), odd rows shifted by dp/2 to
// min + (i + 1) dp; the shifted row's last cell would stick out by dp/2, so it holds nx - 1.
// Positions to 1e-12 m.
TEST(BlockParticles, StaggeredLatticeShiftsOddRowsByHalfDp)
{
    for (const auto& [length, dp] : std::vector<std::pair<scalar, scalar>>{{0.4, 0.05},
                                                                           {0.3, 0.01},
                                                                           {1.0, 0.1},
                                                                           {0.7, 0.1},
                                                                           {0.2, 0.02},
                                                                           {0.1, 0.02},
                                                                           {0.05, 0.01}})
    {
        const long nx = std::lround(length / dp);
        const long nz = 4;
        const auto result = generate(
            "dp " + formatScalar(dp) + ";\nlattice staggered;\nfluid { b { type box; min (0 0); " +
            "max (" + formatScalar(length) + " " + formatScalar(nz * dp) + "); phase water; } }\n");
        const ParticleSet& p = result.particles;
        ASSERT_EQ(p.size(), static_cast<std::size_t>(nz * nx - nz / 2))
            << "length " << length << " dp " << dp;
        std::size_t j = 0;
        for (long k = 0; k < nz; ++k)
        {
            const bool odd = k % 2 == 1;
            for (long i = 0; i < (odd ? nx - 1 : nx); ++i, ++j)
            {
                EXPECT_NEAR(p.x[j], (i + (odd ? 1.0 : 0.5)) * dp, 1e-12) << "i " << i << " k " << k;
                EXPECT_NEAR(p.z[j], (k + 0.5) * dp, 1e-12) << "i " << i << " k " << k;
            }
        }
    }
}

// A staggered box that fills a tank exactly (0.1 m at dp 0.02, where the shifted rows' last
// point lands on x = 0.1 up to round-off) keeps dp/2 from the right wall: no overlap error,
// 5 x 5 - 2 fluid particles.
TEST(BlockParticles, StaggeredLatticeFitsInATank)
{
    const auto result =
        generate("dp 0.02;\nlattice staggered;\n"
                 "fluid { water { type box; min (0 0); max (0.1 0.1); phase water; } }\n"
                 "walls { tank { type tank; min (0 0); max (0.1 0.2); } }\n");
    EXPECT_EQ(countOf(result.particles, ParticleKind::fluid), 23u);
    EXPECT_GE(minimumSpacing(result.particles), 0.5 * 0.02 * std::sqrt(2.0) * (1 - 1e-9));
}

// Right triangle of legs 1 m at dp 0.05: the count lies within one row (20) of area/dp^2 =
// 200, and every particle lies inside the triangle.
TEST(BlockParticles, PolygonCountMatchesItsArea)
{
    const scalar dp = 0.05;
    const auto result = generate(
        "dp 0.05;\nfluid { wedge { type polygon; points ((0 0) (1 0) (0 1)); phase water; } }\n");
    const ParticleSet& p = result.particles;
    const scalar expected = 0.5 / (dp * dp);
    EXPECT_NEAR(static_cast<scalar>(p.size()), expected, 1 / dp);
    // Exactly the cells whose centre lies strictly inside (i + k < 19); those centred on the
    // hypotenuse are left out whatever the round-off.
    EXPECT_EQ(p.size(), 190u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_GT(p.x[i], 0);
        EXPECT_GT(p.z[i], 0);
        EXPECT_LT(p.x[i] + p.z[i], 1 + 1e-9) << "(" << p.x[i] << " " << p.z[i] << ")";
    }
}

// Each fluid particle: mass = rho dp^2 (relative 1e-14), rho = the phase's rho, phase index in
// the order of transportProperties' list (water 0, mud 1), whatever the region order.
TEST(BlockParticles, MassDensityAndPhaseFollowTheRegion)
{
    const scalar dp = 0.02;
    const auto result =
        generate("dp 0.02;\nfluid {\n"
                 "    mudLayer   { type box; min (0 0); max (0.2 0.1); phase mud; }\n"
                 "    waterLayer { type box; min (0 0.1); max (0.2 0.3); phase "
                 "water; }\n}\n");
    const ParticleSet& p = result.particles;
    ASSERT_EQ(countOf(p, ParticleKind::fluid, 1), 10u * 5u);
    ASSERT_EQ(countOf(p, ParticleKind::fluid, 0), 10u * 10u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const bool mud = p.z[i] < 0.1;
        const scalar rho = mud ? 1300 : 1000;
        EXPECT_EQ(p.phase[i], mud ? 1 : 0) << "z " << p.z[i];
        EXPECT_DOUBLE_EQ(p.rho[i], rho);
        EXPECT_NEAR(p.mass[i], rho * dp * dp, 1e-14 * rho * dp * dp);
    }
}

// ---- walls -------------------------------------------------------------------------------

// Wall and dummy counts per closed side (corner fill included) for dummyRows 0..3 and several
// open sets, exactly; no two particles closer than dp (1e-9 relative).
TEST(BlockParticles, TankWallAndDummyCountsIncludeTheCornerFill)
{
    const long nx = 20; // 0.2 m at dp 0.01
    const long nz = 30; // 0.3 m
    struct Sides
    {
        const char* open;
        bool bottom, top, left, right;
    };
    for (const Sides& s :
         {Sides{"top", true, false, true, true}, Sides{"", true, true, true, true},
          Sides{"top right", true, false, true, false},
          Sides{"left right", true, true, false, false}, Sides{"bottom", false, true, true, true}})
    {
        for (int dummyRows : {0, 1, 2, 3})
        {
            const auto result = generate(tankDict(dummyRows, s.open));
            const ParticleSet& p = result.particles;
            const auto [wall, dummy] =
                tankCounts(nx, nz, dummyRows, s.bottom, s.top, s.left, s.right);
            EXPECT_EQ(countOf(p, ParticleKind::wall), wall)
                << "open (" << s.open << ") dummyRows " << dummyRows;
            EXPECT_EQ(countOf(p, ParticleKind::dummy), dummy)
                << "open (" << s.open << ") dummyRows " << dummyRows;
            EXPECT_EQ(countOf(p, ParticleKind::fluid), 200u);
            EXPECT_GE(minimumSpacing(p), 0.01 * (1 - 1e-9))
                << "open (" << s.open << ") dummyRows " << dummyRows;
        }
    }
}

// The closed tank with dummyRows 2: particle for particle, the bottom/top rows span
// x in [-3 dp, 0.2 + 3 dp] and the side rows z in [0, 0.3]; the whole frame is a full
// lattice (its particle count equals its area / dp^2).
TEST(BlockParticles, TankCornersAreCompletelyFilled)
{
    const scalar dp = 0.01;
    const auto result = generate(tankDict(2, ""));
    const ParticleSet& p = result.particles;
    std::set<std::pair<long, long>> cells;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.kind[i] != ParticleKind::fluid)
        {
            cells.insert({std::lround(p.x[i] / dp - 0.5), std::lround(p.z[i] / dp - 0.5)});
        }
    }
    // Frame (26 x 36 cells) minus the inside (20 x 30).
    EXPECT_EQ(cells.size(), 26u * 36u - 20u * 30u);
    for (long i = -3; i < 23; ++i)
    {
        for (long k = -3; k < 33; ++k)
        {
            const bool inside = i >= 0 && i < 20 && k >= 0 && k < 30;
            EXPECT_EQ(cells.count({i, k}), inside ? 0u : 1u) << "cell " << i << " " << k;
        }
    }
}

// Per side: wall row dp/2 behind the surface, dummies at (k + 1/2) dp (to 1e-12 m); the stored
// wallDistance equals that distance and the normal is the unit inward normal of the side.
TEST(BlockParticles, TankRowsLieBehindTheSurfaceWithInwardNormals)
{
    const scalar dp = 0.01;
    const int dummyRows = 2;
    const auto result = generate(tankDict(dummyRows, ""));
    const ParticleSet& p = result.particles;
    std::size_t boundary = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.kind[i] == ParticleKind::fluid)
        {
            EXPECT_EQ(p.wallNormalX[i], 0);
            EXPECT_EQ(p.wallNormalZ[i], 0);
            EXPECT_EQ(p.wallDistance[i], 0);
            continue;
        }
        ++boundary;
        const scalar nx = p.wallNormalX[i];
        const scalar nz = p.wallNormalZ[i];
        scalar behind = 0;
        if (nx == 0 && nz == 1)
        {
            behind = 0 - p.z[i]; // bottom
        }
        else if (nx == 0 && nz == -1)
        {
            behind = p.z[i] - 0.3; // top
        }
        else if (nx == 1 && nz == 0)
        {
            behind = 0 - p.x[i]; // left
        }
        else if (nx == -1 && nz == 0)
        {
            behind = p.x[i] - 0.2; // right
        }
        else
        {
            ADD_FAILURE() << "normal (" << nx << " " << nz << ") is not a side's inward normal";
            continue;
        }
        EXPECT_NEAR(p.wallDistance[i], behind, 1e-12);
        const scalar row = behind / dp - 0.5;
        EXPECT_NEAR(row, std::round(row), 1e-9) << "(" << p.x[i] << " " << p.z[i] << ")";
        EXPECT_GE(std::lround(row), 0);
        EXPECT_LE(std::lround(row), dummyRows);
        if (p.kind[i] == ParticleKind::wall)
        {
            EXPECT_NEAR(behind, 0.5 * dp, 1e-12) << "(" << p.x[i] << " " << p.z[i] << ")";
        }
        else if (std::abs(behind - 0.5 * dp) < 1e-12)
        {
            // A dummy in the first row only in the corner fill, beyond the corner wall particle.
            EXPECT_TRUE(p.x[i] < -dp || p.x[i] > 0.2 + dp) << "(" << p.x[i] << " " << p.z[i] << ")";
        }
    }
    EXPECT_EQ(boundary, 26u * 36u - 20u * 30u);
}

// open (top right): nothing right of x = 0.2 or above z = 0.3; the bottom is extended only at
// the left corner.
TEST(BlockParticles, OpenSidesProduceNoParticles)
{
    const auto result = generate(tankDict(2, "top right"));
    const ParticleSet& p = result.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_LT(p.x[i], 0.2) << "particle " << i;
        EXPECT_LT(p.z[i], 0.3) << "particle " << i;
        EXPECT_FALSE(p.wallNormalX[i] == -1 || p.wallNormalZ[i] == -1) << "particle " << i;
    }
    const auto none = generate(tankDict(2, "top bottom left right"));
    EXPECT_EQ(none.particles.size(), 200u);
}

// A plate from (0 0) to (0.1 0) with normal (0 2): 10 wall + 10 dummy particles at
// x = (i + 1/2) dp, z = -(k + 1/2) dp (1e-12 m), unit normal (0 1), the wall's velocity and
// mass rho dp^2 of its phase (mud); fluid keeps the initial velocity (0 0).
TEST(BlockParticles, PlateWallHasRowsVelocityAndPhase)
{
    const scalar dp = 0.01;
    const auto result =
        generate("dp 0.01;\nfluid { water { type box; min (0 0); max (0.1 0.05); phase water; } }\n"
                 "walls { bed { type plate; start (0 0); end (0.1 0); normal (0 2); dummyRows 1;\n"
                 "    velocity (0.5 -0.1); phase mud; } }\n");
    const ParticleSet& p = result.particles;
    ASSERT_EQ(countOf(p, ParticleKind::fluid), 50u);
    ASSERT_EQ(countOf(p, ParticleKind::wall), 10u);
    ASSERT_EQ(countOf(p, ParticleKind::dummy), 10u);
    std::size_t j = 50; // walls follow the fluid, along the plate, rows inside
    for (long i = 0; i < 10; ++i)
    {
        for (int k = 0; k < 2; ++k, ++j)
        {
            EXPECT_EQ(p.kind[j], k == 0 ? ParticleKind::wall : ParticleKind::dummy);
            EXPECT_NEAR(p.x[j], (i + 0.5) * dp, 1e-12);
            EXPECT_NEAR(p.z[j], -(k + 0.5) * dp, 1e-12);
            EXPECT_NEAR(p.wallDistance[j], (k + 0.5) * dp, 1e-12);
            EXPECT_EQ(p.wallNormalX[j], 0);
            EXPECT_EQ(p.wallNormalZ[j], 1);
            EXPECT_EQ(p.u[j], 0.5);
            EXPECT_EQ(p.w[j], -0.1);
            EXPECT_EQ(p.phase[j], 1);
            EXPECT_DOUBLE_EQ(p.mass[j], 1300 * dp * dp);
            EXPECT_DOUBLE_EQ(p.rho[j], 1300);
        }
    }
    for (std::size_t i = 0; i < 50; ++i)
    {
        EXPECT_EQ(p.u[i], 0);
        EXPECT_EQ(p.w[i], 0);
    }
}

// A slanted plate (0 0) - (0.3 0.4) with normal (-0.8 0.6): 50 cells, positions
// start + t (i + 1/2) dp - n (k + 1/2) dp to 1e-12 m; without `phase` the wall has phase 0.
TEST(BlockParticles, SlantedPlateFollowsItsTangentAndNormal)
{
    const scalar dp = 0.01;
    const auto result = generate(
        "dp 0.01;\nfluid { water { type box; min (-0.5 0.5); max (-0.4 0.6); phase water; } }\n"
        "walls { ramp { type plate; start (0 0); end (0.3 0.4); normal (-8 6); dummyRows 0; } }\n");
    const ParticleSet& p = result.particles;
    ASSERT_EQ(countOf(p, ParticleKind::wall), 50u);
    ASSERT_EQ(countOf(p, ParticleKind::dummy), 0u);
    std::size_t i = 0;
    for (std::size_t j = 0; j < p.size(); ++j)
    {
        if (p.kind[j] != ParticleKind::wall)
        {
            continue;
        }
        EXPECT_NEAR(p.x[j], 0.6 * (i + 0.5) * dp + 0.8 * 0.5 * dp, 1e-12);
        EXPECT_NEAR(p.z[j], 0.8 * (i + 0.5) * dp - 0.6 * 0.5 * dp, 1e-12);
        EXPECT_NEAR(p.wallNormalX[j], -0.8, 1e-15);
        EXPECT_NEAR(p.wallNormalZ[j], 0.6, 1e-15);
        EXPECT_EQ(p.phase[j], 0);
        EXPECT_DOUBLE_EQ(p.mass[j], 1000 * dp * dp);
        ++i;
    }
}

// Each wall of `walls { }` is a patch of that name: a tank's sides share the tank's, a plate has
// its own; every boundary particle carries its wall's patch, every fluid particle none.
TEST(BlockParticles, BoundaryParticlesCarryTheirWallsPatch)
{
    const auto result = generate(tankAndBaffleDict("0.1"));
    EXPECT_EQ(countOf(result.particles, ParticleKind::fluid), 200u);
    expectTankAndBafflePatches(result.particles);
}

// Water reaching over the baffle: refused naming the wall; with priority the 2 x 10 water
// particles in the baffle's rows are dropped (the reordering of removeWallOverlaps), and every
// particle left keeps its patch: boundary particles their wall's, water none.
TEST(BlockParticles, OverlapPriorityKeepsTheSurvivorsPatches)
{
    EXPECT_TRUE(contains(errorOf(tankAndBaffleDict("0.2")), "overlaps wall 'baffle'"));
    const auto result = generate(tankAndBaffleDict("0.2", "priority"));
    EXPECT_EQ(countOf(result.particles, ParticleKind::fluid), 400u - 20u);
    expectTankAndBafflePatches(result.particles);
}

// Without walls there are no patches and no particle has one.
TEST(BlockParticles, NoWallsMeansNoPatches)
{
    const auto result =
        generate("dp 0.1;\nfluid { b { type box; min (0 0); max (1 1); phase water; } }\n");
    EXPECT_TRUE(result.particles.patchNames.empty());
    EXPECT_EQ(result.particles.countInPatch(ParticleSet::noPatch), result.particles.size());
}

// ---- initial conditions ------------------------------------------------------------------

// 0.2 m water over 0.1 m mud, g = (0 -9.81) and (0 -2): at every fluid particle
// p = |g| (rho_w (0.3 - z)) in the water and |g| (rho_w 0.2 + rho_m (0.1 - z)) in the mud,
// to 1e-9 relative; the bottom wall row continues the column with its own density.
TEST(BlockParticles, HydrostaticPressureOfTwoLayers)
{
    const std::string text = "dp 0.01;\nfluid {\n"
                             "    mud   { type box; min (0 0); max (0.1 0.1); phase mud; }\n"
                             "    water { type box; min (0 0.1); max (0.1 0.3); phase water; }\n"
                             "}\n"
                             "walls { tank { type tank; min (0 0); max (0.1 0.5); } }\n"
                             "initialConditions { pressure hydrostatic; }\n";
    for (const scalar g : {gravity, 2.0})
    {
        const auto result = generate(text, {0, -g});
        const ParticleSet& p = result.particles;
        ASSERT_EQ(countOf(p, ParticleKind::fluid), 300u);
        std::size_t bottomWalls = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.kind[i] == ParticleKind::fluid)
            {
                const scalar expected = p.z[i] > 0.1 ? g * 1000 * (0.3 - p.z[i])
                                                     : g * (1000 * 0.2 + 1300 * (0.1 - p.z[i]));
                EXPECT_NEAR(p.p[i], expected, 1e-9 * expected) << "z " << p.z[i];
            }
            else if (p.kind[i] == ParticleKind::wall && p.wallNormalZ[i] == 1 && p.x[i] > 0 &&
                     p.x[i] < 0.1)
            {
                ++bottomWalls;
                const scalar expected = g * (1000 * 0.2 + 1300 * 0.1 + 1000 * (0 - p.z[i]));
                EXPECT_NEAR(p.p[i], expected, 1e-9 * expected) << "x " << p.x[i];
            }
        }
        EXPECT_EQ(bottomWalls, 10u);
    }
}

// Staggered lattice, 0.2 m of water, g = 10: p = rho g (0.2 - z) at every fluid particle to
// 1e-9 relative (rows whose particles are shifted by dp/2 still count whole).
TEST(BlockParticles, HydrostaticPressureOnAStaggeredLattice)
{
    const auto result =
        generate("dp 0.01;\nlattice staggered;\n"
                 "fluid { water { type box; min (0 0); max (0.1 0.2); phase water; } }\n"
                 "walls { tank { type tank; min (0 0); max (0.1 0.3); } }\n"
                 "initialConditions { pressure hydrostatic; }\n",
                 {0, -10});
    const ParticleSet& p = result.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.kind[i] == ParticleKind::fluid)
        {
            const scalar expected = 10 * 1000 * (0.2 - p.z[i]);
            EXPECT_NEAR(p.p[i], expected, 1e-9 * expected) << "(" << p.x[i] << " " << p.z[i] << ")";
        }
    }
}

// Without initialConditions: pressure 0 and velocity 0 everywhere (exact).
TEST(BlockParticles, DefaultInitialConditionsAreRest)
{
    const auto result = generate(tankDict(2, "top"));
    const ParticleSet& p = result.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.p[i], 0);
        EXPECT_EQ(p.u[i], 0);
        EXPECT_EQ(p.w[i], 0);
    }
}

// Uniform velocity (0.3 -0.2) on the fluid only (exact); walls keep their own velocity (0).
TEST(BlockParticles, UniformInitialVelocityAppliesToFluidOnly)
{
    const auto result =
        generate(tankDict(1, "top") + "initialConditions { velocity (0.3 -0.2); }\n");
    const ParticleSet& p = result.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const bool fluid = p.kind[i] == ParticleKind::fluid;
        EXPECT_EQ(p.u[i], fluid ? 0.3 : 0);
        EXPECT_EQ(p.w[i], fluid ? -0.2 : 0);
    }
}

// Taylor-Green vortex with U = 2, L = 0.5: u = -U cos(kx) sin(kz), w = U sin(kx) cos(kz),
// p = -rho U^2 / 4 (cos 2kx + cos 2kz), k = 2 pi / L, to 1e-12 (velocity) and 1e-9 Pa.
TEST(BlockParticles, TaylorGreenInitialVelocityAndPressure)
{
    const auto result =
        generate("dp 0.025;\nfluid { b { type box; min (0 0); max (0.5 0.5); phase water; } }\n"
                 "initialConditions { velocityField taylorGreen; pressure taylorGreen;\n"
                 "    taylorGreen { U 2; L 0.5; } }\n");
    const ParticleSet& p = result.particles;
    ASSERT_EQ(p.size(), 400u);
    const scalar U = 2;
    const scalar k = 2 * pi / 0.5;
    scalar maxSpeed = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const scalar x = p.x[i];
        const scalar z = p.z[i];
        EXPECT_NEAR(p.u[i], -U * std::cos(k * x) * std::sin(k * z), 1e-12);
        EXPECT_NEAR(p.w[i], U * std::sin(k * x) * std::cos(k * z), 1e-12);
        EXPECT_NEAR(p.p[i], -0.25 * 1000 * U * U * (std::cos(2 * k * x) + std::cos(2 * k * z)),
                    1e-9);
        maxSpeed = std::max(maxSpeed, std::hypot(p.u[i], p.w[i]));
    }
    EXPECT_GT(maxSpeed, 0.9 * U);
}

// velocityField taylorGreen without the taylorGreen sub-dictionary names the missing keyword.
TEST(BlockParticles, TaylorGreenNeedsItsParameters)
{
    const std::string message =
        errorOf("dp 0.1;\nfluid { b { type box; min (0 0); max (1 1); phase water; } }\n"
                "initialConditions { velocityField taylorGreen; }\n");
    EXPECT_TRUE(contains(message, "keyword 'taylorGreen'"));
}

// ---- overlaps ----------------------------------------------------------------------------

// Two boxes sharing 0.1 x 0.2: error at the later region's line, naming both regions.
TEST(BlockParticles, OverlappingFluidRegionsAreRefused)
{
    const std::string text = "dp 0.01;\nfluid\n{\n"
                             "    first  { type box; min (0 0); max (0.2 0.2); phase water; }\n"
                             "    second { type box; min (0.1 0); max (0.3 0.2); phase mud; }\n"
                             "}\n";
    const std::string message = errorOf(text);
    EXPECT_TRUE(contains(message, where(text, "second", "second")));
    EXPECT_TRUE(contains(message, "'second' overlaps region 'first'"));
    EXPECT_TRUE(contains(message, "overlap priority"));
}

// With `overlap priority;` the earlier region keeps the shared cells: 400 water + 200 mud,
// every mud particle right of x = 0.2.
TEST(BlockParticles, OverlapPriorityLetsTheEarlierRegionWin)
{
    const auto result =
        generate("dp 0.01;\noverlap priority;\nfluid {\n"
                 "    first  { type box; min (0 0); max (0.2 0.2); phase water; }\n"
                 "    second { type box; min (0.1 0); max (0.3 0.2); phase mud; }\n}\n");
    const ParticleSet& p = result.particles;
    EXPECT_EQ(countOf(p, ParticleKind::fluid, 0), 400u);
    EXPECT_EQ(countOf(p, ParticleKind::fluid, 1), 200u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.phase[i] == 1)
        {
            EXPECT_GT(p.x[i], 0.2);
        }
    }
    EXPECT_GE(minimumSpacing(p), 0.01 * (1 - 1e-9));
}

// Fluid reaching 2 dp into the left wall: error at the region's line naming the wall
// 'tank.left'; with priority the 2 x 10 particles inside the wall are dropped.
TEST(BlockParticles, FluidOverlappingATankWall)
{
    const std::string body =
        "fluid\n{\n    water { type box; min (-0.02 0); max (0.2 0.1); phase water; }\n}\n"
        "walls { tank { type tank; min (0 0); max (0.2 0.3); } }\n";
    const std::string text = "dp 0.01;\n" + body;
    const std::string message = errorOf(text);
    EXPECT_TRUE(contains(message, where(text, "water", "water")));
    EXPECT_TRUE(contains(message, "fluid region 'water' overlaps wall 'tank.left'"));

    const auto result = generate("dp 0.01;\noverlap priority;\n" + body);
    const ParticleSet& p = result.particles;
    EXPECT_EQ(countOf(p, ParticleKind::fluid), 200u);
    EXPECT_GE(minimumSpacing(p), 0.01 * (1 - 1e-9));
}

// Fluid whose first row sits on the bottom surface (closer than dp/2) is refused too.
TEST(BlockParticles, FluidCloserThanHalfDpToAWallIsRefused)
{
    const std::string message = errorOf(
        "dp 0.01;\nfluid { water { type box; min (0 -0.005); max (0.2 0.1); phase water; } }\n"
        "walls { tank { type tank; min (0 0); max (0.2 0.3); } }\n");
    EXPECT_TRUE(contains(message, "overlaps wall 'tank.bottom'"));
}

// Fluid filling the corner beyond both walls: with priority nothing of it may stay among the
// corner particles (all fluid inside the tank, spacing >= dp to 1e-9).
TEST(BlockParticles, FluidInATankCornerIsDroppedWithPriority)
{
    const auto result =
        generate("dp 0.01;\noverlap priority;\n"
                 "fluid { water { type box; min (-0.02 -0.02); max (0.2 0.1); phase water; } }\n"
                 "walls { tank { type tank; min (0 0); max (0.2 0.3); } }\n");
    const ParticleSet& p = result.particles;
    EXPECT_EQ(countOf(p, ParticleKind::fluid), 200u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.kind[i] == ParticleKind::fluid)
        {
            EXPECT_TRUE(p.x[i] > 0 && p.z[i] > 0) << "(" << p.x[i] << " " << p.z[i] << ")";
        }
    }
    EXPECT_GE(minimumSpacing(p), 0.01 * (1 - 1e-9));
}

// ---- input errors --------------------------------------------------------------------------

// Each malformed entry is a FatalError at system/blockParticlesDict:<line> naming its keyword.
TEST(BlockParticles, BadEntriesNameFileLineAndKeyword)
{
    struct BadEntry
    {
        std::string text, needle, keyword, detail;
    };
    const std::string tank = "walls { tank { type tank; min (0 0); max (1 1); } }\n";
    const std::vector<BadEntry> cases = {
        {"dp 0;\nfluid { b { type box; min (0 0); max (1 1); phase water; } }\n", "dp", "dp",
         "must be positive"},
        {"dp -0.01;\nfluid { b { type box; min (0 0); max (1 1); phase water; } }\n", "dp", "dp",
         "must be positive"},
        {"dp ten;\nfluid { b { type box; min (0 0); max (1 1); phase water; } }\n", "dp", "dp",
         "expected a number, found 'ten'"},
        {"dp 0.1;\nfluid\n{\n    b { type box; min (0 0); max (1 1); phase sand; }\n}\n", "b {",
         "phase", "unknown phase 'sand'"},
        {"dp 0.1;\nfluid\n{\n    b { type circle; min (0 0); max (1 1); phase water; }\n}\n", "b {",
         "type", "'circle' is not one of: box polygon"},
        {"dp 0.1;\nfluid\n{\n    b\n    {\n        type box;\n        min (0 0);\n"
         "        max (1 -1);\n        phase water;\n    }\n}\n",
         "max", "max", "must be above and right of min"},
        {"dp 0.1;\nfluid\n{\n    b { type polygon; points ((0 0) (1 0)); phase water; }\n}\n",
         "b {", "points", "at least 3 points"},
        {"dp 0.1;\nlattice hexagonal;\nfluid { b { type box; min (0 0); max (1 1); phase water; "
         "} }\n",
         "lattice", "lattice", "'hexagonal' is not one of"},
        {"dp 0.1;\noverlap ignore;\nfluid { b { type box; min (0 0); max (1 1); phase water; } "
         "}\n",
         "overlap", "overlap", "'ignore' is not one of"},
        {"dp 0.1;\nwalls { tank { type tank; min (0 0); max (1 1); } }\n", "dp", "fluid",
         "not found"},
        {"dp 0.1;\nfluid { }\n", "fluid", "fluid", "no fluid region"},
        {"dp 0.1;\nfluid\n{\n    b 3;\n}\n", "b 3", "b", "region sub-dictionary"},
        {"dp 0.1;\nfluid\n{\n    b { type box; min (0 0); max (0.01 0.01); phase water; }\n}\n",
         "b {", "b", "holds no particle"},
        {"dp 0.1;\nfluid { b { type box; min (0.2 0.2); max (0.8 0.8); phase water; } }\n"
         "walls\n{\n    tank { type tank; min (0 0); max (1 1); open (up); }\n}\n",
         "tank {", "open", "'up' is not a side"},
        {"dp 0.1;\nfluid { b { type box; min (0.2 0.2); max (0.8 0.8); phase water; } }\n"
         "walls\n{\n    tank { type tank; min (0 0); max (1 1); dummyRows 11; }\n}\n",
         "tank {", "dummyRows", "between 0 and 10"},
        {"dp 0.1;\nfluid { b { type box; min (0.2 0.2); max (0.8 0.8); phase water; } }\n"
         "walls\n{\n    tank { type cylinder; min (0 0); max (1 1); }\n}\n",
         "tank {", "type", "'cylinder' is not one of: tank plate"},
        {"dp 0.1;\nfluid { b { type box; min (0.2 0.2); max (0.8 0.8); phase water; } }\n"
         "walls\n{\n    tank { type tank; min (0 0); max (1 1); phase clay; }\n}\n",
         "tank {", "phase", "unknown phase 'clay'"},
        {"dp 0.1;\nfluid { b { type box; min (0.2 0.2); max (0.8 0.8); phase water; } }\n"
         "walls\n{\n    bed { type plate; start (0 0); end (1 0); normal (1 1); }\n}\n",
         "bed {", "normal", "perpendicular"},
        {"dp 0.1;\nfluid { b { type box; min (0.2 0.2); max (0.8 0.8); phase water; } }\n"
         "walls\n{\n    bed { type plate; start (0 0); end (0.01 0); normal (0 1); }\n}\n",
         "bed {", "end", "shorter than dp/2"},
    };
    for (const BadEntry& c : cases)
    {
        const std::string message = errorOf(c.text);
        EXPECT_TRUE(contains(message, where(c.text, c.needle, c.keyword))) << c.text;
        EXPECT_TRUE(contains(message, c.detail)) << c.text;
    }
}

// ---- domain ------------------------------------------------------------------------------

// Default domain: the particles' bounding box widened by 4 dp, and upward by its height
// (1e-12 m); it contains every particle; dp is the dictionary's.
TEST(BlockParticles, DefaultDomainContainsAllParticles)
{
    const scalar dp = 0.01;
    const auto result = generate(tankDict(2, "top"));
    const ParticleSet& p = result.particles;
    const Domain& d = result.domain;
    EXPECT_EQ(d.dp, dp);
    EXPECT_FALSE(d.periodicX || d.periodicZ);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_TRUE(d.contains(p.x[i], p.z[i])) << "(" << p.x[i] << " " << p.z[i] << ")";
    }
    // Particles span x in [-2.5 dp, 0.2 + 2.5 dp], z in [-2.5 dp, 0.3 - dp/2].
    const scalar height = 0.3 - 0.5 * dp + 2.5 * dp;
    EXPECT_NEAR(d.min.x, -2.5 * dp - 4 * dp, 1e-12);
    EXPECT_NEAR(d.max.x, 0.2 + 2.5 * dp + 4 * dp, 1e-12);
    EXPECT_NEAR(d.min.z, -2.5 * dp - 4 * dp, 1e-12);
    EXPECT_NEAR(d.max.z, 0.3 - 0.5 * dp + height, 1e-12);
}

// An explicit domain is taken as written (with periodic x) when it holds every particle.
TEST(BlockParticles, ExplicitDomainIsUsed)
{
    const auto result = generate("dp 0.1;\nfluid { b { type box; min (0 0); max (1 1); phase "
                                 "water; } }\ndomain { min (0 0); max (1 2); periodic (x); }\n");
    EXPECT_EQ(result.domain.min, (vector{0, 0}));
    EXPECT_EQ(result.domain.max, (vector{1, 2}));
    EXPECT_TRUE(result.domain.periodicX);
    EXPECT_FALSE(result.domain.periodicZ);
    EXPECT_EQ(result.domain.dp, 0.1);
}

// An explicit domain that leaves out the tank's walls is an error naming 'domain'.
TEST(BlockParticles, ExplicitDomainExcludingAParticleIsAnError)
{
    const std::string text = tankDict(2, "top") + "domain\n{\n    min (0 0);\n    max (1 1);\n}\n";
    const std::string message = errorOf(text);
    EXPECT_TRUE(contains(message, where(text, "domain", "domain")));
    EXPECT_TRUE(contains(message, "lies outside the domain"));
}

// ---- phases ------------------------------------------------------------------------------

// Index follows the list order; rho and nu are read as written (exact).
TEST(Phases, IndexFollowsTheListOrder)
{
    const Dictionary dict = Dictionary::readString(transportText, "constant/transportProperties");
    const Phases phases(dict);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_EQ(phases.index("water", dict, "phase"), 0u);
    EXPECT_EQ(phases.index("mud", dict, "phase"), 1u);
    EXPECT_EQ(phases[0].name, "water");
    EXPECT_EQ(phases[1].rho, 1300);
    EXPECT_EQ(phases[1].nu, 1e-2);
    const std::string message = fatalMessage([&] { phases.index("sand", dict, "phases"); });
    EXPECT_TRUE(contains(message, "constant/transportProperties:1: keyword 'phases'"));
    EXPECT_TRUE(contains(message, "unknown phase 'sand'"));
    EXPECT_TRUE(contains(message, "water mud"));
}

// A phase without sub-dictionary, rho <= 0 or nu < 0 are errors at file:line naming the keyword.
TEST(Phases, BadPhasesNameTheKeyword)
{
    const auto messageOf = [](const std::string& text)
    {
        return fatalMessage(
            [&] { Phases(Dictionary::readString(text, "constant/transportProperties")); });
    };
    EXPECT_TRUE(contains(messageOf("phases (water mud);\nwater { rho 1000; nu 1e-6; }\n"),
                         "constant/transportProperties:1: keyword 'phases'"));
    EXPECT_TRUE(contains(messageOf("phases (water);\nwater\n{\n    rho 0;\n    nu 1e-6;\n}\n"),
                         "constant/transportProperties:4: keyword 'rho'"));
    EXPECT_TRUE(contains(messageOf("phases (water);\nwater\n{\n    rho 1000;\n    nu -1;\n}\n"),
                         "constant/transportProperties:5: keyword 'nu'"));
    EXPECT_TRUE(contains(messageOf("phases ();\n"), "keyword 'phases'"));
}

// dp = 1e-7 m in a 10 m flume would fill 1e15 lattice cells: refused at once, before anything
// is allocated, with the estimated count and memory, naming the keyword dp.
TEST(BlockParticles, HugeParticleCountIsRefusedBeforeFilling)
{
    const std::string message =
        errorOf("dp 1e-7; fluid { water { type box; min (0 0); max (10 0.3); phase water; } }");
    EXPECT_NE(message.find("system/blockParticlesDict"), std::string::npos) << message;
    EXPECT_NE(message.find("'dp'"), std::string::npos) << message;
    EXPECT_NE(message.find("would create about 3e+14 particles"), std::string::npos) << message;
    EXPECT_NE(message.find("GB"), std::string::npos) << message;
}
