// Tests of look-up by dotted path (Dictionary::lookupEntry, splitDottedPath), of the entry
// writer used for printing (entryText, valueText), and of DictionaryFile's edits: set, add and
// remove change one entry's text, leave the rest of the file as written, and fail without
// changing anything.

#include "DictionaryTestSupport.hpp"
#include "ISPH/dictionary/DictionaryFile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::inputPath;
using ISPH::test::TemporaryDirectory;

namespace
{

const std::string solution = "FoamFile { version 2.0; class dictionary; }\n"
                             "// comment kept\n"
                             "length      2.5e-4;     // the box length\n"
                             "pressure\n"
                             "{\n"
                             "    solver      BiCGSTAB;   // SOR | CG | BiCGSTAB\n"
                             "    maxIter     $count;\n"
                             "}\n"
                             "corrections\n"
                             "{\n"
                             "    XSPH { }\n"
                             "    shifting\n"
                             "    {\n"
                             "        coefficient 4;\n"
                             "    }\n"
                             "}\n"
                             "box { max ($length 1); }\n";

// `solution` with `count` defined before it is used.
DictionaryFile solutionFile()
{
    return DictionaryFile("system/isphSolution", "count 1000;\n" + solution);
}

} // namespace

TEST(DictionaryPath, SplitsAtDots)
{
    EXPECT_EQ(splitDottedPath("a"), (std::vector<std::string>{"a"}));
    EXPECT_EQ(splitDottedPath("corrections.shifting.coefficient"),
              (std::vector<std::string>{"corrections", "shifting", "coefficient"}));
    for (const char* bad : {"", ".", "a.", ".a", "a..b"})
    {
        EXPECT_TRUE(splitDottedPath(bad).empty()) << bad;
    }
}

TEST(DictionaryPath, LookupEntry)
{
    const Dictionary d = Dictionary::readFile(inputPath("controlDict"));
    EXPECT_EQ(Dictionary::valueText(d.lookupEntry("endTime")), "12"); // the override
    EXPECT_EQ(Dictionary::valueText(d.lookupEntry("pressure.sub.b")), "1000");
    EXPECT_EQ(Dictionary::valueText(d.lookupEntry("mud.nu")), "1e-6"); // merged by $defaults
    EXPECT_TRUE(d.lookupEntry("pressure.sub").isDictionary());
}

TEST(DictionaryPath, LookupErrorsNameFileLineAndKeyword)
{
    const Dictionary d = Dictionary::readString("a 1;\nsub\n{\n    solver CG;\n}\n", "system/x");
    EXPECT_EQ(fatalMessage([&] { d.lookupEntry("sub.solvr"); }),
              "system/x:2: keyword 'solvr' not found in dictionary 'system/x/sub' (did you mean "
              "'solver'?)");
    EXPECT_EQ(fatalMessage([&] { d.lookupEntry("nothing.solver"); }),
              "system/x:1: keyword 'nothing' not found in dictionary 'system/x'");
    EXPECT_EQ(fatalMessage([&] { d.lookupEntry("a.b"); }),
              "system/x:1: keyword 'a': expected a dictionary, found '1'");
    EXPECT_EQ(fatalMessage([&] { d.lookupEntry("sub..solver"); }),
              "system/x:1: bad entry path 'sub..solver': it has an empty keyword");
}

TEST(DictionaryPath, EntryAndValueText)
{
    const Dictionary d =
        Dictionary::readString("g (0   -9.81);\np { solver CG; tolerance 1e-6; }\n", "d");
    EXPECT_EQ(Dictionary::entryText(d.lookupEntry("g")), "g               (0 -9.81);\n");
    EXPECT_EQ(Dictionary::valueText(d.lookupEntry("g")), "(0 -9.81)");
    EXPECT_EQ(Dictionary::entryText(d.lookupEntry("p")), "p\n"
                                                         "{\n"
                                                         "    solver          CG;\n"
                                                         "    tolerance       1e-6;\n"
                                                         "}\n");
    EXPECT_EQ(Dictionary::valueText(d.lookupEntry("p")), "solver          CG;\n"
                                                         "tolerance       1e-6;\n");
}

TEST(DictionaryPath, SpansLocateTheWrittenEntry)
{
    const std::string text = "a 1;\nsub { b (1 2); }\ncopy $sub;\nmerged { $sub; }\n";
    const Dictionary d = Dictionary::readString(text, "d");
    const Entry& b = d.lookupEntry("sub.b");
    EXPECT_EQ(text.substr(b.span.keyword, b.span.end - b.span.keyword), "b (1 2);");
    EXPECT_EQ(text.substr(b.span.value, b.span.end - b.span.value), "(1 2);");
    const Entry& sub = d.lookupEntry("sub");
    EXPECT_EQ(text.substr(sub.span.keyword, sub.span.end - sub.span.keyword), "sub { b (1 2); }");
    EXPECT_TRUE(d.lookupEntry("copy").isWritten());
    EXPECT_FALSE(d.lookupEntry("copy.b").isWritten());
    EXPECT_FALSE(d.lookupEntry("merged.b").isWritten());
    Dictionary set = d;
    set.set("c", "2");
    EXPECT_FALSE(set.lookupEntry("c").isWritten());
}

TEST(DictionaryFileSet, ReplacesOnlyTheValue)
{
    DictionaryFile file = solutionFile();
    file.set("pressure.solver", "CG");
    file.set("corrections.shifting.coefficient", "2");
    std::string expected = "count 1000;\n" + solution;
    expected.replace(expected.find("BiCGSTAB;"), 9, "CG;");
    expected.replace(expected.find("coefficient 4;"), 14, "coefficient 2;");
    EXPECT_EQ(file.text(), expected);
    EXPECT_EQ(file.dictionary().subDict("pressure").get<word>("solver"), "CG");
}

TEST(DictionaryFileSet, MacrosNamingTheEntryFollowIt)
{
    DictionaryFile file = solutionFile();
    file.set("length", "5e-4");
    file.set("count", "10");
    EXPECT_EQ(file.dictionary().subDict("box").get<vector>("max"), vector(5e-4, 1));
    EXPECT_EQ(file.dictionary().subDict("pressure").get<label>("maxIter"), 10);
    EXPECT_TRUE(contains(file.text(), "length      5e-4;     // the box length\n"));
    EXPECT_TRUE(contains(file.text(), "box { max ($length 1); }"));
}

TEST(DictionaryFileSet, ValuesOfOtherShapes)
{
    DictionaryFile file("d", "a 1;\nflag;\ng (0 -9.81);\nsub { x 1; }\n");
    file.set("a", "\"two words\"");
    file.set("flag", "on");
    file.set("g", "  (1 2)  ");
    file.set("sub", "3");
    EXPECT_EQ(file.text(), "a \"two words\";\nflag on;\ng (1 2);\nsub 3;\n");
    file.set("a", "");
    EXPECT_EQ(file.text(), "a;\nflag on;\ng (1 2);\nsub 3;\n");
}

TEST(DictionaryFileSet, AKeywordWrittenTwiceSetsTheOneThatCounts)
{
    DictionaryFile file("d", "endTime 10;\nendTime 12; // last wins\n");
    file.set("endTime", "5");
    EXPECT_EQ(file.text(), "endTime 10;\nendTime 5; // last wins\n");
    EXPECT_EQ(file.dictionary().get<scalar>("endTime"), 5);
}

TEST(DictionaryFileSet, ErrorsNameFileAndKeywordAndChangeNothing)
{
    DictionaryFile file = solutionFile();
    const std::string before = file.text();
    EXPECT_EQ(fatalMessage([&] { file.set("pressure.tolerance", "1e-6"); }),
              "system/isphSolution:5: keyword 'tolerance' not found in dictionary "
              "'system/isphSolution/pressure'");
    EXPECT_EQ(fatalMessage([&] { file.set("length", "1; b 2"); }),
              "system/isphSolution:4: keyword 'length': cannot set it to '1; b 2': it does not "
              "read back as one value");
    EXPECT_TRUE(contains(fatalMessage([&] { file.set("length", "(1 2"); }), "unclosed '('"));
    EXPECT_TRUE(contains(fatalMessage([&] { file.set("length", "1 // no ;"); }),
                         "cannot set it to '1 // no ;'"));
    EXPECT_TRUE(contains(fatalMessage([&] { file.set("pressure.solver", "{ a 1; }"); }),
                         "read back as one value"));
    EXPECT_TRUE(contains(fatalMessage([&] { file.set("length", "$nothing"); }),
                         "unknown macro '$nothing'"));
    EXPECT_EQ(file.text(), before);
}

TEST(DictionaryFileSet, EntriesNotWrittenInTheFile)
{
    const TemporaryDirectory tmp;
    tmp.write("case/defaults", "tolerance 1e-6;\n");
    const std::string path = tmp.write("case/dict", "#include \"defaults\"\n"
                                                    "base { nu 1; }\n"
                                                    "water { $base; }\n");
    DictionaryFile file(path);
    EXPECT_TRUE(contains(fatalMessage([&] { file.set("tolerance", "1"); }),
                         "defaults:1: keyword 'tolerance': 'tolerance' is written in an #include "
                         "file of " +
                             path + "; edit it here instead"));
    EXPECT_TRUE(contains(fatalMessage([&] { file.set("water.nu", "2"); }),
                         "dict:2: keyword 'nu': 'water.nu' is a copy made by a $macro; edit the "
                         "entry here instead"));
    file.set("base.nu", "2");
    EXPECT_EQ(file.dictionary().subDict("water").get<scalar>("nu"), 2);
}

TEST(DictionaryFileAdd, SetsAnEntryThatExists)
{
    DictionaryFile file = solutionFile();
    file.add("pressure.solver", "CG");
    EXPECT_EQ(file.dictionary().subDict("pressure").get<word>("solver"), "CG");
    EXPECT_EQ(std::count(file.text().begin(), file.text().end(), '\n'),
              std::count(solution.begin(), solution.end(), '\n') + 1);
}

TEST(DictionaryFileAdd, CreatesEntriesAndSubDictionaries)
{
    DictionaryFile file = solutionFile();
    file.add("pressure.tolerance", "1e-6");
    file.add("corrections.XSPH.coefficient", "0.05");
    file.add("corrections.collision.restitution", "0.5");
    file.add("endTime", "10");
    std::string expected = "count 1000;\n" + solution;
    expected.replace(expected.find("    maxIter     $count;\n") + 24, 0,
                     "    tolerance       1e-6;\n");
    expected.replace(expected.find("    XSPH { }"), 12,
                     "    XSPH {\n"
                     "        coefficient     0.05;\n"
                     "    }");
    expected.replace(expected.find("        coefficient 4;\n    }\n") + 29, 0,
                     "    collision\n"
                     "    {\n"
                     "        restitution     0.5;\n"
                     "    }\n");
    expected += "endTime         10;\n";
    EXPECT_EQ(file.text(), expected);
    const Dictionary& d = file.dictionary();
    EXPECT_EQ(d.subDict("corrections").subDict("collision").get<scalar>("restitution"), 0.5);
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"count", "length", "pressure", "corrections",
                                                 "box", "endTime"}));
}

TEST(DictionaryFileAdd, AtTheEndOfAFileWithoutNewline)
{
    DictionaryFile file("d", "a 1;");
    file.add("b.c", "$a");
    EXPECT_EQ(file.text(), "a 1;\nb\n{\n    c               $a;\n}\n");
    EXPECT_EQ(file.dictionary().subDict("b").get<scalar>("c"), 1);
}

TEST(DictionaryFileAdd, Errors)
{
    DictionaryFile file("d", "a 1;\nbase { x 1; }\ncopy $base;\n");
    const std::string before = file.text();
    EXPECT_EQ(fatalMessage([&] { file.add("a.b", "1"); }),
              "d:1: keyword 'a': expected a dictionary, found '1'");
    EXPECT_EQ(fatalMessage([&] { file.add("copy.y", "1"); }),
              "d:3: keyword 'copy': cannot add 'copy.y': this sub-dictionary is not written as a "
              "block { } in d (a $macro copies it, or an #include file holds it)");
    EXPECT_EQ(fatalMessage([&] { file.add("b", "1; c 2"); }),
              "d: cannot add 'b' as '1; c 2': it does not read back as one value");
    EXPECT_EQ(fatalMessage([&] { file.add("", "1"); }),
              "d:1: bad entry path '': it has an empty keyword");
    EXPECT_EQ(file.text(), before);
}

TEST(DictionaryFileRemove, RemovesTheEntryAndItsLine)
{
    DictionaryFile file = solutionFile();
    file.set("box.max", "(1 1)"); // no longer names $length
    file.remove("length");
    file.remove("pressure.solver");
    file.remove("corrections.shifting");
    std::string expected = "count 1000;\n" + solution;
    for (const char* line : {"length      2.5e-4;     // the box length\n",
                             "    solver      BiCGSTAB;   // SOR | CG | BiCGSTAB\n",
                             "    shifting\n    {\n        coefficient 4;\n    }\n"})
    {
        expected.erase(expected.find(line), std::string(line).size());
    }
    expected.replace(expected.find("($length 1)"), 11, "(1 1)");
    EXPECT_EQ(file.text(), expected);
    EXPECT_FALSE(file.dictionary().subDict("pressure").found("solver"));
}

TEST(DictionaryFileRemove, OnALineWithOthersAndWrittenTwice)
{
    DictionaryFile file("d", "a 1; b 2;\nsub { x 1; y 2; }\nb 3;\n");
    file.remove("b");
    file.remove("sub.x");
    EXPECT_EQ(file.text(), "a 1; \nsub { y 2; }\n");
    EXPECT_FALSE(file.dictionary().found("b"));
}

TEST(DictionaryFileRemove, Errors)
{
    const TemporaryDirectory tmp;
    tmp.write("defaults", "endTime 1;\n");
    const std::string path =
        tmp.write("dict", "#include \"defaults\"\nendTime 2;\nlength 1;\nmax ($length 1);\n");
    DictionaryFile file(path);
    const std::string before = file.text();
    // The second line number is that of the text without the entry.
    EXPECT_EQ(fatalMessage([&] { file.remove("length"); }),
              path + ":3: keyword 'length': cannot remove it: " + path +
                  ":3: unknown macro '$length'");
    // Removing endTime here would let the #include file's value take over.
    EXPECT_TRUE(contains(fatalMessage([&] { file.remove("endTime"); }),
                         "defaults:1: keyword 'endTime': 'endTime' is written in an #include"));
    EXPECT_TRUE(contains(fatalMessage([&] { file.remove("width"); }),
                         ":1: keyword 'width' not found in dictionary '" + path + "'"));
    EXPECT_EQ(file.text(), before);
}

TEST(DictionaryFileWrite, WritesAtomicallyAndReadsBack)
{
    const TemporaryDirectory tmp;
    const std::string path = tmp.write("system/isphSolution", "count 1000;\n" + solution);
    DictionaryFile file(path);
    file.add("corrections.shifting.maxShift", "0.2");
    file.write();
    EXPECT_EQ(DictionaryFile(path).text(), file.text());
    const Dictionary back = Dictionary::readFile(path);
    EXPECT_EQ(back.subDict("corrections").subDict("shifting").get<scalar>("maxShift"), 0.2);
    EXPECT_EQ(back.subDict("FoamFile").get<word>("class"), "dictionary");
    for (const auto& entry : std::filesystem::directory_iterator(tmp.path() / "system"))
    {
        EXPECT_EQ(entry.path().filename(), "isphSolution"); // no temporary file left
    }
    EXPECT_EQ(fatalMessage([&] { DictionaryFile((tmp.path() / "none").string()); }),
              (tmp.path() / "none").string() + ": cannot open file");
}
