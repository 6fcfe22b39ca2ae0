// The assembled pressure Poisson equation (eqs. 9-10 with the Neumann wall ghosts and the
// free-surface mirror particles) on water at rest in a tank: the hydrostatic pressure must
// satisfy every row, which is what makes the state at rest a fixed point of the solver.

#include "ISPH/pressure/PressurePoissonEquation.hpp"
#include "ISPH/boundaries/FreeSurface.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/setup/BlockParticles.hpp"
#include "ISPH/sph/Discretisation.hpp"
#include "ISPH/sph/InterParticleAverage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ISPH;

namespace
{

struct TankAtRest
{
    Dictionary transport = Dictionary::readString("phases (water); water { rho 1000; nu 1e-6; }",
                                                  "constant/transportProperties");
    static constexpr const char* tank =
        "dp 0.01; fluid { water { type box; min (0 0); max (0.4 0.2); phase water; } }"
        "walls { tank { type tank; min (0 0); max (0.4 0.3); } }";
    Dictionary blocks = Dictionary::readString(tank, "system/blockParticlesDict");
    Dictionary kernelDict =
        Dictionary::readString("type hybrid; hOverDp 1.3; splineWeight 0.1;", "kernel");
    Dictionary surfaceDict = Dictionary::readString("densityRatio 0.95;", "freeSurface");
    Dictionary solvers =
        Dictionary::readString("p { solver BiCGSTAB; tolerance 1e-10; }", "solvers");
};

/// Water, rho 1000 kg/m^3, nu 1e-6 m^2/s.
const Phases& water()
{
    static const Dictionary transport = Dictionary::readString(
        "phases (water); water { rho 1000; nu 1e-6; }", "constant/transportProperties");
    static const Phases phases(transport);
    return phases;
}

/// The hybrid kernel at h = 1.3 dp over `particles`: masses, neighbour list and number density.
struct Neighbourhood
{
    Neighbourhood(const Domain& domain, ParticleSet& particles, const Phases& phases)
        : discretisation(
              Dictionary::readString("type hybrid; hOverDp 1.3; splineWeight 0.1;", "kernel"),
              domain.dp),
          list(domain, discretisation.table())
    {
        discretisation.setMasses(particles, phases);
        list.setGradientScale(discretisation.gradientScale());
        list.build(particles);
        fields.resize(particles.size());
        computeNumberDensity(list, discretisation.table(), discretisation.sigma0(), particles,
                             fields.sigma);
    }
    const Discretisation discretisation;
    NeighbourList list;
    ParticleFields fields;
};

/// Water particles of the blockParticlesDict `blocks` under gravity g, with their
/// neighbourhood.
struct Scene
{
    Scene(const std::string& blocks, vector g)
        : blockDict(Dictionary::readString(blocks, "system/blockParticlesDict")),
          builder(blockDict, water(), g), particles(builder.generate()), domain(builder.domain()),
          around(domain, particles, water())
    {
    }
    const Dictionary blockDict;
    BlockParticles builder;
    ParticleSet particles;
    const Domain domain;
    Neighbourhood around;
};

/// A periodic box of water, 0.2 m square at dp = 0.01 m (no walls, no surface).
const char* const periodicWaterBox =
    "dp 0.01; domain { min (0 0); max (0.2 0.2); periodic (x z); }"
    "fluid { water { type box; min (0 0); max (0.2 0.2); phase water; } }";

} // namespace

// Residual of the hydrostatic pressure rho g (z_s - z) (z_s = 0.2 m: the free surface, half a
// spacing above the surface row, whose Dirichlet pressure is rho g dp/2) relative to the row's
// diagonal times rho g dp: below 1e-6 in every row more than 2h from the side walls (walls, surface
// and mirrors are exact there), below 1e-2 at the contact lines; the solved pressure within 5e-4
// rho g H everywhere. With `wallPressure solved` the wall and dummy particles below the surface row
// are unknowns too, and their rows and pressures are held to the same bounds. With a solver that
// reuses its set-up across matrices (`solvers` given) the surface particles keep identity rows (the
// fixed numbering), and a second assembly of the same state, solved on the first one's hierarchy,
// gives the same pressure.
static void checkHydrostaticRows(WallPressure wallPressure, const char* solvers = nullptr)
{
    TankAtRest setup;
    if (solvers)
    {
        setup.solvers = Dictionary::readString(solvers, "solvers");
    }
    const vector g{0, -9.81};
    Scene tank(TankAtRest::tank, g); // the kernel of setup.kernelDict, water of setup.transport
    ParticleSet& particles = tank.particles;
    const Domain& domain = tank.domain;
    const Discretisation& discretisation = tank.around.discretisation;
    const scalar sigma0 = discretisation.sigma0();
    const NeighbourList& list = tank.around.list;
    ParticleFields& fields = tank.around.fields;

    const scalar dt = 1e-3;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        fields.mu[i] = 1e-3;
        if (particles.kind[i] == ParticleKind::fluid)
        {
            particles.w[i] = g.z * dt; // u* = u^n + g dt from rest
        }
    }
    FreeSurface surface(setup.surfaceDict, sigma0, g, domain.dp);
    ASSERT_TRUE(surface.mirrorParticles());
    const std::size_t flagged = surface.detect(list, particles, fields);
    EXPECT_EQ(flagged, 40u); // the top row
    surface.completeSupport(list, particles, fields);

    PressurePoissonEquation ppe(setup.solvers, wallPressure);
    ppe.assemble(list, particles, fields, &surface);
    ppe.setSource(list, particles, fields, particles.u, particles.w, dt, g);
    ppe.addSurfacePressure();
    const scalar surfaceLevel = 0.2;
    const bool fixedNumbering = ppe.solver().reusesAcrossMatrices();
    const std::size_t fluidUnknowns =
        particles.count(ParticleKind::fluid) - (fixedNumbering ? 0 : flagged);
    if (wallPressure == WallPressure::solved)
    {
        EXPECT_GT(ppe.unknowns(), fluidUnknowns); // the boundary rows
    }
    else
    {
        EXPECT_EQ(ppe.unknowns(), fluidUnknowns);
    }
    Eigen::VectorXd hydrostatic(ppe.matrix().rows());
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (ppe.rowOf()[i] >= 0)
        {
            hydrostatic[ppe.rowOf()[i]] = 1000 * 9.81 * (surfaceLevel - particles.z[i]);
        }
    }
    const Eigen::VectorXd residual = ppe.matrix() * hydrostatic - ppe.rhs();
    scalar interior = 0, contact = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const int row = ppe.rowOf()[i];
        if (row < 0)
        {
            continue;
        }
        const scalar relative =
            std::abs(residual[row]) / (ppe.matrix().coeff(row, row) * 1000 * 9.81 * domain.dp);
        const bool nearSide = particles.x[i] < 2 * discretisation.kernel().h() ||
                              particles.x[i] > 0.4 - 2 * discretisation.kernel().h();
        scalar& worst = nearSide ? contact : interior;
        worst = std::max(worst, relative);
    }
    EXPECT_LT(interior, 1e-6);
    EXPECT_LT(contact, 1e-2);

    // And the solver returns it.
    std::vector<scalar> pressure(particles.size(), 0.0);
    const auto result = ppe.solve(pressure);
    EXPECT_TRUE(result.converged);
    scalar error = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid || ppe.rowOf()[i] >= 0)
        {
            error = std::max(error,
                             std::abs(pressure[i] - 1000 * 9.81 * (surfaceLevel - particles.z[i])));
        }
    }
    EXPECT_LT(error, 5e-4 * 1000 * 9.81 * 0.2);
    if (fixedNumbering)
    {
        ppe.assemble(list, particles, fields, &surface);
        ppe.setSource(list, particles, fields, particles.u, particles.w, dt, g);
        ppe.addSurfacePressure();
        std::vector<scalar> again(particles.size(), 0.0);
        EXPECT_TRUE(ppe.solve(again).converged);
        scalar change = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            change = std::max(change, std::abs(again[i] - pressure[i]));
        }
        EXPECT_LT(change, 1e-6 * 1000 * 9.81 * 0.2);
    }
}

// The surface particles' Dirichlet pressure (FreeSurface::detect): on the flat surface of the
// tank at rest, away from the side walls (their normal tilts at the contact lines), the
// hydrostatic pressure of the half spacing above the centres, rho g dp / 2 = 49.05 Pa, to
// 1e-9 of it; 0 with `surfacePressure zero` (the paper's eq. 16); 0 off the surface.
TEST(PressurePoissonEquation, SurfaceParticlesGetTheHalfSpacingColumnsPressure)
{
    const vector g{0, -9.81};
    Scene tank(TankAtRest::tank, g);
    const ParticleSet& particles = tank.particles;
    const Domain& domain = tank.domain;
    ParticleFields& fields = tank.around.fields;
    const scalar column = 1000 * 9.81 * 0.5 * domain.dp;
    for (const char* choice : {"halfSpacing", "zero"})
    {
        const FreeSurface surface(
            Dictionary::readString(std::string("surfacePressure ") + choice + ";", "freeSurface"),
            tank.around.discretisation.sigma0(), g, domain.dp);
        ASSERT_EQ(surface.detect(tank.around.list, particles, fields), 40u) << choice;
        const bool half = std::string(choice) == "halfSpacing";
        std::size_t checked = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const bool inner =
                particles.x[i] > 3 * domain.dp && particles.x[i] < 0.4 - 3 * domain.dp;
            if (!fields.freeSurface[i])
            {
                EXPECT_EQ(fields.surfacePressure[i], 0.0);
            }
            else if (inner)
            {
                EXPECT_NEAR(fields.surfacePressure[i], half ? column : 0.0, 1e-9 * column)
                    << choice << " at x = " << particles.x[i];
                ++checked;
            }
            else
            {
                EXPECT_GE(fields.surfacePressure[i], 0.0);
                EXPECT_LE(fields.surfacePressure[i], half ? column * (1 + 1e-9) : 0.0);
            }
        }
        EXPECT_EQ(checked, 34u) << choice;
    }
}

TEST(PressurePoissonEquation, HydrostaticPressureSatisfiesEveryRowWithPairwiseWalls)
{
    checkHydrostaticRows(WallPressure::pairwise);
}

TEST(PressurePoissonEquation, HydrostaticPressureSatisfiesEveryRowWithSolvedWalls)
{
    checkHydrostaticRows(WallPressure::solved);
}

TEST(PressurePoissonEquation, HydrostaticPressureSatisfiesEveryRowInTheFixedNumbering)
{
    checkHydrostaticRows(WallPressure::pairwise,
                         "p { solver BoomerAMG; tolerance 1e-10; reuseHierarchy 5; }");
}

// solvers { p { ... } pCorr { $p; tolerance 1e-2; } }: the sweeps get pCorr's stopping rule;
// without pCorr they use p's; a pCorr of the same method shares p's solver (and so its
// preconditioner), one of another method solves with its own.
TEST(PressurePoissonEquation, CorrectionSolverFromPCorr)
{
    const Dictionary inherited = Dictionary::readString(
        "p { solver BiCGSTAB; preconditioner Jacobi; tolerance 1e-8; maxIter 500; }"
        "pCorr { $p; tolerance 1e-2; }",
        "system/isphSolution");
    const PressurePoissonEquation shared(inherited);
    EXPECT_DOUBLE_EQ(shared.correctionControls().tolerance, 1e-2);
    EXPECT_EQ(shared.correctionControls().maxIter, 500);
    EXPECT_DOUBLE_EQ(shared.solver().tolerance(), 1e-8);

    const PressurePoissonEquation alone(Dictionary::readString("p { tolerance 1e-7; }", "s"));
    EXPECT_DOUBLE_EQ(alone.correctionControls().tolerance, 1e-7);

    const Dictionary missing = Dictionary::readString("pCorr { tolerance 1e-2; }", "s");
    EXPECT_THROW(PressurePoissonEquation{missing}, FatalError);
}

// A periodic box has no Dirichlet node: the pressure is defined up to a constant. BoomerAMG
// cannot take the singular system (it diverged: Taylor-Green blew up at its second step), so
// the equation fixes its first unknown for it; the pressure after the mean is removed must be
// BiCGSTAB's on the singular system.
TEST(PressurePoissonEquation, PeriodicBoxGivesTheSamePressureWithBoomerAMG)
{
    Scene scene(periodicWaterBox, vector{});
    ParticleSet& particles = scene.particles;
    Neighbourhood& around = scene.around;
    NeighbourList& list = around.list;
    ParticleFields& fields = around.fields;
    // A divergent velocity whose divergence has zero mean over the box.
    const scalar k = 2 * pi / 0.2;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        particles.u[i] = 0.01 * std::sin(k * particles.x[i]) * std::cos(k * particles.z[i]);
        particles.w[i] = 0;
        fields.mu[i] = 1e-3;
    }
    std::vector<scalar> pressures[2];
    const char* const solvers[2] = {"p { solver BiCGSTAB; tolerance 1e-12; maxIter 5000; }",
                                    "p { solver BoomerAMG; tolerance 1e-12; maxIter 200; }"};
    for (int s = 0; s < 2; ++s)
    {
        PressurePoissonEquation ppe(Dictionary::readString(solvers[s], "solvers"));
        ppe.assemble(list, particles, fields, nullptr);
        ppe.setSource(list, particles, fields, particles.u, particles.w, 1e-3, vector{});
        pressures[s].assign(particles.size(), 0.0);
        const auto result = ppe.solve(pressures[s]);
        EXPECT_TRUE(result.converged) << solvers[s];
    }
    scalar largest = 0, difference = 0, mean = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        largest = std::max(largest, std::abs(pressures[0][i]));
        difference = std::max(difference, std::abs(pressures[1][i] - pressures[0][i]));
        mean += pressures[1][i] / particles.size();
    }
    EXPECT_GT(largest, 1.0); // Pa: a real pressure field, not zeros
    EXPECT_LT(difference, 1e-8 * largest);
    EXPECT_NEAR(mean, 0.0, 1e-10 * largest);
}

// Density invariance (isphSolution `incompressibility { densityInvariance }`): water at rest
// in a periodic box whose particles are bunched into bands (x + 0.1 dp sin kx, sigma up to
// about 3% off sigma0). Every row's source is relaxation (sigma - sigma0) / (sigma0 dt) over
// dt sigma (less the mean: the periodic system has no Dirichlet row), and none without it; the
// solved pressure is highest where the particles are bunched, so that its gradient pushes them
// apart.
TEST(PressurePoissonEquation, DensityInvarianceAsksBunchedParticlesToSpreadOut)
{
    Scene scene(periodicWaterBox, vector{});
    ParticleSet& particles = scene.particles;
    Neighbourhood& around = scene.around;
    const scalar k = 2 * pi / 0.2, dt = 1e-3, relaxation = 0.01;
    const scalar sigma0 = around.discretisation.sigma0();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        particles.x[i] += 0.1 * 0.01 * std::sin(k * particles.x[i]);
        particles.u[i] = particles.w[i] = 0;
        around.fields.mu[i] = 1e-3;
    }
    around.list.build(particles);
    computeNumberDensity(around.list, around.discretisation.table(), sigma0, particles,
                         around.fields.sigma);
    const std::vector<scalar>& sigma = around.fields.sigma;
    const auto [least, most] = std::minmax_element(sigma.begin(), sigma.end());
    EXPECT_LT(*least, 0.98 * sigma0);
    EXPECT_GT(*most, 1.02 * sigma0);

    PressurePoissonEquation ppe(
        Dictionary::readString("p { solver BiCGSTAB; tolerance 1e-12; maxIter 5000; }", "solvers"));
    ppe.assemble(around.list, particles, around.fields, nullptr);
    ppe.setSource(around.list, particles, around.fields, particles.u, particles.w, dt, vector{});
    EXPECT_LT(ppe.rhs().cwiseAbs().maxCoeff(), 1e-9); // at rest: nothing to project
    const DensityInvariance density{relaxation, sigma0};
    ppe.setSource(around.list, particles, around.fields, particles.u, particles.w, dt, vector{},
                  &density);
    std::vector<scalar> expected(particles.size());
    scalar mean = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        expected[i] = relaxation * (sigma[i] - sigma0) / (sigma0 * dt) / (dt * sigma[i]);
        mean += expected[i] / particles.size();
    }
    scalar largest = 0, worst = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        largest = std::max(largest, std::abs(expected[i] - mean));
        worst = std::max(worst, std::abs(ppe.rhs()[ppe.rowOf()[i]] - (expected[i] - mean)));
    }
    EXPECT_GT(largest, 0.01); // (sigma - sigma0) / sigma0 = 3% over dt^2 sigma0, times 0.01
    EXPECT_LT(worst, 1e-10 * largest);

    std::vector<scalar> pressure(particles.size(), 0.0);
    ASSERT_TRUE(ppe.solve(pressure).converged);
    EXPECT_GT(pressure[most - sigma.begin()], pressure[least - sigma.begin()]);
    scalar meanP = 0, meanSigma = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        meanP += pressure[i] / particles.size();
        meanSigma += sigma[i] / particles.size();
    }
    scalar covariance = 0, spreadP = 0, spreadSigma = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        covariance += (pressure[i] - meanP) * (sigma[i] - meanSigma);
        spreadP += (pressure[i] - meanP) * (pressure[i] - meanP);
        spreadSigma += (sigma[i] - meanSigma) * (sigma[i] - meanSigma);
    }
    EXPECT_GT(covariance / std::sqrt(spreadP * spreadSigma), 0.9); // P follows the bunching
}

// A closed tank full of water at rest (walls all round, `open ()`, no free surface) with
// `wallPressure solved`: the system is singular (no Dirichlet node) and the wall and dummy
// particles are unknowns too. BiCGSTAB on the singular system and BoomerAMG (with its first unknown
// fixed) must both return the hydrostatic pressure up to a constant, fluid and solved boundary
// particles alike, within 1e-6 rho g H.
TEST(PressurePoissonEquation, ClosedTankWithSolvedWallsIsHydrostaticWithEitherSolver)
{
    const vector g{0, -9.81};
    Scene scene("dp 0.01; fluid { water { type box; min (0 0); max (0.2 0.2); phase water; } }"
                "walls { tank { type tank; min (0 0); max (0.2 0.2); open (); } }",
                g);
    ParticleSet& particles = scene.particles;
    Neighbourhood& around = scene.around;
    NeighbourList& list = around.list;
    ParticleFields& fields = around.fields;
    const scalar dt = 1e-3;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        fields.mu[i] = 1e-3;
        particles.w[i] = particles.kind[i] == ParticleKind::fluid ? g.z * dt : 0.0;
    }
    const char* const solvers[2] = {"p { solver BiCGSTAB; tolerance 1e-12; maxIter 5000; }",
                                    "p { solver BoomerAMG; tolerance 1e-12; maxIter 200; }"};
    for (const char* solverDict : solvers)
    {
        PressurePoissonEquation ppe(Dictionary::readString(solverDict, "solvers"),
                                    WallPressure::solved);
        ppe.assemble(list, particles, fields, nullptr);
        ppe.setSource(list, particles, fields, particles.u, particles.w, dt, g);
        EXPECT_GT(ppe.unknowns(), particles.count(ParticleKind::fluid)) << solverDict;
        std::vector<scalar> pressure(particles.size(), 0.0);
        EXPECT_TRUE(ppe.solve(pressure).converged) << solverDict;
        // P + rho g z is the same constant at every solved particle.
        scalar low = 1e300, high = -1e300;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (ppe.rowOf()[i] >= 0)
            {
                const scalar level = pressure[i] + 1000 * 9.81 * particles.z[i];
                low = std::min(low, level);
                high = std::max(high, level);
            }
        }
        EXPECT_LT(high - low, 1e-6 * 1000 * 9.81 * 0.2) << solverDict;
    }
}

// Eq. 18's curvature factor on a bumped surface: one surface particle of the tank at rest
// raised by dp/2 changes its neighbours' completed sigma, so with the factor (the default)
// some surface particle gets c_s != 1 (by more than 1%); with `curvatureFactor false` every
// surface particle keeps c_s = 1 exactly.
TEST(PressurePoissonEquation, CurvatureFactorFollowsTheSurfaceOnlyWhenSwitchedOn)
{
    TankAtRest setup;
    const Phases phases(setup.transport);
    BlockParticles builder(setup.blocks, phases, vector{0, -9.81});
    ParticleSet particles = builder.generate();
    const Domain domain = builder.domain();
    const Discretisation discretisation(setup.kernelDict, domain.dp);
    discretisation.setMasses(particles, phases);
    std::size_t top = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid && std::abs(particles.x[i] - 0.205) < 1e-9 &&
            particles.z[i] > particles.z[top])
        {
            top = i;
        }
    }
    particles.z[top] += 0.5 * domain.dp;
    NeighbourList list(domain, discretisation.table());
    list.setGradientScale(discretisation.gradientScale());
    list.build(particles);
    for (const bool factor : {true, false})
    {
        ParticleFields fields;
        fields.resize(particles.size());
        computeNumberDensity(list, discretisation.table(), discretisation.sigma0(), particles,
                             fields.sigma);
        FreeSurface surface(Dictionary::readString(std::string("densityRatio 0.95; ") +
                                                       "curvatureFactor " +
                                                       (factor ? "true;" : "false;"),
                                                   "freeSurface"),
                            discretisation.sigma0(), vector{0, -9.81}, domain.dp);
        ASSERT_GT(surface.detect(list, particles, fields), 0u);
        surface.completeSupport(list, particles, fields);
        scalar largest = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (fields.freeSurface[i])
            {
                largest = std::max(largest, std::abs(fields.curvature[i] - 1));
            }
        }
        if (factor)
        {
            EXPECT_GT(largest, 0.01);
        }
        else
        {
            EXPECT_EQ(largest, 0.0);
        }
    }
}

// Water at rest on a flat bed feels no force along the bed, wherever its particles stand
// along the wall rows (translation invariance along a flat wall). A channel periodic in x,
// the hydrostatic pressure, the consistent gradient with smooth wall pairs (the defaults), the
// fluid moved along the bed by s dp: the horizontal pressure acceleration of the three rows
// next to the bed stays below 5e-3 m/s^2 for every s. (With every pair's in-line image, as
// until session 11, the bed row got -1.04 m/s^2 for 0.4 < s < 0.5 and +1.04 for 0.5 < s < 0.6:
// an image kept its weight while its pair left the support. Now at most 9e-4.)
TEST(PressurePoissonEquation, WaterAtRestFeelsNoForceAlongTheBedWhateverItsOffset)
{
    const vector g{0, -9.81};
    const scalar depth = 0.1, dp = 0.01, dt = 1e-4;
    for (const scalar s : {0.0, 0.2, 0.39, 0.41, 0.45, 0.5, 0.55, 0.59, 0.61, 0.8})
    {
        Scene scene("dp 0.01; domain { min (0 -0.05); max (0.4 0.2); periodic (x); }"
                    "fluid { water { type box; min (0 0); max (0.4 0.1); phase water; } }"
                    "walls { bed { type plate; start (0 0); end (0.4 0); normal (0 1); } }",
                    g);
        ParticleSet& particles = scene.particles;
        std::vector<scalar> pressure(particles.size(), 0.0);
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] == ParticleKind::fluid)
            {
                particles.x[i] = std::fmod(particles.x[i] + s * dp, 0.4);
                particles.w[i] = g.z * dt; // u* = u^n + g dt from rest
                pressure[i] = 1000 * 9.81 * (depth - particles.z[i]);
            }
        }
        Neighbourhood around(scene.domain, particles, water());
        PressureGradientOptions options;
        options.smoothWallPairs = true;
        options.wallSpacing = dp;
        options.consistent = true;
        PressureGradientWork work;
        std::vector<scalar> ax(particles.size(), 0.0), az(particles.size(), 0.0);
        addPressureAcceleration(around.list, particles, around.fields, options, pressure,
                                particles.u, particles.w, dt, g, ax, az, &work);
        scalar largest = 0;
        std::size_t counted = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] == ParticleKind::fluid && particles.z[i] < 3 * dp)
            {
                largest = std::max(largest, std::abs(ax[i]));
                ++counted;
            }
        }
        EXPECT_EQ(counted, 120u);
        EXPECT_LT(largest, 5e-3) << "fluid moved by " << s << " dp along the bed";
    }
}
