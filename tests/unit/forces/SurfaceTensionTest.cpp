// The surface-tension model (paper eq. 3) on a lattice patch: a circular drop of phase 0 in
// phase 1, and a flat interface. dp = 0.01 m, hybrid kernel at h = 1.3 dp.

#include "ISPH/forces/SurfaceTension.hpp"

#include "../sph/LatticePatch.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ISPH;
using ISPH::testing::dp;
using ISPH::testing::LatticePatch;

namespace
{
const char* const twoPhases =
    "phases (drop bath); drop { rho 1000; nu 1e-6; } bath { rho 1000; nu 1e-6; }";
const char* const square =
    "dp 0.01; fluid { bath { type box; min (0 0); max (0.4 0.4); phase bath; } }";
constexpr scalar alpha = 0.07;

/// The patch with phase 0 where inside(x, z), the model's accelerations and curvature.
template <class Inside> struct Interface
{
    LatticePatch patch{square, twoPhases};
    SurfaceTension model;
    std::vector<scalar> ax, az;

    explicit Interface(Inside inside)
        : model(Dictionary::readString("coefficient 0.07;", "surfaceTension"), patch.discretisation)
    {
        for (std::size_t i = 0; i < patch.particles.size(); ++i)
        {
            patch.particles.phase[i] = inside(patch.particles.x[i], patch.particles.z[i]) ? 0 : 1;
        }
        ax.assign(patch.particles.size(), 0.0);
        az.assign(patch.particles.size(), 0.0);
        StepContext step{patch.list, patch.particles, patch.fields, 0.0, 1e-3};
        model.addAcceleration(step, ax, az);
    }
};
} // namespace

// A drop of radius R = 0.1 m (10 dp) at the patch centre: the mean curvature of the particles
// within dp of the circle is -1/R (inward normal) to 5% (measured -9.89 1/m for -10, 1.1%),
// every force there
// points into the drop, and the forces sum to zero by symmetry (to 1e-10 of their total size).
TEST(SurfaceTension, DropCurvatureAndInwardForce)
{
    const scalar R = 0.1, cx = 0.2, cz = 0.2;
    Interface drop([&](scalar x, scalar z) { return std::hypot(x - cx, z - cz) < R; });
    const ParticleSet& particles = drop.patch.particles;
    scalar sum = 0, count = 0, fx = 0, fz = 0, size = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const scalar rx = particles.x[i] - cx, rz = particles.z[i] - cz;
        const scalar r = std::hypot(rx, rz);
        fx += drop.ax[i];
        fz += drop.az[i];
        size += std::hypot(drop.ax[i], drop.az[i]);
        if (std::abs(r - R) < dp)
        {
            sum += drop.model.curvature()[i];
            ++count;
            EXPECT_LT(drop.ax[i] * rx + drop.az[i] * rz, 0.0) << "at r = " << r;
        }
    }
    ASSERT_GT(count, 0);
    EXPECT_NEAR(sum / count, -1 / R, 0.05 / R);
    EXPECT_LT(std::hypot(fx, fz), 1e-10 * size);
}

// A flat interface (phase 0 below z = 0.2 m) has no curvature: no force along it or across it
// away from the patch's side edges, to 1e-9 of the drop's force scale alpha |grad C| / (R rho).
TEST(SurfaceTension, FlatInterfaceHasNoForce)
{
    Interface flat([](scalar, scalar z) { return z < 0.2; });
    const ParticleSet& particles = flat.patch.particles;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.x[i] > 0.08 && particles.x[i] < 0.32)
        {
            EXPECT_NEAR(flat.ax[i], 0.0, 1e-9);
            EXPECT_NEAR(flat.az[i], 0.0, 1e-9);
        }
    }
}
