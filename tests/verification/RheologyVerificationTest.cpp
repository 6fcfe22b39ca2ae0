// ispHMudFoam on the rheology tutorials: the Bingham and Herschel-Bulkley plane Poiseuille
// flows against their analytical profiles, implicit against explicit viscosity, and the
// two-layer Couette flow. Each test states the quantity and its tolerance.

#include "ChannelProfile.hpp"
#include "ISPH/theory/BinghamPoiseuille.hpp"
#include "ISPH/theory/HerschelBulkleyPoiseuille.hpp"
#include "SolverRuns.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

using namespace ISPH;
using namespace ISPH::testing;

namespace
{

// The Bingham channel of the tutorial: -H <= y <= H with y = z - H.
const scalar H = 0.05, G = 100, tauY = 2, muB = 0.1;

/// Largest |u - exact| of the profile's rows, with exact(y) for y = z - H.
template <class Exact> scalar profileError(const ChannelProfile& profile, Exact exact)
{
    scalar error = 0;
    for (std::size_t k = 0; k < profile.z.size(); ++k)
    {
        error = std::max(error, std::abs(profile.u[k] - exact(profile.z[k] - H)));
    }
    return error;
}

/// Largest |u_a - u_b| between two profiles.
scalar profileDifference(const ChannelProfile& a, const ChannelProfile& b)
{
    scalar difference = 0;
    for (std::size_t k = 0; k < a.u.size(); ++k)
    {
        difference = std::max(difference, std::abs(a.u[k] - b.u[k]));
    }
    return difference;
}

/// Steps, the mean dt and the wall time of the run, from its summary.
struct RunCost
{
    double steps, wall;
};
RunCost runCost(const TutorialCase& tutorial)
{
    const std::string log = tutorial.log("ispHMudFoam");
    return {summaryValue(log, "steps"), summaryValue(log, "wall time")};
}

} // namespace

// Bingham plane Poiseuille flow (tutorial binghamPoiseuille: H = 0.05 m, G = 100 Pa/m,
// tau_y = 2 Pa, mu_B = 0.1 Pa s, Papanastasiou m = 100 s, rho = 1 kg/m3, dp = H/20, implicit
// viscosity), steady after 0.1 s, measured at t = 0.2 s:
//  - the plug speed, the largest row speed and the vertex of the parabola fitted through the
//    yielded rows (those below 98% of the plug speed), within 3% of G (H - y0)^2 / (2 mu_B) =
//    0.45 m/s;
//  - the plug half-width, that vertex, within 3% of tau_y / G = 0.02 m;
//  - the plug edge, where u comes within 1% of the plug speed, within 2 dp of the same crossing
//    of the exact profile (y0 + sqrt(2 mu_B 0.01 u_p / G) = y0 + 1.2 dp);
//  - the whole profile within 3% of u_p, and steady: u(0.2) - u(0.1) within 0.5% of u_p (the
//    rows' noise is about 0.1%).
TEST(RheologyVerification, BinghamPoiseuille)
{
    TutorialCase tutorial("verification/binghamPoiseuille");
    ASSERT_NO_FATAL_FAILURE(runCase(tutorial));
    const scalar dp = 0.0025, edgeLevel = 0.01;
    const ChannelProfile profile(readTime(tutorial, "0.2"), dp, 2 * H);
    const ChannelProfile before(readTime(tutorial, "0.1"), dp, 2 * H);
    const scalar up = binghamPlugVelocity(H, G, tauY, muB);
    const scalar y0 = binghamPlugHalfWidth(H, G, tauY);
    const scalar exactEdge = y0 + std::sqrt(2 * muB * edgeLevel * up / G);
    const auto fit = fitYieldedChannel(profile, H, 0.02);
    const scalar edge = profile.plugEdge(H, edgeLevel), fineEdge = profile.plugEdge(H, 1e-3);
    const scalar exactFineEdge = y0 + std::sqrt(2 * muB * 1e-3 * up / G);
    const scalar error =
        profileError(profile, [&](scalar y) { return binghamVelocity(y, H, G, tauY, muB); });
    const scalar change = profileDifference(profile, before);
    const RunCost cost = runCost(tutorial);
    std::printf("Bingham Poiseuille: plug speed %.4f m/s (max row; %+.2f%%), fit %.4f m/s "
                "(%+.2f%%), half-width %.5f m (%+.2f%%, %d rows), plug edge at 1%% %.5f m "
                "(%+.2f dp from the exact crossing; at 0.1%%: %+.2f dp); profile L-inf error "
                "%.2f%% of u_p; change 0.1-0.2 s %.1e u_p; %g steps (mean dt %.2e s), %.2f s\n",
                profile.maxSpeed(), 100 * (profile.maxSpeed() / up - 1), fit.plugSpeed,
                100 * (fit.plugSpeed / up - 1), fit.plugHalfWidth,
                100 * (fit.plugHalfWidth / y0 - 1), fit.rows, edge, (edge - exactEdge) / dp,
                (fineEdge - exactFineEdge) / dp, 100 * error / up, change / up, cost.steps,
                0.2 / cost.steps, cost.wall);
    EXPECT_NEAR(profile.maxSpeed(), up, 0.03 * up);
    EXPECT_NEAR(fit.plugSpeed, up, 0.03 * up);
    EXPECT_NEAR(fit.plugHalfWidth, y0, 0.03 * y0);
    EXPECT_NEAR(edge, exactEdge, 2 * dp);
    EXPECT_LE(error, 0.03 * up);
    EXPECT_LE(change, 5e-3 * up);
}

// Implicit against explicit viscosity on the Bingham channel, coarsened so that the explicit
// run is affordable: dp = H/5 (10 particles across), m = 1 s (the plug viscosity mu_B +
// m tau_y = 21 mu_B sets the explicit step 0.1 dp^2 rho / 2.1 = 4.8e-6 s), both run to the
// steady state at t = 0.1 s. The implicit run (at the movement limit of eq. 11, no viscous
// limit) takes a step at least 100 times longer, and its steady profile equals the explicit
// one within 1% of u_p at every row.
TEST(RheologyVerification, ImplicitViscosityMatchesExplicitAtLargerSteps)
{
    const auto run = [](const std::string& viscosity)
    {
        auto tutorial = std::make_unique<TutorialCase>("verification/binghamPoiseuille");
        tutorial->set("system/blockParticlesDict", "dp", "0.01");
        tutorial->set("system/blockParticlesDict", "length", "0.06");
        tutorial->set("constant/transportProperties", "mud.m", "1");
        tutorial->set("system/isphSchemes", "viscosity", viscosity);
        tutorial->set("system/controlDict", "endTime", "0.1");
        tutorial->set("system/controlDict", "writeInterval", "0.05");
        tutorial->set("system/controlDict", "maxDeltaT", "1");
        runCase(*tutorial);
        return tutorial;
    };
    const auto implicit = run("implicit");
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    const auto explicitRun = run("explicit");
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    const scalar dp = 0.01;
    const ChannelProfile a(readTime(*implicit, "0.1"), dp, 2 * H);
    const ChannelProfile b(readTime(*explicitRun, "0.1"), dp, 2 * H);
    const scalar difference = profileDifference(a, b);
    const RunCost costImplicit = runCost(*implicit), costExplicit = runCost(*explicitRun);
    const scalar dtImplicit = 0.1 / costImplicit.steps, dtExplicit = 0.1 / costExplicit.steps;
    std::printf("Bingham channel (dp = H/5, m = 1 s) to t = 0.1 s: implicit %g steps, mean dt "
                "%.2e s, %.2f s; explicit %g steps, mean dt %.2e s, %.2f s; largest profile "
                "difference %.2f%% of u_p (plug %.4f and %.4f m/s)\n",
                costImplicit.steps, dtImplicit, costImplicit.wall, costExplicit.steps, dtExplicit,
                costExplicit.wall, 100 * difference / 0.45, a.maxSpeed(), b.maxSpeed());
    EXPECT_LE(difference, 0.01 * 0.45);
    EXPECT_GE(dtImplicit, 100 * dtExplicit);
}

// Herschel-Bulkley plane Poiseuille flow (tutorial herschelBulkleyPoiseuille: the Bingham
// channel with a shear-thinning mud, K = 0.5 Pa s^0.5, n = 0.5, tau_y = 2 Pa, m = 100 s, nuMax
// 1000 m2/s, rho = 1 kg/m3, dp = H/40, implicit viscosity), steady at t = 0.2 s: the plug
// speed (largest row speed) within 3% of (G H - tau_y)^3 / (3 G K^2) = 0.36 m/s, the profile
// within 3% of u_p at every row, the plug edge (u within 1% of the plug speed) within 2 dp of
// the same crossing of the exact profile (y0 + (3 G K^2 0.01 u_p)^(1/3) / G = y0 + 5.2 dp),
// and steady: u(0.2) - u(0.16) within 0.5% of u_p (the plug still gains 0.2% between 0.1 and
// 0.14 s).
TEST(RheologyVerification, HerschelBulkleyPoiseuille)
{
    TutorialCase tutorial("verification/herschelBulkleyPoiseuille");
    ASSERT_NO_FATAL_FAILURE(runCase(tutorial));
    const scalar dp = 0.00125, K = 0.5, n = 0.5, edgeLevel = 0.01;
    const ChannelProfile profile(readTime(tutorial, "0.2"), dp, 2 * H);
    const ChannelProfile before(readTime(tutorial, "0.16"), dp, 2 * H);
    const scalar up = herschelBulkleyPlugVelocity(H, G, tauY, K, n);
    const scalar y0 = tauY / G;
    const scalar exactEdge = y0 + std::cbrt(3 * G * K * K * edgeLevel * up) / G;
    const scalar edge = profile.plugEdge(H, edgeLevel);
    const scalar error = profileError(profile, [&](scalar y)
                                      { return herschelBulkleyVelocity(y, H, G, tauY, K, n); });
    const scalar change = profileDifference(profile, before);
    const RunCost cost = runCost(tutorial);
    std::printf("Herschel-Bulkley Poiseuille: plug speed %.4f m/s (%+.2f%% of %.2f), profile "
                "L-inf error %.2f%% of u_p, plug edge at 1%% %.5f m (%+.2f dp from the exact "
                "crossing %.5f m), change 0.16-0.2 s %.1e u_p; %g steps, %.2f s\n",
                profile.maxSpeed(), 100 * (profile.maxSpeed() / up - 1), up, 100 * error / up, edge,
                (edge - exactEdge) / dp, exactEdge, change / up, cost.steps, cost.wall);
    EXPECT_NEAR(profile.maxSpeed(), up, 0.03 * up);
    EXPECT_LE(error, 0.03 * up);
    EXPECT_NEAR(edge, exactEdge, 2 * dp);
    EXPECT_LE(change, 5e-3 * up);
}

namespace
{
/// The two-layer Couette profile: lines fitted through the rows of each layer (z < h and
/// z > h), their slopes and their values at the interface z = h, and the largest row error
/// against the exact piecewise-linear profile, all relative to the plate speed U.
struct TwoLayerFit
{
    scalar lowerSlope = 0, upperSlope = 0;         // du/dz h / U
    scalar lowerInterface = 0, upperInterface = 0; // u(h) / U of each line
    scalar error = 0;                              // max |u - u_exact| / U
};

TwoLayerFit fitTwoLayers(const ChannelProfile& profile, scalar h, scalar U, scalar muRatio)
{
    // Exact: equal stress mu_1 S_1 = mu_2 S_2 and S_1 h + S_2 h = U.
    const scalar interface = U / (1 + 1 / muRatio);
    TwoLayerFit fit;
    scalar sums[2][5] = {}; // n, sum z, sum u, sum z^2, sum z u per layer
    for (std::size_t k = 0; k < profile.z.size(); ++k)
    {
        const scalar z = profile.z[k], u = profile.u[k];
        const bool lower = z < h;
        const scalar exact = lower ? interface * z / h : interface + (U - interface) * (z - h) / h;
        fit.error = std::max(fit.error, std::abs(u - exact) / U);
        scalar* s = sums[lower ? 0 : 1];
        s[0] += 1;
        s[1] += z;
        s[2] += u;
        s[3] += z * z;
        s[4] += z * u;
    }
    scalar slope[2], at[2];
    for (int layer = 0; layer < 2; ++layer)
    {
        const scalar* s = sums[layer];
        slope[layer] = (s[0] * s[4] - s[1] * s[2]) / (s[0] * s[3] - s[1] * s[1]);
        at[layer] = (s[2] - slope[layer] * s[1]) / s[0] + slope[layer] * h;
    }
    fit.lowerSlope = slope[0] * h / U;
    fit.upperSlope = slope[1] * h / U;
    fit.lowerInterface = at[0] / U;
    fit.upperInterface = at[1] / U;
    return fit;
}
} // namespace

// Two-layer Couette flow (tutorial twoLayerCouette: gap L = 1e-3 m, top plate at U =
// 1.25e-5 m/s, the lower half of nu = 1e-6 m2/s under an upper half ten times as viscous,
// equal densities, dp = L/40, implicit viscosity, k = 1), steady at t = 1 s. With the harmonic
// pair viscosity (the default) the profile is the exact piecewise-linear one: every row within
// 2% of U, the slope of each layer (a line fitted through its rows) within 2% of the exact
// S_1 h / U = 1/1.1 and S_2 h / U = 1/11, and the interface velocity (each line at z = h)
// within 2% of U / 1.1. The arithmetic mean of eq. 33 as printed overstates the viscosity of
// the pairs across the interface; its row error must be the larger of the two.
TEST(RheologyVerification, TwoLayerCouette)
{
    const scalar L = 1e-3, h = 0.5 * L, U = 1.25e-5, dp = 2.5e-5, ratio = 10;
    const auto run = [&](const std::string& average)
    {
        TutorialCase tutorial("verification/twoLayerCouette");
        tutorial.set("system/isphSchemes", "viscosityAverage", average);
        runCase(tutorial);
        return ::testing::Test::HasFatalFailure()
                   ? TwoLayerFit{}
                   : fitTwoLayers(ChannelProfile(readTime(tutorial, "1"), dp, L), h, U, ratio);
    };
    const TwoLayerFit harmonic = run("harmonic");
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    const TwoLayerFit arithmetic = run("arithmetic");
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    for (const auto& [name, fit] : {std::pair{"harmonic", harmonic}, {"arithmetic", arithmetic}})
    {
        std::printf("two-layer Couette, %s mean: row error %.2f%% of U; slopes %.4f, %.4f "
                    "(exact %.4f, %.4f); interface velocity %.4f, %.4f U (exact %.4f)\n",
                    name, 100 * fit.error, fit.lowerSlope, fit.upperSlope, 1 / 1.1, 1 / 11.0,
                    fit.lowerInterface, fit.upperInterface, 1 / 1.1);
    }
    EXPECT_LE(harmonic.error, 0.02);
    EXPECT_NEAR(harmonic.lowerSlope, 1 / 1.1, 0.02 / 1.1);
    EXPECT_NEAR(harmonic.upperSlope, 1 / 11.0, 0.02 / 11.0);
    EXPECT_NEAR(harmonic.lowerInterface, 1 / 1.1, 0.02 / 1.1);
    EXPECT_NEAR(harmonic.upperInterface, 1 / 1.1, 0.02 / 1.1);
    EXPECT_GT(arithmetic.error, harmonic.error);
}

// A run with rheology and implicit viscosity (the Bingham channel at dp = H/10, 0.04 s, 40
// steps) stopped after steps 21 (just after a reordering) and 33, then continued with
// startFrom latestTime, ends in the state of the uninterrupted run exactly (0 m, 0 m/s): the
// apparent viscosity is recomputed from the stored state and the pressure acceleration that
// the implicit step carries is stored with the time folder. The log names the rheology model
// and the viscous solve stage, which a Newtonian case does not have (hydrostatic tank).
TEST(RheologyVerification, RestartWithRheologyAndImplicitViscosityIsExact)
{
    const auto channel = []
    {
        auto tutorial = std::make_unique<TutorialCase>("verification/binghamPoiseuille");
        tutorial->set("system/blockParticlesDict", "dp", "0.005");
        tutorial->set("system/blockParticlesDict", "length", "0.04");
        tutorial->set("system/controlDict", "endTime", "0.04");
        tutorial->set("system/controlDict", "writeInterval", "1");
        return tutorial;
    };
    const auto uninterrupted = channel();
    ASSERT_NO_FATAL_FAILURE(runCase(*uninterrupted));
    const std::string log = uninterrupted->log("ispHMudFoam");
    EXPECT_NE(log.find("Models: wallGuard, rheology"), std::string::npos) << log;
    EXPECT_NE(log.find("viscosity on (implicit, CG Jacobi)"), std::string::npos) << log;
    EXPECT_NE(log.find("    viscous solve "), std::string::npos) << log;
    EXPECT_NE(log.find("    rheology "), std::string::npos) << log;
    const ParticleSet reference = readTime(*uninterrupted, "0.04");
    for (const int stopStep : {21, 33})
    {
        expectRestartExact(channel, reference, stopStep, "0.04", 0.04);
    }

    TutorialCase newtonian("verification/hydrostaticTank");
    newtonian.set("system/controlDict", "endTime", "0.01");
    ASSERT_NO_FATAL_FAILURE(runCase(newtonian));
    const std::string newtonianLog = newtonian.log("ispHMudFoam");
    EXPECT_EQ(newtonianLog.find("rheology"), std::string::npos) << newtonianLog;
    EXPECT_EQ(newtonianLog.find("viscous solve"), std::string::npos) << newtonianLog;
    EXPECT_NE(newtonianLog.find("viscosity on (explicit)"), std::string::npos) << newtonianLog;
}
