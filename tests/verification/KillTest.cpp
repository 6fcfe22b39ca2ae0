// SIGKILL at chosen moments of a short run, one after the other on the same case: inside the
// writes (a temporary written but not renamed, a time folder without its particles.vtp,
// particles.pvd not yet listing the new folder, the function objects not yet written) and in
// the middle of steps. The moments are chosen through ISPH_KILL_AT (core/KillPoint.hpp): the
// process kills itself when it passes the named point the n-th time, so the test does not
// depend on timing. After every kill each time folder and particles.pvd stay readable; the
// next run tidies what the kill left and continues with startFrom latestTime; the last one
// reaches endTime with the state of an uninterrupted run, every write time present once and
// no temporary left.

#include "ISPH/io/ParticleIO.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <vector>

using namespace ISPH;
using ISPH::testing::TutorialCase;

namespace
{

namespace fs = std::filesystem;

void shorten(TutorialCase& tutorial)
{
    tutorial.set("system/controlDict", "endTime", "0.02");
    tutorial.set("system/controlDict", "writeInterval", "0.004");
    tutorial.set("system/controlDict", "functions.energy.executeInterval", "1");
}

/// Every time folder holding particles.vtp reads, with `particles` particles; particles.pvd
/// is a whole file whose every entry exists and reads.
void expectReadable(const TutorialCase& tutorial, std::size_t particles, const std::string& when)
{
    for (const auto& folder : tutorial.times())
    {
        const std::string file = tutorial.path(folder.name + "/particles.vtp");
        EXPECT_NO_THROW(EXPECT_EQ(readParticles(file).size(), particles) << when << ": " << file)
            << when << ": " << file;
    }
    const std::string collection = tutorial.text("particles.pvd");
    EXPECT_NE(collection.find("</VTKFile>"), std::string::npos) << when << ":\n" << collection;
    for (auto at = collection.find("file=\""); at != std::string::npos;
         at = collection.find("file=\"", at + 1))
    {
        const std::string listed =
            collection.substr(at + 6, collection.find('"', at + 6) - (at + 6));
        EXPECT_NO_THROW(readParticles(tutorial.path(listed))) << when << ": " << listed;
    }
}

/// The temporaries of atomic writes anywhere in the case.
std::vector<std::string> temporaries(const TutorialCase& tutorial)
{
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(tutorial.path()))
    {
        const std::string name = entry.path().filename().string();
        if (name.size() > 1 && name[0] == '.' && name.find(".tmp") != std::string::npos)
        {
            found.push_back(entry.path().string());
        }
    }
    return found;
}

struct Kill
{
    std::string at;     ///< ISPH_KILL_AT: "<point>:<n>"
    std::string leaves; ///< what the kill leaves, as the next run's tidy reports it ("" none)
    std::string newest; ///< the newest complete time folder after the kill
    bool listed;        ///< whether particles.pvd lists it
};

} // namespace

TEST(Kill, AtChosenMomentsTheFoldersStayReadableAndTheRestartReachesTheEnd)
{
    TutorialCase reference("verification/hydrostaticTank");
    shorten(reference);
    ASSERT_EQ(reference.run("blockParticles"), 0) << reference.log("blockParticles");
    ASSERT_EQ(reference.run("ispHMudFoam"), 0) << reference.log("ispHMudFoam");
    const ParticleSet uninterrupted = readParticles(reference.path("0.02/particles.vtp"));

    TutorialCase tutorial("verification/hydrostaticTank");
    shorten(tutorial);
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    const std::size_t n = readParticles(tutorial.path("0/particles.vtp")).size();
    const std::string solver = std::string(ISPH_BINARY_DIR) + "/bin/ispHMudFoam";
    // Each run counts the points from its own start. Its atomic writes: particles.pvd rebuilt
    // at start-up, the start folder's arrays completed (once), then at each write time (every
    // 4 steps of 1e-3 s) the time folder's particles.vtp and particles.pvd.
    const std::vector<Kill> kills{
        {"beforeRename:1", ".particles.pvd.tmp", "0", true}, // the start-up particles.pvd
        {"beforeRename:2", ".particles.vtp.tmp", "0", true}, // completing the start folder's arrays
        {"midStep:3", "", "0", true},                        // before the first write
        {"timeFolderCreated:1", "0.004 has no particles.vtp", "0", true},
        {"beforeRename:3", ".particles.pvd.tmp", "0.004",
         false},                                       // 0.004/particles.vtp in place, not listed
        {"beforeCollection:1", "", "0.008", false},    // 0.008 written, not listed
        {"beforeFunctionsWrite:1", "", "0.012", true}, // 0.012 written and listed
        {"midStep:2", "", "0.012", true},
        {"beforeRename:4", "0.02 has no particles.vtp", "0.016",
         true}, // 0.016 written, 0.02's temporary
    };
    std::string expectedReport;
    for (const Kill& kill : kills)
    {
        const std::string log = tutorial.path("log." + kill.at);
        const int status = std::system(("ISPH_KILL_AT=" + kill.at + " '" + solver + "' -case '" +
                                        tutorial.path() + "' > '" + log + "' 2>&1")
                                           .c_str());
        const std::string text = tutorial.text("log." + kill.at);
        // Killed by the signal (the shell reports 128 + 9 when it does not exec the solver).
        EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 137))
            << kill.at << " exited with status " << status << ":\n"
            << text;
        EXPECT_EQ(text.find("\nEnd\n"), std::string::npos) << kill.at << ":\n" << text;
        if (!expectedReport.empty())
        {
            EXPECT_NE(text.find(expectedReport), std::string::npos)
                << "the run after the kill does not report '" << expectedReport << "':\n"
                << text;
        }
        expectedReport = kill.leaves;
        expectReadable(tutorial, n, "after the kill at " + kill.at);
        // The kill came where it was meant to.
        ASSERT_FALSE(tutorial.times().empty());
        EXPECT_EQ(tutorial.times().back().name, kill.newest) << kill.at;
        EXPECT_EQ(tutorial.text("particles.pvd").find("\"" + kill.newest + "/particles.vtp\"") !=
                      std::string::npos,
                  kill.listed)
            << kill.at << ":\n"
            << tutorial.text("particles.pvd");
    }

    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    const std::string log = tutorial.log("ispHMudFoam");
    EXPECT_NE(log.find(expectedReport), std::string::npos) << log;
    expectReadable(tutorial, n, "at the end");
    EXPECT_TRUE(temporaries(tutorial).empty()) << temporaries(tutorial).front();
    std::vector<std::string> names;
    for (const auto& folder : tutorial.times())
    {
        names.push_back(folder.name);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"0", "0.004", "0.008", "0.012", "0.016", "0.02"}));
    EXPECT_EQ(tutorial.text("particles.pvd"), reference.text("particles.pvd"));

    // The restarts continue the run exactly: the state at endTime is the uninterrupted one.
    const ParticleSet restarted = readParticles(tutorial.path("0.02/particles.vtp"));
    ASSERT_EQ(restarted.size(), uninterrupted.size());
    scalar difference = 0;
    for (std::size_t i = 0; i < restarted.size(); ++i)
    {
        difference = std::max({difference, std::abs(restarted.x[i] - uninterrupted.x[i]),
                               std::abs(restarted.z[i] - uninterrupted.z[i]),
                               std::abs(restarted.u[i] - uninterrupted.u[i]),
                               std::abs(restarted.w[i] - uninterrupted.w[i])});
    }
    EXPECT_LT(difference, 1e-12);
}
