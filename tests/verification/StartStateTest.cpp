// ispHMudFoam checks what it starts from before the first step: a case without blockParticles'
// output says to run it, and a start particles.vtp with a value that is not finite or a
// particle outside the domain is refused naming the file, the particle and the array (exit
// status 1, nothing written).

#include "ISPH/io/ParticleIO.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace ISPH;
using ISPH::testing::TutorialCase;

namespace
{

/// Runs the hydrostatic tank after `edit` has changed its start particles; returns the log.
template <class Edit> std::string runEdited(Edit edit)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    EXPECT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    scalar time = 0;
    ParticleSet particles = readParticles(tutorial.path("0/particles.vtp"), &time);
    edit(particles);
    writeParticles(tutorial.path("0/particles.vtp"), particles, time);
    EXPECT_EQ(tutorial.run("ispHMudFoam"), 1) << tutorial.log("ispHMudFoam");
    EXPECT_EQ(tutorial.times().size(), 1u);
    return tutorial.log("ispHMudFoam");
}

} // namespace

TEST(StartState, MissingSetUpSaysRunBlockParticles)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    EXPECT_EQ(tutorial.run("ispHMudFoam"), 1);
    const std::string log = tutorial.log("ispHMudFoam");
    EXPECT_NE(log.find("constant/domain: run blockParticles first"), std::string::npos) << log;
}

TEST(StartState, NotFiniteVelocityIsNamed)
{
    const std::string log = runEdited(
        [](ParticleSet& particles) { particles.w[7] = std::numeric_limits<scalar>::quiet_NaN(); });
    EXPECT_NE(log.find("0/particles.vtp: particle"), std::string::npos) << log;
    EXPECT_NE(log.find("array U (z) is not a finite number"), std::string::npos) << log;
}

TEST(StartState, ParticleOutsideTheDomainIsNamed)
{
    const std::string log = runEdited([](ParticleSet& particles) { particles.x[3] = 1e3; });
    EXPECT_NE(log.find("lies outside the domain of constant/domain"), std::string::npos) << log;
}

TEST(StartState, TwoParticlesAtOnePositionAreNamed)
{
    const std::string log = runEdited(
        [](ParticleSet& particles)
        {
            particles.x[5] = particles.x[4];
            particles.z[5] = particles.z[4];
        });
    EXPECT_NE(log.find("0/particles.vtp: particles 4 and 5 lie at the same position"),
              std::string::npos)
        << log;
}

TEST(StartState, NoFluidParticlesIsNamed)
{
    const std::string log = runEdited(
        [](ParticleSet& particles)
        {
            for (auto& kind : particles.kind)
            {
                kind = kind == ParticleKind::fluid ? ParticleKind::dummy : kind;
            }
        });
    EXPECT_NE(log.find("0/particles.vtp holds no fluid particles"), std::string::npos) << log;
}

// What a SIGKILL during a write leaves (a stale temporary of an atomic write, a time folder
// without particles.vtp, a particles.pvd that misses the newest folder) is tidied when the
// solver starts: the temporary removed, the folder reported and skipped, particles.pvd
// listing every complete time folder again; the run goes on.
TEST(StartState, InterruptedWritesAreTidied)
{
    namespace fs = std::filesystem;
    TutorialCase tutorial("verification/hydrostaticTank");
    tutorial.set("system/controlDict", "endTime", "0.02");
    tutorial.set("system/controlDict", "writeInterval", "0.01");
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    std::ofstream(tutorial.path("0/.particles.vtp.tmp4242")) << "half a file";
    fs::create_directories(tutorial.path("0.5"));
    std::ofstream(tutorial.path("particles.pvd")) << "<VTKFile/>";
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    const std::string log = tutorial.log("ispHMudFoam");
    EXPECT_FALSE(fs::exists(tutorial.path("0/.particles.vtp.tmp4242")));
    EXPECT_NE(log.find(".particles.vtp.tmp4242, left by an interrupted write"), std::string::npos)
        << log;
    EXPECT_NE(log.find("0.5 has no particles.vtp"), std::string::npos) << log;
    const std::string collection = tutorial.text("particles.pvd");
    for (const char* time : {"0/particles.vtp", "0.01/particles.vtp", "0.02/particles.vtp"})
    {
        EXPECT_NE(collection.find(time), std::string::npos) << time << " missing in\n"
                                                            << collection;
    }
}

// A run whose start time is its endTime says so and exits 0, writing no time folder.
TEST(StartState, EndTimeAlreadyReachedSaysSo)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    tutorial.set("system/controlDict", "endTime", "0.01");
    tutorial.set("system/controlDict", "writeInterval", "0.01");
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    ASSERT_EQ(tutorial.times().size(), 2u);
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    const std::string log = tutorial.log("ispHMudFoam");
    EXPECT_NE(log.find("endTime 0.01 already reached (the run starts from time 0.01): nothing "
                       "to do"),
              std::string::npos)
        << log;
    EXPECT_EQ(log.find("Run summary"), std::string::npos) << log;
    EXPECT_EQ(tutorial.times().size(), 2u);
}

namespace
{
/// The names of the arrays in a particle file (its XML part), sorted.
std::vector<std::string> arrayNames(const std::string& bytes)
{
    std::vector<std::string> names;
    const std::string xml = bytes.substr(0, bytes.find("<AppendedData"));
    for (auto at = xml.find(" Name=\""); at != std::string::npos; at = xml.find(" Name=\"", at + 1))
    {
        const auto start = at + 7;
        names.push_back(xml.substr(start, xml.find('"', start) - start));
    }
    std::sort(names.begin(), names.end());
    return names;
}
} // namespace

// The start folder carries the same arrays as the later time folders (blockParticles writes
// the particle state only; the solver adds freeSurface and numberDensity at the start state),
// so that ParaView can colour by them at the first time; the particle state in it stays as
// blockParticles wrote it.
TEST(StartState, StartFolderCarriesTheArraysOfLaterTimes)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    const ParticleSet written = readParticles(tutorial.path("0/particles.vtp"));
    EXPECT_TRUE(readParticleArray(tutorial.path("0/particles.vtp"), "freeSurface").empty());
    ASSERT_EQ(tutorial.run("ispHMudFoam", "-case '" + tutorial.path() + "' -steps 1"), 0)
        << tutorial.log("ispHMudFoam");
    ASSERT_EQ(tutorial.times().size(), 2u);
    const std::string later = tutorial.times()[1].name + "/particles.vtp";
    EXPECT_EQ(arrayNames(tutorial.text("0/particles.vtp")), arrayNames(tutorial.text(later)));

    scalar time = -1;
    const ParticleSet start = readParticles(tutorial.path("0/particles.vtp"), &time);
    EXPECT_EQ(time, 0.0);
    EXPECT_EQ(start.x, written.x);
    EXPECT_EQ(start.z, written.z);
    EXPECT_EQ(start.p, written.p);
    EXPECT_EQ(start.mass, written.mass);
    EXPECT_EQ(start.id, written.id);
    const std::vector<scalar> surface =
        readParticleArray(tutorial.path("0/particles.vtp"), "freeSurface");
    const std::vector<scalar> density =
        readParticleArray(tutorial.path("0/particles.vtp"), "numberDensity");
    ASSERT_EQ(surface.size(), start.size());
    ASSERT_EQ(density.size(), start.size());
    // The top row of the water at rest is its free surface, nothing below it is; the number
    // density is positive everywhere.
    scalar top = -1e9;
    for (std::size_t i = 0; i < start.size(); ++i)
    {
        top = start.kind[i] == ParticleKind::fluid ? std::max(top, start.z[i]) : top;
    }
    int flagged = 0;
    for (std::size_t i = 0; i < start.size(); ++i)
    {
        EXPECT_GT(density[i], 0) << i;
        if (start.kind[i] == ParticleKind::fluid && start.z[i] > top - 1e-9)
        {
            EXPECT_EQ(surface[i], 1.0) << "top fluid particle " << i;
        }
        if (start.kind[i] == ParticleKind::fluid && start.z[i] < top - 0.05)
        {
            EXPECT_EQ(surface[i], 0.0) << "deep fluid particle " << i;
        }
        flagged += surface[i] == 1.0;
    }
    EXPECT_GT(flagged, 30);
}
