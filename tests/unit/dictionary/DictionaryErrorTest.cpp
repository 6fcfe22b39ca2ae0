// Tests of the reader's error messages: each names file and line (and the keyword).

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::inputPath;
using ISPH::test::parseError;
using ISPH::test::startsWith;

namespace
{

// A controlDict whose line 12 is `endTime ten;`.
Dictionary controlDict()
{
    return Dictionary::readString("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                                  "    class dictionary;\n    object controlDict;\n}\n\n"
                                  "application     ispHMudFoam;\n"          // 9
                                  "startTime       0;\n"                    // 10
                                  "writeControl    sometimes;\n"            // 11
                                  "endTime         ten;\n"                  // 12
                                  "g               (0 -9.81 1);\n"          // 13
                                  "phases          water;\n"                // 14
                                  "adaptive        maybe;\n"                // 15
                                  "deltaT          1 2;\n"                  // 16
                                  "n               1.5;\n"                  // 17
                                  "big             1e999;\n"                // 18
                                  "huge            99999999999999999999;\n" // 19
                                  "points          3((0 0) (1 0));\n"       // 20
                                  "pressure        { solver x; }\n"         // 21
                                  "vectors         ((0 0) (1 x));\n"        // 22
                                  "count           -1(1);\n"                // 23
                                  "number          42;\n"                   // 24
                                  "ints            (1 3000000000);\n",      // 25
                                  "system/controlDict");
}

std::string getError(const std::function<void(const Dictionary&)>& action)
{
    const Dictionary d = controlDict();
    return fatalMessage([&] { action(d); });
}

} // namespace

TEST(DictionaryErrors, TypeMismatchNumber)
{
    EXPECT_EQ(getError([](const Dictionary& d) { d.get<scalar>("endTime"); }),
              "system/controlDict:12: keyword 'endTime': expected a number, found 'ten'");
}

TEST(DictionaryErrors, TypeMismatchOtherTypes)
{
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<label>("endTime"); }),
                   "system/controlDict:12: keyword 'endTime': expected an integer, found 'ten'"));
    EXPECT_TRUE(startsWith(getError([](const Dictionary& d) { d.get<int>("n"); }),
                           "system/controlDict:17: keyword 'n': expected an integer, found '1.5'"));
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<word>("startTime"); }),
                   "system/controlDict:10: keyword 'startTime': expected a word, found '0'"));
    EXPECT_TRUE(startsWith(getError([](const Dictionary& d) { d.get<vector>("g"); }),
                           "system/controlDict:13: keyword 'g': expected a vector (x z), found "
                           "'(0 -9.81 1)'"));
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<std::vector<word>>("phases"); }),
                   "system/controlDict:14: keyword 'phases': expected a list, found 'water'"));
    EXPECT_TRUE(startsWith(getError([](const Dictionary& d) { d.get<bool>("adaptive"); }),
                           "system/controlDict:15: keyword 'adaptive': expected true/false, on/off "
                           "or yes/no, found 'maybe'"));
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<scalar>("g"); }),
                   "system/controlDict:13: keyword 'g': expected a number, found '(0 -9.81 1)'"));
    EXPECT_TRUE(startsWith(getError([](const Dictionary& d) { d.get<scalar>("pressure"); }),
                           "system/controlDict:21: keyword 'pressure': expected a number, found a "
                           "dictionary"));
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.subDict("number"); }),
                   "system/controlDict:24: keyword 'number': expected a dictionary, found '42'"));
}

TEST(DictionaryErrors, TrailingTokens)
{
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<scalar>("deltaT"); }),
                   "system/controlDict:16: keyword 'deltaT': expected a single value, found 2 "
                   "tokens"));
}

TEST(DictionaryErrors, OutOfRange)
{
    const std::string scalarError = getError([](const Dictionary& d) { d.get<scalar>("big"); });
    EXPECT_TRUE(startsWith(scalarError, "system/controlDict:18: keyword 'big': expected a number"));
    EXPECT_TRUE(contains(scalarError, "out of range"));
    const std::string labelError = getError([](const Dictionary& d) { d.get<label>("huge"); });
    EXPECT_TRUE(
        startsWith(labelError, "system/controlDict:19: keyword 'huge': expected an integer"));
    EXPECT_TRUE(contains(labelError, "out of range"));
    const std::string intError =
        getError([](const Dictionary& d) { d.get<std::vector<int>>("ints"); });
    EXPECT_TRUE(startsWith(intError, "system/controlDict:25: keyword 'ints': list element 2: "
                                     "expected an integer"));
}

TEST(DictionaryErrors, ListElementsAndCounts)
{
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<std::vector<vector>>("points"); }),
                   "system/controlDict:20: keyword 'points': list count 3 does not match "
                   "its 2 elements"));
    EXPECT_TRUE(startsWith(
        getError([](const Dictionary& d) { d.get<std::vector<vector>>("vectors"); }),
        "system/controlDict:22: keyword 'vectors': list element 2: expected a vector (x z), "
        "found '(1 x)'"));
    EXPECT_TRUE(
        startsWith(getError([](const Dictionary& d) { d.get<std::vector<scalar>>("count"); }),
                   "system/controlDict:23: keyword 'count': invalid list count '-1'"));
    // A multi-line list reports the line of the bad element.
    const Dictionary d = Dictionary::readString("a\n(\n  1\n  x\n);", "f");
    EXPECT_TRUE(startsWith(fatalMessage([&] { d.get<std::vector<scalar>>("a"); }),
                           "f:4: keyword 'a': list element 2: expected a number, found 'x'"));
}

TEST(DictionaryErrors, NotFoundWithSuggestion)
{
    EXPECT_EQ(getError([](const Dictionary& d) { d.get<scalar>("endtime"); }),
              "system/controlDict:1: keyword 'endtime' not found in dictionary "
              "'system/controlDict' (did you mean 'endTime'?)");
    EXPECT_EQ(getError([](const Dictionary& d) { d.get<scalar>("purgeWrite"); }),
              "system/controlDict:1: keyword 'purgeWrite' not found in dictionary "
              "'system/controlDict'");
    // In a sub-dictionary: its line and scoped name.
    EXPECT_EQ(getError([](const Dictionary& d) { d.subDict("pressure").get<word>("solvr"); }),
              "system/controlDict:21: keyword 'solvr' not found in dictionary "
              "'system/controlDict/pressure' (did you mean 'solver'?)");
    EXPECT_TRUE(startsWith(getError([](const Dictionary& d) { d.subDict("nothing"); }),
                           "system/controlDict:1: keyword 'nothing' not found"));
    EXPECT_FALSE(
        contains(getError([](const Dictionary& d) { d.get<word>("FoamFil"); }), "did you mean"));
}

TEST(DictionaryErrors, GetWordAllowed)
{
    EXPECT_EQ(getError(
                  [](const Dictionary& d) {
                      d.getWord("writeControl", {"timeStep", "runTime", "adjustableRunTime"});
                  }),
              "system/controlDict:11: keyword 'writeControl': 'sometimes' is not one of: timeStep "
              "runTime adjustableRunTime");
    const Dictionary d = Dictionary::readString("writeControl runtime;", "c");
    EXPECT_TRUE(contains(fatalMessage(
                             [&] {
                                 d.getWord("writeControl", {"timeStep", "runTime"});
                             }),
                         "c:1: keyword 'writeControl': 'runtime' is not one of: timeStep runTime "
                         "(did you mean 'runTime'?)"));
}

TEST(DictionaryErrors, ErrorHelper)
{
    EXPECT_EQ(getError([](const Dictionary& d) { d.error("startTime", "must be positive"); }),
              "system/controlDict:10: keyword 'startTime': must be positive");
    EXPECT_EQ(
        getError([](const Dictionary& d) { d.subDict("pressure").error("tol", "is needed"); }),
        "system/controlDict:21: keyword 'tol': is needed");
}

TEST(DictionaryErrors, MissingSemicolon)
{
    EXPECT_EQ(parseError("application x;\ndeltaT 1e-3\nendTime 10;\n"),
              "test:2: keyword 'deltaT': missing ';'");
    EXPECT_EQ(parseError("a { b 1 }"), "test:1: keyword 'b': missing ';'");
    EXPECT_EQ(parseError("a 1;\nb 2"), "test:2: keyword 'b': missing ';'");
    EXPECT_EQ(parseError("a 1;\nb"), "test:2: keyword 'b': missing ';'");
    EXPECT_EQ(parseError("a 1;\nb 2\np { x 1; }"), "test:2: keyword 'b': missing ';'");
    EXPECT_EQ(parseError("a 1;\nb 2 { x 1; }"), "test:2: keyword 'b': missing ';'");
    EXPECT_EQ(parseError("a\n{\n  b (1 2)\n  c 3;\n}"), "test:3: keyword 'b': missing ';'");
    EXPECT_EQ(parseError("a 1\n#include \"x\""), "test:1: keyword 'a': missing ';'");
}

TEST(DictionaryErrors, UnclosedAndUnexpected)
{
    EXPECT_EQ(parseError("a 1;\np\n{\n  b 1;\n"), "test:3: unclosed '{' opened at line 3");
    EXPECT_EQ(parseError("a (1 2\n\n"), "test:1: unclosed '(' opened at line 1");
    EXPECT_EQ(parseError("a 1;\nb (1 2;\nc 3;\n"), "test:2: unclosed '(' opened at line 2");
    EXPECT_EQ(parseError("a [0 1;\n"), "test:1: unclosed '[' opened at line 1");
    EXPECT_EQ(parseError("a (1 ];\n"), "test:1: unclosed '(' opened at line 1");
    EXPECT_EQ(parseError("a ((1 2) }\n"), "test:1: unclosed '(' opened at line 1");
    EXPECT_EQ(parseError("a 1;\n}\n"), "test:2: unexpected '}'");
    EXPECT_EQ(parseError("a 1 );\n"), "test:1: unexpected ')'");
    EXPECT_EQ(parseError("a ];\n"), "test:1: unexpected ']'");
    EXPECT_EQ(parseError("a 1;\n\n3 4;"), "test:3: expected a keyword, found '3'");
    EXPECT_EQ(parseError("(a b);"), "test:1: expected a keyword, found '('");
    EXPECT_EQ(parseError("\"\" 1;"), "test:1: expected a keyword, found '\"\"'");
}

TEST(DictionaryErrors, Directives)
{
    EXPECT_EQ(parseError("a 1;\n#inputMode merge;\n"), "test:2: unknown directive '#inputMode'");
    EXPECT_EQ(parseError("a #calc \"1+1\";\n"), "test:1: unknown directive '#calc'");
    EXPECT_EQ(parseError("a (#include \"x\");\n"),
              "test:1: directive '#include' is not allowed inside a value");
    EXPECT_EQ(parseError("#include\n"), "test:1: #include: expected a file name");
    EXPECT_EQ(parseError("#include ;\n"), "test:1: #include: expected a file name");
}

TEST(DictionaryErrors, EmptyInput)
{
    EXPECT_EQ(parseError(""), "test:1: file is empty");
    EXPECT_EQ(parseError("  // nothing\n/* at all */\n"), "test:1: file is empty");
}

TEST(DictionaryErrors, CannotOpenFile)
{
    EXPECT_EQ(fatalMessage([] { Dictionary::readFile("no/such/controlDict"); }),
              "no/such/controlDict: cannot open file");
    EXPECT_TRUE(
        contains(fatalMessage([] { Dictionary::readFile(ISPH_TEST_INPUTS); }), "cannot open file"));
}

TEST(DictionaryErrors, DeepNestingIsAnErrorNotACrash)
{
    std::string braces;
    for (int i = 0; i < 100000; ++i)
    {
        braces += "a { ";
    }
    EXPECT_TRUE(contains(parseError(braces), "nested more than"));
    // Deep brackets are fine to parse (no recursion) and to look up.
    const std::string parens = "a " + std::string(100000, '(') + std::string(100000, ')') + ";";
    const Dictionary d = Dictionary::readString(parens, "p");
    EXPECT_TRUE(
        contains(fatalMessage([&] { d.get<scalar>("a"); }), "expected a number, found '(((("));
    EXPECT_TRUE(contains(fatalMessage([&] { d.get<std::vector<vector>>("a"); }),
                         "list element 1: expected a vector (x z)"));
    EXPECT_EQ(Dictionary::readString(d.toString(), "q").findEntry("a")->tokens.size(), 200000u);
}

// Malformed sample files, read by path: messages start with the path as given.
TEST(DictionaryErrors, MalformedInputFiles)
{
    struct Case
    {
        const char* file;
        const char* expected; // after "<path>:"
    };
    const Case cases[] = {
        {"missingSemicolon", "4: keyword 'deltaT': missing ';'"},
        {"unclosedBrace", "4: unclosed '{' opened at line 4"},
        {"unclosedList", "1: unclosed '(' opened at line 1"},
        {"unknownDirective", "2: unknown directive '#inputMode'"},
        {"emptyFile", "1: file is empty"},
        {"unterminatedString", "2: a string must end on the line it starts"},
    };
    for (const Case& c : cases)
    {
        const std::string path = inputPath(c.file);
        EXPECT_TRUE(
            startsWith(fatalMessage([&] { Dictionary::readFile(path); }), path + ":" + c.expected))
            << c.file;
    }
    const std::string path = inputPath("typeMismatch");
    const Dictionary d = Dictionary::readFile(path);
    EXPECT_EQ(fatalMessage([&] { d.get<scalar>("endTime"); }),
              path + ":12: keyword 'endTime': expected a number, found 'ten'");
    EXPECT_EQ(fatalMessage([&] { d.get<scalar>("endTme"); }),
              path + ":1: keyword 'endTme' not found in dictionary '" + path +
                  "' (did you mean 'endTime'?)");
}
