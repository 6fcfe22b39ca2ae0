// blockParticles on copies of the tutorials: what it writes (0/particles.vtp, constant/domain,
// particles.pvd), how it reports a typo in its dictionary, and its command line.

#include "ISPH/case/Domain.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

using namespace ISPH;
using ISPH::testing::TutorialCase;
namespace fs = std::filesystem;

namespace
{

std::size_t countOf(const ParticleSet& p, ParticleKind kind, int phase = -1)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        n += p.kind[i] == kind && (phase < 0 || p.phase[i] == phase);
    }
    return n;
}

} // namespace

// waveOverMud at the paper's dp = 0.01 m (the tutorial runs at 0.02): 1000 x 30 fluid
// particles (20000 water = phase 0, 10000 mud = phase 1), all boundary particles outside the
// fluid box, the piston's wall row (patch `paddle`: 50 particles over its 0.5 m, behind x = 0),
// and the hydrostatic pressure of the bottom mud row, 1000 g 0.2 + 1300 g (0.1 - 0.005), to
// 1e-9 relative.
TEST(TutorialSmoke, WaveOverMud)
{
    TutorialCase tutorial("waveMud/waveOverMud");
    tutorial.set("system/blockParticlesDict", "dp", "0.01");
    const fs::path caseDir = tutorial.path();
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");

    scalar time = -1;
    const ParticleSet p = readParticles((caseDir / "0" / "particles.vtp").string(), &time);
    EXPECT_EQ(time, 0);
    EXPECT_EQ(countOf(p, ParticleKind::fluid), 30000u);
    EXPECT_EQ(countOf(p, ParticleKind::fluid, 0), 20000u);
    EXPECT_EQ(countOf(p, ParticleKind::fluid, 1), 10000u);

    const scalar g = 9.81;
    const scalar bottom = 1000 * g * 0.2 + 1300 * g * (0.1 - 0.005);
    const auto paddle = p.patchIndex("paddle");
    std::size_t bottomRow = 0, paddleWall = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.kind[i] != ParticleKind::fluid)
        {
            EXPECT_TRUE(p.x[i] < 0 || p.x[i] > 10 || p.z[i] < 0 || p.z[i] > 0.3)
                << kindName(p.kind[i]) << " particle inside the fluid at (" << p.x[i] << " "
                << p.z[i] << ")";
            if (p.patch[i] == paddle && p.kind[i] == ParticleKind::wall)
            {
                ++paddleWall;
                EXPECT_LT(p.x[i], 0.0);
            }
            continue;
        }
        EXPECT_TRUE(p.x[i] > 0 && p.x[i] < 10 && p.z[i] > 0 && p.z[i] < 0.3);
        EXPECT_EQ(p.phase[i], p.z[i] < 0.1 ? 1 : 0) << "z " << p.z[i];
        if (p.z[i] < 0.01)
        {
            ++bottomRow;
            EXPECT_NEAR(p.p[i], bottom, 1e-9 * bottom) << "x " << p.x[i];
        }
    }
    EXPECT_EQ(bottomRow, 1000u);
    EXPECT_EQ(paddleWall, 50u);
    const Domain domain =
        Domain::read(Dictionary::readFile((caseDir / "constant" / "domain").string()));
    EXPECT_EQ(domain.min, (vector{-0.3, -0.1}));
    EXPECT_EQ(domain.max, (vector{10.1, 0.8}));
}

// hydrostaticTank: 40 x 20 = 800 fluid particles; constant/domain reads back with dp 0.01
// and holds every particle; particles.pvd lists 0/particles.vtp; the log ends with End.
TEST(TutorialSmoke, HydrostaticTank)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    const fs::path caseDir = tutorial.path();
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    const std::string output = tutorial.log("blockParticles");
    EXPECT_NE(output.find("\nEnd\n"), std::string::npos) << output;

    const ParticleSet p = readParticles((caseDir / "0" / "particles.vtp").string());
    EXPECT_EQ(countOf(p, ParticleKind::fluid), 800u);
    EXPECT_GT(countOf(p, ParticleKind::wall), 0u);
    EXPECT_GT(countOf(p, ParticleKind::dummy), 0u);

    ASSERT_TRUE(fs::exists(caseDir / "constant" / "domain"));
    const Domain domain =
        Domain::read(Dictionary::readFile((caseDir / "constant" / "domain").string()));
    EXPECT_EQ(domain.dp, 0.01);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_TRUE(domain.contains(p.x[i], p.z[i])) << "(" << p.x[i] << " " << p.z[i] << ")";
    }

    const std::string pvd = tutorial.text("particles.pvd");
    EXPECT_NE(pvd.find("file=\"0/particles.vtp\""), std::string::npos) << pvd;
}

// `dp ten;` in blockParticlesDict: exit code non-zero, the message names
// system/blockParticlesDict:<line of dp> and keyword 'dp', and no 0/ folder or
// constant/domain is written.
TEST(TutorialSmoke, TypoInBlockParticlesDictIsReported)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    const fs::path caseDir = tutorial.path();
    const fs::path dictPath = caseDir / "system" / "blockParticlesDict";
    std::string text = tutorial.text("system/blockParticlesDict");
    const std::string entry = "dp          0.01;";
    const auto at = text.find(entry);
    ASSERT_NE(at, std::string::npos) << "the tutorial no longer writes '" << entry << "'";
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    text.replace(at, entry.size(), "dp          ten;");
    std::ofstream(dictPath) << text;

    EXPECT_NE(tutorial.run("blockParticles"), 0);
    const std::string output = tutorial.log("blockParticles");
    EXPECT_NE(output.find("system/blockParticlesDict:" + std::to_string(line) + ":"),
              std::string::npos)
        << output;
    EXPECT_NE(output.find("keyword 'dp'"), std::string::npos) << output;
    EXPECT_FALSE(fs::exists(caseDir / "0"));
    EXPECT_FALSE(fs::exists(caseDir / "constant" / "domain"));
}

// -help: exit code 0 and the usage names the -case option; an unknown option: non-zero exit
// code naming the option.
TEST(TutorialSmoke, CommandLine)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    EXPECT_EQ(tutorial.run("blockParticles", "-help"), 0) << tutorial.log("blockParticles");
    const std::string help = tutorial.log("blockParticles");
    EXPECT_NE(help.find("-case"), std::string::npos) << help;

    EXPECT_NE(tutorial.run("blockParticles", "-noSuchOption"), 0);
    const std::string unknown = tutorial.log("blockParticles");
    EXPECT_NE(unknown.find("noSuchOption"), std::string::npos) << unknown;

    // A stray word and an empty -case are errors (exit 1), not ignored or a filesystem error.
    EXPECT_EQ(tutorial.run("ispHMudFoam", "-case '" + tutorial.path() + "' foo"), 1);
    EXPECT_NE(tutorial.log("ispHMudFoam").find("unexpected argument"), std::string::npos)
        << tutorial.log("ispHMudFoam");
    EXPECT_EQ(tutorial.run("ispHMudFoam", "-case ''"), 1);
    EXPECT_NE(tutorial.log("ispHMudFoam").find("-case: the case directory must not be empty"),
              std::string::npos)
        << tutorial.log("ispHMudFoam");
    EXPECT_EQ(tutorial.run("ispHMudFoam", "-case '" + tutorial.path() + "' -steps -3"), 1);
    EXPECT_NE(tutorial.log("ispHMudFoam").find("option -steps"), std::string::npos)
        << tutorial.log("ispHMudFoam");
}

// A tutorial copied out of the source tree (to a temporary folder) whose Allrun or Allclean
// runs without etc/bashrc sourced says so and stops (exit 1) before
// it runs anything, rather than failing on a missing RunFunctions.
TEST(TutorialSmoke, CopiedTutorialAsksForTheEnvironment)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    for (const std::string script : {"Allrun", "Allclean"})
    {
        // TutorialCase copies the case's dictionaries; the scripts come as a user copies them.
        fs::copy_file(fs::path(ISPH_SOURCE_DIR) / "tutorials/verification/hydrostaticTank" / script,
                      tutorial.path(script), fs::copy_options::overwrite_existing);
        const std::string command = "cd '" + tutorial.path() + "' && env -u ISPH_PROJECT_DIR ./" +
                                    script + " > out." + script + " 2>&1";
        const int status = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(status)) << script;
        EXPECT_EQ(WEXITSTATUS(status), 1) << script;
        const std::string out = tutorial.text("out." + script);
        EXPECT_NE(out.find("source the ISPH suite's etc/bashrc first"), std::string::npos)
            << script << ": " << out;
        EXPECT_EQ(out.find("command not found"), std::string::npos) << script << ": " << out;
    }
    EXPECT_FALSE(fs::exists(tutorial.path("log.blockParticles")));
}
