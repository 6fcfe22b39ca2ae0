// The SPH operators of the solver on a square lattice patch (dp = 0.01 m, hybrid kernel,
// h = 1.3 dp, support 2h = 2.6 dp), against fields whose exact derivatives are known: the
// pressure gradient (eqs. 6-7), the PPE divergence (eq. 10 with eq. 35's correction) and
// Laplacian (eq. 9), the viscous term with its no-slip wall extrapolation (Morris et al. 1997),
// the momentum conservation of the XSPH and collision corrections (eqs. 13-14), and the time
// step of eq. 11. The expected values carry every sign and factor, so a flipped sign or a
// missing factor (2, dt, sigma_i, rho, the gradient normalisation 1/M2) fails a test.
//
// Why linear and quadratic fields are (nearly) exact at an interior particle: the kernel
// gradient is normalised by the lattice moment M2 (Discretisation), so the lattice sums
// sum_j (1/sigma0) (-dW/dr) x_j^2 / r_j equal 1, and the lattice's point symmetry cancels the
// odd terms (the constant of a gradient, the quadratic part of a gradient, the linear part of a
// Laplacian). What is left is rounding, relative to the field's own size over the support.
// "Interior" is more than 2 x 2h from the patch edge, not 2h: the pair coefficient A_ij holds
// sigma_j too, and a neighbour whose own support is cut has sigma_j < sigma0 (with 2h only, the
// gradient of a linear pressure is off by 1.4%).

#include "ISPH/corrections/CollisionCorrection.hpp"
#include "ISPH/corrections/XSPHCorrection.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/pressure/PressurePoissonEquation.hpp"
#include "ISPH/setup/BlockParticles.hpp"
#include "ISPH/solver/TimeStepControl.hpp"
#include "ISPH/sph/Discretisation.hpp"
#include "ISPH/sph/InterParticleAverage.hpp"
#include "ISPH/sph/InterfaceColour.hpp"
#include "ISPH/sph/LatticeStiffness.hpp"
#include "ISPH/viscous/LaminarViscosity.hpp"
#include "LatticePatch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace ISPH;
using namespace ISPH::testing;

namespace
{

/// The pressure acceleration -(grad P / rho) of the pressure field p(x, z) with u = w = 0,
/// g = 0, no free surface and no mirrors, compared with -(grad p)(x_i) / rho0 at the interior.
template <class Pressure, class Gradient>
WorstError pressureGradientError(Pressure p, Gradient gradient)
{
    LatticePatch patch(waterSquare);
    const std::size_t n = patch.particles.size();
    const std::vector<scalar> pressure = patch.sample(p);
    const std::vector<scalar> zero(n, 0.0);
    std::vector<scalar> ax(n, 0.0), az(n, 0.0);
    addPressureAcceleration(patch.list, patch.particles, patch.fields, {}, pressure, zero, zero,
                            1e-3, vector{}, ax, az);
    WorstError error;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (patch.interior(i))
        {
            error.add(vector{ax[i], az[i]},
                      -gradient(patch.particles.x[i], patch.particles.z[i]) / rho0);
        }
    }
    return error;
}

/// The water square with its outer ring flagged as free surface (Dirichlet rows, so that the
/// PPE is not singular and does not shift the source by its mean), the PPE assembled on it
/// (no mirrors: the free-surface object is null).
struct AssembledPatch
{
    LatticePatch patch{waterSquare};
    PressurePoissonEquation ppe{
        Dictionary::readString("p { solver BiCGSTAB; tolerance 1e-10; }", "solvers")};

    AssembledPatch()
    {
        for (std::size_t i = 0; i < patch.particles.size(); ++i)
        {
            patch.fields.freeSurface[i] = patch.edgeDistance(i) < dp ? 1 : 0;
        }
        ppe.assemble(patch.list, patch.particles, patch.fields, nullptr);
    }

    int row(std::size_t i) const { return ppe.rowOf()[i]; }

    /// A row whose neighbours are all unknowns (no Dirichlet or boundary neighbour).
    bool neighboursAllUnknown(std::size_t i) const
    {
        if (row(i) < 0)
        {
            return false;
        }
        for (int k = patch.list.start[i]; k < patch.list.start[i + 1]; ++k)
        {
            if (row(static_cast<std::size_t>(patch.list.neighbour[k])) < 0)
            {
                return false;
            }
        }
        return true;
    }
};

/// setSource's row -div(u)/(dt sigma_i) for the velocity (u, w)(x, z), compared with the exact
/// divergence at the rows selected by `checked(assembled, i)`; `inviscid` sets mu = 0.
template <class Velocity, class Divergence, class Checked>
WorstError divergenceError(Velocity velocity, Divergence divergence, Checked checked,
                           bool inviscid = false)
{
    AssembledPatch assembled;
    if (inviscid)
    {
        std::fill(assembled.patch.fields.mu.begin(), assembled.patch.fields.mu.end(), 0.0);
    }
    const LatticePatch& patch = assembled.patch;
    const scalar dt = 1e-3;
    const std::vector<scalar> u =
        patch.sample([&](scalar x, scalar z) { return velocity(x, z).x; });
    const std::vector<scalar> w =
        patch.sample([&](scalar x, scalar z) { return velocity(x, z).z; });
    assembled.ppe.setSource(patch.list, patch.particles, patch.fields, u, w, dt, vector{});
    WorstError error;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (assembled.row(i) >= 0 && checked(assembled, i))
        {
            const scalar exact = -divergence(patch.particles.x[i], patch.particles.z[i]) /
                                 (dt * patch.fields.sigma[i]);
            error.add(assembled.ppe.rhs()[assembled.row(i)], exact);
        }
    }
    return error;
}

bool everyRow(const AssembledPatch&, std::size_t)
{
    return true;
}

bool interiorRow(const AssembledPatch& assembled, std::size_t i)
{
    return assembled.neighboursAllUnknown(i) && assembled.patch.interior(i);
}

/// The viscous acceleration of the velocity u(x, z) (w = 0) on `patch`.
template <class Velocity>
void viscousAcceleration(LatticePatch& patch, Velocity u, std::vector<scalar>& ax,
                         std::vector<scalar>& az)
{
    patch.particles.u = patch.sample(u);
    patch.particles.w.assign(patch.particles.size(), 0.0);
    ax.assign(patch.particles.size(), 0.0);
    az.assign(patch.particles.size(), 0.0);
    ViscousTerm term;
    term.dp = dp;
    addViscousAcceleration(patch.list, patch.particles, patch.fields, term, ax, az);
}

/// Water in a channel periodic in x (20 dp long, 10 dp deep) on a no-slip floor at z = 0: a
/// plate with its wall row at z = -dp/2 and two dummy rows, at rest.
const char* const waterOnFloor =
    "dp 0.01; domain { min (0 -0.05); max (0.2 0.15); periodic (x); }"
    "fluid { water { type box; min (0 0); max (0.2 0.1); phase water; } }"
    "walls { floor { type plate; start (0 0); end (0.2 0); normal (0 1); } }";

/// The viscous acceleration in each of the three rows within 2h of the floor (z = 0.5, 1.5,
/// 2.5 dp; the first two reach wall particles), against the exact (ax, 0).
template <class Velocity> std::array<WorstError, 3> viscousErrorsAtFloor(Velocity u, scalar exactAx)
{
    LatticePatch patch(waterOnFloor);
    std::vector<scalar> ax, az;
    viscousAcceleration(patch, u, ax, az);
    std::array<WorstError, 3> errors;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        const auto row = static_cast<std::size_t>(patch.particles.z[i] / dp);
        if (patch.particles.kind[i] == ParticleKind::fluid && row < errors.size())
        {
            errors[row].add(vector{ax[i], az[i]}, vector{exactAx, 0});
        }
    }
    for (const auto& error : errors)
    {
        EXPECT_EQ(error.count(), 20u);
    }
    return errors;
}

/// Water below a denser phase (masses 1000/sigma0 and 2500/sigma0), 16 x 16 particles jittered
/// by up to 0.2 dp, with random velocities (fixed seed) converging on the patch centre so that
/// most close pairs approach each other.
struct JitteredTwoPhasePatch
{
    LatticePatch patch{"dp 0.01; fluid { water { type box; min (0 0); max (0.16 0.08); "
                       "phase water; } heavy { type box; min (0 0.08); max (0.16 0.16); "
                       "phase heavy; } }",
                       "phases (water heavy); water { rho 1000; nu 1e-6; } "
                       "heavy { rho 2500; nu 1e-4; }"};

    JitteredTwoPhasePatch()
    {
        std::mt19937 random(20240611);
        std::uniform_real_distribution<scalar> jitter(-0.2 * dp, 0.2 * dp);
        std::uniform_real_distribution<scalar> speed(-0.5, 0.5);
        ParticleSet& particles = patch.particles;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            particles.x[i] += jitter(random);
            particles.z[i] += jitter(random);
            particles.u[i] = -(particles.x[i] - 0.08) / length + speed(random);
            particles.w[i] = -(particles.z[i] - 0.08) / length + speed(random);
        }
        patch.update();
    }

    vector momentum() const
    {
        vector total;
        for (std::size_t i = 0; i < patch.particles.size(); ++i)
        {
            total += patch.particles.mass[i] * vector{patch.particles.u[i], patch.particles.w[i]};
        }
        return total;
    }

    /// sum_i m_i |u_i|: the scale of the momentum.
    scalar momentumScale() const
    {
        scalar total = 0;
        for (std::size_t i = 0; i < patch.particles.size(); ++i)
        {
            total +=
                patch.particles.mass[i] * mag(vector{patch.particles.u[i], patch.particles.w[i]});
        }
        return total;
    }

    /// Runs the model's correctVelocity; returns the largest velocity change.
    scalar correct(ParticleModel& model)
    {
        const std::vector<scalar> u0 = patch.particles.u;
        const std::vector<scalar> w0 = patch.particles.w;
        StepContext step{patch.list, patch.particles, patch.fields, 0.0, 1e-3};
        model.correctVelocity(step);
        scalar largest = 0;
        for (std::size_t i = 0; i < patch.particles.size(); ++i)
        {
            largest = std::max(
                largest, mag(vector{patch.particles.u[i] - u0[i], patch.particles.w[i] - w0[i]}));
        }
        return largest;
    }
};

/// The momentum change of the model's correctVelocity relative to sum m |u|, and the largest
/// velocity change (m/s), on the jittered two-phase patch.
void expectMomentumConserved(ParticleModel& model, scalar minimumChange)
{
    JitteredTwoPhasePatch setup;
    const vector before = setup.momentum();
    const scalar scale = setup.momentumScale();
    const scalar change = setup.correct(model);
    const vector after = setup.momentum();
    EXPECT_GT(change, minimumChange);
    EXPECT_LT(mag(after - before), 1e-12 * scale);
}

} // namespace

// Tolerances: the lattice sums leave only rounding (1e-16 to 1e-13 measured); each tolerance is
// a few hundred times the measured error and far below what a wrong sign or factor gives (a
// factor 2, dt or rho is 100% or more; the missing 1/M2 normalisation is 8%; a neighbour with
// a cut support, sigma_j < sigma0, already 1%).

// -(grad P)/rho of p = 2000 + 1.5e4 x - 4e4 z Pa: (-15, 40) m/s^2 at the 14 x 14 interior
// particles (more than 2 x 2h from the edge), to 1e-11 relative (measured 3e-14, rounding of
// the 2000 Pa constant and of the P_i terms that cancel by symmetry). The normalised lattice
// moment makes eq. 6 exact for a linear field.
TEST(OperatorPressureGradient, LinearPressureIsExact)
{
    const auto error =
        pressureGradientError([](scalar x, scalar z) { return 2000 + 1.5e4 * x - 4e4 * z; },
                              [](scalar, scalar) {
                                  return vector{1.5e4, -4e4};
                              });
    EXPECT_EQ(error.count(), 14u * 14u);
    EXPECT_LT(error.relative(), 1e-11);
}

// p = 1e5 (x^2 + x z + 2 z^2) / L^2 Pa (L = 0.1 m): -(grad p)(x_i)/rho0 = -(1e5/(rho0 L^2))
// (2x + z, x + 4z) at the interior, relative to its largest value there, to 1e-11 (measured
// 4e-14): the quadratic part of P_j - P_i is even in r_j - r_i and cancels by the lattice's
// point symmetry, so eq. 6 stays exact.
TEST(OperatorPressureGradient, QuadraticPressureIsExactOnTheLattice)
{
    const scalar c = 1e5 / (length * length);
    const auto error =
        pressureGradientError([c](scalar x, scalar z) { return c * (x * x + x * z + 2 * z * z); },
                              [c](scalar x, scalar z) {
                                  return vector{c * (2 * x + z), c * (x + 4 * z)};
                              });
    EXPECT_EQ(error.count(), 14u * 14u);
    EXPECT_LT(error.relative(), 1e-11);
}

// setSource's row for u = 0.7 + 0.3 x + 0.1 z, w = -0.4 - 0.2 x + 0.5 z m/s (div u = 0.8 1/s):
// -0.8 / (dt sigma_i) at every one of the 22 x 22 unknown rows, also next to the Dirichlet ring
// where the support is cut, to 1e-12 relative (measured 3e-15): the correction matrix of
// eq. 35 makes the divergence exact for a linear field whatever the support.
TEST(OperatorDivergence, LinearVelocityIsExactInEveryRow)
{
    const auto error = divergenceError(
        [](scalar x, scalar z) {
            return vector{0.7 + 0.3 * x + 0.1 * z, -0.4 - 0.2 * x + 0.5 * z};
        },
        [](scalar, scalar) { return 0.8; }, everyRow);
    EXPECT_EQ(error.count(), 22u * 22u);
    EXPECT_LT(error.relative(), 1e-12);
}

// The same for an inviscid fluid (nu 0): eq. 8's viscosity weight 2 mu_j / (mu_i + mu_j) is
// 0/0 there and must fall back to the plain average (it gave a zero source before).
TEST(OperatorDivergence, LinearVelocityOfAnInviscidFluidIsExact)
{
    const auto error = divergenceError(
        [](scalar x, scalar z) {
            return vector{0.7 + 0.3 * x + 0.1 * z, -0.4 - 0.2 * x + 0.5 * z};
        },
        [](scalar, scalar) { return 0.8; }, everyRow, true);
    EXPECT_EQ(error.count(), 22u * 22u);
    EXPECT_LT(error.relative(), 1e-12);
}

// u = (x^2 + 2 x z + 3 z^2) / L, w = (-x^2 + x z + 2 z^2) / L m/s (L = 0.1 m): div u =
// (3 x + 6 z) / L, the row -div u / (dt sigma_i) at the 14 x 14 interior rows, relative to its
// largest value there, to 1e-12 (measured 7e-16): the quadratic part of u_j - u_i is even and
// cancels on the lattice. (Within 2 x 2h of the Dirichlet ring it is not exact: 4e-5 at rows
// only 3.5 dp from the edge, where the neighbours' sigma_j are cut.)
TEST(OperatorDivergence, QuadraticVelocityIsExactOnTheLattice)
{
    const auto error = divergenceError(
        [](scalar x, scalar z) {
            return vector{(x * x + 2 * x * z + 3 * z * z) / length,
                          (-x * x + x * z + 2 * z * z) / length};
        },
        [](scalar x, scalar z) { return (3 * x + 6 * z) / length; }, interiorRow);
    EXPECT_EQ(error.count(), 14u * 14u);
    EXPECT_LT(error.relative(), 1e-12);
}

// Eq. 9's rows: (A p)_row = sum_j w_ij (p_i - p_j) for p = P0 ((x^2 + 3 x z + 2 z^2)/L^2 +
// (x - 2 z)/L + 1), P0 = 1e4 Pa, L = 0.1 m, equals -lap(p) / (rho0 sigma_i) with lap p =
// 6 P0 / L^2 (the row is -(1/dt) div(u*)_i / sigma_i and the projection lap P / rho =
// div u* / dt). Checked at the 14 x 14 interior rows (all neighbours unknowns), relative to the
// exact value, to 1e-10 (measured 3e-13): the linear and mixed parts cancel by symmetry and the
// normalised lattice moment gives exactly 2 per direction. And A 1 = 0 there, to 1e-13 of the
// diagonal (measured 4e-16: the diagonal is the sum of the off-diagonal weights).
TEST(OperatorLaplacian, QuadraticPressureGivesItsLaplacian)
{
    AssembledPatch assembled;
    const LatticePatch& patch = assembled.patch;
    const scalar p0 = 1e4;
    const std::vector<scalar> pressure = patch.sample(
        [p0](scalar x, scalar z) {
            return p0 *
                   ((x * x + 3 * x * z + 2 * z * z) / (length * length) + (x - 2 * z) / length + 1);
        });
    const auto& matrix = assembled.ppe.matrix();
    Eigen::VectorXd p(matrix.rows());
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (assembled.row(i) >= 0)
        {
            p[assembled.row(i)] = pressure[i];
        }
    }
    const Eigen::VectorXd laplacianRows = matrix * p;
    const Eigen::VectorXd constantRows = matrix * Eigen::VectorXd::Ones(matrix.rows());
    WorstError error;
    scalar constantResidual = 0;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (!interiorRow(assembled, i))
        {
            continue;
        }
        const int row = assembled.row(i);
        error.add(laplacianRows[row], -6 * p0 / (length * length) / (rho0 * patch.fields.sigma[i]));
        constantResidual =
            std::max(constantResidual, std::abs(constantRows[row]) / matrix.coeff(row, row));
    }
    EXPECT_EQ(error.count(), 14u * 14u);
    EXPECT_LT(error.relative(), 1e-10);
    EXPECT_LT(constantResidual, 1e-13);
}

// The viscous acceleration of u = U0 ((x + z)/L + z^2/L^2) (U0 = 1 m/s, L = 0.1 m, w = 0) at
// the interior: (2 nu U0 / L^2, 0) = (mu/rho) lap u, to 1e-10 relative (measured 1.4e-13): the
// linear part cancels by symmetry and the normalised lattice moment gives exactly 2 for z^2.
TEST(OperatorViscous, QuadraticShearInTheInterior)
{
    LatticePatch patch(waterSquare);
    std::vector<scalar> ax, az;
    viscousAcceleration(
        patch, [](scalar x, scalar z) { return (x + z) / length + z * z / (length * length); }, ax,
        az);
    WorstError error;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (patch.interior(i))
        {
            error.add(vector{ax[i], az[i]}, vector{2 * nu / (length * length), 0});
        }
    }
    EXPECT_EQ(error.count(), 14u * 14u);
    EXPECT_LT(error.relative(), 1e-10);
}

// A linear shear u = a z (a = 10 1/s) over the no-slip floor at z = 0 (wall particles u = 0):
// zero viscous acceleration in each of the three rows within 2h of the floor, to 1e-12 of
// nu a / dp (the size of one wall pair's term). Morris et al.'s extrapolation gives a wall
// particle at depth d_j the velocity difference (1 + d_j / z_i) a z_i = a (z_i + d_j), which
// continues the linear profile exactly, so the sum is that of a linear field on a full
// lattice: zero to rounding (measured 7e-16 of nu a / dp; without the extrapolation, wall
// particles at u = 0, the first row is off by order 1 of it).
TEST(OperatorViscous, LinearShearOverNoSlipWallHasNoViscousForce)
{
    const scalar a = 10;
    const auto errors = viscousErrorsAtFloor([a](scalar, scalar z) { return a * z; }, 0);
    for (std::size_t row = 0; row < errors.size(); ++row)
    {
        EXPECT_LT(errors[row].relativeTo(nu * a / dp), 1e-12) << "row " << row;
    }
}

// u = U0 z^2 / L^2 (U0 = 1 m/s, L = 0.1 m) over the floor: about 2 nu U0 / L^2 in the rows
// within 2h of it. The extrapolation is linear: a wall particle at depth d_j stands for
// u_i (1 + d_j / z_i) = z_i^2 + z_i d_j instead of u_i - u(-d_j) = z_i^2 - d_j^2, which the
// curvature of z^2 does not satisfy. Measured: 27.6% low in the first row (z = dp/2), 2.6% low
// in the second (z = 1.5 dp), exact to rounding (8e-16) in the third (no wall particle within
// 2h); tolerances 30%, 3% and 1e-10.
TEST(OperatorViscous, QuadraticShearOverNoSlipWall)
{
    const scalar exact = 2 * nu / (length * length);
    const auto errors =
        viscousErrorsAtFloor([](scalar, scalar z) { return z * z / (length * length); }, exact);
    EXPECT_LT(errors[0].relative(), 0.30);
    EXPECT_LT(errors[1].relative(), 0.03);
    EXPECT_LT(errors[2].relative(), 1e-10);
}

// XSPH with eps = 0.5 on the jittered two-phase patch: sum m u changes by less than 1e-12 of
// sum m |u| (measured 6e-17: the pair terms m_i m_j W_ij (u_j - u_i) / rho_ij are
// antisymmetric, so only rounding is left), while the velocities change by more than 0.01 m/s
// (measured 0.29 m/s; so that a model that does nothing cannot pass).
TEST(OperatorMomentum, XSPHConservesMomentumAcrossPhases)
{
    XSPHCorrection model(Dictionary::readString("coefficient 0.5;", "XSPH"));
    expectMomentumConserved(model, 0.01);
}

// Collision (C_R = 0.5, distance 1.5 dp: the nearest and diagonal neighbours of the jittered
// lattice) on the same patch: sum m u changes by less than 1e-12 of sum m |u| (measured 3e-16:
// the pair impulse m_i m_j / (m_i + m_j) (1 + C_R) (u_ij . r_ij) r_ij / r_ij^2 is
// antisymmetric), while the velocities change by more than 0.01 m/s (measured 1.6 m/s).
TEST(OperatorMomentum, CollisionConservesMomentumAcrossPhases)
{
    CollisionCorrection model(Dictionary::readString("restitution 0.5; distance 1.5;", "collision"),
                              dp);
    expectMomentumConserved(model, 0.01);
}

// Eq. 11 with maxCo 0.1, viscousNumber 0.1, maxDeltaT 2e-3 s, dp = 0.01 m, each limit active in
// its own regime, to 1e-12 relative (closed forms, rounding only):
//  - movement (U = 2 m/s, |g| = 9.81, nu = 1e-6): U dt + |g| dt^2 / 2 = maxCo dp = 1e-3 m
//    (dt = 4.9e-4 s; the viscous limit is 10 s); with g = 0 dt = maxCo dp / U; from rest
//    dt = sqrt(2 maxCo dp / |g|) = 0.0143 s would exceed maxDeltaT, so it is checked with
//    maxDeltaT 1 s;
//  - viscous (U = 0, |g| = 9.81, nu = 0.02 m^2/s): viscousNumber dp^2 / nu = 5e-4 s;
//  - maxDeltaT (U = 0.01 m/s, g = 0, nu = 1e-6): 2e-3 s;
//  - the lattice limit maxLatticeNumber / omega (sph/LatticeStiffness.hpp).
TEST(OperatorTimeStep, EachLimitActsInItsRegime)
{
    const TimeStepControl control(
        Dictionary::readString("adjustTimeStep yes; maxCo 0.1; viscousNumber 0.1; maxDeltaT 2e-3;",
                               "system/controlDict"),
        1e-4);
    ASSERT_TRUE(control.adjustable());
    const scalar travel = 0.1 * dp;

    const scalar movement = control.deltaT(2, 1e-6, 9.81, dp);
    EXPECT_NEAR(2 * movement + 9.81 * movement * movement / 2, travel, 1e-12 * travel);
    EXPECT_LT(movement, travel / 2); // the body force shortens the step
    EXPECT_NEAR(control.deltaT(2, 1e-6, 0, dp), travel / 2, 1e-12 * travel / 2);

    const TimeStepControl unbounded(
        Dictionary::readString("maxCo 0.1; viscousNumber 0.1; maxDeltaT 1;", "system/controlDict"),
        1e-4);
    const scalar fromRest = std::sqrt(2 * travel / 9.81);
    EXPECT_NEAR(unbounded.deltaT(0, 1e-6, 9.81, dp), fromRest, 1e-12 * fromRest);

    const scalar viscous = 0.1 * dp * dp / 0.02;
    EXPECT_NEAR(control.deltaT(0, 0.02, 9.81, dp), viscous, 1e-12 * viscous);

    EXPECT_DOUBLE_EQ(control.deltaT(0.01, 1e-6, 0, dp), 2e-3);

    // Implicit viscosity drops the viscous limit: the movement limit (here maxDeltaT) again.
    const TimeStepControl implicit(
        Dictionary::readString("adjustTimeStep yes; maxCo 0.1; viscousNumber 0.1; maxDeltaT 2e-3;",
                               "system/controlDict"),
        1e-4, false);
    EXPECT_EQ(implicit.deltaT(0, 0.02, 9.81, dp), 2e-3);

    // The lattice limit omega dt <= maxLatticeNumber (0.35 by default): the stiffest shear mode
    // of the tutorials' kernel at the bottom of the dam break's column at a/200 (P/rho =
    // 9.81 * 0.292 m^2/s^2, dp = 0.73 mm) is omega = 1.8e3 1/s, so dt = 1.9e-4 s < maxDeltaT.
    const Discretisation discretisation(
        Dictionary::readString("type hybrid; hOverDp 1.3; splineWeight 0.1;", "kernel"), 7.3e-4);
    const scalar omega =
        latticeFrequency(latticeStiffnessSummary(discretisation), 9.81 * 0.292, 7.3e-4);
    EXPECT_NEAR(omega, 1.8e3, 0.05e3);
    EXPECT_NEAR(control.deltaT(0, 1e-6, 9.81, 7.3e-4, omega), 0.35 / omega, 1e-12 / omega);
    const TimeStepControl half(
        Dictionary::readString("maxCo 0.1; maxDeltaT 2e-3; maxLatticeNumber 0.5;",
                               "system/controlDict"),
        1e-4);
    EXPECT_NEAR(half.deltaT(0, 1e-6, 9.81, 7.3e-4, omega), 0.5 / omega, 1e-12 / omega);
    // At rest without pressure (omega = 0) there is no lattice limit.
    EXPECT_EQ(control.deltaT(0.01, 1e-6, 0, dp, 0), 2e-3);
    EXPECT_THROW(TimeStepControl(
                     Dictionary::readString("maxLatticeNumber 1.5;", "system/controlDict"), 1e-4),
                 FatalError);
}

// adjustTimeStep no: deltaT is controlDict's deltaT (3e-4 s) whatever the flow.
TEST(OperatorTimeStep, FixedStepWithoutAdjustTimeStep)
{
    const TimeStepControl control(
        Dictionary::readString("adjustTimeStep no; maxDeltaT 1e-3;", "system/controlDict"), 3e-4);
    EXPECT_FALSE(control.adjustable());
    EXPECT_EQ(control.deltaT(5, 1e-2, 9.81, dp), 3e-4);
    EXPECT_EQ(control.deltaT(0, 0, 0, dp), 3e-4);
}

namespace
{
const char* const waterMudTransport =
    "phases (water mud); water { rho 1000; nu 1e-6; } mud { rho 1240; nu 1e-3; }";
/// Mud below z = 0.12, water above: the interface lies half-way between the rows at 0.115
/// and 0.125.
const char* const waterOverMud =
    "dp 0.01; fluid { mud { type box; min (0 0); max (0.24 0.12); phase mud; } "
    "water { type box; min (0 0.12); max (0.24 0.24); phase water; } }";
constexpr scalar interfaceZ = 0.12;
} // namespace

// Eq. 21's colour on the lattice: the two rows next to the interface lie at the same distance
// from it, so their colours lie symmetrically about 1/2 (to rounding, 1e-12) and the distance
// ratio of eq. 22 (as derived in InterfaceColour.hpp) is 1 across, Hu & Adams' half-way
// interface; a pair one row further (d_i / d_j = 1/3 on the lattice) gets a ratio below 1, and
// k_ji = 1 / k_ij for every pair across, so the Poisson weights of eq. 24 stay symmetric.
TEST(OperatorInterface, ColourPutsTheInterfaceHalfWayOnTheLattice)
{
    LatticePatch patch(waterOverMud, waterMudTransport);
    computeInterfaceColour(patch.list, patch.particles, patch.fields.colour);
    const ParticleSet& particles = patch.particles;
    std::size_t across = 0, further = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.x[i] < 0.06 || particles.x[i] > 0.18)
        {
            continue; // the patch's side edges cut the colour's support
        }
        for (int k = patch.list.start[i]; k < patch.list.start[i + 1]; ++k)
        {
            const auto j = static_cast<std::size_t>(patch.list.neighbour[k]);
            if (particles.phase[i] == particles.phase[j])
            {
                continue;
            }
            const scalar ratio = interfaceDistanceRatio(particles, patch.fields, i, j);
            EXPECT_NEAR(ratio * interfaceDistanceRatio(particles, patch.fields, j, i), 1.0, 1e-12);
            const scalar di = std::abs(particles.z[i] - interfaceZ);
            const scalar dj = std::abs(particles.z[j] - interfaceZ);
            if (std::abs(di - dj) < 1e-9)
            {
                EXPECT_NEAR(ratio, 1.0, 1e-12);
                ++across;
            }
            else if (di < dj)
            {
                EXPECT_GT(ratio, 0.0);
                EXPECT_LT(ratio, 1.0);
                ++further;
            }
        }
    }
    EXPECT_GT(across, 0u);
    EXPECT_GT(further, 0u);
}

// The layered hydrostatic pressure, p = rho_w g (H - z) above the interface and rho_w g (H -
// z_I) + rho_m g (z_I - z) below it (H = 0.24 m), balances gravity: -(grad P)/rho_i = g at
// the interior particles of both phases. Away from the interface both treatments are exact
// (the rows more than a support away, to 1e-11); on the rows next to it the pairs that span
// the interface unevenly leave an error: Hu & Adams 0.56% of g, the modified treatment 3.1%
// (measured; tolerances 1% and 5%). The colour ratio puts the interface pressure of eq. 25
// at the pair's average, where eq. 6 wants the pressure half-way along the pair.
TEST(OperatorInterface, LayeredHydrostaticPressureBalancesGravity)
{
    const scalar g = 9.81, top = 0.24, rhoW = 1000, rhoM = 1240;
    for (const bool modified : {false, true})
    {
        LatticePatch patch(waterOverMud, waterMudTransport);
        if (modified)
        {
            computeInterfaceColour(patch.list, patch.particles, patch.fields.colour);
        }
        const std::size_t n = patch.particles.size();
        const std::vector<scalar> pressure = patch.sample(
            [&](scalar, scalar z)
            {
                return z > interfaceZ ? rhoW * g * (top - z)
                                      : rhoW * g * (top - interfaceZ) + rhoM * g * (interfaceZ - z);
            });
        const std::vector<scalar> zero(n, 0.0);
        std::vector<scalar> ax(n, 0.0), az(n, 0.0);
        addPressureAcceleration(patch.list, patch.particles, patch.fields, {}, pressure, zero, zero,
                                1e-3, vector{}, ax, az);
        WorstError away, interfaceRows;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (patch.interior(i))
            {
                const bool nearInterface =
                    std::abs(patch.particles.z[i] - interfaceZ) < patch.support();
                (nearInterface ? interfaceRows : away).add(vector{ax[i], az[i]}, vector{0, g});
            }
        }
        EXPECT_GT(away.count(), 0u);
        EXPECT_GT(interfaceRows.count(), 0u);
        EXPECT_LT(away.relative(), 1e-11);
        EXPECT_LT(interfaceRows.relative(), modified ? 5e-2 : 1e-2);
    }
}
