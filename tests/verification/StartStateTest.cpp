// ispHMudFoam checks what it starts from before the first step: a case without blockParticles'
// output says to run it, and a start particles.vtp with a value that is not finite or a
// particle outside the domain is refused naming the file, the particle and the array (exit
// status 1, nothing written).

#include "ISPH/io/ParticleIO.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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
