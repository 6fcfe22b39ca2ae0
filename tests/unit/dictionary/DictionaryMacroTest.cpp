// Tests of $macro substitution: plain, scoped, absolute, parent scope, dictionary merge.

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::parseError;
using ISPH::test::startsWith;

TEST(DictionaryMacro, Plain)
{
    const Dictionary d = Dictionary::readString("rho 1000;\nrho2 $rho;\ng (0 -9.81);\n"
                                                "list ($rho 2 $rho);\nv $g;\n",
                                                "d");
    EXPECT_EQ(d.get<scalar>("rho2"), 1000);
    EXPECT_EQ(d.get<std::vector<scalar>>("list"), (std::vector<scalar>{1000, 2, 1000}));
    EXPECT_EQ(d.get<vector>("v"), vector(0, -9.81));
}

TEST(DictionaryMacro, ScopedAndAbsolute)
{
    const Dictionary d =
        Dictionary::readString("water { rho 1000; props { nu 1e-6; } }\n"
                               "rho $water.rho;\n"
                               "nu $water.props.nu;\n"
                               "braced ${water.rho};\n"
                               "mud { water { rho 1; } a $water.rho; b $:water.rho; }\n",
                               "d");
    EXPECT_EQ(d.get<scalar>("rho"), 1000);
    EXPECT_EQ(d.get<scalar>("nu"), 1e-6);
    EXPECT_EQ(d.get<scalar>("braced"), 1000);
    EXPECT_EQ(d.subDict("mud").get<scalar>("a"), 1);    // nearest scope first
    EXPECT_EQ(d.subDict("mud").get<scalar>("b"), 1000); // absolute from the top
}

TEST(DictionaryMacro, SubDictionaryRefersToParent)
{
    const Dictionary d =
        Dictionary::readString("nu 1e-6;\n"
                               "outer { rho 1000; inner { a $nu; b $rho; c $..rho; } }\n",
                               "d");
    const Dictionary& inner = d.subDict("outer").subDict("inner");
    EXPECT_EQ(inner.get<scalar>("a"), 1e-6);
    EXPECT_EQ(inner.get<scalar>("b"), 1000);
    EXPECT_EQ(inner.get<scalar>("c"), 1000);
}

TEST(DictionaryMacro, DictionaryMerge)
{
    const Dictionary d = Dictionary::readString("defaults { nu 1e-6; rho 1000; sub { x 1; } }\n"
                                                "mud { $defaults; rho 1300; sub { y 2; } }\n",
                                                "d");
    const Dictionary& mud = d.subDict("mud");
    EXPECT_EQ(mud.toc(), (std::vector<std::string>{"nu", "rho", "sub"}));
    EXPECT_EQ(mud.get<scalar>("nu"), 1e-6);
    EXPECT_EQ(mud.get<scalar>("rho"), 1300); // later entries override merged ones
    EXPECT_EQ(mud.subDict("sub").toc(), (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(mud.subDict("sub").name(), "d/mud/sub");
    // The source is unchanged.
    EXPECT_EQ(d.subDict("defaults").get<scalar>("rho"), 1000);
    EXPECT_FALSE(d.subDict("defaults").subDict("sub").found("y"));
}

TEST(DictionaryMacro, DictionaryAsValueIsCopied)
{
    const Dictionary d =
        Dictionary::readString("water { rho 1000; }\nwater2 $water;\nwater3 { $water; }\n", "d");
    EXPECT_TRUE(d.isDict("water2"));
    EXPECT_EQ(d.subDict("water2").get<scalar>("rho"), 1000);
    EXPECT_EQ(d.subDict("water2").name(), "d/water2");
    EXPECT_EQ(d.subDict("water3").get<scalar>("rho"), 1000);
}

TEST(DictionaryMacro, ErrorsPointAtTheMacro)
{
    const Dictionary d = Dictionary::readString("word ten;\n\nx $word;\n", "d");
    EXPECT_TRUE(startsWith(fatalMessage([&] { d.get<scalar>("x"); }),
                           "d:3: keyword 'x': expected a number, found 'ten'"));
}

TEST(DictionaryMacro, UnknownMacro)
{
    EXPECT_TRUE(startsWith(parseError("a 1;\nb $c;\n"), "test:2: unknown macro '$c'"));
    EXPECT_TRUE(startsWith(parseError("a { b 1; }\nc $a.x;\n"), "test:2: unknown macro '$a.x'"));
    EXPECT_TRUE(startsWith(parseError("a 1;\nc $a.b;\n"), "test:2: unknown macro '$a.b'"));
    EXPECT_TRUE(startsWith(parseError("a 1;\n\nc $:b;\n"), "test:3: unknown macro '$:b'"));
    EXPECT_TRUE(startsWith(parseError("a { b $...x; }"), "test:1: unknown macro '$...x'"));
    EXPECT_TRUE(startsWith(parseError("a $;"), "test:1: unknown macro '$'"));
    EXPECT_TRUE(startsWith(parseError("a $a..b;"), "test:1: unknown macro '$a..b'"));
    EXPECT_TRUE(
        contains(parseError("a\n{\n    $nothing;\n}\n"), "test:3: unknown macro '$nothing'"));
    // A macro cannot refer to itself or to later entries: they are expanded when read.
    EXPECT_TRUE(contains(parseError("a $a;"), "unknown macro '$a'"));
    EXPECT_TRUE(contains(parseError("a $b;\nb 1;"), "unknown macro '$b'"));
}

TEST(DictionaryMacro, MisusedMacros)
{
    EXPECT_TRUE(contains(parseError("a 1;\n{\n"), "expected a keyword"));
    EXPECT_TRUE(
        startsWith(parseError("a 1;\nb { $a; }\n"), "test:2: macro '$a' is not a dictionary"));
    EXPECT_TRUE(
        startsWith(parseError("a { x 1; }\nb (1 $a);\n"), "test:2: macro '$a' names a dictionary"));
    EXPECT_TRUE(
        startsWith(parseError("a { x 1; }\nb { $a x 1; }\n"), "test:2: missing ';' after '$a'"));
}

TEST(DictionaryMacro, ExponentialExpansionIsRejected)
{
    std::string text = "a0 (1 2);\n";
    for (int i = 1; i <= 40; ++i)
    {
        text += "a" + std::to_string(i) + " ($a" + std::to_string(i - 1) + " $a" +
                std::to_string(i - 1) + ");\n";
    }
    EXPECT_TRUE(contains(parseError(text), "macro expansion too large"));

    std::string dicts = "d0 { x 1; }\n";
    for (int i = 1; i <= 40; ++i)
    {
        dicts += "d" + std::to_string(i) + " { a $d" + std::to_string(i - 1) + "; b $d" +
                 std::to_string(i - 1) + "; }\n";
    }
    EXPECT_TRUE(contains(parseError(dicts), "macro expansion too large"));
}

TEST(DictionaryMacro, NestingThroughCopiesIsBounded)
{
    // Each copy nests the previous one a level deeper.
    std::string text = "d0 { x 1; }\n";
    for (int i = 1; i <= 150; ++i)
    {
        text += "d" + std::to_string(i) + " { a $d" + std::to_string(i - 1) + "; }\n";
    }
    EXPECT_TRUE(contains(parseError(text), "nested more than"));
}
