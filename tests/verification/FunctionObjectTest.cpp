// Function objects in a real run: the hydrostatic tank's `energy` (phaseTotals) writes
// postProcessing/energy/<startTime>/phaseTotals.dat, and a restarted run writes into the
// folder of its own start time, leaving the first run's record as it was.

#include "CaseMeasures.hpp"
#include "TutorialCase.hpp"

#include "ISPH/analysis/ParticleTracksRecord.hpp"
#include "ISPH/io/ParticleIO.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

using ISPH::testing::TutorialCase;

// Columns: time, then mass, momentum x and z, kinetic and potential energy of the water.
// The mass is conserved exactly (to 1e-12 relative); water at rest keeps its kinetic energy
// below 1e-6 of its potential energy (max |u| stays below 1.4e-3 m/s, the still-tank test);
// lines every executeInterval = 10 steps of 1e-3 s.
TEST(FunctionObjects, PhaseTotalsRecordsAndRestartsInANewStartTimeFolder)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    tutorial.set("system/controlDict", "endTime", "0.1");
    tutorial.set("system/controlDict", "writeInterval", "0.05");
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    tutorial.set("system/controlDict", "endTime", "0.2");
    std::rename(tutorial.path("log.ispHMudFoam").c_str(), tutorial.path("log.first").c_str());
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");

    const std::string first = tutorial.path("postProcessing/energy/0/phaseTotals.dat");
    const std::string second = tutorial.path("postProcessing/energy/0.1/phaseTotals.dat");
    EXPECT_NE(tutorial.text("postProcessing/energy/0/phaseTotals.dat").find("water:kinetic [J/m]"),
              std::string::npos);
    const auto before = ISPH::testing::readDataRows(first);
    const auto after = ISPH::testing::readDataRows(second);
    ASSERT_EQ(before.size(), 10u); // steps 10, 20, ..., 100
    ASSERT_EQ(after.size(), 10u);
    EXPECT_NEAR(before.front()[0], 0.01, 1e-9);
    EXPECT_NEAR(before.back()[0], 0.1, 1e-9);
    EXPECT_NEAR(after.front()[0], 0.11, 1e-9);
    EXPECT_NEAR(after.back()[0], 0.2, 1e-9);
    for (const auto* rows : {&before, &after})
    {
        for (const auto& row : *rows)
        {
            ASSERT_EQ(row.size(), 6u);
            EXPECT_NEAR(row[1], before.front()[1], 1e-12 * before.front()[1]);
            EXPECT_LT(row[4], 1e-6 * row[5]);
        }
    }
}

// particleTracks in a run of the hydrostatic tank (1e-3 s steps): records every 25 steps, the
// restart's in the folder of its start time; the record at 0.1 s holds every fluid particle at
// the position particles.vtp of that time holds; massTransport reads the record.
TEST(FunctionObjects, ParticleTracksRecordsTheRunAndRestarts)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    tutorial.set("system/controlDict", "endTime", "0.05");
    tutorial.set("system/controlDict", "writeInterval", "0.05");
    {
        std::string control = tutorial.text("system/controlDict");
        const std::size_t open = control.find('{', control.find("\nfunctions"));
        ASSERT_NE(open, std::string::npos);
        control.insert(open + 1,
                       "\n    tracks { type particleTracks; phase water; writeInterval 25; }\n");
        std::ofstream(tutorial.path("system/controlDict")) << control;
    }
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    tutorial.set("system/controlDict", "endTime", "0.1");
    std::rename(tutorial.path("log.ispHMudFoam").c_str(), tutorial.path("log.first").c_str());
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");

    EXPECT_NE(tutorial.text("postProcessing/tracks/0/particleTracks.dat").find("0 = water"),
              std::string::npos);
    EXPECT_NE(tutorial.text("postProcessing/tracks/0.05/particleTracks.dat").find("# time [s]"),
              std::string::npos);
    const ISPH::ParticleTracksRecord record(ISPH::findParticleTracks(tutorial.path()));
    ASSERT_EQ(record.times().size(), 4u); // steps 25, 50 and, restarted, 75, 100
    EXPECT_NEAR(record.times()[0], 0.025, 1e-9);
    EXPECT_NEAR(record.times()[3], 0.1, 1e-9);
    const ISPH::TrackSnapshot last = record.snapshot(3);
    const ISPH::ParticleSet particles = ISPH::readParticles(tutorial.path("0.1/particles.vtp"));
    std::unordered_map<ISPH::label, std::size_t> fluid;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ISPH::ParticleKind::fluid)
        {
            fluid.emplace(particles.id[i], i);
        }
    }
    ASSERT_EQ(last.size(), fluid.size());
    for (std::size_t k = 0; k < last.size(); ++k)
    {
        const auto match = fluid.find(last.id[k]);
        ASSERT_NE(match, fluid.end()) << "id " << last.id[k];
        EXPECT_NEAR(last.x[k], particles.x[match->second], 1e-8);
        EXPECT_NEAR(last.z[k], particles.z[match->second], 1e-8);
    }
    // Still water: the drift over 0.025 s -> 0.1 s (three "periods" of 0.025 s) is tiny.
    EXPECT_EQ(tutorial.run("massTransport", "-case '" + tutorial.path() + "' -T 0.025"), 0)
        << tutorial.log("massTransport");
    EXPECT_NE(tutorial.log("massTransport").find("3 periods"), std::string::npos)
        << tutorial.log("massTransport");
    EXPECT_NE(tutorial.log("massTransport").find("postProcessing/tracks"), std::string::npos);
}

// Still water over Bingham mud (paper section 6.2, Table 1), Hu & Adams' interface treatment,
// implicit viscosity, 2 s (2000 steps) at dp = 0.01 m. The aim is half of the paper's
// "after modification" errors: free surface 1.65e-4 m, interface 2e-5 m, densities 0.35% (water)
// and 0.065% (mud), each checked at every line of stillStateErrors.dat. Measured at 1.9 s: 5.4e-5
// m, 6.1e-6 m, 0.035% and 0.020% with the paper's P = 0 on the surface particles, whose centres
// lie dp/2 below the free surface, so that the water column was dp/2 short and the bed pressure
// 2.2% low (rho_w g dp / 2 = 49 Pa of 2137 Pa; the paper's 0.01%). With the default half-spacing
// surface pressure (session 17): 9.3e-6 m, 1.0e-5 m, 0.007% and 0.030%, and the bed pressure
// +0.064% to +0.068% over the 2 s, checked at 0.1%. With `interfaceTreatment modified` the
// interface error is 2.5e-5 m at 4 s, four times Hu & Adams' (README "Water over mud").
TEST(FunctionObjects, StillWaterOverMudStaysWithinHalfThePaperErrorsAndLayeredHydrostatic)
{
    TutorialCase tutorial("waveMud/stillWaterMud");
    tutorial.set("system/controlDict", "endTime", "2");
    tutorial.set("system/controlDict", "writeInterval", "1");
    ASSERT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    ASSERT_EQ(tutorial.run("ispHMudFoam"), 0) << tutorial.log("ispHMudFoam");
    const auto rows =
        ISPH::testing::readDataRows(tutorial.path("postProcessing/still/0/stillStateErrors.dat"));
    ASSERT_EQ(rows.size(), 40u); // every 50 steps of 1e-3 s
    for (const auto& row : rows)
    {
        ASSERT_EQ(row.size(), 7u);
        EXPECT_LT(row[1], 1.65e-4) << "free surface at t = " << row[0];
        EXPECT_LT(row[2], 2e-5) << "interface at t = " << row[0];
        EXPECT_LT(row[4], 0.35) << "water density at t = " << row[0];
        EXPECT_LT(row[5], 0.065) << "mud density at t = " << row[0];
        EXPECT_LT(std::abs(row[6]), 0.1) << "bed pressure at t = " << row[0];
    }
    // Two-fluid hydrostatics at t = 2 s: the least-squares slope dp/dz of each layer's
    // interior (more than 3 dp from the walls, the interface and the surface) is -rho g of
    // that layer, so it changes at the interface by the density ratio 1.24.
    const ISPH::ParticleSet particles = ISPH::readParticles(tutorial.path("2/particles.vtp"));
    const double dp = 0.01, g = 9.81;
    auto slope = [&](double zLow, double zHigh)
    {
        double n = 0, sz = 0, sp = 0, szz = 0, szp = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const double x = particles.x[i], z = particles.z[i];
            if (particles.kind[i] == ISPH::ParticleKind::fluid && x > 3 * dp && x < 1 - 3 * dp &&
                z > zLow && z < zHigh)
            {
                n += 1;
                sz += z;
                sp += particles.p[i];
                szz += z * z;
                szp += z * particles.p[i];
            }
        }
        return (n * szp - sz * sp) / (n * szz - sz * sz);
    };
    const double water = slope(0.1 + 3 * dp, 0.2 - 3 * dp);
    const double mud = slope(3 * dp, 0.1 - 3 * dp);
    EXPECT_NEAR(water / (-1000 * g), 1.0, 5e-3); // measured 1.00004
    EXPECT_NEAR(mud / (-1240 * g), 1.0, 5e-3);   // measured 0.9987
    EXPECT_NEAR(mud / water, 1.24, 1.24 * 5e-3); // measured 1.2384
}
