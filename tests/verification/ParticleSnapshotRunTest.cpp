// The particleSnapshot application on the hydrostatic tank's set-up (blockParticles' 0 folder):
// one line of output naming the PNG and exit 0; exit 1 with a message naming the missing field,
// or the missing particles of a case that has not been set up.

#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

using ISPH::testing::TutorialCase;

TEST(TutorialSmoke, ParticleSnapshotDrawsOrSaysWhatIsMissing)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    {
        GTEST_SKIP() << "gnuplot is not installed (./Allwmake installs gnuplot-nox)";
    }
    TutorialCase tutorial("verification/hydrostaticTank");
    EXPECT_EQ(tutorial.run("particleSnapshot"), 1); // not set up yet
    EXPECT_NE(tutorial.log("particleSnapshot").find("no time folder with particles.vtp"),
              std::string::npos)
        << tutorial.log("particleSnapshot");
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    ASSERT_EQ(tutorial.run("particleSnapshot", "-case '" + tutorial.path() + "' -field p"), 0)
        << tutorial.log("particleSnapshot");
    const std::string out = tutorial.log("particleSnapshot");
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out; // quiet: one line
    EXPECT_NE(out.find("postProcessing/particleSnapshot/0/p.png"), std::string::npos) << out;
    EXPECT_GT(std::filesystem::file_size(tutorial.path("postProcessing/particleSnapshot/0/p.png")),
              1000u);
    EXPECT_EQ(tutorial.run("particleSnapshot", "-case '" + tutorial.path() + "' -field strainRate"),
              1);
    EXPECT_NE(tutorial.log("particleSnapshot").find("no field 'strainRate'"), std::string::npos)
        << tutorial.log("particleSnapshot");
}
