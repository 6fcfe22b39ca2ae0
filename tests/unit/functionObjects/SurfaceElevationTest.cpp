// surfaceElevation: the gauge reads the height of a block of lattice particles (top row dp/2
// below the surface) and follows a sloping surface; its file names the gauges.

#include "ISPH/functionObjects/SurfaceElevation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

struct GaugeCase
{
    fs::path dir = fs::temp_directory_path() / ("isph_gauges_" + std::to_string(::getpid()));
    scalar dp = 0.01;
    Dictionary kernelDict = Dictionary::readString("type hybrid;", "system/isphSchemes/kernel");
    Discretisation discretisation{kernelDict, dp};
    Dictionary transport =
        Dictionary::readString("phases (water); water { rho 1000; nu 1e-6; }", "transport");
    Phases phases{transport};

    GaugeCase()
    {
        fs::create_directories(dir / "system");
        std::ofstream(dir / "system/controlDict") << "endTime 1; deltaT 1e-3; writeInterval 1;";
    }
    ~GaugeCase() { fs::remove_all(dir); }

    /// Columns of lattice particles over 0 <= x <= 1 whose surface is at height(x): the
    /// cells of size dp below it.
    template <class Height> ParticleSet water(Height height) const
    {
        ParticleSet particles;
        const scalar rho = 1000;
        for (int a = 0; a < 100; ++a)
        {
            const scalar x = (a + 0.5) * dp;
            for (int b = 0; (b + 1) * dp <= height(x) + 1e-12; ++b)
            {
                particles.push(x, (b + 0.5) * dp, ParticleKind::fluid, 0,
                               rho / discretisation.sigma0(), rho);
            }
        }
        return particles;
    }
};

} // namespace

// A flat surface at 0.2 m is read within 0.1 dp (measured: 0.062 dp low; the fraction C of
// the hybrid kernel is 1/2 slightly below the cell edge). A surface of slope 0.1 built from
// whole cells (each column's height rounded down to a multiple of dp, so the staircase lies
// dp/2 below the line on average) is read within 0.15 dp of that mean (measured 0.08 dp),
// and its slope within 10%.
TEST(SurfaceElevation, ReadsFlatAndSlopingSurfaces)
{
    GaugeCase setup;
    const Case runCase(setup.dir.string());
    const Dictionary dict = Dictionary::readString("type surfaceElevation; x (0.3 0.5 0.7);",
                                                   "system/controlDict/gauges");
    const word name = "gauges";
    SurfaceElevation gauges({name, dict, runCase, setup.phases, setup.discretisation, 0.0});

    const ParticleSet flat = setup.water([](scalar) { return 0.2; });
    for (const scalar x : {0.3, 0.5, 0.7})
    {
        EXPECT_NEAR(gauges.elevation(flat, x), 0.2, 0.1 * setup.dp) << "x = " << x;
    }
    EXPECT_TRUE(std::isnan(gauges.elevation(flat, 1.5))); // no water there

    const ParticleSet sloping = setup.water([](scalar x) { return 0.15 + 0.1 * x; });
    const scalar left = gauges.elevation(sloping, 0.3);
    const scalar right = gauges.elevation(sloping, 0.7);
    EXPECT_NEAR(left, 0.18 - 0.5 * setup.dp, 0.15 * setup.dp);
    EXPECT_NEAR(right, 0.22 - 0.5 * setup.dp, 0.15 * setup.dp);
    EXPECT_NEAR((right - left) / 0.4, 0.1, 0.01);

    gauges.execute({flat, ParticleFields{}, setup.phases, {0, -9.81}, 0.5});
    gauges.write();
    std::ifstream in(setup.dir / "postProcessing/gauges/0/surfaceElevation.dat");
    std::string header, columns, line;
    std::getline(in, header);
    std::getline(in, columns);
    std::getline(in, line);
    EXPECT_NE(columns.find("eta(x=0.5) [m]"), std::string::npos) << columns;
    EXPECT_EQ(line.substr(0, 4), "0.5 ");
}
