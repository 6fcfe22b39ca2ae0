// ispHMudFoam checks what it starts from before the first step: a case without blockParticles'
// output says to run it, and a start particles.vtp with a value that is not finite or a
// particle outside the domain is refused naming the file, the particle and the array (exit
// status 1, nothing written).

#include "ISPH/io/ParticleIO.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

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
