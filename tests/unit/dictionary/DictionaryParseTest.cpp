// Tests of the dictionary reader: syntax elements, typed look-ups, override, sub-dictionaries.

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::inputPath;

TEST(DictionaryParse, SampleFile)
{
    const std::string path = inputPath("controlDict");
    const Dictionary dict = Dictionary::readFile(path);
    EXPECT_EQ(dict.name(), path);
    EXPECT_EQ(dict.file(), path);

    const std::vector<std::string> expectedToc = {
        "application", "startTime", "endTime",  "deltaT",    "writeControl", "writeInterval",
        "title",       "g",         "phases",   "points",    "adaptive",     "water",
        "defaults",    "mud",       "pressure", "purgeWrite"};
    EXPECT_EQ(dict.toc(), expectedToc); // no FoamFile; override keeps the first position

    EXPECT_EQ(dict.get<word>("application"), "ispHMudFoam");
    EXPECT_EQ(dict.get<scalar>("startTime"), 0.0);
    EXPECT_EQ(dict.get<label>("endTime"), 12); // last one wins
    EXPECT_EQ(dict.get<int>("endTime"), 12);
    EXPECT_EQ(dict.get<scalar>("deltaT"), 1e-3);
    EXPECT_EQ(dict.getWord("writeControl", {"timeStep", "runTime", "adjustableRunTime"}),
              "adjustableRunTime");
    EXPECT_EQ(dict.get<scalar>("writeInterval"), 0.05);
    EXPECT_EQ(dict.get<word>("title"), "a \"quoted\" string");
    EXPECT_EQ(dict.get<vector>("g"), vector(0, -9.81)); // dimension set skipped
    EXPECT_EQ(dict.get<std::vector<word>>("phases"), (std::vector<word>{"water", "mud"}));
    const auto points = dict.get<std::vector<vector>>("points");
    ASSERT_EQ(points.size(), 3u);
    EXPECT_EQ(points[2], vector(1, 1));
    EXPECT_TRUE(dict.get<bool>("adaptive"));

    EXPECT_TRUE(dict.isDict("water"));
    EXPECT_EQ(dict.subDict("water").get<scalar>("rho"), 1000);
    const Dictionary& mud = dict.subDict("mud");
    EXPECT_EQ(mud.name(), path + "/mud");
    EXPECT_EQ(mud.line(), 33);
    EXPECT_EQ(mud.toc(), (std::vector<std::string>{"nu", "sigma", "rho", "nuRef"}));
    EXPECT_EQ(mud.get<scalar>("nu"), 1e-6);
    EXPECT_EQ(mud.get<scalar>("nuRef"), 1e-6);
    EXPECT_EQ(mud.get<scalar>("rho"), 1300);
    const Dictionary& sub = dict.subDict("pressure").subDict("sub");
    EXPECT_EQ(sub.name(), path + "/pressure/sub");
    EXPECT_EQ(sub.get<scalar>("b"), 1000);
    EXPECT_EQ(dict.get<label>("purgeWrite"), 3); // from the #include

    // The FoamFile header is parsed and can be asked for.
    EXPECT_EQ(dict.subDict("FoamFile").get<word>("object"), "controlDict");
}

TEST(DictionaryParse, ScalarsIntegersAndSwitches)
{
    const Dictionary d = Dictionary::readString("a 1; b -2.5e-3; c .5; d +7; e 1e3; f 10.0;"
                                                "t1 true; t2 on; t3 yes; f1 false; f2 off; f3 no;",
                                                "d");
    EXPECT_EQ(d.get<scalar>("a"), 1.0);
    EXPECT_EQ(d.get<scalar>("b"), -2.5e-3);
    EXPECT_EQ(d.get<scalar>("c"), 0.5);
    EXPECT_EQ(d.get<label>("d"), 7);
    EXPECT_EQ(d.get<label>("e"), 1000); // whole numbers written as floats are integers too
    EXPECT_EQ(d.get<int>("f"), 10);
    for (const char* k : {"t1", "t2", "t3"})
    {
        EXPECT_TRUE(d.get<bool>(k)) << k;
    }
    for (const char* k : {"f1", "f2", "f3"})
    {
        EXPECT_FALSE(d.get<bool>(k)) << k;
    }
    const Dictionary big = Dictionary::readString("n 9007199254740993;", "d");
    EXPECT_EQ(big.get<label>("n"), 9007199254740993LL); // exact, not through double
}

TEST(DictionaryParse, GetOrDefault)
{
    const Dictionary d = Dictionary::readString("a 2; w name; v (1 2);", "d");
    EXPECT_EQ(d.getOrDefault<scalar>("a", 5), 2);
    EXPECT_EQ(d.getOrDefault<scalar>("missing", 5), 5);
    EXPECT_EQ(d.getOrDefault<label>("missing", 3), 3);
    EXPECT_EQ(d.getOrDefault<word>("w", "other"), "name");
    EXPECT_EQ(d.getOrDefault<word>("missing", "other"), "other");
    EXPECT_EQ(d.getOrDefault("v", vector(0, 0)), vector(1, 2));
    EXPECT_EQ(d.getOrDefault("missing", vector(3, 4)), vector(3, 4));
    EXPECT_EQ(d.getOrDefault("missing", true), true);
    EXPECT_EQ(d.getOrDefault("missing", std::vector<scalar>{1}), std::vector<scalar>{1});
    EXPECT_EQ(d.getWordOrDefault("w", {"name", "x"}, "x"), "name");
    EXPECT_EQ(d.getWordOrDefault("missing", {"name", "x"}, "x"), "x");
    // A present but malformed value is still an error.
    EXPECT_TRUE(contains(fatalMessage([&] { d.getOrDefault<scalar>("w", 1); }),
                         "d:1: keyword 'w': expected a number, found 'name'"));
    EXPECT_TRUE(contains(fatalMessage(
                             [&] {
                                 d.getWordOrDefault("w", {"a", "b"}, "a");
                             }),
                         "'name' is not one of: a b"));
}

TEST(DictionaryParse, Lists)
{
    const Dictionary d = Dictionary::readString("a (1 2 3);\n"
                                                "b 3(1 2 3);\n"
                                                "c ();\n"
                                                "d 0();\n"
                                                "e (water \"mud 2\" air);\n"
                                                "f 2((0 0) (1.5 -2));\n"
                                                "g\n(\n    4\n    5\n);\n"
                                                "h (-1 2 3000000000);\n",
                                                "d");
    EXPECT_EQ(d.get<std::vector<scalar>>("a"), (std::vector<scalar>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<label>>("b"), (std::vector<label>{1, 2, 3}));
    EXPECT_TRUE(d.get<std::vector<scalar>>("c").empty());
    EXPECT_TRUE(d.get<std::vector<word>>("d").empty());
    EXPECT_EQ(d.get<std::vector<word>>("e"), (std::vector<word>{"water", "mud 2", "air"}));
    EXPECT_EQ(d.get<std::vector<vector>>("f"), (std::vector<vector>{{0, 0}, {1.5, -2}}));
    EXPECT_EQ(d.get<std::vector<int>>("g"), (std::vector<int>{4, 5}));
    EXPECT_EQ(d.get<std::vector<label>>("h"), (std::vector<label>{-1, 2, 3000000000LL}));
}

TEST(DictionaryParse, DimensionSets)
{
    const Dictionary d = Dictionary::readString("value [0 1 -2 0 0 0 0] (0 -9.81);\n"
                                                "nu    nu [0 2 -1 0 0 0 0] 1e-6;\n"
                                                "rho   [1 -3 0 0 0 0 0] 1000;\n"
                                                "dims  [0 1 -2 0 0 0 0];\n",
                                                "d");
    EXPECT_EQ(d.get<vector>("value"), vector(0, -9.81));
    EXPECT_EQ(d.get<scalar>("nu"), 1e-6);
    EXPECT_EQ(d.get<scalar>("rho"), 1000);
    ASSERT_NE(d.findEntry("dims"), nullptr);
    EXPECT_EQ(d.findEntry("dims")->tokens.size(), 9u);
}

TEST(DictionaryParse, SubDictionaries)
{
    const Dictionary d = Dictionary::readString("a 1;\n"
                                                "pressure\n"
                                                "{\n"
                                                "    solver BiCGSTAB;\n"
                                                "    sub { a 2; deeper { b 3; } }\n"
                                                "}\n"
                                                "empty {}\n",
                                                "system/isphSolution");
    EXPECT_TRUE(d.isDict("pressure"));
    EXPECT_FALSE(d.isDict("a"));
    EXPECT_FALSE(d.isDict("missing"));
    const Dictionary& p = d.subDict("pressure");
    EXPECT_EQ(p.name(), "system/isphSolution/pressure");
    EXPECT_EQ(p.file(), "system/isphSolution");
    EXPECT_EQ(p.line(), 2);
    EXPECT_EQ(p.get<word>("solver"), "BiCGSTAB");
    EXPECT_EQ(p.subDict("sub").get<scalar>("a"), 2);
    EXPECT_EQ(p.subDict("sub").subDict("deeper").get<scalar>("b"), 3);
    EXPECT_EQ(p.subDict("sub").subDict("deeper").name(), "system/isphSolution/pressure/sub/deeper");
    EXPECT_TRUE(d.subDict("empty").toc().empty());
    const Entry* entry = d.findEntry("pressure");
    ASSERT_NE(entry, nullptr);
    EXPECT_TRUE(entry->isDictionary());
    EXPECT_EQ(entry->line, 2);
    EXPECT_EQ(d.findEntry("nothing"), nullptr);
}

TEST(DictionaryParse, SubDictOrEmpty)
{
    const Dictionary d = Dictionary::readString("a { x 1; }\nb 2;\n", "top");
    EXPECT_EQ(d.subDictOrEmpty("a").get<scalar>("x"), 1);
    const Dictionary& empty = d.subDictOrEmpty("none");
    EXPECT_TRUE(empty.toc().empty());
    EXPECT_EQ(empty.name(), "top/none");
    EXPECT_EQ(&empty, &d.subDictOrEmpty("none")); // stable reference
    EXPECT_EQ(empty.getOrDefault<scalar>("y", 4), 4);
    EXPECT_TRUE(contains(fatalMessage([&] { empty.get<scalar>("y"); }),
                         "keyword 'y' not found in dictionary 'top/none'"));
    EXPECT_TRUE(contains(fatalMessage([&] { d.subDictOrEmpty("b"); }),
                         "top:2: keyword 'b': expected a dictionary, found '2'"));
}

TEST(DictionaryParse, OverrideLastOneWins)
{
    const Dictionary d = Dictionary::readString("a 1;\nb 2;\na 3;\nb { x 1; }\n", "d");
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(d.get<scalar>("a"), 3);
    EXPECT_EQ(d.findEntry("a")->line, 3); // errors point at the value in force
    EXPECT_TRUE(d.isDict("b"));
}

TEST(DictionaryParse, RepeatedSubDictionaryMerges)
{
    // As OpenFOAM's default merge mode: a sub-dictionary given again is merged.
    const Dictionary d =
        Dictionary::readString("p { a 1; b 2; s { x 1; } }\np { b 3; c 4; s { y 2; } }\n", "d");
    const Dictionary& p = d.subDict("p");
    EXPECT_EQ(p.toc(), (std::vector<std::string>{"a", "b", "s", "c"}));
    EXPECT_EQ(p.get<scalar>("b"), 3);
    EXPECT_EQ(p.subDict("s").toc(), (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(p.subDict("s").name(), "d/p/s");
}

TEST(DictionaryParse, QuotedKeywordsEmptyEntriesAndStraySemicolons)
{
    const Dictionary d = Dictionary::readString(";; \"(U|k)\" 1; flag; ;\nname \"\"; ;", "d");
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"(U|k)", "flag", "name"}));
    EXPECT_EQ(d.get<scalar>("(U|k)"), 1);
    EXPECT_TRUE(d.found("flag"));
    EXPECT_TRUE(d.findEntry("flag")->tokens.empty());
    EXPECT_EQ(d.get<word>("name"), "");
    EXPECT_TRUE(contains(fatalMessage([&] { d.get<scalar>("flag"); }),
                         "keyword 'flag': expected a number, found nothing"));
}

TEST(DictionaryParse, MultiLineValuesAndListsOfDictionaries)
{
    const Dictionary d = Dictionary::readString("points\n"
                                                "(\n"
                                                "    (0 0)\n"
                                                "    (1 0)\n"
                                                ")\n"
                                                ";\n"
                                                "value uniform\n"
                                                "    (0 0);\n"
                                                "regions ( box { min (0 0); max (1 1); } );\n",
                                                "d");
    EXPECT_EQ(d.get<std::vector<vector>>("points").size(), 2u);
    EXPECT_EQ(d.findEntry("value")->tokens.size(), 5u);
    EXPECT_EQ(d.findEntry("regions")->tokens.size(), 17u);
}

TEST(DictionaryParse, CopyAndMoveKeepTheTree)
{
    Dictionary original = Dictionary::readString("a { b { c 1; } }", "top");
    Dictionary copy = original;
    EXPECT_EQ(copy.subDict("a").subDict("b").get<scalar>("c"), 1);
    EXPECT_EQ(copy.subDict("a").subDict("b").name(), "top/a/b");
    copy.set("a", "{ d 2; }");
    EXPECT_FALSE(original.subDict("a").found("d")); // deep copy
    Dictionary moved = std::move(original);
    EXPECT_EQ(moved.subDict("a").subDict("b").get<scalar>("c"), 1);
    // After the move, macros in set() still find entries through the parents.
    Dictionary& sub = const_cast<Dictionary&>(moved.subDict("a"));
    sub.set("e", "$:a.b.c");
    EXPECT_EQ(sub.get<scalar>("e"), 1);
    copy = moved;
    EXPECT_EQ(copy.subDict("a").get<scalar>("e"), 1);
}

TEST(DictionaryParse, EditDistance)
{
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("writeIntervall", "writeInterval"), 1u);
    EXPECT_EQ(editDistance("endTime", "endtime"), 1u);
}
