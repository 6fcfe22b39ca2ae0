// The Taylor-Green vortex at Re = 100 (U = L = 1, nu = 0.01): the decay rates of the
// verification notes, incompressibility, and the momentum balance of velocity and pressure.

#include "ISPH/theory/TaylorGreen.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace ISPH;

namespace
{

const scalar U = 1;
const scalar L = 1;
const scalar nu = 0.01;
const scalar rho = 1000;
const scalar k = 2 * pi / L;

/// Velocity as a function of (x, z, t).
vector velocity(scalar x, scalar z, scalar t)
{
    return taylorGreenVelocity({x, z}, t, U, L, nu);
}

/// max |u| over the lattice (i, j) L / 64, which holds the maximum U e^{-2 nu k^2 t} at (0, L/4).
scalar maxSpeed(scalar t)
{
    const int n = 64;
    scalar result = 0;
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < n; ++j)
        {
            result = std::max(result, mag(velocity(i * L / n, j * L / n, t)));
        }
    }
    return result;
}

/// The kinetic energy per unit density, 1/2 |u|^2 integrated over the box by the midpoint rule
/// (exact for these trigonometric fields).
scalar kineticEnergy(scalar t)
{
    const int n = 64;
    scalar sum = 0;
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < n; ++j)
        {
            sum += 0.5 * magSqr(velocity((i + 0.5) * L / n, (j + 0.5) * L / n, t));
        }
    }
    return sum * L * L / (n * n);
}

} // namespace

// max |u| = exp(-0.7896 t) and E(t) / E(0) = exp(-1.5791 t) (the notes' rates), 1e-4 relative,
// for t <= 2; the energy factor of the library equals the energy of the field to 1e-12.
TEST(TheoryTaylorGreen, DecayRatesAtRe100To1e4Relative)
{
    const scalar energy0 = kineticEnergy(0);
    for (const scalar t : {0.0, 0.5, 1.0, 2.0})
    {
        EXPECT_NEAR(maxSpeed(t), std::exp(-0.7896 * t), 1e-4 * std::exp(-0.7896 * t))
            << "max |u| at t = " << t;
        const scalar ratio = kineticEnergy(t) / energy0;
        EXPECT_NEAR(ratio, std::exp(-1.5791 * t), 1e-4 * std::exp(-1.5791 * t))
            << "E(t)/E(0) at t = " << t;
        EXPECT_NEAR(taylorGreenEnergyDecay(t, L, nu), ratio, 1e-12 * ratio)
            << "energy decay factor at t = " << t;
    }
}

// div u by central differences (step 1e-5 L) is below 1e-6 of the gradient scale U k.
TEST(TheoryTaylorGreen, VelocityIsDivergenceFreeTo1e6)
{
    std::mt19937 random(3);
    std::uniform_real_distribution<scalar> uniform(0, L);
    const scalar h = 1e-5 * L;
    for (int sample = 0; sample < 100; ++sample)
    {
        const scalar x = uniform(random);
        const scalar z = uniform(random);
        const scalar t = 0.01 * sample;
        const scalar divergence = (velocity(x + h, z, t).x - velocity(x - h, z, t).x) / (2 * h) +
                                  (velocity(x, z + h, t).z - velocity(x, z - h, t).z) / (2 * h);
        EXPECT_NEAR(divergence, 0, 1e-6 * U * k) << "div u at (" << x << ", " << z << ")";
    }
}

// du/dt + (u . grad) u = -grad p / rho + nu lap u by central differences (steps 1e-5 in t,
// 1e-4 L in space), residual below 1e-6 of the scale U^2 k, for both components.
TEST(TheoryTaylorGreen, VelocityAndPressureSatisfyNavierStokesTo1e6)
{
    std::mt19937 random(5);
    std::uniform_real_distribution<scalar> uniform(0, L);
    const scalar h = 1e-4 * L;
    const scalar dt = 1e-5;
    for (int sample = 0; sample < 100; ++sample)
    {
        const scalar x = uniform(random);
        const scalar z = uniform(random);
        const scalar t = 0.02 * sample;
        const vector u = velocity(x, z, t);
        const vector dudt = (velocity(x, z, t + dt) - velocity(x, z, t - dt)) / (2 * dt);
        const vector dudx = (velocity(x + h, z, t) - velocity(x - h, z, t)) / (2 * h);
        const vector dudz = (velocity(x, z + h, t) - velocity(x, z - h, t)) / (2 * h);
        const vector laplacian = (velocity(x + h, z, t) + velocity(x - h, z, t) +
                                  velocity(x, z + h, t) + velocity(x, z - h, t) - 4 * u) /
                                 (h * h);
        const auto p = [&](scalar px, scalar pz) {
            return taylorGreenPressure({px, pz}, t, U, L, nu, rho);
        };
        const vector gradP{(p(x + h, z) - p(x - h, z)) / (2 * h),
                           (p(x, z + h) - p(x, z - h)) / (2 * h)};
        const vector residual = dudt + u.x * dudx + u.z * dudz + gradP / rho - nu * laplacian;
        EXPECT_NEAR(residual.x, 0, 1e-6 * U * U * k) << "x momentum at (" << x << ", " << z << ")";
        EXPECT_NEAR(residual.z, 0, 1e-6 * U * U * k) << "z momentum at (" << x << ", " << z << ")";
    }
}
