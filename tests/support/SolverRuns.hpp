#pragma once
// What the tutorial-based solver tests share: running a case as a user would (blockParticles,
// then ispHMudFoam), reading a time folder back and the error of a velocity profile (the
// figures of the run summary and the other measures: CaseMeasures.hpp).

#include "CaseMeasures.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace ISPH::testing
{

inline ParticleSet readTime(const TutorialCase& tutorial, const std::string& name,
                            scalar* time = nullptr)
{
    return readParticles(tutorial.path(name + "/particles.vtp"), time);
}

/// blockParticles then ispHMudFoam; a failure of either is a fatal test failure with its log.
inline void runCase(TutorialCase& tutorial)
{
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
}

/// Largest |u - u_exact(z)| of the fluid particles.
template <class Exact> scalar maxVelocityError(const ParticleSet& particles, Exact exact)
{
    scalar error = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid)
        {
            error = std::max(error, std::abs(particles.u[i] - exact(particles.z[i])));
        }
    }
    return error;
}

/// Largest difference of positions and velocities between two states, matched by id.
inline std::pair<scalar, scalar> stateDifference(const ParticleSet& a, const ParticleSet& b)
{
    std::int64_t largestId = -1; // ids need not be dense: excluded particles leave gaps
    for (const auto* set : {&a, &b})
    {
        for (const auto id : set->id)
        {
            largestId = std::max<std::int64_t>(largestId, id);
        }
    }
    std::vector<std::size_t> ofId(static_cast<std::size_t>(largestId + 1));
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        ofId[static_cast<std::size_t>(b.id[i])] = i;
    }
    scalar position = 0, velocity = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const std::size_t j = ofId[static_cast<std::size_t>(a.id[i])];
        position = std::max({position, std::abs(a.x[i] - b.x[j]), std::abs(a.z[i] - b.z[j])});
        velocity = std::max({velocity, std::abs(a.u[i] - b.u[j]), std::abs(a.w[i] - b.w[j])});
    }
    return {position, velocity};
}

/// Runs the case `make()` gives after `stopStep` steps (ispHMudFoam -steps), then continues it
/// with startFrom latestTime, and expects its state at the time folder `endTime` to equal
/// `reference` (the uninterrupted run's) to the last bit. `make` returns a
/// std::unique_ptr<TutorialCase>; `endValue` is endTime as a number.
template <class MakeCase>
void expectRestartExact(MakeCase make, const ParticleSet& reference, int stopStep,
                        const std::string& endTime, scalar endValue)
{
    const auto interrupted = make();
    ASSERT_EQ(interrupted->run("blockParticles"), 0);
    ASSERT_EQ(interrupted->run("ispHMudFoam", "-case '" + interrupted->path() + "' -steps " +
                                                  std::to_string(stopStep)),
              0)
        << interrupted->log("ispHMudFoam");
    EXPECT_NE(interrupted->log("ispHMudFoam").find("Stopped after the -steps limit"),
              std::string::npos);
    ASSERT_EQ(interrupted->times().size(), 2u);
    const scalar stoppedAt = interrupted->times()[1].value;
    ASSERT_LT(stoppedAt, endValue) << "the run ended before step " << stopStep;
    ASSERT_EQ(interrupted->run("ispHMudFoam"), 0) << interrupted->log("ispHMudFoam");
    const auto [position, velocity] = stateDifference(reference, readTime(*interrupted, endTime));
    std::printf("%s stopped after step %d (t = %g s); restart differs by %.2e m, %.2e m/s\n",
                interrupted->path().c_str(), stopStep, stoppedAt, position, velocity);
    EXPECT_EQ(position, 0) << "stopped after step " << stopStep;
    EXPECT_EQ(velocity, 0) << "stopped after step " << stopStep;
}

} // namespace ISPH::testing
