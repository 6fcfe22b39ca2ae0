// The case directory: controlDict's time control, time-folder names and listing, opening a
// case, choosing the start folder, constant/g and constant/domain.

#include "../dictionary/DictionaryTestSupport.hpp"

#include "ISPH/case/Case.hpp"
#include "ISPH/case/Domain.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::TemporaryDirectory;
namespace fs = std::filesystem;

namespace
{

const std::string controlDictText = "application     ispHMudFoam;\n"       // 1
                                    "startFrom       latestTime;\n"        // 2
                                    "startTime       0;\n"                 // 3
                                    "endTime         1;\n"                 // 4
                                    "deltaT          1e-3;\n"              // 5
                                    "writeControl    adjustableRunTime;\n" // 6
                                    "writeInterval   0.1;\n";              // 7

/// `base` with the line starting with `keyword` replaced by `keyword value;` (appended when
/// there is none).
std::string controlDictWith(const std::string& keyword, const std::string& value,
                            const std::string& base = controlDictText)
{
    const std::string key = keyword + " ";
    std::string text;
    std::size_t start = 0;
    bool replaced = false;
    while (start < base.size())
    {
        const std::size_t end = base.find('\n', start);
        const std::string line = base.substr(start, end - start);
        if (line.compare(0, key.size(), key) == 0)
        {
            text += keyword + " " + value + ";\n";
            replaced = true;
        }
        else
        {
            text += line + "\n";
        }
        start = end + 1;
    }
    if (!replaced)
    {
        text += keyword + " " + value + ";\n";
    }
    return text;
}

std::string timeControlError(const std::string& text)
{
    return fatalMessage([&]
                        { TimeControl::read(Dictionary::readString(text, "system/controlDict")); });
}

/// A case directory with system/controlDict and time folders (each with particles.vtp
/// unless listed in `withoutFile`).
void makeCase(const TemporaryDirectory& dir, const std::string& controlDict,
              const std::vector<std::string>& times,
              const std::vector<std::string>& withoutFile = {})
{
    dir.write("system/controlDict", controlDict);
    for (const auto& t : times)
    {
        dir.write(t + "/particles.vtp", "stand-in");
    }
    for (const auto& t : withoutFile)
    {
        fs::create_directories(dir.path() / t);
    }
}

std::vector<std::string> names(const std::vector<TimeFolder>& folders)
{
    std::vector<std::string> result;
    for (const auto& folder : folders)
    {
        result.push_back(folder.name);
    }
    return result;
}

} // namespace

// ---- TimeControl -------------------------------------------------------------------------

// Every keyword as written (exact), timePrecision 6 by default.
TEST(CaseTimeControl, ReadsTheKeywords)
{
    const TimeControl t = TimeControl::read(
        Dictionary::readString(controlDictWith("timePrecision", "8"), "system/controlDict"));
    EXPECT_EQ(t.application, "ispHMudFoam");
    EXPECT_EQ(t.startFrom, "latestTime");
    EXPECT_EQ(t.startTime, 0);
    EXPECT_EQ(t.endTime, 1);
    EXPECT_EQ(t.deltaT, 1e-3);
    EXPECT_EQ(t.writeControl, "adjustableRunTime");
    EXPECT_EQ(t.writeInterval, 0.1);
    EXPECT_EQ(t.timePrecision, 8);
    EXPECT_EQ(TimeControl::read(Dictionary::readString(controlDictText, "system/controlDict"))
                  .timePrecision,
              6);
}

// endTime equal to or before startTime: error at system/controlDict:4 naming 'endTime'.
TEST(CaseTimeControl, EndTimeNotAfterStartTimeIsAnError)
{
    for (const char* endTime : {"0", "-0.5"})
    {
        const std::string message = timeControlError(controlDictWith("endTime", endTime));
        EXPECT_TRUE(contains(message, "system/controlDict:4: keyword 'endTime'")) << endTime;
        EXPECT_TRUE(contains(message, "must be larger than startTime")) << endTime;
    }
    const std::string later = timeControlError(controlDictWith("startTime", "2"));
    EXPECT_TRUE(contains(later, "system/controlDict:4: keyword 'endTime'"));
}

// deltaT 0 or negative: error at system/controlDict:5 naming 'deltaT'.
TEST(CaseTimeControl, NonPositiveDeltaTIsAnError)
{
    for (const char* deltaT : {"0", "-1e-3"})
    {
        const std::string message = timeControlError(controlDictWith("deltaT", deltaT));
        EXPECT_TRUE(contains(message, "system/controlDict:5: keyword 'deltaT': must be positive"))
            << deltaT;
    }
}

// writeControl not one of timeStep runTime adjustableRunTime: error at line 6 listing them.
TEST(CaseTimeControl, UnknownWriteControlIsAnError)
{
    const std::string message = timeControlError(controlDictWith("writeControl", "everyStep"));
    EXPECT_TRUE(contains(message, "system/controlDict:6: keyword 'writeControl'"));
    EXPECT_TRUE(contains(message, "timeStep runTime adjustableRunTime"));
}

// writeControl timeStep with writeInterval 2.5: error at line 7; 10 is accepted; 0 is refused.
TEST(CaseTimeControl, TimeStepNeedsAWholeWriteInterval)
{
    const std::string timeStep = controlDictWith("writeControl", "timeStep");
    const std::string message = timeControlError(controlDictWith("writeInterval", "2.5", timeStep));
    EXPECT_TRUE(contains(message, "system/controlDict:7: keyword 'writeInterval'"));
    EXPECT_TRUE(contains(message, "whole number of steps"));

    const std::string whole = controlDictWith("writeInterval", "10", timeStep);
    EXPECT_EQ(TimeControl::read(Dictionary::readString(whole, "system/controlDict")).writeInterval,
              10);
    EXPECT_TRUE(contains(timeControlError(controlDictWith("writeInterval", "0")),
                         "system/controlDict:7: keyword 'writeInterval': must be positive"));
}

// timePrecision outside 1..17 and a missing endTime are errors naming the keyword.
TEST(CaseTimeControl, OtherBadEntriesNameTheKeyword)
{
    EXPECT_TRUE(contains(timeControlError(controlDictWith("timePrecision", "0")),
                         "system/controlDict:8: keyword 'timePrecision'"));
    EXPECT_TRUE(contains(timeControlError(controlDictWith("timePrecision", "18")),
                         "keyword 'timePrecision'"));
    EXPECT_TRUE(contains(timeControlError(controlDictWith("startFrom", "firstTime")),
                         "system/controlDict:2: keyword 'startFrom'"));
    EXPECT_TRUE(
        contains(timeControlError("deltaT 1; writeInterval 1;\n"), "keyword 'endTime' not found"));
}

// ---- time folders ------------------------------------------------------------------------

// OpenFOAM-style names with 6 significant digits: "0", "0.05", "1", "1e-05", "12.5" (exact
// strings); round-off below the precision does not show; -0 and 1e-16 give "0".
TEST(TimeFolders, TimeNameFormatting)
{
    EXPECT_EQ(timeName(0, 6), "0");
    EXPECT_EQ(timeName(0.05, 6), "0.05");
    EXPECT_EQ(timeName(1, 6), "1");
    EXPECT_EQ(timeName(1e-5, 6), "1e-05");
    EXPECT_EQ(timeName(12.5, 6), "12.5");
    EXPECT_EQ(timeName(0.1 + 0.2, 6), "0.3");
    EXPECT_EQ(timeName(-0.0, 6), "0");
    EXPECT_EQ(timeName(1e-16, 6), "0");
    EXPECT_EQ(timeName(1.23456789, 3), "1.23");
    EXPECT_EQ(timeName(123456789, 6), "1.23457e+08");
}

// Numeric folders sorted by value (0 < 1e-05 < 0.05 < 0.5 < 2 < 10), whatever the string
// order; non-numeric folders and plain files are ignored; values exact.
TEST(TimeFolders, ListSortsNumericallyAndIgnoresOtherEntries)
{
    TemporaryDirectory dir;
    for (const char* name :
         {"10", "0.5", "2", "0", "0.05", "1e-05", "constant", "system", "1abc", "0.5.1", "-"})
    {
        fs::create_directories(dir.path() / name);
    }
    dir.write("3", "a file named like a time");
    const auto folders = listTimeFolders(dir.path().string());
    EXPECT_EQ(names(folders), (std::vector<std::string>{"0", "1e-05", "0.05", "0.5", "2", "10"}));
    ASSERT_EQ(folders.size(), 6u);
    EXPECT_EQ(folders[1].value, 1e-5);
    EXPECT_EQ(folders[3].value, 0.5);
    EXPECT_EQ(folders[5].value, 10);
}

// Names strtod reads but that are no times ("nan", "inf", "infinity", hex) are not listed.
TEST(TimeFolders, NonDecimalNamesAreNoTimes)
{
    TemporaryDirectory dir;
    for (const char* name : {"nan", "inf", "infinity", "0x10", "1"})
    {
        fs::create_directories(dir.path() / name);
    }
    EXPECT_EQ(names(listTimeFolders(dir.path().string())), (std::vector<std::string>{"1"}));
}

// With a file name: only the folders that hold it; a missing case directory lists nothing.
TEST(TimeFolders, WithFileSkipsFoldersWithoutIt)
{
    TemporaryDirectory dir;
    dir.write("0/particles.vtp", "x");
    dir.write("0.1/other.txt", "x");
    dir.write("0.2/particles.vtp", "x");
    fs::create_directories(dir.path() / "0.3");
    EXPECT_EQ(names(listTimeFolders(dir.path().string(), "particles.vtp")),
              (std::vector<std::string>{"0", "0.2"}));
    EXPECT_EQ(names(listTimeFolders(dir.path().string())),
              (std::vector<std::string>{"0", "0.1", "0.2", "0.3"}));
    EXPECT_TRUE(listTimeFolders((dir.path() / "absent").string()).empty());
}

// ---- Case --------------------------------------------------------------------------------

// A missing path and a plain file are no case: FatalError naming the path.
TEST(Case, NonDirectoryIsAnError)
{
    TemporaryDirectory dir;
    const std::string file = dir.write("notACase", "text");
    const std::string missing = (dir.path() / "missing").string();
    EXPECT_TRUE(contains(fatalMessage([&] { Case c(file); }), file));
    EXPECT_TRUE(
        contains(fatalMessage([&] { Case c(missing); }), "'" + missing + "' does not exist"));
}

// A directory without system/controlDict: FatalError naming the missing file.
TEST(Case, DirectoryWithoutControlDictIsAnError)
{
    TemporaryDirectory dir;
    fs::create_directories(dir.path() / "system");
    const std::string message = fatalMessage([&] { Case c(dir.path().string()); });
    EXPECT_TRUE(contains(message, "is not a case directory"));
    EXPECT_TRUE(contains(message, (dir.path() / "system/controlDict").string()));
}

// A bad controlDict in a case: the message names <root>/system/controlDict and the line.
TEST(Case, BadControlDictNamesTheFile)
{
    TemporaryDirectory dir;
    makeCase(dir, controlDictWith("deltaT", "-1"), {});
    const std::string message = fatalMessage([&] { Case c(dir.path().string()); });
    EXPECT_TRUE(
        contains(message, (dir.path() / "system/controlDict").string() + ":5: keyword 'deltaT'"));
}

// Paths in the case are <root>/<relative>; a missing dictionary is an error naming it.
TEST(Case, PathsAndMissingDictionaries)
{
    TemporaryDirectory dir;
    makeCase(dir, controlDictText, {});
    const Case runCase(dir.path().string());
    EXPECT_EQ(runCase.path("constant/g"), (dir.path() / "constant/g").string());
    EXPECT_TRUE(runCase.exists("system/controlDict"));
    EXPECT_FALSE(runCase.exists("constant/g"));
    EXPECT_TRUE(contains(fatalMessage([&] { runCase.readDict("constant/g"); }),
                         "cannot find " + (dir.path() / "constant/g").string()));
    EXPECT_EQ(runCase.time().endTime, 1);
    EXPECT_EQ(runCase.timeName(0.1), "0.1");
}

// latestTime: the folder of largest value holding particles.vtp ("1", not "2" that lacks
// it, not "0.5" that sorts last as a string).
TEST(Case, StartFolderLatestTime)
{
    TemporaryDirectory dir;
    makeCase(dir, controlDictText, {"0", "1", "0.5"}, {"2"});
    const Case runCase(dir.path().string());
    const TimeFolder start = runCase.startFolder();
    EXPECT_EQ(start.name, "1");
    EXPECT_EQ(start.value, 1);
    EXPECT_EQ(names(runCase.timeFolders()), (std::vector<std::string>{"0", "0.5", "1"}));
}

// startTime: the folder whose value equals startTime (0.5, among 0 0.5 1).
TEST(Case, StartFolderStartTime)
{
    TemporaryDirectory dir;
    makeCase(dir, controlDictWith("startTime", "0.5", controlDictWith("startFrom", "startTime")),
             {"0", "0.5", "1"});
    const Case runCase(dir.path().string());
    EXPECT_EQ(runCase.time().startTime, 0.5);
    EXPECT_EQ(runCase.startFolder().name, "0.5");
}

// A startTime without its folder (0.7), or a folder without particles.vtp, is an error at
// the startTime entry; a case without any time folder says to run blockParticles.
TEST(Case, MissingStartFolderIsAnError)
{
    TemporaryDirectory dir;
    makeCase(dir, controlDictWith("startTime", "0.7", controlDictWith("startFrom", "startTime")),
             {"0", "0.5", "1"}, {"0.7"});
    const Case runCase(dir.path().string());
    const std::string message = fatalMessage([&] { runCase.startFolder(); });
    EXPECT_TRUE(contains(message,
                         (dir.path() / "system/controlDict").string() + ":3: keyword 'startTime'"));
    EXPECT_TRUE(contains(message, "no time folder 0.7"));

    TemporaryDirectory empty;
    makeCase(empty, controlDictText, {}, {"0"});
    const Case bare(empty.path().string());
    EXPECT_TRUE(contains(fatalMessage([&] { bare.startFolder(); }), "run blockParticles first"));
}

// constant/g with a dimension set: value (0 -9.81) exactly, no unused-keyword warning; a g
// without value names the keyword.
TEST(Case, ReadGravityAcceptsDimensions)
{
    TemporaryDirectory dir;
    makeCase(dir, controlDictText, {});
    dir.write("constant/g", "FoamFile { version 2.0; format ascii; class dictionary; object g; "
                            "}\ndimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81);\n");
    const Case runCase(dir.path().string());
    ::testing::internal::CaptureStderr();
    const vector g = runCase.readGravity();
    const std::string warnings = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(g.x, 0);
    EXPECT_EQ(g.z, -9.81);
    EXPECT_EQ(warnings, "");

    dir.write("constant/g", "value [0 1 -2 0 0 0 0] (0.5 -9.8);\n");
    EXPECT_EQ(runCase.readGravity(), (vector{0.5, -9.8}));

    dir.write("constant/g", "dimensions [0 1 -2 0 0 0 0];\n");
    EXPECT_TRUE(contains(fatalMessage([&] { runCase.readGravity(); }), "keyword 'value'"));
}

// ---- Domain ------------------------------------------------------------------------------

// toDictionaryText then Domain::read gives back dp, min, max and the periodic flags exactly,
// for periodic (x), (x z) and ().
TEST(Domain, DictionaryTextRoundTrip)
{
    for (const auto& [px, pz] : std::vector<std::pair<bool, bool>>{
             {true, false}, {true, true}, {false, false}, {false, true}})
    {
        Domain written;
        written.dp = 0.01;
        written.min = {-0.1, -0.25};
        written.max = {10.1, 0.8 + 1e-13};
        written.periodicX = px;
        written.periodicZ = pz;
        const std::string text = written.toDictionaryText();
        const Domain read = Domain::read(Dictionary::readString(text, "constant/domain"));
        EXPECT_EQ(read.dp, written.dp);
        EXPECT_EQ(read.min, written.min);
        EXPECT_EQ(read.max, written.max);
        EXPECT_EQ(read.periodicX, px) << text;
        EXPECT_EQ(read.periodicZ, pz) << text;
    }
    Domain periodic;
    periodic.dp = 0.02;
    periodic.min = {0, 0};
    periodic.max = {1, 1};
    periodic.periodicX = true;
    const std::string text = periodic.toDictionaryText();
    EXPECT_TRUE(contains(text, "periodic (x);"));
    EXPECT_TRUE(contains(text, "object domain;"));
}

// dp <= 0, max not above/right of min and an unknown periodic direction are errors at
// constant/domain:<line> naming the keyword.
TEST(Domain, BadEntriesNameTheKeyword)
{
    const auto messageOf = [](const std::string& text) {
        return fatalMessage([&] { Domain::read(Dictionary::readString(text, "constant/domain")); });
    };
    EXPECT_TRUE(
        contains(messageOf("dp 0;\nmin (0 0);\nmax (1 1);\n"), "constant/domain:1: keyword 'dp'"));
    EXPECT_TRUE(contains(messageOf("dp 0.1;\nmin (0 0);\nmax (1 0);\n"),
                         "constant/domain:3: keyword 'max'"));
    EXPECT_TRUE(contains(messageOf("dp 0.1;\nmin (0 0);\nmax (1 1);\nperiodic (y);\n"),
                         "constant/domain:4: keyword 'periodic': 'y' is not a direction"));
    EXPECT_TRUE(contains(messageOf("dp 0.1;\nmax (1 1);\n"), "keyword 'min' not found"));
}

// contains() includes the edges and excludes points a hair outside.
TEST(Domain, ContainsIncludesTheEdges)
{
    Domain d;
    d.min = {-1, 0};
    d.max = {2, 3};
    EXPECT_TRUE(d.contains(-1, 0));
    EXPECT_TRUE(d.contains(2, 3));
    EXPECT_TRUE(d.contains(0.5, 1.5));
    EXPECT_FALSE(d.contains(-1.000001, 1));
    EXPECT_FALSE(d.contains(1, 3.000001));
    EXPECT_EQ(d.size(), (vector{3, 3}));
}

// timePrecision 3 cannot tell 9.999 from 10 (writeInterval 1e-3 up to endTime 10): it is raised
// to 4, the smallest that names every write time apart, with a warning naming the entry; a
// sufficient precision is left alone.
TEST(CaseTimeControl, TimePrecisionTooSmallForTheWriteIntervalIsRaised)
{
    const std::string text = "endTime 10; deltaT 1e-4; writeInterval 1e-3; timePrecision 3;";
    ::testing::internal::CaptureStderr();
    const TimeControl raised =
        TimeControl::read(Dictionary::readString(text, "system/controlDict"));
    const std::string warning = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(raised.timePrecision, 4);
    EXPECT_NE(timeName(9.999, raised.timePrecision), timeName(10, raised.timePrecision));
    EXPECT_NE(warning.find("system/controlDict:1: timePrecision 3"), std::string::npos) << warning;
    EXPECT_NE(warning.find("raised to 4"), std::string::npos) << warning;

    const TimeControl kept = TimeControl::read(Dictionary::readString(
        "endTime 10; deltaT 1e-4; writeInterval 0.5; timePrecision 3;", "system/controlDict"));
    EXPECT_EQ(kept.timePrecision, 3);
}
