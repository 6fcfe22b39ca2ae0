// surfaceElevation: the gauge reads the height of a block of lattice particles (top row dp/2
// below the surface) and follows a sloping surface; its file names the gauges.

#include "ISPH/functionObjects/SurfaceElevation.hpp"
#include "ISPH/functionObjects/Probes.hpp"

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
    EXPECT_NE(columns.find("z(x=0.5) [m]"), std::string::npos) << columns;
    EXPECT_EQ(line.substr(0, 4), "0.5 ");
}

// probes: in a 1 m x 0.3 m block with u = 0.1 + 0.2 x, w = -0.05 z m/s and the hydrostatic
// p = 1000 g (0.3 - z), the Shepard interpolation at points off the lattice, more than a
// support from the block's edges, reads each field to 1e-3 of its size there (a linear field
// is exact where the points' kernel moments vanish; off the lattice they nearly do); a point
// in the air reads NaN. The file names each point's columns.
TEST(Probes, ReadLinearFieldsAndNaNInTheAir)
{
    GaugeCase setup;
    const Case runCase(setup.dir.string());
    const word name = "probes";
    const Dictionary dict =
        Dictionary::readString("type probes; points ((0.503 0.117) (0.2 0.05) (0.5 0.5));",
                               "system/controlDict/functions/probes");
    Probes probes({name, dict, runCase, setup.phases, setup.discretisation, 0.0});
    ParticleSet particles = setup.water([](scalar) { return 0.3; });
    const scalar g = 9.81;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        particles.u[i] = 0.1 + 0.2 * particles.x[i];
        particles.w[i] = -0.05 * particles.z[i];
        particles.p[i] = 1000 * g * (0.3 - particles.z[i]);
    }
    for (const vector r : {vector{0.503, 0.117}, vector{0.2, 0.05}})
    {
        const Probes::Sample s = probes.sample(particles, r);
        EXPECT_NEAR(s.u, 0.1 + 0.2 * r.x, 1e-3 * (0.1 + 0.2 * r.x)) << r.x;
        EXPECT_NEAR(s.w, -0.05 * r.z, 1e-3 * 0.05 * r.z) << r.x;
        EXPECT_NEAR(s.p, 1000 * g * (0.3 - r.z), 1e-3 * 1000 * g * (0.3 - r.z)) << r.x;
    }
    EXPECT_TRUE(std::isnan(probes.sample(particles, {0.5, 0.5}).p));
    probes.write();
    std::ifstream in(setup.dir / "postProcessing/probes/0/probes.dat");
    std::string header, columns;
    std::getline(in, header);
    std::getline(in, columns);
    EXPECT_NE(columns.find("U_x(0.503 0.117) [m/s]"), std::string::npos) << columns;
    EXPECT_NE(columns.find("p(0.5 0.5) [Pa]"), std::string::npos) << columns;
}
