// Tests of #include: relative paths, nesting, override order, cycles, missing files.

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::inputPath;
using ISPH::test::startsWith;
using ISPH::test::TemporaryDirectory;

TEST(DictionaryInclude, RelativeToTheIncludingFile)
{
    const TemporaryDirectory tmp;
    tmp.write("case/constant/common", "rho 1000;\n#include \"more/extra\"\n");
    tmp.write("case/constant/more/extra", "nu 1e-6;\n");
    const std::string path =
        tmp.write("case/system/controlDict", "a 1;\n"
                                             "#include \"../constant/common\"\n"
                                             "b $rho;\n");
    const Dictionary d = Dictionary::readFile(path);
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"a", "rho", "nu", "b"}));
    EXPECT_EQ(d.get<scalar>("b"), 1000);
    EXPECT_EQ(d.get<scalar>("nu"), 1e-6);
    // Entries remember the file they were written in.
    EXPECT_EQ(d.findEntry("nu")->file, (tmp.path() / "case/constant/more/extra").string());
    EXPECT_EQ(d.findEntry("nu")->line, 1);
}

TEST(DictionaryInclude, IntoSubDictionaryAndOverride)
{
    const TemporaryDirectory tmp;
    tmp.write("defaults", "FoamFile { version 2.0; format ascii; class dictionary; }\n"
                          "solver CG;\ntolerance 1e-6;\n");
    const std::string path = tmp.write("dict", "pressure\n{\n    #include \"defaults\"\n"
                                               "    tolerance 1e-9;\n}\nafter 1;\n");
    const Dictionary d = Dictionary::readFile(path);
    const Dictionary& p = d.subDict("pressure");
    EXPECT_EQ(p.toc(), (std::vector<std::string>{"solver", "tolerance"}));
    EXPECT_EQ(p.get<word>("solver"), "CG");
    EXPECT_EQ(p.get<scalar>("tolerance"), 1e-9);
    std::ostringstream unused;
    EXPECT_EQ(d.reportUnused(unused), 1) << unused.str(); // only 'after'; never FoamFile
}

TEST(DictionaryInclude, ReadStringResolvesAgainstTheDirectory)
{
    const TemporaryDirectory tmp;
    tmp.write("inc", "x 2;\n");
    const Dictionary d =
        Dictionary::readString("#include \"inc\"\ny $x;\n", "generated", tmp.path().string());
    EXPECT_EQ(d.get<scalar>("y"), 2);
    // The sample input file includes a neighbour by a relative name.
    EXPECT_EQ(Dictionary::readFile(inputPath("controlDict")).get<label>("purgeWrite"), 3);
}

TEST(DictionaryInclude, Cycle)
{
    const TemporaryDirectory tmp;
    const std::string a = tmp.write("a", "x 1;\n#include \"b\"\n");
    const std::string b = tmp.write("b", "y 2;\n\n#include \"a\"\n");
    const std::string message = fatalMessage([&] { Dictionary::readFile(a); });
    EXPECT_EQ(message, b + ":3: #include cycle: " + a + " -> " + b + " -> " + a);

    const std::string self = tmp.write("self", "#include \"self\"\n");
    EXPECT_EQ(fatalMessage([&] { Dictionary::readFile(self); }),
              self + ":1: #include cycle: " + self + " -> " + self);

    // The sample files of the repository.
    const std::string cycleA = inputPath("cycleA");
    const std::string cycleB = inputPath("cycleB");
    EXPECT_TRUE(
        startsWith(fatalMessage([&] { Dictionary::readFile(cycleA); }),
                   cycleB + ":3: #include cycle: " + cycleA + " -> " + cycleB + " -> " + cycleA));
}

TEST(DictionaryInclude, SameFileTwiceIsNotACycle)
{
    const TemporaryDirectory tmp;
    tmp.write("part", "n 1;\n");
    const std::string path = tmp.write("d", "#include \"part\"\nm $n;\n#include \"part\"\n");
    EXPECT_EQ(Dictionary::readFile(path).get<scalar>("m"), 1);
}

TEST(DictionaryInclude, MissingFile)
{
    const TemporaryDirectory tmp;
    const std::string path = tmp.write("system/d", "a 1;\n\n#include \"nothing\"\n");
    EXPECT_EQ(fatalMessage([&] { Dictionary::readFile(path); }),
              path + ":3: cannot open #include file '" + (tmp.path() / "system/nothing").string() +
                  "'");
    EXPECT_TRUE(
        contains(fatalMessage([&] { Dictionary::readString("#include \"/dev/zero\"", "s"); }),
                 "s:1: cannot open #include file '/dev/zero'"));
    EXPECT_TRUE(contains(
        fatalMessage([&] { Dictionary::readString("#include \".\"", "s", tmp.path().string()); }),
        "cannot open #include file"));
}

TEST(DictionaryInclude, IncludeIfPresent)
{
    const TemporaryDirectory tmp;
    tmp.write("there", "a 1;\n");
    const Dictionary d = Dictionary::readString(
        "#includeIfPresent \"nothing\"\n#includeIfPresent \"there\"\n", "s", tmp.path().string());
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"a"}));
}

TEST(DictionaryInclude, ErrorsNameTheIncludedFile)
{
    const TemporaryDirectory tmp;
    const std::string inner = tmp.write("inner", "a 1;\nb ten\n");
    const std::string path = tmp.write("outer", "#include \"inner\"\n");
    EXPECT_EQ(fatalMessage([&] { Dictionary::readFile(path); }),
              inner + ":2: keyword 'b': missing ';'");
    // An included file must be balanced by itself.
    tmp.write("closes", "}\n");
    const std::string closes = tmp.write("opens", "p {\n#include \"closes\"\n");
    EXPECT_TRUE(contains(fatalMessage([&] { Dictionary::readFile(closes); }), "unexpected '}'"));
    // An error in a value read from an include points at the included file.
    tmp.write("values", "\n\nendTime ten;\n");
    const Dictionary d = Dictionary::readString("#include \"values\"\n", "s", tmp.path().string());
    EXPECT_EQ(fatalMessage([&] { d.get<scalar>("endTime"); }),
              (tmp.path() / "values").string() +
                  ":3: keyword 'endTime': expected a number, found 'ten'");
}

TEST(DictionaryInclude, DepthIsLimited)
{
    const TemporaryDirectory tmp;
    for (int i = 0; i < 40; ++i)
    {
        tmp.write("f" + std::to_string(i), "#include \"f" + std::to_string(i + 1) + "\"\n");
    }
    tmp.write("f40", "end 1;\n");
    EXPECT_TRUE(contains(fatalMessage([&] { Dictionary::readFile((tmp.path() / "f0").string()); }),
                         "#include nested more than 32 deep"));
    // 30 levels are fine.
    const Dictionary d = Dictionary::readFile((tmp.path() / "f10").string());
    EXPECT_EQ(d.get<label>("end"), 1);
}

TEST(DictionaryInclude, ExponentialIncludesAreLimited)
{
    const TemporaryDirectory tmp;
    for (int i = 0; i < 20; ++i)
    {
        const std::string next = "g" + std::to_string(i + 1);
        tmp.write("g" + std::to_string(i),
                  "#include \"" + next + "\"\n#include \"" + next + "\"\n");
    }
    tmp.write("g20", "x 1;\n");
    EXPECT_TRUE(contains(fatalMessage([&] { Dictionary::readFile((tmp.path() / "g0").string()); }),
                         "#include directives"));
}
