// The implicit (backward Euler) viscous step against the explicit viscous operator it
// inverts: u* - dt a_visc(u*) = u~ at every fluid particle, with a moving no-slip floor, two
// phases of viscosity ratio 100, both pair averages and the interface coefficient k_ij of the
// colour (k != 1); and the pair viscosity of eq. 33.

#include "../sph/LatticePatch.hpp"

#include "ISPH/viscous/ImplicitViscosity.hpp"
#include "ISPH/viscous/LaminarViscosity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ISPH;
using namespace ISPH::testing;

namespace
{

/// Water (nu = 1e-4 m2/s) below a phase a hundred times as viscous, periodic in x, on a floor
/// moving at 0.05 m/s; the fluid starts from a smooth velocity field u~.
struct ShearedLayers
{
    LatticePatch patch{"dp 0.01; domain { min (0 -0.05); max (0.2 0.25); periodic (x); }"
                       "fluid { water { type box; min (0 0); max (0.2 0.1); phase water; } "
                       "mud { type box; min (0 0.1); max (0.2 0.2); phase mud; } }"
                       "walls { floor { type plate; start (0 0); end (0.2 0); normal (0 1); "
                       "velocity (0.05 0); } }",
                       "phases (water mud); water { rho 1000; nu 1e-4; } mud { rho 1300; "
                       "nu 1e-2; }"};

    ShearedLayers()
    {
        ParticleSet& particles = patch.particles;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] == ParticleKind::fluid)
            {
                particles.u[i] = 0.1 * std::sin(2 * M_PI * particles.x[i] / 0.2) + particles.z[i];
                particles.w[i] = 0.05 * std::cos(2 * M_PI * particles.x[i] / 0.2) *
                                 std::sin(M_PI * particles.z[i] / 0.2);
            }
            else
            {
                particles.u[i] = 0.05; // the floor's velocity
                particles.w[i] = 0;
            }
        }
    }

    /// Solves the implicit step with `term` and `solver`, then returns the largest
    /// |u* - dt a_visc(u*) - u~| relative to max |u~|.
    scalar residual(const ViscousTerm& term, const std::string& solver, scalar dt)
    {
        ParticleSet& particles = patch.particles;
        const std::vector<scalar> u0 = particles.u, w0 = particles.w;
        ImplicitViscosity step(Dictionary::readString(solver, "solvers/U"));
        const auto result = step.solve(patch.list, particles, patch.fields, term, dt);
        EXPECT_TRUE(result.converged);
        std::vector<scalar> ax(particles.size(), 0.0), az(particles.size(), 0.0);
        addViscousAcceleration(patch.list, particles, patch.fields, term, ax, az);
        scalar worst = 0, scale = 0, change = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] != ParticleKind::fluid)
            {
                EXPECT_EQ(particles.u[i], 0.05); // boundary particles are left alone
                continue;
            }
            worst = std::max({worst, std::abs(particles.u[i] - dt * ax[i] - u0[i]),
                              std::abs(particles.w[i] - dt * az[i] - w0[i])});
            scale = std::max(scale, std::hypot(u0[i], w0[i]));
            change = std::max(change, std::abs(particles.u[i] - u0[i]));
        }
        EXPECT_GT(change, 0.01 * scale); // the step did change the velocity
        return worst / scale;
    }
};

} // namespace

// dt = 0.1 s: dt nu / dp^2 = 100 in the water, 1e4 in the upper phase (the explicit limit is
// 1e-3 and 1e-5 s). The implicit solution satisfies the backward-Euler equation of the
// explicit operator to the solver tolerance (1e-12 asked, 1e-9 checked), for the harmonic
// pair viscosity with k = 1 (CG) and the arithmetic one with the distance ratio k_ij = d_i/d_j
// of a colour that falls linearly through 1/2 at the interface z = 0.1 m (BiCGSTAB; the
// interface pairs' k from 1/5 to 5).
TEST(ImplicitViscosity, SolvesTheBackwardEulerStepOfTheExplicitOperator)
{
    {
        ShearedLayers layers;
        ViscousTerm term;
        term.dp = dp;
        EXPECT_LT(layers.residual(term, "solver CG; preconditioner Jacobi; tolerance 1e-12;", 0.1),
                  1e-9);
    }
    {
        ShearedLayers layers;
        ViscousTerm term;
        term.dp = dp;
        term.average = ViscousTerm::Average::arithmetic;
        term.distanceRatio = true;
        std::vector<scalar>& colour = layers.patch.fields.colour;
        colour.assign(layers.patch.particles.size(), 0.0);
        for (std::size_t i = 0; i < colour.size(); ++i)
        {
            colour[i] = std::clamp(0.5 - (layers.patch.particles.z[i] - 0.1) / 0.06, 0.0, 1.0);
        }
        const NeighbourList& list = layers.patch.list;
        int unequal = 0; // interface pairs with k far from 1
        for (std::size_t i = 0; i < colour.size(); ++i)
        {
            for (int k = list.start[i]; k < list.start[i + 1]; ++k)
            {
                const auto j = static_cast<std::size_t>(list.neighbour[k]);
                const bool fluid = layers.patch.particles.kind[j] == ParticleKind::fluid;
                unequal += fluid && std::abs(interfaceDistanceRatio(layers.patch.particles,
                                                                    layers.patch.fields, i, j) -
                                             1) > 0.5;
            }
        }
        EXPECT_GT(unequal, 0);
        EXPECT_LT(
            layers.residual(term, "solver BiCGSTAB; preconditioner Jacobi; tolerance 1e-12;", 0.1),
            1e-9);
    }
}

// Eq. 33's pair viscosity: at k = 1 the harmonic mean 2 mu_i mu_j/(mu_i + mu_j) and the
// arithmetic (mu_i + mu_j)/2; both mu for equal viscosities. The harmonic form with
// k = d_i/d_j (the parts of the gap r_ij = d_i + d_j on either side of an interface) carries
// the shear stress of the exact two-layer profile: tau (d_i/mu_i + d_j/mu_j) is the velocity
// difference, and mu_ij (u_i - u_j) / r_ij = tau (1e-14 relative); the arithmetic one
// overstates it (by 3.1x for mu_j = 10 mu_i, k = 1).
TEST(ImplicitViscosity, PairViscosityOfEq33)
{
    ViscousTerm harmonic, arithmetic;
    arithmetic.average = ViscousTerm::Average::arithmetic;
    EXPECT_DOUBLE_EQ(harmonic.pairViscosity(1, 10, 1), 20.0 / 11);
    EXPECT_DOUBLE_EQ(arithmetic.pairViscosity(1, 10, 1), 5.5);
    EXPECT_EQ(harmonic.pairViscosity(0.3, 0.3, 1), 0.3);
    EXPECT_EQ(arithmetic.pairViscosity(0.3, 0.3, 1), 0.3);
    const scalar tau = 2, muI = 1e-3, muJ = 1e-2;
    for (scalar di : {0.2, 0.5, 0.8})
    {
        const scalar dj = 1 - di;
        const scalar du = tau * (di / muI + dj / muJ);
        const scalar flux = harmonic.pairViscosity(muI, muJ, di / dj) * du / (di + dj);
        EXPECT_NEAR(flux, tau, 1e-14 * tau) << "d_i = " << di;
    }
    EXPECT_NEAR(arithmetic.pairViscosity(1, 10, 1) / harmonic.pairViscosity(1, 10, 1), 3.025,
                1e-12);
}
