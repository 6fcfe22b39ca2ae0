// massTransport on synthetic particles: a water layer over a mud layer whose particles orbit
// (x, z amplitudes 0.02 and 0.005 m, T = 1 s) while drifting at the known u_L(z) = 1e-3 z / s,
// written to time folders every 0.25 s with writeParticles, their order shuffled at each write.

#include "ISPH/analysis/MassTransport.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/ParticleIO.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <tuple>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

const scalar T = 1.0;

scalar drift(scalar z)
{
    return 1e-3 * z;
}

fs::path writeDriftingCase(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    std::mt19937 random(11);
    for (int n = 0; n <= 13; ++n) // t = 0 ... 3.25 s
    {
        const scalar t = 0.25 * n;
        const scalar phase = 2 * pi * t / T;
        ParticleSet particles;
        for (int i = 0; i < 40; ++i)
        {
            for (int j = 0; j < 30; ++j)
            {
                const scalar x0 = 0.005 + 0.01 * i, z0 = 0.005 + 0.01 * j;
                particles.push(x0 + drift(z0) * t + 0.02 * std::sin(phase),
                               z0 + 0.005 * std::cos(phase) - 0.005, ParticleKind::fluid,
                               z0 < 0.1 ? 1 : 0, 0.1, z0 < 0.1 ? 1300 : 1000);
                particles.id.back() = 30 * i + j;
            }
        }
        particles.push(-0.01, 0, ParticleKind::wall, 0, 0.1, 1000); // a wall: ignored
        particles.id.back() = 100000;
        std::vector<std::size_t> order(particles.size());
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            order[k] = k;
        }
        std::shuffle(order.begin(), order.end(), random);
        particles.reorder(order);
        const fs::path folder = dir / timeName(t, 6);
        fs::create_directories(folder);
        writeParticles((folder / "particles.vtp").string(), particles, t);
    }
    return dir;
}

/// The window of the synthetic cases: whole periods of T over 0.1 <= x <= 0.3 m, 0.02 m bins.
MassTransportOptions driftWindow(const fs::path& dir)
{
    MassTransportOptions options;
    options.caseDir = dir.string();
    options.window.period = T;
    options.dz = 0.02;
    options.window.xMin = 0.1;
    options.window.xMax = 0.3;
    return options;
}

} // namespace

TEST(MassTransport, RecoversKnownDriftProfile)
{
    const fs::path dir = writeDriftingCase("massTransport");
    MassTransportOptions options = driftWindow(dir);
    const MassTransportProfile p = runMassTransport(options);
    EXPECT_EQ(p.periods, 3);
    EXPECT_NEAR(p.ta, 0, 1e-12);
    EXPECT_NEAR(p.tb, 3, 1e-12);
    ASSERT_EQ(p.bins.size(), 15u);
    EXPECT_NEAR(p.bins[0].z, 0.01, 1e-12);
    ASSERT_EQ(p.phaseNames.size(), 2u);
    for (const DriftBin& bin : p.bins)
    {
        // Two rows of 20 particles (x0 from 0.105 to 0.295 m) per bin, at its lower edge and
        // 0.01 m above: bin.z is their mean elevation; one phase per bin.
        const scalar expected = drift(bin.z);
        EXPECT_EQ(bin.count[2], 40);
        EXPECT_NEAR(bin.drift[2], expected, 1e-9) << "z = " << bin.z;
        const std::size_t phase = bin.z < 0.1 ? 1 : 0;
        EXPECT_EQ(bin.count[phase], 40);
        EXPECT_NEAR(bin.drift[phase], expected, 1e-9);
        EXPECT_TRUE(std::isnan(bin.drift[1 - phase]));
    }
    EXPECT_TRUE(fs::exists(dir / "postProcessing/massTransport/massTransport.dat"));
    // -time 1: starts at t_a = 1, and the last whole period is then t_b = 3.
    options.window.times = parseTimeRange("1:");
    const MassTransportProfile later = runMassTransport(options);
    EXPECT_EQ(later.periods, 2);
    EXPECT_NEAR(later.ta, 1, 1e-12);
    fs::remove_all(dir);
}

TEST(MassTransport, ChoosesTheLongestWholeNumberOfPeriods)
{
    std::size_t a = 9, b = 9;
    int periods = 0;
    chooseWholePeriods({0.0, 0.4, 1.105, 1.5, 2.01, 2.6}, 1.0, a, b, periods);
    EXPECT_EQ(a, 0u);
    EXPECT_EQ(b, 4u);
    EXPECT_EQ(periods, 2);
    EXPECT_THROW(chooseWholePeriods({0.0, 0.4, 0.6}, 1.0, a, b, periods), FatalError);
}

TEST(MassTransport, MissingFoldersOrPeriodIsAClearError)
{
    MassTransportOptions options;
    options.caseDir = (fs::temp_directory_path() / "isph_massTransport_none").string();
    EXPECT_THROW(runMassTransport(options), FatalError);
}

namespace
{

// The drifting particles of writeDriftingCase as a particleTracks record of the mud only
// (phase 1), every 0.05 s, in two start-time folders: 0 (t = 0.05 to 2.5 s) and the restart
// 2 (t = 2 to 3.5 s). The first folder's rows from t = 2 s on are wrong (shifted by 1 m): the
// restart's folder must replace them.
fs::path writeDriftingTracks(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    for (const auto& [start, from, to] : {std::tuple{"0", 1, 50}, std::tuple{"2", 40, 70}})
    {
        const fs::path folder = dir / "postProcessing/mudTracks" / start;
        fs::create_directories(folder);
        std::ofstream out(folder / "particleTracks.dat");
        out.precision(10);
        out << "# particleTracks: positions of the fluid particles every 10 steps; phases 0 = "
               "water (not recorded), 1 = mud\n# time [s]  id [-]  phase [-]  x [m]  z [m]\n";
        for (int n = from; n <= to; ++n)
        {
            const scalar t = 0.05 * n;
            const scalar phase = 2 * pi * t / T;
            const scalar wrong = std::string(start) == "0" && n >= 40 ? 1.0 : 0.0;
            for (int i = 0; i < 40; ++i)
            {
                for (int j = 0; j < 10; ++j) // z0 < 0.1: the mud
                {
                    const scalar x0 = 0.005 + 0.01 * i, z0 = 0.005 + 0.01 * j;
                    out << t << ' ' << 30 * i + j << " 1 "
                        << x0 + drift(z0) * t + 0.02 * std::sin(phase) + wrong << ' '
                        << z0 + 0.005 * std::cos(phase) - 0.005 << '\n';
                }
            }
        }
    }
    return dir;
}

} // namespace

// From the tracks, t_a = 0.05 s and t_b = 3.05 s (the last record a whole number of periods on);
// the profile is the mud's, exact; the water's columns are empty. With -timeFolders the case has
// nothing to read: a clear error.
TEST(MassTransport, ReadsParticleTracksJoiningRestarts)
{
    const fs::path dir = writeDriftingTracks("massTransportTracks");
    MassTransportOptions options = driftWindow(dir);
    const MassTransportProfile p = runMassTransport(options);
    EXPECT_EQ(p.source, (dir / "postProcessing/mudTracks").string());
    EXPECT_EQ(p.periods, 3);
    EXPECT_NEAR(p.ta, 0.05, 1e-12);
    EXPECT_NEAR(p.tb, 3.05, 1e-12);
    ASSERT_EQ(p.bins.size(), 5u); // the mud's 10 rows, 2 per bin
    // At t_a and t_b (whole periods apart) the orbits sit 0.005 (cos(2 pi t_a / T) - 1) above z0.
    const scalar offset = 0.005 * (std::cos(2 * pi * 0.05 / T) - 1);
    for (const DriftBin& bin : p.bins)
    {
        EXPECT_EQ(bin.count[1], 40);
        EXPECT_NEAR(bin.drift[1], drift(bin.z - offset), 1e-9) << "z = " << bin.z;
        EXPECT_EQ(bin.count[0], 0);
        EXPECT_TRUE(std::isnan(bin.drift[0]));
    }
    options.tracks = "mudTracks";
    EXPECT_NEAR(runMassTransport(options).bins[0].drift[1], p.bins[0].drift[1], 1e-15);
    options.tracks = "waterTracks";
    EXPECT_THROW(runMassTransport(options), FatalError);
    options.tracks.clear();
    options.timeFolders = true;
    EXPECT_THROW(runMassTransport(options), FatalError);
    fs::remove_all(dir);
}
