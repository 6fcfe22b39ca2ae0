// The free-surface velocity filter (boundaries/FreeSurfaceVelocityFilter.hpp) on the surface
// row of water at rest in a tank (dp = 0.01 m, the hybrid kernel at h = 1.3 dp): a velocity
// field its fit can follow is left as it is, particle-scale noise on the surface row is
// relaxed at dt / tau per step, and only the free-surface particles change.

#include "ISPH/boundaries/FreeSurfaceVelocityFilter.hpp"
#include "ISPH/boundaries/FreeSurface.hpp"
#include "ISPH/core/Error.hpp"

#include "../sph/LatticePatch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace ISPH;

namespace
{

/// The tank of the hydrostatic tutorial (0.4 x 0.2 m of water, dp = 0.01 m) as the solver sets
/// it up, its top row flagged as the free surface (eq. 15, gamma = 0.95).
struct SurfaceRow : ISPH::testing::LatticePatch
{
    SurfaceRow()
        : LatticePatch(
              "dp 0.01; fluid { water { type box; min (0 0); max (0.4 0.2); phase water; } }"
              "walls { tank { type tank; min (0 0); max (0.4 0.3); open (top); } }")
    {
        const FreeSurface surface(Dictionary::readString("densityRatio 0.95;", "freeSurface"),
                                  discretisation.sigma0(), vector{0, -9.81}, 0.01);
        flagged = surface.detect(list, particles, fields);
    }

    /// Sets the fluid's velocity to (u(x, z), w(x, z)).
    void setVelocity(const std::function<scalar(scalar, scalar)>& u,
                     const std::function<scalar(scalar, scalar)>& w)
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] == ParticleKind::fluid)
            {
                particles.u[i] = u(particles.x[i], particles.z[i]);
                particles.w[i] = w(particles.x[i], particles.z[i]);
            }
        }
    }

    /// Applies the filter of the freeSurface dictionary `settings` once with dt.
    void filter(const std::string& settings, scalar dt)
    {
        FreeSurfaceVelocityFilter velocityFilter(Dictionary::readString(settings, "freeSurface"),
                                                 domain.dp, 9.81);
        velocityFilter.apply(list, particles, fields, dt);
    }

    std::size_t flagged = 0;
};

// A wave's potential flow near the surface, u = cos(kx) e^{kz}, w = sin(kx) e^{kz} with
// k dp = 0.1, and an arbitrary quadratic field: the quadratic fit moves no surface particle's
// velocity by more than (k dp)^3 of the wave's (measured 5.3e-5 of it), and the quadratic field
// not at all (1e-12); the linear fit, which misses the wave's curvature, moves it at least 10
// times as much (measured 2.3e-3).
TEST(FreeSurfaceVelocityFilter, QuadraticFitFollowsSmoothFields)
{
    SurfaceRow scene;
    ASSERT_EQ(scene.flagged, 40u);
    const scalar k = 0.1 / scene.domain.dp;
    const auto waveU = [k](scalar x, scalar z)
    { return std::cos(k * x) * std::exp(k * (z - 0.2)); };
    const auto waveW = [k](scalar x, scalar z)
    { return std::sin(k * x) * std::exp(k * (z - 0.2)); };
    auto largestChange = [&](const std::string& settings)
    {
        scene.setVelocity(waveU, waveW);
        const ParticleSet before = scene.particles;
        scene.filter(settings, 0.02); // dt = tau: the whole way to the fit
        scalar largest = 0;
        for (std::size_t i = 0; i < before.size(); ++i)
        {
            largest = std::max({largest, std::abs(scene.particles.u[i] - before.u[i]),
                                std::abs(scene.particles.w[i] - before.w[i])});
        }
        return largest;
    };
    const scalar quadratic = largestChange("velocityFilterTime 0.02;");
    const scalar linear = largestChange("velocityFilter linear; velocityFilterTime 0.02;");
    std::printf("largest change: quadratic fit %.2e, linear fit %.2e\n", quadratic, linear);
    EXPECT_LT(quadratic, 1e-3); // (k dp)^3
    EXPECT_GT(linear, 10 * quadratic);

    scene.setVelocity([](scalar x, scalar z) { return 1 + 2 * x - 3 * z + 4 * x * x - 5 * x * z; },
                      [](scalar x, scalar z) { return -2 + x * x + 6 * z * z; });
    const ParticleSet before = scene.particles;
    scene.filter("velocityFilterTime 0.02;", 0.02);
    for (std::size_t i = 0; i < before.size(); ++i)
    {
        EXPECT_NEAR(scene.particles.u[i], before.u[i], 1e-12) << i;
        EXPECT_NEAR(scene.particles.w[i], before.w[i], 1e-12) << i;
    }
}

// Noise along the surface row (u = +-1 mm/s alternating from particle to particle, the
// interior at rest) with dt = tau / 4: away from the side walls (columns 3 dp or more from
// them) every surface particle's velocity falls by 10% to 13% (measured 11.6%: the fit keeps
// 54% of a particle's own deviation, so a step of dt = tau would remove 46%); in the columns
// next to the walls, whose fits have fewer neighbours, it falls less but does not grow (0.4%
// in the corner columns); no interior or wall particle changes, and `velocityFilter none`
// changes nothing.
TEST(FreeSurfaceVelocityFilter, DampsParticleScaleNoiseOnTheSurfaceOnly)
{
    SurfaceRow scene;
    auto setNoise = [&]
    {
        for (std::size_t i = 0; i < scene.particles.size(); ++i)
        {
            const bool surface = scene.fields.freeSurface[i] != 0;
            const long column = std::lround(scene.particles.x[i] / scene.domain.dp - 0.5);
            scene.particles.u[i] = surface ? (column % 2 ? 1e-3 : -1e-3) : 0.0;
            scene.particles.w[i] = 0;
        }
    };
    setNoise();
    const ParticleSet before = scene.particles;
    scene.filter("velocityFilterTime 0.02;", 0.005);
    for (std::size_t i = 0; i < before.size(); ++i)
    {
        if (scene.fields.freeSurface[i])
        {
            const scalar ratio = scene.particles.u[i] / before.u[i];
            const scalar fromWall = std::min(scene.particles.x[i], 0.4 - scene.particles.x[i]);
            if (fromWall > 3 * scene.domain.dp)
            {
                EXPECT_GT(ratio, 0.87) << i;
                EXPECT_LT(ratio, 0.90) << i;
            }
            EXPECT_GT(ratio, 0) << i;
            EXPECT_LT(ratio, 1) << i;
        }
        else
        {
            EXPECT_EQ(scene.particles.u[i], before.u[i]) << i;
            EXPECT_EQ(scene.particles.w[i], before.w[i]) << i;
        }
    }
    setNoise();
    scene.filter("velocityFilter none;", 0.005);
    for (std::size_t i = 0; i < before.size(); ++i)
    {
        EXPECT_EQ(scene.particles.u[i], before.u[i]) << i;
    }
}

// The default relaxation time is 0.6 sqrt(dp / |g|); bad settings are errors naming the
// keyword.
TEST(FreeSurfaceVelocityFilter, DefaultsAndErrors)
{
    const FreeSurfaceVelocityFilter defaults(
        Dictionary::readString("densityRatio 0.95;", "freeSurface"), 0.01, 9.81);
    EXPECT_EQ(defaults.fit(), FreeSurfaceVelocityFilter::Fit::quadratic);
    EXPECT_NEAR(defaults.relaxationTime(), 0.6 * std::sqrt(0.01 / 9.81), 1e-15);
    auto message = [](const std::string& settings, scalar gravity)
    {
        try
        {
            FreeSurfaceVelocityFilter(Dictionary::readString(settings, "system/isphSolution"), 0.01,
                                      gravity);
        }
        catch (const FatalError& error)
        {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("velocityFilterTime -1;", 9.81).find("velocityFilterTime"),
              std::string::npos);
    EXPECT_NE(message("velocityFilter cubic;", 9.81).find("velocityFilter"), std::string::npos);
    EXPECT_NE(message("densityRatio 0.95;", 0).find("constant/g is zero"), std::string::npos);
    EXPECT_EQ(message("velocityFilterTime 0.01;", 0), "no error");
    EXPECT_EQ(message("velocityFilter none;", 0), "no error");
}

} // namespace
