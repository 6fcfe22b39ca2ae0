// waveProbes on synthetic gauge records with a known damping: progressive waves
// eta = H(x)/2 cos(k_r x - omega t) with H = H0 exp(-k_i x), a random error of the gauges'
// heights (3 %) and noise on every sample (5e-5 m). The first-harmonic fit recovers k_i within
// 2.5 standard errors.

#include "ISPH/analysis/WaveProbesCase.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

const scalar ki = 0.2, kr = 4.79, H0 = 0.02, T = 1.0;

fs::path freshCase(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Writes postProcessing/gauges/<start>/surfaceElevation.dat as the function object does,
// samples every 0.01 s from `from` to `to`.
void writeRecords(const fs::path& caseDir, const std::string& start, scalar from, scalar to,
                  unsigned seed)
{
    const fs::path folder = caseDir / "postProcessing/gauges" / start;
    fs::create_directories(folder);
    std::ofstream out(folder / "surfaceElevation.dat");
    out.precision(10);
    std::vector<scalar> x, heightError;
    std::mt19937 random(seed);
    std::normal_distribution<scalar> gaugeError(0, 0.03), noise(0, 5e-5);
    std::string columns = "time [s]";
    for (scalar xg = 1; xg <= 8.01; xg += 0.5)
    {
        x.push_back(xg);
        heightError.push_back(std::exp(gaugeError(random)));
        columns += "  eta(x=" + std::to_string(xg) + ") [m]";
    }
    out << "# surfaceElevation: height z of the free surface at each gauge\n# " << columns << "\n";
    const scalar omega = 2 * pi / T;
    for (scalar t = from; t <= to + 1e-9; t += 0.01)
    {
        out << t;
        for (std::size_t g = 0; g < x.size(); ++g)
        {
            const scalar H = H0 * std::exp(-ki * x[g]) * heightError[g];
            out << ' ' << 0.3 + 0.5 * H * std::cos(kr * x[g] - omega * t) + noise(random);
        }
        out << '\n';
    }
}

} // namespace

TEST(WaveProbes, RecoversKnownDampingWithinItsStandardError)
{
    const fs::path dir = freshCase("waveProbes");
    writeRecords(dir, "0", 0, 20, 3);
    for (const bool zeroCrossing : {false, true})
    {
        WaveProbesOptions options;
        options.caseDir = dir.string();
        options.window.times = parseTimeRange("10:20");
        options.zeroCrossing = zeroCrossing;
        const WaveProbesResult r = runWaveProbes(options);
        EXPECT_EQ(r.records.x.size(), 15u);
        EXPECT_NEAR(r.period, T, 0.01); // estimated from the zero crossings
        EXPECT_GT(r.fit.kiError, 0);
        EXPECT_LT(r.fit.kiError, 0.05 * ki);
        // The first harmonic is unbiased; crest minus trough picks up the noise's extremes.
        EXPECT_NEAR(r.fit.ki, ki, zeroCrossing ? 0.05 * ki : 2.5 * r.fit.kiError)
            << "zeroCrossing " << zeroCrossing;
        EXPECT_EQ(r.zeroCrossing[0].waves, 9);
        EXPECT_TRUE(fs::exists(dir / "postProcessing/waveProbes/waveHeights.dat"));
        EXPECT_TRUE(fs::exists(dir / "postProcessing/waveProbes/decayFit.dat"));
        EXPECT_TRUE(fs::exists(dir / "postProcessing/waveProbes/waveProbes.gp"));
    }
    fs::remove_all(dir);
}

// Noise-free heights: the first harmonic gives H to 1e-6 and k_i exactly.
TEST(WaveProbes, ExactHeightsGiveExactFit)
{
    std::vector<scalar> x, H;
    for (int i = 0; i < 5; ++i)
    {
        x.push_back(i);
        H.push_back(H0 * std::exp(-ki * i));
    }
    const DecayFit fit = fitExponentialDecay(x, H, 0.5, 10);
    EXPECT_EQ(fit.points, 4u);
    EXPECT_NEAR(fit.ki, ki, 1e-12);
    EXPECT_NEAR(fit.H0, H0, 1e-12);
    EXPECT_NEAR(fit.kiError, 0, 1e-12);
    std::vector<scalar> t, eta;
    for (int i = 0; i < 400; ++i)
    {
        t.push_back(0.01 * i);
        eta.push_back(0.01 * std::sin(2 * pi * t.back() / T + 0.3) + 0.2);
    }
    EXPECT_NEAR(firstHarmonicHeight(t, eta, 2 * pi / T), 0.02, 1e-6);
    EXPECT_THROW(fitExponentialDecay(x, H, 3.5, 10), FatalError);
}

// A restart's folder replaces the records from its start time on; -latestTime takes it alone.
TEST(WaveProbes, RestartFoldersAreJoinedInTimeOrder)
{
    const fs::path dir = freshCase("waveProbesRestart");
    writeRecords(dir, "0", 0, 12, 5);
    writeRecords(dir, "10", 10, 20, 5);
    WaveProbesOptions options;
    options.caseDir = dir.string();
    const WaveProbesResult all = runWaveProbes(options);
    EXPECT_NEAR(all.records.time.front(), 0, 1e-12);
    EXPECT_NEAR(all.records.time.back(), 20, 1e-9);
    EXPECT_EQ(all.records.time.size(), 2001u);
    options.latestTime = true;
    const WaveProbesResult latest = runWaveProbes(options);
    EXPECT_NEAR(latest.records.time.front(), 10, 1e-12);
    fs::remove_all(dir);
}

TEST(WaveProbes, MissingDataIsAClearError)
{
    const fs::path dir = freshCase("waveProbesMissing");
    WaveProbesOptions options;
    options.caseDir = dir.string();
    try
    {
        runWaveProbes(options);
        FAIL() << "expected FatalError";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find("no surfaceElevation data"), std::string::npos);
    }
    EXPECT_THROW(parseTimeRange("a:b"), FatalError);
    EXPECT_THROW(parseTimeRange("5:1"), FatalError);
    EXPECT_TRUE(parseTimeRange("1:").contains(100));
    EXPECT_FALSE(parseTimeRange(":1").contains(1.5));
    fs::remove_all(dir);
}
