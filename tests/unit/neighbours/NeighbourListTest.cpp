// The cell-linked neighbour list against a brute-force search: the same pairs (within 2h,
// minimum image across periodic directions), the same separations and kernel values.

#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/kernels/Kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace ISPH;

namespace
{

Domain makeDomain(vector min, vector max, bool periodicX, bool periodicZ)
{
    Domain domain;
    domain.dp = 0.01;
    domain.min = min;
    domain.max = max;
    domain.periodicX = periodicX;
    domain.periodicZ = periodicZ;
    return domain;
}

ParticleSet randomParticles(const Domain& domain, std::size_t n, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> ux(domain.min.x, domain.max.x);
    std::uniform_real_distribution<scalar> uz(domain.min.z, domain.max.z);
    ParticleSet particles;
    for (std::size_t i = 0; i < n; ++i)
    {
        particles.push(ux(random), uz(random), ParticleKind::fluid, 0, 1, 1);
    }
    return particles;
}

/// Checks the list against all pairs (i, j) with |r_i - r_j| < 2h (minimum image).
void checkAgainstBruteForce(const Domain& domain, std::size_t n, unsigned seed)
{
    const Dictionary dict = Dictionary::readString("type cubicSpline; hOverDp 1.3;", "kernel");
    const auto kernel = Kernel::New(dict, domain.dp);
    const KernelTable table(*kernel);
    const ParticleSet particles = randomParticles(domain, n, seed);
    NeighbourList list(domain, table);
    list.build(particles);
    ASSERT_EQ(list.size(), n);
    const vector size = domain.size();
    const scalar support = kernel->supportRadius();
    auto minimumImage = [&](std::size_t i, std::size_t j, scalar& dx, scalar& dz)
    {
        dx = particles.x[i] - particles.x[j];
        dz = particles.z[i] - particles.z[j];
        if (domain.periodicX)
        {
            dx -= size.x * std::round(dx / size.x);
        }
        if (domain.periodicZ)
        {
            dz -= size.z * std::round(dz / size.z);
        }
    };
    std::size_t expectedPairs = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        std::set<int> found;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            EXPECT_TRUE(found.insert(j).second) << "pair listed twice";
            scalar dx, dz;
            minimumImage(i, static_cast<std::size_t>(j), dx, dz);
            EXPECT_NEAR(list.dx[k], dx, 1e-12);
            EXPECT_NEAR(list.dz[k], dz, 1e-12);
            EXPECT_NEAR(list.r[k], std::hypot(dx, dz), 1e-12);
            EXPECT_NEAR(list.W[k], kernel->W(list.r[k]), 1e-6 * kernel->W(0));
        }
        for (std::size_t j = 0; j < n; ++j)
        {
            scalar dx, dz;
            minimumImage(i, static_cast<std::size_t>(j), dx, dz);
            if (j != i && std::hypot(dx, dz) < support)
            {
                ++expectedPairs;
                EXPECT_TRUE(found.count(static_cast<int>(j))) << "missing pair " << i << " " << j;
            }
        }
    }
    EXPECT_EQ(list.pairs(), expectedPairs);
}

} // namespace

// Exact pair sets (no pair missing or extra) for a walled box, a channel periodic in x, a box
// periodic in x and z, and a periodic box only 3 cells wide.
TEST(NeighbourList, MatchesBruteForceInABox)
{
    checkAgainstBruteForce(makeDomain({0, 0}, {0.3, 0.2}, false, false), 1500, 1);
}

TEST(NeighbourList, MatchesBruteForceWithPeriodicX)
{
    checkAgainstBruteForce(makeDomain({-0.1, 0}, {0.2, 0.1}, true, false), 1000, 2);
}

TEST(NeighbourList, MatchesBruteForceWithPeriodicXAndZ)
{
    checkAgainstBruteForce(makeDomain({0, 0}, {0.2, 0.2}, true, true), 1200, 3);
}

TEST(NeighbourList, MatchesBruteForceOnANarrowPeriodicStrip)
{
    // 3 cells of 2h = 0.026 across.
    checkAgainstBruteForce(makeDomain({0, 0}, {0.08, 0.3}, true, false), 600, 4);
}

// A periodic length below twice the support radius is refused.
TEST(NeighbourList, TooShortPeriodicLengthIsAnError)
{
    const Domain domain = makeDomain({0, 0}, {0.04, 0.3}, true, false);
    const Dictionary dict = Dictionary::readString("type cubicSpline; hOverDp 1.3;", "kernel");
    const auto kernel = Kernel::New(dict, domain.dp);
    const KernelTable table(*kernel);
    EXPECT_THROW(NeighbourList(domain, table), FatalError);
}

// The cell order is a permutation of the particles.
TEST(NeighbourList, CellOrderIsAPermutation)
{
    const Domain domain = makeDomain({0, 0}, {0.3, 0.2}, false, false);
    const Dictionary dict = Dictionary::readString("type WendlandC2;", "kernel");
    const auto kernel = Kernel::New(dict, domain.dp);
    const KernelTable table(*kernel);
    const ParticleSet particles = randomParticles(domain, 500, 5);
    NeighbourList list(domain, table);
    list.sortByCell(particles);
    std::vector<std::size_t> order = list.cellOrder();
    std::sort(order.begin(), order.end());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        EXPECT_EQ(order[i], i);
    }
}
