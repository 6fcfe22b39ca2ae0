// ParticleSet: reordering keeps every particle's data together.

#include "ISPH/particles/ParticleSet.hpp"

#include <gtest/gtest.h>

using namespace ISPH;

TEST(ParticleSet, ReorderMovesEveryArrayTogether)
{
    ParticleSet particles;
    for (int i = 0; i < 5; ++i)
    {
        particles.push(i, 10 + i, i % 2 ? ParticleKind::wall : ParticleKind::fluid,
                       static_cast<std::uint8_t>(i), 100 + i, 1000 + i);
        particles.p[i] = -i;
    }
    particles.reorder({4, 2, 0, 1, 3});
    const std::vector<int> expected = {4, 2, 0, 1, 3};
    for (std::size_t i = 0; i < 5; ++i)
    {
        const int old = expected[i];
        EXPECT_EQ(particles.x[i], old);
        EXPECT_EQ(particles.z[i], 10 + old);
        EXPECT_EQ(particles.mass[i], 100 + old);
        EXPECT_EQ(particles.rho[i], 1000 + old);
        EXPECT_EQ(particles.p[i], -old);
        EXPECT_EQ(particles.phase[i], old);
        EXPECT_EQ(particles.id[i], old);
        EXPECT_EQ(particles.kind[i], old % 2 ? ParticleKind::wall : ParticleKind::fluid);
    }
    EXPECT_EQ(particles.count(ParticleKind::wall), 2u);
}
