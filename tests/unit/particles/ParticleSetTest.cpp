// ParticleSet: reordering keeps every particle's data together; patches by name.

#include "../dictionary/DictionaryTestSupport.hpp"

#include "ISPH/particles/ParticleSet.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;

TEST(ParticleSet, ReorderMovesEveryArrayTogether)
{
    ParticleSet particles;
    for (int i = 0; i < 5; ++i)
    {
        particles.push(i, 10 + i, i % 2 ? ParticleKind::wall : ParticleKind::fluid,
                       static_cast<std::uint8_t>(i), 100 + i, 1000 + i);
        particles.p[i] = -i;
        particles.patch[i] = i % 2 ? 20 + i : ParticleSet::noPatch;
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
        EXPECT_EQ(particles.patch[i], old % 2 ? 20 + old : ParticleSet::noPatch);
    }
    EXPECT_EQ(particles.count(ParticleKind::wall), 2u);
}

// Reordering with a shorter order then resizing (how blockParticles drops particles) keeps
// each survivor's patch; particles added by push or resize have no patch.
TEST(ParticleSet, DroppingParticlesKeepsPatchWithItsParticle)
{
    ParticleSet particles;
    for (int i = 0; i < 6; ++i)
    {
        particles.push(i, 0, ParticleKind::wall, 0, 1, 1);
        particles.patch[i] = i % 3;
    }
    particles.reorder({5, 1, 3});
    particles.resize(3);
    EXPECT_EQ(particles.patch, (std::vector<std::int32_t>{2, 1, 0}));
    EXPECT_EQ(particles.x, (std::vector<scalar>{5, 1, 3}));

    particles.push(9, 0, ParticleKind::fluid, 0, 1, 1);
    particles.resize(5);
    EXPECT_EQ(particles.patch,
              (std::vector<std::int32_t>{2, 1, 0, ParticleSet::noPatch, ParticleSet::noPatch}));
}

// patchIndex gives the position in patchNames; countInPatch counts its particles.
TEST(ParticleSet, PatchIndexAndCountFollowPatchNames)
{
    ParticleSet particles;
    particles.patchNames = {"tank", "piston", "bed"};
    for (int i = 0; i < 7; ++i)
    {
        particles.push(i, 0, ParticleKind::wall, 0, 1, 1);
        particles.patch[i] = i < 4 ? 1 : 2;
    }
    EXPECT_EQ(particles.patchIndex("tank"), 0);
    EXPECT_EQ(particles.patchIndex("piston"), 1);
    EXPECT_EQ(particles.patchIndex("bed"), 2);
    EXPECT_EQ(particles.countInPatch(particles.patchIndex("tank")), 0u);
    EXPECT_EQ(particles.countInPatch(particles.patchIndex("piston")), 4u);
    EXPECT_EQ(particles.countInPatch(particles.patchIndex("bed")), 3u);
    EXPECT_EQ(particles.countInPatch(ParticleSet::noPatch), 0u);
}

// An unknown name is a FatalError naming it and listing the patches (or saying there are none).
TEST(ParticleSet, UnknownPatchNameListsTheValidNames)
{
    ParticleSet particles;
    particles.patchNames = {"tank", "piston"};
    const std::string message = fatalMessage([&] { particles.patchIndex("paddle"); });
    EXPECT_TRUE(contains(message, "unknown patch 'paddle'"));
    EXPECT_TRUE(contains(message, "patches are: tank piston"));
    particles.patchNames.clear();
    EXPECT_TRUE(contains(fatalMessage([&] { particles.patchIndex("tank"); }),
                         "patches are: none (no walls)"));
}
