// Tests of the writer: set(), toString() round trip, and formatScalar().

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::inputPath;

namespace
{

// Same keywords in the same order, same value tokens (type and text), recursively.
void expectSameValues(const Dictionary& a, const Dictionary& b)
{
    ASSERT_EQ(a.toc(), b.toc()) << a.name();
    for (const std::string& keyword : a.toc())
    {
        const Entry* x = a.findEntry(keyword);
        const Entry* y = b.findEntry(keyword);
        ASSERT_EQ(x->isDictionary(), y->isDictionary()) << keyword;
        if (x->isDictionary())
        {
            expectSameValues(*x->dictionary, *y->dictionary);
            continue;
        }
        ASSERT_EQ(x->tokens.size(), y->tokens.size()) << keyword;
        for (std::size_t i = 0; i < x->tokens.size(); ++i)
        {
            EXPECT_EQ(x->tokens[i].type, y->tokens[i].type) << keyword;
            EXPECT_EQ(x->tokens[i].text, y->tokens[i].text) << keyword;
            EXPECT_EQ(x->tokens[i].number, y->tokens[i].number) << keyword;
        }
    }
}

} // namespace

TEST(DictionaryWrite, SetAddsAndReplaces)
{
    Dictionary d;
    d.set("endTime", "10");
    d.set("g", "(0 -9.81)");
    d.set("title", "\"two words\"");
    d.set("deltaT", formatScalar(1e-3));
    d.set("endTime", "12"); // replaces in place
    d.set("pressure", "{ solver CG; tolerance 1e-6; }");
    d.set("flag", "");
    EXPECT_EQ(d.toc(),
              (std::vector<std::string>{"endTime", "g", "title", "deltaT", "pressure", "flag"}));
    EXPECT_EQ(d.get<label>("endTime"), 12);
    EXPECT_EQ(d.get<vector>("g"), vector(0, -9.81));
    EXPECT_EQ(d.get<word>("title"), "two words");
    EXPECT_EQ(d.get<scalar>("deltaT"), 1e-3);
    EXPECT_EQ(d.subDict("pressure").get<word>("solver"), "CG");
    EXPECT_TRUE(d.findEntry("flag")->tokens.empty());
    // Replacing a sub-dictionary replaces it (no merge).
    d.set("pressure", "{ solver BiCGSTAB; }");
    EXPECT_EQ(d.subDict("pressure").toc(), (std::vector<std::string>{"solver"}));
    d.set("pressure", "1");
    EXPECT_FALSE(d.isDict("pressure"));
    // Macros refer to the dictionary's entries.
    d.set("copy", "$endTime");
    EXPECT_EQ(d.get<label>("copy"), 12);
}

TEST(DictionaryWrite, SetRejectsMalformedValues)
{
    Dictionary d = Dictionary::readString("a 1;", "system/x");
    EXPECT_TRUE(
        contains(fatalMessage([&] { d.set("b", "1; c 2"); }), "keyword 'b': set: unexpected 'c'"));
    EXPECT_TRUE(contains(fatalMessage([&] { d.set("b", "(1 2"); }), "unclosed '('"));
    EXPECT_TRUE(contains(fatalMessage([&] { d.set("b", "{ x 1; "); }), "unclosed '{'"));
    EXPECT_TRUE(contains(fatalMessage([&] { d.set("b", "\"open"); }), "unterminated string"));
    EXPECT_TRUE(
        contains(fatalMessage([&] { d.set("b", "$nothing"); }), "unknown macro '$nothing'"));
    EXPECT_TRUE(contains(fatalMessage([&] { d.set("", "1"); }), "empty keyword"));
    EXPECT_EQ(d.toc(), (std::vector<std::string>{"a"}));
}

TEST(DictionaryWrite, ToStringFormat)
{
    Dictionary d = Dictionary::readString("a 1;", "system/controlDict");
    d.set("g", "( 0 -9.81 )");
    d.set("sub", "{ x 3(1 2 3); }");
    EXPECT_EQ(d.toString(), "a               1;\n"
                            "g               (0 -9.81);\n"
                            "sub\n"
                            "{\n"
                            "    x               3(1 2 3);\n"
                            "}\n");
    const std::string withHeader = d.toString("dictionary");
    EXPECT_EQ(withHeader.substr(0, withHeader.find("a  ")), "FoamFile\n"
                                                            "{\n"
                                                            "    version     2.0;\n"
                                                            "    format      ascii;\n"
                                                            "    class       dictionary;\n"
                                                            "    object      controlDict;\n"
                                                            "}\n\n");
    const Dictionary back = Dictionary::readString(withHeader, "back");
    EXPECT_EQ(back.subDict("FoamFile").get<word>("object"), "controlDict");
    EXPECT_EQ(back.toc(), d.toc());
}

TEST(DictionaryWrite, RoundTripOfTheSampleFile)
{
    const Dictionary original = Dictionary::readFile(inputPath("controlDict"));
    const std::string text = original.toString("dictionary");
    const Dictionary back = Dictionary::readString(text, "back");
    expectSameValues(original, back);
    EXPECT_EQ(back.get<vector>("g"), vector(0, -9.81));
    EXPECT_EQ(back.get<word>("title"), "a \"quoted\" string");
    EXPECT_EQ(back.toString(), original.toString()); // stable
}

TEST(DictionaryWrite, RoundTripOfOddKeywordsAndStrings)
{
    Dictionary d;
    d.set("\"(U|k)\"", "1"); // a quoted keyword text is part of the name here
    const std::vector<std::string> keywords = {"(U|k)", "two words",  "$notAMacro", "#notDirective",
                                               "12",    "semi;colon", "quote\"d",   "back\\slash"};
    for (std::size_t i = 0; i < keywords.size(); ++i)
    {
        d.set(keywords[i], std::to_string(i));
    }
    d.set("s", "\"with \\\"quotes\\\" and \\\\ backslash // not a comment\"");
    d.set("w", "-inf");
    d.set("n", formatScalar(0.1 + 0.2));
    const Dictionary back = Dictionary::readString(d.toString(), "back");
    expectSameValues(d, back);
    for (std::size_t i = 0; i < keywords.size(); ++i)
    {
        EXPECT_EQ(back.get<label>(keywords[i]), static_cast<label>(i)) << keywords[i];
    }
    EXPECT_EQ(back.get<word>("s"), "with \"quotes\" and \\ backslash // not a comment");
    EXPECT_EQ(back.get<scalar>("n"), 0.1 + 0.2);
}

TEST(FormatScalar, ShortestRoundTrip)
{
    EXPECT_EQ(formatScalar(0.05), "0.05");
    EXPECT_EQ(formatScalar(12), "12");
    EXPECT_EQ(formatScalar(1e-6), "1e-06");
    EXPECT_EQ(formatScalar(0.1 + 0.2), "0.30000000000000004");
    EXPECT_EQ(formatScalar(0), "0");
    EXPECT_EQ(formatScalar(-2.5), "-2.5");
    EXPECT_EQ(formatScalar(1e20), "1e+20");
    EXPECT_EQ(formatScalar(123456789), "123456789");
    EXPECT_EQ(formatScalar(-10), "-10"); // not -1e+01
    EXPECT_EQ(formatScalar(200), "200");
    EXPECT_EQ(formatScalar(300000), "300000");
    EXPECT_EQ(formatScalar(1e6), "1e+06");
    for (const double value :
         {1.0 / 3, std::acos(-1.0), 9.81, 1e-300, 5e-324, 1.7976931348623157e308})
    {
        EXPECT_EQ(std::strtod(formatScalar(value).c_str(), nullptr), value) << value;
    }
}

TEST(FormatScalar, ReadsBackThroughTheDictionary)
{
    for (const double value : {0.05, 1e-3, 2.0 / 3, -1e-12, 1e10})
    {
        Dictionary d;
        d.set("v", formatScalar(value));
        EXPECT_EQ(Dictionary::readString(d.toString(), "x").get<scalar>("v"), value);
    }
}
