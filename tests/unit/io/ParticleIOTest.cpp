// VTK round trip: what writeParticles writes, readParticles gives back exactly.

#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/AtomicFile.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{
fs::path freshDirectory(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("isph_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

ParticleSet randomParticles(std::size_t n)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<scalar> uniform(-1, 1);
    ParticleSet particles;
    for (std::size_t i = 0; i < n; ++i)
    {
        particles.push(uniform(random), uniform(random), static_cast<ParticleKind>(i % 3),
                       static_cast<std::uint8_t>(i % 2), 0.1 + uniform(random),
                       1000 + uniform(random));
        particles.u[i] = uniform(random);
        particles.w[i] = uniform(random);
        particles.p[i] = 1e4 * uniform(random);
        particles.wallNormalX[i] = uniform(random);
        particles.wallNormalZ[i] = uniform(random);
        particles.wallDistance[i] = uniform(random);
        particles.id[i] = static_cast<label>(1000000007LL * i);
    }
    return particles;
}
} // namespace

TEST(ParticleIO, RoundTripGivesIdenticalArrays)
{
    const fs::path dir = freshDirectory("roundtrip");
    const ParticleSet written = randomParticles(1000);
    const std::string path = (dir / "particles.vtp").string();
    writeParticles(path, written, 0.25);
    const ParticleSet read = readParticles(path);
    ASSERT_EQ(read.size(), written.size());
    for (const auto& field : ParticleSet::scalarFields())
    {
        EXPECT_EQ(read.*field.field, written.*field.field) << "array " << field.name;
    }
    EXPECT_EQ(read.phase, written.phase);
    EXPECT_EQ(read.kind, written.kind);
    EXPECT_EQ(read.id, written.id);
    // Nothing but the file itself is left in the folder (the temporary was renamed).
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    fs::remove_all(dir);
}

TEST(ParticleIO, FileIsCompressedAppendedBinaryWithNamedArrays)
{
    const fs::path dir = freshDirectory("format");
    writeParticles((dir / "particles.vtp").string(), randomParticles(10), 0);
    std::ifstream in(dir / "particles.vtp", std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    for (const char* name :
         {"U", "p", "rho", "mass", "phase", "kind", "id", "wallNormal", "wallDistance"})
    {
        EXPECT_NE(text.find("Name=\"" + std::string(name) + "\""), std::string::npos) << name;
    }
    fs::remove_all(dir);
}

TEST(ParticleIO, MissingOrCorruptFileIsAClearError)
{
    const fs::path dir = freshDirectory("corrupt");
    EXPECT_THROW(readParticles((dir / "none.vtp").string()), FatalError);
    writeTextAtomically((dir / "bad.vtp").string(), "this is not VTK");
    try
    {
        readParticles((dir / "bad.vtp").string());
        FAIL() << "expected an error";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find("bad.vtp"), std::string::npos);
    }
    fs::remove_all(dir);
}

TEST(ParticleIO, FailedWriteKeepsThePreviousFile)
{
    const fs::path dir = freshDirectory("atomic");
    const std::string path = (dir / "file.txt").string();
    writeTextAtomically(path, "old");
    EXPECT_THROW(writeAtomically(path,
                                 [](const std::string& tmp)
                                 {
                                     std::ofstream(tmp) << "half";
                                     throw FatalError("interrupted");
                                 }),
                 FatalError);
    std::ifstream in(path);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    fs::remove_all(dir);
}

TEST(ParticleIO, CollectionListsTimeFoldersInOrder)
{
    const fs::path dir = freshDirectory("pvd");
    for (const char* t : {"0", "0.5", "0.05", "1"})
    {
        fs::create_directories(dir / t);
        writeParticles((dir / t / "particles.vtp").string(), randomParticles(3), std::stod(t));
    }
    fs::create_directories(dir / "constant");
    writeCollection(dir.string());
    std::ifstream in(dir / "particles.pvd");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto a = text.find("file=\"0/particles.vtp\"");
    const auto b = text.find("file=\"0.05/particles.vtp\"");
    const auto c = text.find("file=\"0.5/particles.vtp\"");
    const auto d = text.find("file=\"1/particles.vtp\"");
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(d, std::string::npos);
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
    EXPECT_LT(c, d);
    EXPECT_EQ(text.find("constant"), std::string::npos);
    fs::remove_all(dir);
}
