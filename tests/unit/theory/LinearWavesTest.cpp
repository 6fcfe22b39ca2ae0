// The linear dispersion relation and Biesel's piston transfer function against the table of the
// verification notes (g = 9.81 m/s^2), and the solver's deep- and shallow-water limits.

#include "ISPH/theory/LinearWaves.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

using namespace ISPH;

namespace
{

const scalar g = 9.81;

struct WaveRow
{
    scalar T;
    scalar h;
    scalar k;
    scalar L;
    scalar c;
    scalar heightToStroke;
};

const WaveRow table[] = {{0.8, 0.2, 7.0762, 0.8879, 1.1099, 1.3312},
                         {0.87, 0.2, 6.2626, 1.0033, 1.1532, 1.2026},
                         {1.0, 0.2, 5.1826, 1.2124, 1.2124, 1.0151},
                         {1.1, 0.2, 4.5886, 1.3693, 1.2448, 0.9055},
                         {1.0, 0.3, 4.5764, 1.3729, 1.3729, 1.2989}};

} // namespace

// k, L, c and H/S for each (T, h) of the table, 2e-4 relative (the table has 5 digits).
TEST(TheoryLinearWaves, TableOfWavesAndPistonTransferTo2e4Relative)
{
    const scalar tolerance = 2e-4;
    for (const auto& row : table)
    {
        const scalar k = waveNumber(2 * pi / row.T, row.h, g);
        EXPECT_NEAR(k, row.k, tolerance * row.k) << "k at T = " << row.T << ", h = " << row.h;
        EXPECT_NEAR(wavelength(row.T, row.h, g), row.L, tolerance * row.L)
            << "L at T = " << row.T << ", h = " << row.h;
        EXPECT_NEAR(waveCelerity(row.T, row.h, g), row.c, tolerance * row.c)
            << "c at T = " << row.T << ", h = " << row.h;
        EXPECT_NEAR(pistonHeightToStroke(k, row.h), row.heightToStroke,
                    tolerance * row.heightToStroke)
            << "H/S at T = " << row.T << ", h = " << row.h;
    }
}

// omega^2 = g k tanh(kh) to 1e-13 relative for omega^2 h / g from 1e-10 to 1e6 (shallow to
// deep water).
TEST(TheoryLinearWaves, DispersionResidualTo1e13OverAllDepths)
{
    const scalar omega = 2 * pi;
    for (scalar y = 1e-10; y <= 1e6; y *= 10)
    {
        const scalar h = y * g / (omega * omega);
        const scalar k = waveNumber(omega, h, g);
        EXPECT_NEAR(g * k * std::tanh(k * h), omega * omega, 1e-13 * omega * omega)
            << "dispersion residual at omega^2 h / g = " << y;
    }
}

// Deep water (kh = 100): k = omega^2 / g and H/S = 2 to 1e-12; shallow water (kh = 2e-4):
// k = omega / sqrt(g h) and H/S = kh to 1e-7 relative (the corrections are about (kh)^2 / 6).
TEST(TheoryLinearWaves, DeepAndShallowWaterLimits)
{
    const scalar omega = 2 * pi;
    const scalar deepK = omega * omega / g;
    const scalar deepH = 100 / deepK;
    EXPECT_NEAR(waveNumber(omega, deepH, g), deepK, 1e-12 * deepK) << "deep-water k";
    EXPECT_NEAR(pistonHeightToStroke(deepK, deepH), 2, 1e-12) << "deep-water H/S";
    const scalar shallowOmega = 2 * pi / 100;
    const scalar shallowH = 1e-4;
    const scalar shallowK = shallowOmega / std::sqrt(g * shallowH);
    EXPECT_NEAR(waveNumber(shallowOmega, shallowH, g), shallowK, 1e-7 * shallowK)
        << "shallow-water k";
    EXPECT_NEAR(pistonHeightToStroke(shallowK, shallowH), shallowK * shallowH,
                1e-7 * shallowK * shallowH)
        << "shallow-water H/S";
    // c_g: half the phase speed in deep water, the phase speed sqrt(g h) in shallow water.
    EXPECT_NEAR(groupVelocity(omega, deepK, deepH), 0.5 * omega / deepK, 1e-12 * omega / deepK)
        << "deep-water c_g";
    EXPECT_NEAR(groupVelocity(shallowOmega, shallowK, shallowH), std::sqrt(g * shallowH),
                1e-7 * std::sqrt(g * shallowH))
        << "shallow-water c_g";
    EXPECT_THROW(waveNumber(omega, 0, g), FatalError);
}
