// particleSnapshot on a tiny two-phase case (time folders 0.5 and 1 written with
// writeParticles): a valid PNG of the requested width per time folder (the latest by default,
// both with -time), and a clear error for a field the file lacks or a case without particles.

#include "ISPH/analysis/ParticleSnapshot.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/ParticleIO.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

fs::path writeTinyCase()
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_snapshot_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "constant");
    std::ofstream(dir / "constant/transportProperties")
        << "phases (water mud); water { rho 1000; nu 1e-6; } mud { rho 1300; nu 1e-2; }\n";
    for (const scalar t : {0.5, 1.0})
    {
        ParticleSet particles;
        for (int i = 0; i < 40; ++i)
        {
            for (int j = 0; j < 10; ++j)
            {
                const bool mud = j < 4;
                particles.push(0.01 * i + 0.005, 0.01 * j + 0.005, ParticleKind::fluid, mud, 0.1,
                               mud ? 1300 : 1000);
                particles.u.back() = 0.1 * t * j;
                particles.p.back() = 9.81 * 1000 * (0.1 - 0.01 * j);
            }
            particles.push(0.01 * i + 0.005, -0.005, ParticleKind::wall, 1, 0.1, 1300);
        }
        fs::create_directories(dir / timeName(t, 6));
        writeParticles((dir / timeName(t, 6) / "particles.vtp").string(), particles, t);
    }
    return dir;
}

// The PNG signature and the IHDR width and height (big-endian) of a file.
bool readPng(const fs::path& path, unsigned& width, unsigned& height)
{
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
        bytes.compare(12, 4, "IHDR") != 0)
    {
        return false;
    }
    auto word = [&](std::size_t at)
    {
        unsigned value = 0;
        for (std::size_t k = 0; k < 4; ++k)
        {
            value = value << 8 | static_cast<unsigned char>(bytes[at + k]);
        }
        return value;
    };
    width = word(16);
    height = word(20);
    return true;
}

} // namespace

TEST(ParticleSnapshot, WritesAPngPerTimeAndRefusesAMissingField)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    {
        GTEST_SKIP() << "gnuplot is not installed (./Allwmake installs gnuplot-nox)";
    }
    const fs::path dir = writeTinyCase();
    ParticleSnapshotOptions o;
    o.caseDir = dir.string();
    o.width = 640;
    const ParticleSnapshotResult latest = runParticleSnapshot(o);
    ASSERT_EQ(latest.images.size(), 1u);
    EXPECT_EQ(latest.images[0], (dir / "postProcessing/particleSnapshot/1/phase.png").string());
    EXPECT_EQ(latest.particles, 440u);
    unsigned width = 0, height = 0;
    ASSERT_TRUE(readPng(latest.images[0], width, height));
    EXPECT_EQ(width, 640u);
    EXPECT_GT(height, 100u);
    EXPECT_GT(fs::file_size(latest.images[0]), 2000u); // more than a blank frame
    // The key names the phases of transportProperties.
    std::ifstream script(dir / "postProcessing/particleSnapshot/1/phase.gp");
    const std::string text((std::istreambuf_iterator<char>(script)),
                           std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("'mud' 1"), std::string::npos) << text;

    o.field = "U";
    o.times = parseTimeRange("0:1");
    const ParticleSnapshotResult both = runParticleSnapshot(o);
    ASSERT_EQ(both.images.size(), 2u);
    EXPECT_TRUE(readPng(both.images[0], width, height));
    EXPECT_TRUE(fs::exists(dir / "postProcessing/particleSnapshot/0.5/U.png"));
    o.latestTime = true;
    EXPECT_EQ(runParticleSnapshot(o).images.size(), 1u);

    o.field = "mu"; // not written without a rheology
    try
    {
        runParticleSnapshot(o);
        ADD_FAILURE() << "a missing field was drawn";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find("no field 'mu'"), std::string::npos)
            << error.what();
    }
    o.field = "p";
    o.times = parseTimeRange("2:3");
    EXPECT_THROW(runParticleSnapshot(o), FatalError); // no time folder in the range
    fs::remove_all(dir);
}
