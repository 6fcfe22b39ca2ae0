// Incident/reflected separation (analysis/Reflection.hpp) on synthetic records: an incident
// wave of height H_I and a reflected one of K_r H_I with an arbitrary phase, both with the
// linear wave number of the sinusoidalWave tutorial (T = 0.87 s, d = 0.2 m), plus noise on
// every sample. Two gauges (Goda & Suzuki) and three (Mansard & Funke) recover K_r; a standing
// wave gives 1, a progressive one 0; gauges half a wavelength apart are refused; waveProbes
// -reflection reads the gauges of a case and writes reflection.dat.

#include "ISPH/analysis/Reflection.hpp"
#include "ISPH/analysis/WaveProbesCase.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/theory/LinearWaves.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

const scalar T = 0.87, depth = 0.2, HI = 0.04, omega = 2 * pi / T;
const scalar k = waveNumber(omega, depth, 9.81);

scalar eta(scalar x, scalar t, scalar Kr, scalar phaseR)
{
    return 0.2 + 0.5 * HI * std::cos(k * x - omega * t + 0.3) +
           0.5 * Kr * HI * std::cos(k * x + omega * t + phaseR);
}

// 10 periods sampled every 0.01 s with Gaussian noise of `noise` m.
WaveSeparation separate(const std::vector<scalar>& x, scalar Kr, scalar phaseR, scalar noise,
                        unsigned seed)
{
    std::mt19937 random(seed);
    std::normal_distribution<scalar> error(0, noise);
    std::vector<std::complex<scalar>> Z;
    for (const scalar xg : x)
    {
        std::vector<scalar> t, e;
        for (scalar time = 5; time <= 5 + 10 * T; time += 0.01)
        {
            t.push_back(time);
            e.push_back(eta(xg, time, Kr, phaseR) + error(random));
        }
        Z.push_back(firstHarmonicAmplitude(t, e, omega));
    }
    return separateIncidentReflected(x, Z, k);
}

} // namespace

TEST(Reflection, GodaSuzukiRecoversKnownReflectionWithNoise)
{
    // Noise of 1 mm on a 4 cm wave (2.5 %): K_r within 0.01 for several reflected phases.
    for (const scalar Kr : {0.05, 0.2, 0.5})
    {
        for (const scalar phase : {0.0, 1.3, 2.9, 4.4})
        {
            const WaveSeparation s = separate({8.0, 8.25}, Kr, phase, 1e-3, 7);
            EXPECT_NEAR(s.Kr, Kr, 0.01) << "K_r " << Kr << ", phase " << phase;
            EXPECT_NEAR(s.incidentHeight, HI, 0.02 * HI);
            EXPECT_NEAR(s.conditioning, 1 - std::abs(std::cos(k * 0.25)), 1e-12);
        }
    }
}

TEST(Reflection, MansardFunkeThreeGaugesRecoverReflection)
{
    const WaveSeparation s = separate({8.0, 8.1, 8.25}, 0.15, 2.0, 1e-3, 11);
    EXPECT_NEAR(s.Kr, 0.15, 0.01);
    EXPECT_NEAR(s.incidentHeight, HI, 0.02 * HI);
    EXPECT_GT(s.residual, 0); // noise leaves a misfit with three gauges
    EXPECT_LT(s.residual, 0.05 * HI);
}

// Both waves decaying at k_i = 0.36 1/m (the sinusoidal wave's numerical damping) about the
// gauges' mean x: with k_i given, K_r there is recovered; without it the incident wave's decay
// across the 0.25 m reads as an extra reflection of about (1 - e^{-0.09}) / 2 = 0.043.
TEST(Reflection, DampedWavesNeedTheirDamping)
{
    const scalar ki = 0.36, Kr = 0.1;
    const std::vector<scalar> x = {2.0, 2.25};
    const scalar xm = 2.125;
    std::vector<std::complex<scalar>> Z;
    for (const scalar xg : x)
    {
        std::vector<scalar> t, e;
        for (scalar time = 5; time <= 5 + 10 * T; time += 0.01)
        {
            t.push_back(time);
            e.push_back(0.5 * HI * std::exp(-ki * (xg - xm)) * std::cos(k * xg - omega * time) +
                        0.5 * Kr * HI * std::exp(ki * (xg - xm)) *
                            std::cos(k * xg + omega * time + 0.4));
        }
        Z.push_back(firstHarmonicAmplitude(t, e, omega));
    }
    const WaveSeparation damped = separateIncidentReflected(x, Z, k, ki);
    EXPECT_NEAR(damped.Kr, Kr, 2e-3);
    EXPECT_NEAR(damped.reference, xm, 1e-12);
    const WaveSeparation plain = separateIncidentReflected(x, Z, k);
    EXPECT_GT(std::abs(plain.Kr - Kr), 0.02); // the bias the damping removes
    EXPECT_THROW(separateIncidentReflected(x, Z, k, -0.1), FatalError);
}

TEST(Reflection, StandingAndProgressiveWaves)
{
    EXPECT_NEAR(separate({3.0, 3.3}, 1.0, 0.7, 0, 1).Kr, 1.0, 1e-6);
    EXPECT_LT(separate({3.0, 3.3}, 0.0, 0.0, 0, 1).Kr, 1e-6);
}

TEST(Reflection, RefusesGaugesHalfAWavelengthApart)
{
    const scalar L = 2 * pi / k;
    EXPECT_THROW(separate({4.0, 4.0 + 0.5 * L}, 0.1, 0, 0, 1), FatalError);
    EXPECT_THROW(separate({4.0, 4.0 + 0.02 * L}, 0.1, 0, 0, 1), FatalError);
    EXPECT_THROW(separate({4.0}, 0.1, 0, 0, 1), FatalError);
}

TEST(Reflection, WaveProbesSeparatesTheCaseGauges)
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_reflection_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "postProcessing/gauges/0");
    fs::create_directories(dir / "constant");
    std::ofstream(dir / "constant/waveProperties")
        << "waveMaker { patch paddle; type regular; height 0.04; period 0.87; depth 0.2; }\n";
    {
        std::ofstream out(dir / "postProcessing/gauges/0/surfaceElevation.dat");
        out.precision(10);
        const std::vector<scalar> x = {2.0, 8.0, 8.25};
        out << "# surfaceElevation: height z of the free surface at each gauge\n"
            << "# time [s]  eta(x=2) [m]  eta(x=8) [m]  eta(x=8.25) [m]\n";
        std::mt19937 random(3);
        std::normal_distribution<scalar> noise(0, 5e-4);
        for (scalar t = 0; t <= 20; t += 0.01)
        {
            out << t;
            for (const scalar xg : x)
            {
                out << ' ' << eta(xg, t, 0.08, 1.0) + noise(random);
            }
            out << '\n';
        }
    }
    WaveProbesOptions o;
    o.caseDir = dir.string();
    o.reflectionGauges = {8.0, 8.25};
    const WaveProbesResult r = runWaveProbes(o);
    ASSERT_TRUE(r.reflection);
    EXPECT_NEAR(r.separation.Kr, 0.08, 0.01);
    EXPECT_NEAR(r.separation.k, k, 1e-9);
    EXPECT_TRUE(fs::exists(dir / "postProcessing/waveProbes/reflection.dat"));

    o.reflectionGauges = {8.0, 8.5}; // 8.5 was not recorded
    EXPECT_THROW(runWaveProbes(o), FatalError);
    fs::remove(dir / "constant/waveProperties");
    o.reflectionGauges = {8.0, 8.25}; // no depth, no -depth
    EXPECT_THROW(runWaveProbes(o), FatalError);
    o.depth = 0.2;
    EXPECT_NEAR(runWaveProbes(o).separation.Kr, 0.08, 0.01);
    fs::remove_all(dir);
}
