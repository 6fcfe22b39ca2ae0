// The piston wave maker (waves/PistonWaveMaker.hpp) and the absorber (waves/WaveAbsorber.hpp):
// the stroke from Biesel's transfer function against the reference table
// (shared/reference/verification.md), the ramp, Goring's solitary paddle, the time series and
// its errors, the moving patch, and the absorber acting only in its zone.

#include "ISPH/case/Domain.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/theory/SolitaryWave.hpp"
#include "ISPH/waves/PistonWaveMaker.hpp"
#include "ISPH/waves/WaveAbsorber.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

using namespace ISPH;

namespace
{

constexpr scalar g = 9.81;

/// Two fluid particles, then a paddle (patch 0) of two particles and a floor (patch 1).
ParticleSet flume()
{
    ParticleSet particles;
    particles.patchNames = {"paddle", "flume"};
    particles.push(0.1, 0.1, ParticleKind::fluid, 0, 1, 1000);
    particles.push(9.5, 0.1, ParticleKind::fluid, 0, 1, 1000);
    for (const auto& [x, z, kind, patch] : {std::tuple{-0.005, 0.1, ParticleKind::wall, 0},
                                            {-0.015, 0.1, ParticleKind::dummy, 0},
                                            {5.0, -0.005, ParticleKind::wall, 1}})
    {
        particles.push(x, z, kind, 0, 1, 1000);
        particles.patch.back() = patch;
    }
    return particles;
}

PistonWaveMaker maker(const std::string& text, const std::string& caseDir = ".")
{
    const Dictionary dict = Dictionary::readString(text, "constant/waveProperties/waveMaker");
    return PistonWaveMaker(dict, flume(), g, caseDir);
}

/// The FatalError message of `make` ("no error" when it throws none).
template <class Make> std::string errorOf(Make make)
{
    try
    {
        make();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "no error";
}

/// The message of the wave maker built from `text`.
std::string makerError(const std::string& text)
{
    return errorOf([&] { maker(text); });
}

std::string regular(scalar T, scalar d, const std::string& extra = "")
{
    return "patch paddle; type regular; height 0.04; period " + std::to_string(T) + "; depth " +
           std::to_string(d) + "; " + extra;
}

} // namespace

TEST(PistonWaveMaker, StrokeFromBieselsTransferFunction)
{
    // verification.md: (T, h, H/S).
    for (const auto& [T, d, ratio] : {std::tuple{0.8, 0.2, 1.3312},
                                      {0.87, 0.2, 1.2026},
                                      {1.0, 0.2, 1.0151},
                                      {1.1, 0.2, 0.9055},
                                      {1.0, 0.3, 1.2989}})
    {
        const PistonWaveMaker m = maker(regular(T, d));
        EXPECT_NEAR(0.04 / m.stroke(), ratio, 1e-4) << "T = " << T << ", h = " << d;
    }
    EXPECT_NEAR(maker(regular(0.87, 0.2)).stroke(), 0.04 / 1.2026, 1e-5); // 3.326 cm
}

TEST(PistonWaveMaker, RampsOverThreePeriodsByDefault)
{
    EXPECT_EQ(waveMakerRamp(-1, 2.61), 0);
    EXPECT_EQ(waveMakerRamp(0, 2.61), 0);
    EXPECT_NEAR(waveMakerRamp(1.305, 2.61), 0.5, 1e-14);
    EXPECT_EQ(waveMakerRamp(2.61, 2.61), 1);
    EXPECT_EQ(waveMakerRamp(5, 2.61), 1);
    EXPECT_EQ(waveMakerRamp(0, 0), 1);
    for (scalar t = 0; t < 2.6; t += 0.01)
    {
        EXPECT_LE(waveMakerRamp(t, 2.61), waveMakerRamp(t + 0.01, 2.61));
    }

    const scalar T = 0.87;
    const PistonWaveMaker m = maker(regular(T, 0.2));
    const scalar S = m.stroke();
    EXPECT_EQ(m.displacement(0), 0);
    // Ramped over 3 T, then the full sinusoid X = (S/2) sin(omega t).
    const scalar t1 = 1.25 * T;
    EXPECT_NEAR(m.displacement(t1), waveMakerRamp(t1, 3 * T) * 0.5 * S, 1e-12);
    EXPECT_LT(m.displacement(t1), 0.5 * S);
    EXPECT_NEAR(m.displacement(3.25 * T), 0.5 * S, 1e-12);
    EXPECT_NEAR(m.displacement(10.75 * T), -0.5 * S, 1e-12);
    // The paddle starts at rest: X ~ t^3 near 0.
    EXPECT_LT(std::abs(m.displacement(1e-3)), 1e-8 * S);

    const PistonWaveMaker noRamp = maker(regular(T, 0.2, "rampPeriods 0;"));
    EXPECT_NEAR(noRamp.displacement(0.25 * T), 0.5 * S, 1e-12);
    EXPECT_THROW(maker(regular(T, 0.2, "rampPeriods -1;")), FatalError);
}

TEST(PistonWaveMaker, GoringSolitaryPaddle)
{
    const scalar a = 0.03, d = 0.1;
    const PistonWaveMaker m = maker("patch paddle; type solitary; amplitude 0.03; depth 0.1;");
    const scalar total = std::sqrt(16 * a * d / 3); // Goring's total stroke, 0.1265 m
    EXPECT_NEAR(m.stroke(), total, 1e-3 * total);
    EXPECT_EQ(m.displacement(0), 0);
    scalar previous = 0;
    for (scalar t = 0.01; t < 3; t += 0.01)
    {
        const scalar X = m.displacement(t);
        EXPECT_GE(X, previous) << "t = " << t;
        previous = X;
    }
    EXPECT_NEAR(m.displacement(5), total, 2e-3 * total);
    EXPECT_NEAR(m.displacement(5), m.stroke(), 1e-6 * total);

    // dX/dt = c eta(X, t) / (d + eta): with the crest at x = c (t - t0), t0 = 4 / (K c).
    const scalar c = solitaryWaveCelerity(a, d, g);
    const scalar t0 = 4 / (std::sqrt(3 * a / (4 * d * d * d)) * c);
    for (scalar t : {0.2, 0.4, t0, 0.6, 0.8})
    {
        const scalar h = 1e-5;
        const scalar X = m.displacement(t);
        const scalar rate = (m.displacement(t + h) - m.displacement(t - h)) / (2 * h);
        // X is measured from X(0), 3.4e-4 S ahead of the paddle of the formula.
        const scalar expected = goringPaddleVelocity(X + m.displacement(0), t - t0, a, d, g);
        EXPECT_NEAR(rate, expected, 2e-3 * c * a / d) << "t = " << t;
    }
}

TEST(PistonWaveMaker, TimeSeriesInterpolatesLinearly)
{
    const PaddleTimeSeries series =
        PaddleTimeSeries::fromText("# time displacement\n0 0\n1 0.02  # ramp\n\n3 -0.02\n", "s");
    EXPECT_EQ(series.size(), 3u);
    EXPECT_DOUBLE_EQ(series(-1), 0);
    EXPECT_DOUBLE_EQ(series(0.5), 0.01);
    EXPECT_DOUBLE_EQ(series(2), 0);
    EXPECT_DOUBLE_EQ(series(2.5), -0.01);
    EXPECT_DOUBLE_EQ(series(10), -0.02); // held after the last row
    EXPECT_DOUBLE_EQ(series.stroke(), 0.04);

    const std::string dir = ::testing::TempDir() + "waveMakerSeries";
    std::filesystem::create_directories(dir + "/constant");
    std::ofstream(dir + "/constant/paddle.dat") << "0 0\n0.5 0.01\n";
    const PistonWaveMaker m =
        maker("patch paddle; type timeSeries; file \"constant/paddle.dat\";", dir);
    EXPECT_DOUBLE_EQ(m.displacement(0.25), 0.005);
    EXPECT_DOUBLE_EQ(m.stroke(), 0.01);
}

TEST(PistonWaveMaker, TimeSeriesErrorsNameTheFileAndLine)
{
    auto message = [](const std::string& text)
    { return errorOf([&] { PaddleTimeSeries::fromText(text, "paddle.dat"); }); };
    EXPECT_NE(message("0 0\n1 0.1\n1 0.2\n").find("paddle.dat:3: time 1 does not increase"),
              std::string::npos);
    EXPECT_NE(message("0 0\n1 x\n").find("paddle.dat:2: expected two numbers"), std::string::npos);
    EXPECT_NE(message("0 0 5\n1 0\n").find("paddle.dat:1: expected two numbers"),
              std::string::npos);
    EXPECT_NE(message("# only\n0 0\n").find("at least two rows"), std::string::npos);
    EXPECT_THROW(maker("patch paddle; type timeSeries; file \"/nonexistent/paddle.dat\";"),
                 FatalError);
    const std::string missing =
        makerError("patch paddle; type timeSeries; file \"/nonexistent/paddle.dat\";");
    EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;
    EXPECT_NE(missing.find("keyword 'file'"), std::string::npos) << missing;
}

TEST(PistonWaveMaker, UnknownPatchListsThePatches)
{
    const std::string patch =
        makerError("patch piston; type regular; height 0.04; period 1; depth 0.2;");
    EXPECT_NE(patch.find("keyword 'patch'"), std::string::npos) << patch;
    EXPECT_NE(patch.find("paddle"), std::string::npos) << patch;
    EXPECT_THROW(maker("patch paddle; type cnoidal;"), FatalError);
    EXPECT_THROW(maker("patch paddle; type regular; height 0; period 1; depth 0.2;"), FatalError);
    // A misspelt type is the error named, even where the patch is missing too.
    const std::string type = makerError("type reguler; height 0.04; period 1; depth 0.2;");
    EXPECT_NE(type.find("keyword 'type'"), std::string::npos) << type;
    EXPECT_NE(type.find("reguler"), std::string::npos) << type;
}

TEST(PistonWaveMaker, WarnsWhenTheDepthIsNotTheFluidColumnAtThePaddle)
{
    // A paddle row at x = -0.005 (z = 0.005 ... 0.395, normals +x) beside three fluid
    // columns 0.2 m deep (20 rows of dp = 0.01 m).
    ParticleSet particles;
    particles.patchNames = {"paddle"};
    for (int row = 0; row < 40; ++row)
    {
        particles.push(-0.005, 0.005 + 0.01 * row, ParticleKind::wall, 0, 0.1, 1000);
        particles.patch.back() = 0;
        particles.wallNormalX.back() = 1;
    }
    for (int column = 0; column < 3; ++column)
    {
        for (int row = 0; row < 20; ++row)
        {
            particles.push(0.005 + 0.01 * column, 0.005 + 0.01 * row, ParticleKind::fluid, 0, 0.1,
                           1000);
        }
    }
    const FluidColumn column = fluidColumnNextTo(particles, 0);
    EXPECT_NEAR(column.depth, 0.2, 1e-12);
    EXPECT_NEAR(column.spacing, 0.01, 1e-12);
    const auto warning = [&](scalar depth)
    {
        const Dictionary dict =
            Dictionary::readString("patch paddle; type regular; height 0.02; period 1; depth " +
                                       std::to_string(depth) + ";",
                                   "constant/waveProperties/waveMaker");
        return PistonWaveMaker(dict, particles, g, ".").depthWarning();
    };
    EXPECT_EQ(warning(0.2), "");
    EXPECT_EQ(warning(0.23), ""); // within two spacings and the wave's height
    const std::string deeper = warning(0.3);
    EXPECT_NE(deeper.find("depth 0.3 m"), std::string::npos) << deeper;
    EXPECT_NE(deeper.find("0.2 m"), std::string::npos) << deeper;
    // The two-particle paddle of flume() cannot tell its spacing: no warning.
    EXPECT_EQ(maker(regular(1.0, 0.5)).depthWarning(), "");
}

namespace
{
struct Step
{
    Dictionary kernel = Dictionary::readString("type hybrid;", "system/isphSchemes/kernel");
    Discretisation discretisation{kernel, 0.01};
    Domain domain{0.01, {-0.1, -0.1}, {10.1, 1}, false, false};
    ParticleSet particles = flume();
    NeighbourList list{domain, discretisation.table()};
    ParticleFields fields;
    Step()
    {
        list.build(particles);
        fields.resize(particles.size());
    }
};
} // namespace

TEST(PistonWaveMaker, MovesOnlyItsPatchAtTheMeanVelocityOfTheStep)
{
    Step s;
    for (scalar& u : s.particles.u)
    {
        u = 0.3;
    }
    const PistonWaveMaker m = maker(regular(0.87, 0.2, "rampPeriods 0;"));
    const scalar t = 0.1, dt = 2e-3;
    StepContext step{s.list, s.particles, s.fields, t, dt};
    PistonWaveMaker(Dictionary::readString(regular(0.87, 0.2, "rampPeriods 0;"), "w"), s.particles,
                    g, ".")
        .moveBoundaries(step);
    const scalar expected = (m.displacement(t + dt) - m.displacement(t)) / dt;
    EXPECT_DOUBLE_EQ(s.particles.u[2], expected);
    EXPECT_DOUBLE_EQ(s.particles.u[3], expected);
    EXPECT_EQ(s.particles.w[2], 0);
    EXPECT_EQ(s.particles.u[0], 0.3); // fluid
    EXPECT_EQ(s.particles.u[4], 0.3); // another wall
}

TEST(WaveAbsorber, DampsOnlyInsideItsZone)
{
    Step s;
    s.particles.push(8.0, 0.1, ParticleKind::fluid, 0, 1, 1000);  // at the zone's start
    s.particles.push(10.2, 0.1, ParticleKind::fluid, 0, 1, 1000); // beyond its end
    s.particles.push(9.5, -0.005, ParticleKind::wall, 0, 1, 1000);
    for (std::size_t i = 0; i < s.particles.size(); ++i)
    {
        s.particles.u[i] = 0.2;
        s.particles.w[i] = -0.1;
    }
    s.fields.resize(s.particles.size());
    const WaveAbsorber absorber(
        Dictionary::readString("start 8; end 10; strength 20;", "absorber"));
    EXPECT_EQ(absorber.rate(7.9), 0);
    EXPECT_EQ(absorber.rate(8), 0);
    EXPECT_DOUBLE_EQ(absorber.rate(9), 5);
    EXPECT_DOUBLE_EQ(absorber.rate(10), 20);
    EXPECT_DOUBLE_EQ(absorber.rate(11), 20);

    const scalar dt = 1e-3;
    StepContext step{s.list, s.particles, s.fields, 0.0, dt};
    WaveAbsorber(8, 10, 20).correctVelocity(step);
    const ParticleSet& p = s.particles;
    EXPECT_EQ(p.u[0], 0.2); // x = 0.1
    EXPECT_EQ(p.w[0], -0.1);
    EXPECT_EQ(p.u[5], 0.2);                                           // x = 8, the zone's start
    EXPECT_DOUBLE_EQ(p.u[1], 0.2 * std::exp(-20 * 0.75 * 0.75 * dt)); // x = 9.5
    EXPECT_DOUBLE_EQ(p.w[1], -0.1 * std::exp(-20 * 0.75 * 0.75 * dt));
    EXPECT_DOUBLE_EQ(p.u[6], 0.2 * std::exp(-20 * dt)); // beyond the end: full strength
    EXPECT_EQ(p.u[7], 0.2);                             // a wall particle in the zone
    EXPECT_EQ(p.u[2], 0.2);                             // the paddle

    EXPECT_THROW(WaveAbsorber(Dictionary::readString("start 8; end 8; strength 1;", "a")),
                 FatalError);
    EXPECT_THROW(WaveAbsorber(Dictionary::readString("start 8; end 9; strength -1;", "a")),
                 FatalError);
    // The zone must meet the domain x in [0, 10].
    const Dictionary beyond = Dictionary::readString("start 10; end 11; strength 1;", "a");
    const Dictionary before = Dictionary::readString("start -3; end 0; strength 1;", "a");
    const Dictionary inside = Dictionary::readString("start 9; end 10; strength 1;", "a");
    EXPECT_THROW(WaveAbsorber(beyond, 0, 10), FatalError);
    EXPECT_THROW(WaveAbsorber(before, 0, 10), FatalError);
    EXPECT_NO_THROW(WaveAbsorber(inside, 0, 10));
}
