// VTK round trip: what writeParticles writes, readParticles gives back exactly; files from
// before patches existed, and bad or missing files.

#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/AtomicFile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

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
        // Fluid (kind 0) has no patch; the boundary particles cycle through the three walls.
        particles.patch[i] =
            i % 3 == 0 ? ParticleSet::noPatch : static_cast<std::int32_t>((i / 3) % 3);
    }
    particles.patchNames = {"tank", "piston", "bed"};
    return particles;
}

/// A particles.vtp as written before patches existed (no `patch` array, no `patchNames`
/// field data): one fluid particle and one wall particle, ASCII.
const char* const fileWithoutPatches = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <FieldData>
      <DataArray type="Float64" Name="TimeValue" NumberOfTuples="1" format="ascii">0.5</DataArray>
    </FieldData>
    <Piece NumberOfPoints="2" NumberOfVerts="2" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">
      <PointData>
        <DataArray type="Float64" Name="U" NumberOfComponents="3" format="ascii">1 0 2 0 0 0</DataArray>
        <DataArray type="Float64" Name="p" format="ascii">100 200</DataArray>
        <DataArray type="Float64" Name="rho" format="ascii">1000 1000</DataArray>
        <DataArray type="Float64" Name="mass" format="ascii">0.1 0.1</DataArray>
        <DataArray type="Float64" Name="wallNormal" NumberOfComponents="3" format="ascii">0 0 0 0 0 1</DataArray>
        <DataArray type="Float64" Name="wallDistance" format="ascii">0 0.005</DataArray>
        <DataArray type="UInt8" Name="phase" format="ascii">0 0</DataArray>
        <DataArray type="UInt8" Name="kind" format="ascii">0 1</DataArray>
        <DataArray type="Int64" Name="id" format="ascii">0 1</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">0.1 0 0.2 0.3 0 -0.005</DataArray>
      </Points>
      <Verts>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">1 2</DataArray>
      </Verts>
    </Piece>
  </PolyData>
</VTKFile>
)";
} // namespace

class ParticleIOEncoding : public ::testing::TestWithParam<ParticleFileEncoding>
{
};

INSTANTIATE_TEST_SUITE_P(
    ParticleIO, ParticleIOEncoding,
    ::testing::Values(ParticleFileEncoding::inlineBase64, ParticleFileEncoding::appendedRaw),
    [](const auto& info)
    { return info.param == ParticleFileEncoding::inlineBase64 ? "inlineBase64" : "appendedRaw"; });

// Both the files the suite writes (inline base64) and those it wrote before (appended raw)
// read back exactly.
TEST_P(ParticleIOEncoding, RoundTripGivesIdenticalArrays)
{
    const fs::path dir = freshDirectory("roundtrip");
    const ParticleSet written = randomParticles(1000);
    const std::string path = (dir / "particles.vtp").string();
    writeParticles(path, written, 0.25, {}, 0, GetParam());
    const ParticleSet read = readParticles(path);
    ASSERT_EQ(read.size(), written.size());
    for (const auto& field : ParticleSet::scalarFields())
    {
        EXPECT_EQ(read.*field.field, written.*field.field) << "array " << field.name;
    }
    EXPECT_EQ(read.phase, written.phase);
    EXPECT_EQ(read.kind, written.kind);
    EXPECT_EQ(read.id, written.id);
    EXPECT_EQ(read.patch, written.patch);
    EXPECT_EQ(read.patchNames, written.patchNames);
    // Nothing but the file itself is left in the folder (the temporary was renamed).
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    fs::remove_all(dir);
}

// The file is XML throughout (no raw bytes after it), so that every XML parser reads it: the
// VTK of ParaView 5.11-5.12.0 with expat >= 2.6 could not read appended raw data.
TEST(ParticleIO, FileIsXmlWithCompressedInlineArraysAndNamedArrays)
{
    const fs::path dir = freshDirectory("format");
    writeParticles((dir / "particles.vtp").string(), randomParticles(10), 0);
    std::ifstream in(dir / "particles.vtp", std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
    EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
    EXPECT_TRUE(std::all_of(text.begin(), text.end(),
                            [](char c) { return c == '\n' || (c >= ' ' && c < 127); }))
        << "a byte that is not printable ASCII";
    for (const char* name :
         {"U", "p", "rho", "mass", "phase", "kind", "id", "wallNormal", "wallDistance"})
    {
        EXPECT_NE(text.find("Name=\"" + std::string(name) + "\""), std::string::npos) << name;
    }
    EXPECT_NE(text.find("type=\"Int32\" Name=\"patch\""), std::string::npos);
    // The names are field data (one set for the file), beside TimeValue.
    const auto fieldData = text.find("<FieldData>");
    const auto names = text.find("type=\"String\" Name=\"patchNames\"");
    ASSERT_NE(fieldData, std::string::npos);
    ASSERT_NE(names, std::string::npos);
    EXPECT_LT(fieldData, names);
    EXPECT_LT(names, text.find("</FieldData>"));
    fs::remove_all(dir);
}

// Particles without walls (no patch names, every patch noPatch) read back the same.
TEST(ParticleIO, RoundTripWithoutPatches)
{
    const fs::path dir = freshDirectory("nopatches");
    ParticleSet written = randomParticles(20);
    written.patchNames.clear();
    std::fill(written.patch.begin(), written.patch.end(), ParticleSet::noPatch);
    const std::string path = (dir / "particles.vtp").string();
    writeParticles(path, written, 0);
    const ParticleSet read = readParticles(path);
    EXPECT_EQ(read.patch, written.patch);
    EXPECT_TRUE(read.patchNames.empty());
    fs::remove_all(dir);
}

// A file from before patches existed reads without error: patch noPatch for every particle,
// no patch names, and the other arrays as written.
TEST(ParticleIO, FileWithoutPatchesReadsWithNoPatch)
{
    const fs::path dir = freshDirectory("oldfile");
    const std::string path = (dir / "particles.vtp").string();
    writeTextAtomically(path, fileWithoutPatches);
    scalar time = -1;
    const ParticleSet read = readParticles(path, &time);
    EXPECT_EQ(time, 0.5);
    ASSERT_EQ(read.size(), 2u);
    EXPECT_EQ(read.patch, (std::vector<std::int32_t>{ParticleSet::noPatch, ParticleSet::noPatch}));
    EXPECT_TRUE(read.patchNames.empty());
    EXPECT_EQ(read.kind, (std::vector<ParticleKind>{ParticleKind::fluid, ParticleKind::wall}));
    EXPECT_EQ(read.x, (std::vector<scalar>{0.1, 0.3}));
    EXPECT_EQ(read.wallDistance, (std::vector<scalar>{0, 0.005}));
    fs::remove_all(dir);
}

// A patch index beyond patchNames is a FatalError naming the file, the particle id and the
// valid patches.
TEST(ParticleIO, PatchOutsideThePatchNamesIsAClearError)
{
    const fs::path dir = freshDirectory("badpatch");
    ParticleSet written = randomParticles(10);
    written.patch[4] = 3; // patchNames holds 3 names: 0 to 2
    const std::string path = (dir / "particles.vtp").string();
    writeParticles(path, written, 0);
    try
    {
        readParticles(path);
        FAIL() << "expected an error";
    }
    catch (const FatalError& error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("particle id " + std::to_string(written.id[4]) + " has patch 3"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("-1 (no patch), 0 (tank), 1 (piston), 2 (bed)"), std::string::npos)
            << message;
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

// Particle files read from two threads at once (the benchmarks evaluate their runs in
// parallel): each read gives its own result, a good file its particles and a bad one its own
// error, and VTK prints nothing. VTK's output window is global; two reads that both swapped
// it had left a destroyed one installed (heap corruption in speedVsError --jobs 2).
TEST(ParticleIO, ReadsFromTwoThreadsAtOnceEachGiveTheirOwnResult)
{
    const fs::path dir = freshDirectory("threads");
    const std::string good = (dir / "good.vtp").string();
    const std::string bad = (dir / "bad.vtp").string();
    writeParticles(good, randomParticles(200), 0.5);
    writeTextAtomically(bad, "this is not VTK");
    ::testing::internal::CaptureStderr();
    std::atomic<int> wrong{0};
    const auto reader = [&](bool even)
    {
        for (int k = 0; k < 60; ++k)
        {
            const bool readGood = (k % 2 == 0) == even;
            try
            {
                const ParticleSet particles = readParticles(readGood ? good : bad);
                wrong += readGood && particles.size() == 200 ? 0 : 1;
            }
            catch (const FatalError& error)
            {
                const std::string text = error.what();
                wrong += !readGood && text.find("bad.vtp") != std::string::npos ? 0 : 1;
            }
        }
    };
    std::thread first(reader, true), second(reader, false);
    first.join();
    second.join();
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    fs::remove_all(dir);
}

// A truncated or corrupted particles.vtp is one clear error naming the file, and none of
// VTK's own messages reach stderr. A corrupted block header of the appended data (VTK trusts
// its block count and would allocate without bound) is refused before VTK reads it. A damaged
// file that VTK still reads must give back the particles as written.
TEST_P(ParticleIOEncoding, TruncatedOrCorruptedFileIsOneClearError)
{
    const fs::path dir = freshDirectory("damaged");
    const std::string good = (dir / "good.vtp").string();
    const ParticleSet particles = randomParticles(400);
    const bool raw = GetParam() == ParticleFileEncoding::appendedRaw;
    writeParticles(good, particles, 0.5, {}, 0, GetParam());
    std::ifstream in(good, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Where the data starts: the appended data, or the first inline array's text.
    const std::size_t data = raw ? bytes.find('_', bytes.find("<AppendedData")) + 1
                                 : bytes.find('>', bytes.find("format=\"binary\"")) + 1;
    ASSERT_GT(data, 100u);
    ASSERT_LT(data + 1000, bytes.size());

    std::vector<std::pair<std::string, std::string>> damaged; // what, content
    for (const std::size_t length : {std::size_t{40}, data / 2, data - 5, data + 3, data + 30})
    {
        damaged.emplace_back("truncated to " + std::to_string(length), bytes.substr(0, length));
    }
    for (int tenth = 1; tenth < 10; ++tenth)
    {
        const std::size_t length = data + (bytes.size() - 40 - data) * tenth / 10;
        damaged.emplace_back("truncated to " + std::to_string(length), bytes.substr(0, length));
    }
    for (int step = 0; step < 12; ++step)
    {
        // 8 bytes overwritten, from the first block header to the end of the data.
        const std::size_t offset = data + (bytes.size() - 40 - data) * step / 12;
        std::string content = bytes;
        std::fill_n(content.begin() + static_cast<std::ptrdiff_t>(offset), 8, '\x55');
        damaged.emplace_back("8 bytes at " + std::to_string(offset), content);
    }
    // The block count of the first array (TimeValue) as large as the header allows (in base64,
    // "/////w" is the four bytes 0xff).
    std::string hugeCount = bytes;
    if (raw)
    {
        std::fill_n(hugeCount.begin() + static_cast<std::ptrdiff_t>(data), 4, '\xff');
    }
    else
    {
        hugeCount.replace(data, 6, "/////w");
    }
    damaged.emplace_back("block count 2^32-1", hugeCount);

    int refused = 0;
    const std::string path = (dir / "damaged.vtp").string();
    for (const auto& [what, content] : damaged)
    {
        std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
        ::testing::internal::CaptureStderr();
        try
        {
            const ParticleSet read = readParticles(path);
            EXPECT_EQ(read.x, particles.x) << what;
            EXPECT_EQ(read.p, particles.p) << what;
            EXPECT_EQ(read.id, particles.id) << what;
        }
        catch (const FatalError& error)
        {
            ++refused;
            const std::string message = error.what();
            EXPECT_NE(message.find(path), std::string::npos) << what << ": " << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << what << ": " << message;
        }
        EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << what;
    }
    EXPECT_GE(refused, static_cast<int>(damaged.size()) - 2);
    fs::remove_all(dir);
}

namespace
{
/// The bytes of the file at `path`.
std::string fileBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}

/// The line (from 1) of position `at` of `text`, as a string.
std::string lineAt(const std::string& text, std::size_t at)
{
    return std::to_string(
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// A particles.vtp of 20 random particles with appended raw data, in the fresh directory `name`.
struct AppendedFile
{
    fs::path dir;
    std::string path;
    std::string bytes;
};

AppendedFile appendedFile(const std::string& name)
{
    AppendedFile file{freshDirectory(name), "", ""};
    file.path = (file.dir / "particles.vtp").string();
    writeParticles(file.path, randomParticles(20), 0.5, {}, 0, ParticleFileEncoding::appendedRaw);
    file.bytes = fileBytes(file.path);
    return file;
}

/// Where the n-th (from 0) `offset="` at or after `from` is, and its value's [start, end).
struct OffsetAttribute
{
    std::size_t at = std::string::npos, start = std::string::npos, end = std::string::npos;
};

OffsetAttribute offsetAttribute(const std::string& bytes, std::size_t from, int n = 0)
{
    OffsetAttribute offset;
    offset.at = bytes.find("offset=\"", from);
    for (int k = 0; k < n && offset.at != std::string::npos; ++k)
    {
        offset.at = bytes.find("offset=\"", offset.at + 1);
    }
    if (offset.at != std::string::npos)
    {
        offset.start = offset.at + std::string("offset=\"").size();
        offset.end = bytes.find('"', offset.start);
    }
    return offset;
}

/// Writes `damaged` to `path` and expects readParticles to refuse it with a message holding
/// `expected`, VTK silent.
void expectRefused(const std::string& path, const std::string& damaged, const std::string& expected,
                   const std::string& what)
{
    std::ofstream(path, std::ios::binary | std::ios::trunc) << damaged;
    ::testing::internal::CaptureStderr();
    try
    {
        readParticles(path);
        ADD_FAILURE() << what << " accepted";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << what;
}
} // namespace

// A points array without NumberOfComponents="3" (found by fuzzParticleFile: VTK 9.1 reads it
// into a float array of one component and leaks it) is refused before VTK reads the file,
// naming the file and the line, in either encoding.
TEST_P(ParticleIOEncoding, PointsWithoutThreeComponentsAreRefusedNamingTheLine)
{
    const fs::path dir = freshDirectory("pointComponents");
    const std::string path = (dir / "particles.vtp").string();
    writeParticles(path, randomParticles(20), 0.5, {}, 0, GetParam());
    const std::string bytes = fileBytes(path);
    const std::size_t points = bytes.find("<Points>");
    ASSERT_NE(points, std::string::npos);
    const std::size_t components = bytes.find("NumberOfComponents=\"3\"", points);
    ASSERT_NE(components, std::string::npos);
    for (const std::string replacement : {"NumberOfComponents=\"1\"", "ubmeNrOfComponents=\"3\""})
    {
        std::string damaged = bytes;
        damaged.replace(components, replacement.size(), replacement);
        expectRefused(path, damaged, path + ":" + lineAt(bytes, components) + ": the Points array",
                      replacement);
    }
    fs::remove_all(dir);
}

// VTK's XML reader takes every element nested in FieldData (PointData, CellData) for an array:
// one of another name and without a type attribute made it dereference a null array (found by
// fuzzParticleFile). Such an element is refused, naming the file, the line and the element.
TEST_P(ParticleIOEncoding, UnknownElementInsideFieldDataIsRefusedNamingTheLine)
{
    const fs::path dir = freshDirectory("fieldDataElement");
    const std::string path = (dir / "particles.vtp").string();
    writeParticles(path, randomParticles(20), 0.5, {}, 0, GetParam());
    const std::string bytes = fileBytes(path);
    for (const std::string container : {"<FieldData>", "<PointData>"})
    {
        const std::size_t opening = bytes.find(container);
        ASSERT_NE(opening, std::string::npos) << container;
        const std::size_t element = bytes.find("<DataArray type=", opening);
        ASSERT_NE(element, std::string::npos) << container;
        std::string damaged = bytes;
        damaged.replace(element, std::string("<DataArray type=").size(), "<DataArryya tpe=");
        expectRefused(path, damaged,
                      path + ":" + lineAt(bytes, element) +
                          ": truncated or corrupted: an element <DataArryya> inside <" +
                          container.substr(1),
                      container + " with <DataArryya>");
    }
    fs::remove_all(dir);
}

// An appended array pointing at another array's block: VTK 9.1 read a String array from an
// Int64 block and crashed (found by fuzzParticleFile). Refused, naming the file and the line.
TEST(ParticleIO, AppendedArraySharingAnotherArraysDataIsRefusedNamingTheLine)
{
    const AppendedFile file = appendedFile("sharedOffset");
    // The second array's offset replaced by the first one's ("0"), padded to its length.
    const OffsetAttribute second = offsetAttribute(file.bytes, 0, 1);
    ASSERT_NE(second.at, std::string::npos);
    std::string damaged = file.bytes;
    damaged.replace(second.start, second.end - second.start,
                    "0" + std::string(second.end - second.start - 1, ' '));
    expectRefused(file.path, damaged,
                  file.path + ":" + lineAt(file.bytes, second.at) +
                      ": truncated or corrupted: the appended data of array '",
                  "an array sharing another array's data");
    fs::remove_all(file.dir);
}

// An appended array whose offset points into the middle of another array's block, where the
// bytes read as a valid header for its own size: VTK would take another array's bytes for this
// one's (no valid file has blocks that overlap). Refused, naming the file, the line and both
// arrays.
TEST(ParticleIO, AppendedOffsetIntoAnotherArraysBlockIsRefusedNamingBothArrays)
{
    const AppendedFile file = appendedFile("offsetInsideBlock");
    const std::string& bytes = file.bytes;
    const std::string& path = file.path;
    ASSERT_NE(bytes.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    const std::size_t headerSize =
        bytes.find("header_type=\"UInt64\"") != std::string::npos ? 8 : 4;
    const std::size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
    const auto header = [&](std::size_t at)
    {
        std::uint64_t value = 0;
        std::memcpy(&value, bytes.data() + data + at, headerSize);
        return value;
    };
    const auto offsetOf = [&](const std::string& name)
    {
        const OffsetAttribute offset = offsetAttribute(bytes, bytes.find("Name=\"" + name + "\""));
        return std::make_pair(offset.start, offset.end);
    };
    // TimeValue (one Float64) is read from inside the compressed data of p (20 Float64), where
    // the header of one compressed block of 8 bytes is written.
    const auto [timeStart, timeEnd] = offsetOf("TimeValue");
    const auto [pStart, pEnd] = offsetOf("p");
    const std::string pOffset = bytes.substr(pStart, pEnd - pStart);
    const std::size_t pBlock = std::stoul(pOffset);
    ASSERT_EQ(header(pBlock), 1u); // one compressed block, stored in header(pBlock + 3 h) bytes
    const std::uint64_t pExtent = 4 * headerSize + header(pBlock + 3 * headerSize);
    const std::size_t inside = pBlock + 4 * headerSize + 8;
    ASSERT_LT(inside + 4 * headerSize, pBlock + pExtent);
    std::string damaged = bytes;
    const std::uint64_t fake[4] = {1, 8, 8, 8};
    for (int k = 0; k < 4; ++k)
    {
        damaged.replace(data + inside + k * headerSize, headerSize,
                        std::string(reinterpret_cast<const char*>(&fake[k]), headerSize));
    }
    damaged.replace(timeStart, timeEnd - timeStart, std::to_string(inside));
    const std::size_t pressureElement = damaged.rfind('<', damaged.find("Name=\"p\""));
    expectRefused(path, damaged,
                  path + ":" + lineAt(damaged, pressureElement) +
                      ": truncated or corrupted: the appended data of array 'p' (offset " +
                      pOffset + ", " + std::to_string(pExtent) +
                      " bytes) overlap those of array 'TimeValue' (offset " +
                      std::to_string(inside) + ")",
                  "an offset into another array's block");
    fs::remove_all(file.dir);
}

TEST(ParticleIO, AppendedOffsetThatIsNotAWholeNumberIsRefusedNamingTheLine)
{
    const AppendedFile file = appendedFile("offsetNotANumber");
    // The third array's offset given a letter after its first digit, as the fuzzer's "1S0".
    const OffsetAttribute third = offsetAttribute(file.bytes, 0, 2);
    ASSERT_NE(third.at, std::string::npos);
    std::string damaged = file.bytes;
    damaged[third.start + 1] = 'S';
    expectRefused(file.path, damaged,
                  file.path + ":" + lineAt(file.bytes, third.at) +
                      ": truncated or corrupted: the offset \"",
                  "an offset that is not a whole number");
    fs::remove_all(file.dir);
}

// The appended data start at the '_' right after the <AppendedData> tag. Without it VTK
// scans on for the first '_' and reads its block headers from wherever that leaves it (with
// none in the file, fuzzParticleFile's input made it allocate 7.8 GB); with a '_' later in the
// data it would read every array shifted. Both are refused, naming the line of the tag.
TEST(ParticleIO, AppendedDataWithoutItsStartMarkerIsRefusedNamingTheLine)
{
    const AppendedFile file = appendedFile("appendedMarker");
    const std::size_t tag = file.bytes.find("<AppendedData");
    ASSERT_NE(tag, std::string::npos);
    const std::size_t marker = file.bytes.find('_', tag);
    ASSERT_NE(marker, std::string::npos);
    const std::string expected = file.path + ":" + lineAt(file.bytes, tag) +
                                 ": truncated or corrupted: the <AppendedData> element does not "
                                 "start with the '_' that marks the start of its data";
    std::string withoutMarker = file.bytes;
    withoutMarker.erase(marker, 1);
    expectRefused(file.path, withoutMarker, expected, "no '_' before the appended data");
    std::string markerLater = file.bytes;
    markerLater.replace(marker, 1, " ");
    markerLater.insert(marker + 40, "_");
    expectRefused(file.path, markerLater, expected, "the '_' inside the appended data");
    fs::remove_all(file.dir);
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
