// particleTracks: records the fluid particles of the chosen phases (not the walls, not the
// other phases) as rows `time id phase x z`, which ParticleTracksRecord reads back; its
// writeInterval sets the steps between records; an unknown phase is an error.

#include "ISPH/functionObjects/ParticleTracks.hpp"
#include "ISPH/analysis/ParticleTracksRecord.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

struct TracksCase
{
    fs::path dir = fs::temp_directory_path() / ("isph_tracks_" + std::to_string(::getpid()));
    Dictionary kernelDict = Dictionary::readString("type hybrid;", "system/isphSchemes/kernel");
    Discretisation discretisation{kernelDict, 0.01};
    Dictionary transport = Dictionary::readString(
        "phases (water mud); water { rho 1000; nu 1e-6; } mud { rho 1300; nu 1e-2; }", "transport");
    Phases phases{transport};
    ParticleFields fields;

    TracksCase()
    {
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        std::ofstream(dir / "system/controlDict") << "endTime 1; deltaT 1e-3; writeInterval 1;";
    }
    ~TracksCase() { fs::remove_all(dir); }

    // 10 water particles over 6 mud particles, and a wall particle of each phase.
    ParticleSet particles(scalar shift) const
    {
        ParticleSet set;
        for (int i = 0; i < 16; ++i)
        {
            const bool mud = i < 6;
            set.push(0.01 * i + shift, mud ? 0.005 : 0.015, ParticleKind::fluid, mud ? 1 : 0, 0.1,
                     mud ? 1300 : 1000);
            set.id.back() = 100 + i;
        }
        set.push(-0.01, 0, ParticleKind::wall, 1, 0.1, 1300);
        set.id.back() = 7;
        set.push(-0.02, 0, ParticleKind::wall, 0, 0.1, 1000);
        set.id.back() = 8;
        return set;
    }
};

} // namespace

TEST(ParticleTracks, RecordsTheChosenPhaseAndReadsBack)
{
    TracksCase setup;
    const Case runCase(setup.dir.string());
    const Dictionary dict = Dictionary::readString(
        "type particleTracks; phase mud; writeInterval 20;", "system/controlDict/mudTracks");
    const word name = "mudTracks";
    {
        ParticleTracks tracks({name, dict, runCase, setup.phases, setup.discretisation, 0.0});
        EXPECT_EQ(tracks.executeInterval(), 20);
        EXPECT_TRUE(tracks.records(1));
        EXPECT_FALSE(tracks.records(0));
        for (const scalar t : {0.02, 0.04, 0.06})
        {
            const ParticleSet set = setup.particles(t);
            tracks.execute({set, setup.fields, setup.phases, {0, -9.81}, t});
        }
        tracks.write();
    }
    const std::string file = (setup.dir / "postProcessing/mudTracks/0/particleTracks.dat").string();
    std::ifstream in(file);
    std::string line1, line2;
    std::getline(in, line1);
    std::getline(in, line2);
    EXPECT_NE(line1.find("1 = mud"), std::string::npos) << line1;
    EXPECT_NE(line1.find("0 = water (not recorded)"), std::string::npos) << line1;
    EXPECT_EQ(line2, "# time [s]  id [-]  phase [-]  x [m]  z [m]");

    const ParticleTracksRecord record(findParticleTracks(setup.dir.string()));
    ASSERT_EQ(record.times().size(), 3u);
    EXPECT_DOUBLE_EQ(record.times()[1], 0.04);
    const TrackSnapshot s = record.snapshot(2);
    ASSERT_EQ(s.size(), 6u); // the mud's fluid particles only
    for (std::size_t k = 0; k < s.size(); ++k)
    {
        EXPECT_EQ(s.id[k], label(100 + k));
        EXPECT_EQ(s.phase[k], 1);
        EXPECT_NEAR(s.x[k], 0.01 * k + 0.06, 1e-12);
        EXPECT_NEAR(s.z[k], 0.005, 1e-12);
    }
}

TEST(ParticleTracks, UnknownPhaseAndTwoIntervalsAreErrors)
{
    TracksCase setup;
    const Case runCase(setup.dir.string());
    const word name = "tracks";
    for (const char* text : {"type particleTracks; phase sand;",
                             "type particleTracks; writeInterval 5; executeInterval 5;",
                             "type particleTracks; writeInterval 0;"})
    {
        const Dictionary dict = Dictionary::readString(text, "system/controlDict/tracks");
        EXPECT_THROW(ParticleTracks({name, dict, runCase, setup.phases, setup.discretisation, 0.0}),
                     FatalError)
            << text;
    }
    // No phase: every phase.
    const Dictionary all = Dictionary::readString("type particleTracks;", "system/controlDict/t");
    ParticleTracks tracks({name, all, runCase, setup.phases, setup.discretisation, 0.0});
    EXPECT_TRUE(tracks.records(0));
    EXPECT_TRUE(tracks.records(1));
    EXPECT_EQ(tracks.executeInterval(), 1);
}

TEST(ParticleTracks, MalformedRowsAndMissingRecordsAreNamed)
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_tracksbad_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    EXPECT_EQ(findParticleTracks(dir.string()), ""); // none: the caller falls back
    EXPECT_THROW(findParticleTracks(dir.string(), "mudTracks"), FatalError);
    fs::create_directories(dir / "postProcessing/mudTracks/0");
    std::ofstream(dir / "postProcessing/mudTracks/0/particleTracks.dat")
        << "# header\n0.1 5 1 0.2 0.3\n0.1 6 1 0.2\n";
    try
    {
        ParticleTracksRecord record((dir / "postProcessing/mudTracks").string());
        ADD_FAILURE() << "a row of four numbers was read";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find("particleTracks.dat:3"), std::string::npos)
            << error.what();
    }
    fs::remove_all(dir);
}
