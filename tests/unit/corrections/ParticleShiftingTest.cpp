// Particle shifting (corrections/ParticleShifting.hpp) on a water patch with one particle out of
// place: the shift is D grad C with D = A h U_max dt, so it grows with the time step, until D
// reaches maxDiffusionNumber h^2, the bound of an explicit diffusion step; beyond it the shift
// no longer grows (at maxCo 0.25 the dam break's unbounded D = 0.77 h^2 drove its bed row into
// the wall).

#include "ISPH/corrections/ParticleShifting.hpp"
#include "ISPH/core/Error.hpp"

#include "../sph/LatticePatch.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ISPH;
using ISPH::testing::dp;

namespace
{

/// The shift (x, z) of the particle nearest the patch centre, moved by 5 % of dp along x, after
/// one shifting step of `dt` with every particle at u = 1 m/s (U_max = 1 m/s, and no velocity
/// gradient, so that the Taylor correction of the velocity is zero).
vector shiftOfDisplaced(const std::string& settings, scalar dt)
{
    ISPH::testing::LatticePatch patch(ISPH::testing::waterSquare);
    std::size_t centre = 0;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        patch.particles.u[i] = 1.0;
        if (std::hypot(patch.particles.x[i] - 0.12, patch.particles.z[i] - 0.12) <
            std::hypot(patch.particles.x[centre] - 0.12, patch.particles.z[centre] - 0.12))
        {
            centre = i;
        }
    }
    patch.particles.x[centre] += 0.05 * dp;
    patch.list.build(patch.particles);
    ParticleShifting shifting(Dictionary::readString(settings, "shifting"), patch.discretisation);
    const vector before{patch.particles.x[centre], patch.particles.z[centre]};
    StepContext step{patch.list, patch.particles, patch.fields, 0.0, dt};
    shifting.constrainPositions(step);
    return {patch.particles.x[centre] - before.x, patch.particles.z[centre] - before.z};
}

} // namespace

TEST(ParticleShifting, GrowsWithTheTimeStepUpToItsDiffusionNumberBound)
{
    const std::string settings = "coefficient 4; maxShift 0.1;"; // the dam break's
    const scalar h = 1.3 * dp;
    // D = A h U dt: 5.2e-7 m^2 at dt = 1e-5 s; the bound 0.35 h^2 = 5.9e-5 m^2 (dt = 1.14e-3 s).
    const vector small = shiftOfDisplaced(settings, 1e-5);
    ASSERT_GT(std::abs(small.x), 1e-6 * dp);
    EXPECT_LT(small.x, 0) << "the displaced particle is pushed back towards its lattice place";
    EXPECT_NEAR(small.z, 0, 1e-12 * dp);
    const vector doubled = shiftOfDisplaced(settings, 2e-5);
    EXPECT_NEAR(doubled.x / small.x, 2, 1e-9);

    const scalar bound = 0.35 * h * h / (4 * h * 1.0 * 1e-5); // D at the bound over D at 1e-5 s
    for (const scalar dt : {1e-2, 1e-1})
    {
        const vector large = shiftOfDisplaced(settings, dt);
        EXPECT_NEAR(large.x / small.x, bound, 1e-9 * bound) << "dt = " << dt;
        EXPECT_LT(std::abs(large.x), 0.1 * dp) << "the maxShift limit does not bind here";
    }
    // Another bound, given in the dictionary.
    const vector other = shiftOfDisplaced(settings + " maxDiffusionNumber 0.2;", 1e-1);
    EXPECT_NEAR(other.x / small.x, bound * 0.2 / 0.35, 1e-9 * bound);
}

TEST(ParticleShifting, DiffusionNumberOutsideItsRangeNamesTheKeyword)
{
    for (const std::string value : {"0", "-0.1", "1.5"})
    {
        try
        {
            shiftOfDisplaced("coefficient 4; maxDiffusionNumber " + value + ";", 1e-3);
            ADD_FAILURE() << value << " accepted";
        }
        catch (const FatalError& error)
        {
            EXPECT_NE(std::string(error.what()).find("maxDiffusionNumber"), std::string::npos)
                << error.what();
        }
    }
}
