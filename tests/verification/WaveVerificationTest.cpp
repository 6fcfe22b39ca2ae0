// The piston wave maker and the absorber on a shortened copy of tutorials/waves/sinusoidalWave
// (dp = 0.02 m, H = 4 cm, T = 0.87 s in 0.2 m of water): the paddle follows X(t) and a
// restart continues the uninterrupted run exactly; the generated wave's celerity against
// linear theory and its height near the paddle.

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/theory/LinearWaves.hpp"
#include "ISPH/waves/PistonWaveMaker.hpp"
#include "SolverRuns.hpp"
#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace ISPH;
using ISPH::testing::readTime;
using ISPH::testing::runCase;
using ISPH::testing::TutorialCase;

namespace
{

constexpr scalar period = 0.87, depth = 0.2, height = 0.04, g = 9.81;

/// The tutorial in a flume `length` long with the absorber over its last metre.
std::unique_ptr<TutorialCase> flume(const std::string& length, const std::string& endTime)
{
    auto tutorial = std::make_unique<TutorialCase>("waves/sinusoidalWave");
    tutorial->set("system/blockParticlesDict", "length", length);
    tutorial->set("system/blockParticlesDict", "domain.max", "(" + length + ".1 0.6)");
    const scalar end = std::stod(length);
    tutorial->set("constant/waveProperties", "absorber.start", std::to_string(end - 1));
    tutorial->set("constant/waveProperties", "absorber.end", length);
    tutorial->set("system/controlDict", "endTime", endTime);
    tutorial->set("system/controlDict", "functions.gauges.x", "(1 2)");
    tutorial->set("system/controlDict", "functions.gauges.executeInterval", "2");
    return tutorial;
}

/// Rows of postProcessing/gauges/0/surfaceElevation.dat: time, then one height per gauge.
std::vector<std::vector<scalar>> gaugeRows(const TutorialCase& tutorial)
{
    std::istringstream in(tutorial.text("postProcessing/gauges/0/surfaceElevation.dat"));
    std::vector<std::vector<scalar>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream values(line);
        std::vector<scalar> row;
        for (scalar v; values >> v;)
        {
            row.push_back(v);
        }
        rows.push_back(row);
    }
    return rows;
}

/// The first harmonic at omega of gauge `column` over [t0, t1] (trapezoidal rule): twice
/// its amplitude (the height of a sinusoid) and its phase, -(k x + c) for cos(k x - w t + c).
std::pair<scalar, scalar> firstHarmonic(const std::vector<std::vector<scalar>>& rows,
                                        std::size_t column, scalar t0, scalar t1)
{
    const scalar omega = 2 * pi / period;
    std::complex<scalar> sum = 0;
    for (std::size_t r = 1; r < rows.size(); ++r)
    {
        const scalar ta = rows[r - 1][0], tb = rows[r][0];
        if (ta < t0 || tb > t1)
        {
            continue;
        }
        sum += 0.5 * (tb - ta) *
               (rows[r - 1][column] * std::exp(std::complex<scalar>(0, -omega * ta)) +
                rows[r][column] * std::exp(std::complex<scalar>(0, -omega * tb)));
    }
    const std::complex<scalar> a = 2.0 * sum / (t1 - t0);
    return {2 * std::abs(a), std::arg(a)};
}

} // namespace

// A run stopped after steps 13 and 27 (ispHMudFoam -steps N) and continued reaches the
// uninterrupted run's state exactly, with the paddle moving from the first step (no ramp);
// and the paddle stands where X(t) puts it (the predictor integrates the mean velocity of
// each step, so only rounding separates them).
TEST(WaveVerification, PaddleFollowsItsMotionAndRestartIsExact)
{
    auto make = []
    {
        auto tutorial = flume("3", "0.2"); // 40 steps of 5e-3 s
        tutorial->set("constant/waveProperties", "waveMaker.rampPeriods", "0");
        tutorial->set("system/controlDict", "writeInterval", "1");
        return tutorial;
    };
    const auto uninterrupted = make();
    ASSERT_NO_FATAL_FAILURE(runCase(*uninterrupted));
    const std::string log = uninterrupted->log("ispHMudFoam");
    EXPECT_NE(log.find("Wave maker on patch 'paddle': regular, H = 0.04 m, period 0.87 s"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("stroke 0.0332617 m, ramp 0 periods"), std::string::npos) << log;
    EXPECT_NE(log.find("Models: collision, shifting, wallGuard, waveMaker, absorber"),
              std::string::npos)
        << log;
    const ParticleSet reference = readTime(*uninterrupted, "0.2");

    const Dictionary waveMaker = Dictionary::readString(
        "patch paddle; type regular; height 0.04; period 0.87; depth 0.2; rampPeriods 0;",
        "waveMaker");
    const PistonWaveMaker motion(waveMaker, reference, g, ".");
    const std::int32_t paddle = reference.patchIndex("paddle");
    scalar largest = 0;
    std::size_t moved = 0;
    for (std::size_t i = 0; i < reference.size(); ++i)
    {
        if (reference.patch[i] == paddle && reference.kind[i] == ParticleKind::wall)
        {
            largest =
                std::max(largest, std::abs(reference.x[i] - (-0.01 + motion.displacement(0.2))));
            ++moved;
        }
    }
    EXPECT_EQ(moved, 20u);
    EXPECT_GT(motion.displacement(0.2), 0.01); // the paddle has moved by 0.5 dp and more
    EXPECT_LT(largest, 1e-12);
    for (const int stopStep : {13, 27})
    {
        ISPH::testing::expectRestartExact(make, reference, stopStep, "0.2", 0.2);
    }
}

// The coarse flume (4 m, absorber over 3-4 m, ramp over one period), 6 s, 1 200 steps: from
// the gauges at x = 1 and 2 m (5 and 10 depths from the paddle), over the waves from one
// period after the ramped front (which moves at the linear group speed) to the end:
//  - the celerity omega / k from the first-harmonic phase difference between the gauges
//    against linear theory (c = 1.1532 m/s): within 20%. Measured +16%: at dp = 0.02 the
//    surface is noisy (gauge jumps of 5 mm within a few steps) and 2 periods right after the
//    front are not steady; in the 10 m tutorial, 2-period windows give k from -14% to +7%
//    of theory, while 10 periods between 2 and 4 m give c within 0.5% (README, "Waves").
//  - the height at x = 1 m (twice the first-harmonic amplitude over 3 periods) against H:
//    within [0.5, 1.0] H. Measured 0.65 H; the coarse scheme damps the wave by about
//    0.3 1/m (README, "Waves"), 0.76 H in the tutorial's long window.
TEST(WaveVerification, SinusoidalWaveCelerityAndHeightNearThePaddle)
{
    const auto tutorial = flume("4", "6");
    tutorial->set("constant/waveProperties", "waveMaker.rampPeriods", "1");
    ASSERT_NO_FATAL_FAILURE(runCase(*tutorial));
    const auto rows = gaugeRows(*tutorial);
    ASSERT_GT(rows.size(), 100u);

    const scalar k = waveNumber(2 * pi / period, depth, g);
    const scalar c = 2 * pi / period / k;
    const scalar cg = 0.5 * c * (1 + 2 * k * depth / std::sinh(2 * k * depth));
    auto window = [&](scalar x)
    {
        const scalar start = x / cg + 2 * period;
        const scalar end = start + std::floor((rows.back()[0] - start) / period) * period;
        return std::pair{start, end};
    };
    const auto [a0, a1] = window(1);
    const auto [b0, b1] = window(2);
    ASSERT_GE(b1 - b0, 2 * period - 1e-9);
    const scalar height1 = firstHarmonic(rows, 1, a0, a1).first;
    // k from the phase difference over dx: phase(x1) - phase(x2) = k dx mod 2 pi, the branch
    // within half a turn of the linear k dx.
    auto measuredK = [&](std::size_t col1, std::size_t col2, scalar dx, scalar t0, scalar t1)
    {
        const scalar d =
            firstHarmonic(rows, col1, t0, t1).second - firstHarmonic(rows, col2, t0, t1).second;
        return (std::remainder(d - k * dx, 2 * pi) + k * dx) / dx;
    };
    const scalar kFar = measuredK(1, 2, 1.0, b0, b1);
    const scalar celerity = 2 * pi / period / kFar;
    std::printf("sinusoidalWave (4 m, dp 0.02): H(1 m) = %.4f m = %.3f H over %.2f-%.2f s; "
                "k(1-2 m) = %.4f rad/m over %.2f-%.2f s (theory %.4f); c = %.4f m/s (theory "
                "%.4f, %+.2f%%)\n",
                height1, height1 / height, a0, a1, kFar, b0, b1, k, celerity, c,
                100 * (celerity / c - 1));
    EXPECT_NEAR(celerity / c, 1, 0.2);
    EXPECT_GE(height1 / height, 0.5);
    EXPECT_LE(height1 / height, 1.0);
}

// The other two paddle types run through the solver and say what they do; a bad time series
// stops the run at start-up with the file and line.
TEST(WaveVerification, SolitaryAndTimeSeriesPaddlesRun)
{
    auto withWaveMaker = [](const std::string& waveMaker)
    {
        auto tutorial = flume("3", "0.1");
        std::ofstream(tutorial->path("constant/waveProperties"))
            << "waveMaker { patch paddle; " << waveMaker << " }\n";
        return tutorial;
    };
    {
        const auto tutorial = withWaveMaker("type solitary; amplitude 0.03; depth 0.2;");
        ASSERT_NO_FATAL_FAILURE(runCase(*tutorial));
        EXPECT_NE(tutorial->log("ispHMudFoam")
                      .find("Wave maker on patch 'paddle': solitary (Goring), a = 0.03 m"),
                  std::string::npos)
            << tutorial->log("ispHMudFoam");
    }
    const auto tutorial = withWaveMaker("type timeSeries; file \"constant/paddle.dat\";");
    std::ofstream(tutorial->path("constant/paddle.dat")) << "# t X\n0 0\n0.1 0.002\n0.1 0\n";
    ASSERT_EQ(tutorial->run("blockParticles"), 0);
    EXPECT_EQ(tutorial->run("ispHMudFoam"), 1);
    EXPECT_NE(tutorial->log("ispHMudFoam").find("paddle.dat:4: time 0.1 does not increase"),
              std::string::npos)
        << tutorial->log("ispHMudFoam");
    std::ofstream(tutorial->path("constant/paddle.dat")) << "# t X\n0 0\n0.1 0.002\n";
    ASSERT_EQ(tutorial->run("ispHMudFoam"), 0) << tutorial->log("ispHMudFoam");
    EXPECT_NE(tutorial->log("ispHMudFoam")
                  .find("timeSeries 'constant/paddle.dat', 2 rows over 0-0.1 s, stroke 0.002 m"),
              std::string::npos)
        << tutorial->log("ispHMudFoam");
}

// The massTransport tutorial's chain, coarse (dp = 0.025 m: four mud rows) and short (the
// ramp's three periods, 3.3 s): the solver, then massTransport over the two periods from
// t = 1.1 s for 0.5 <= x <= 2.5 m. Every mud particle that starts the window in it is in one
// bin of the profile (the counts add up, exactly), and the mud, driven through the water,
// drifts far slower than the paddle's orbital speed (pi H / T = 0.14 m/s; the full tutorial's
// mud drifts at 0.1-1.8 mm/s): below 1 cm/s in every bin.
TEST(WaveVerification, MassTransportTutorialBinsEveryMudParticle)
{
    TutorialCase tutorial("waveMud/massTransport");
    tutorial.set("system/blockParticlesDict", "dp", "0.025");
    tutorial.set("system/controlDict", "endTime", "3.3");
    ASSERT_NO_FATAL_FAILURE(runCase(tutorial));
    ASSERT_EQ(tutorial.run("massTransport", "-case '" + tutorial.path() +
                                                "' -time 1.1:3.3 -xmin 0.5 -xmax 2.5 -dz 0.025"),
              0)
        << tutorial.log("massTransport");
    EXPECT_NE(tutorial.log("massTransport").find("2 periods"), std::string::npos)
        << tutorial.log("massTransport");

    const ParticleSet start = readParticles(tutorial.path("1.1/particles.vtp"));
    int mudInWindow = 0;
    for (std::size_t i = 0; i < start.size(); ++i)
    {
        mudInWindow += start.kind[i] == ParticleKind::fluid && start.phase[i] == 1 &&
                       start.x[i] >= 0.5 && start.x[i] <= 2.5;
    }
    ASSERT_GT(mudInWindow, 0);
    // Columns: z, u_water, u_mud, u_all, n_water, n_mud, n_all.
    std::ifstream in(tutorial.path("postProcessing/massTransport/massTransport.dat"));
    int binned = 0, mudBins = 0;
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream row(line);
        std::string z, water, mud, all;
        int nWater = 0, nMud = 0;
        row >> z >> water >> mud >> all >> nWater >> nMud;
        binned += nMud;
        if (nMud > 0)
        {
            ++mudBins;
            EXPECT_LT(std::abs(std::stod(mud)), 0.01) << "bin at z = " << z;
        }
    }
    EXPECT_EQ(binned, mudInWindow);
    EXPECT_GE(mudBins, 4); // the four mud rows, each in its bin or more
}
