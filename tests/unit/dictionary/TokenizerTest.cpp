// Tests of the dictionary tokenizer: token kinds, numbers, strings, comments, line numbers.

#include "DictionaryTestSupport.hpp"

#include "ISPH/dictionary/Tokenizer.hpp"

#include <gtest/gtest.h>

using namespace ISPH;
using ISPH::test::contains;
using ISPH::test::fatalMessage;
using ISPH::test::startsWith;

namespace
{

std::vector<Token> tokens(const std::string& text)
{
    return Tokenizer::tokenize(text, "f");
}

} // namespace

TEST(Tokenizer, KindsOfTokens)
{
    const auto t = tokens("application ispHMudFoam; g (0 -9.81); \"a b\" {}[]");
    ASSERT_EQ(t.size(), 14u);
    EXPECT_EQ(t[0].type, Token::Type::Word);
    EXPECT_EQ(t[0].text, "application");
    EXPECT_EQ(t[1].text, "ispHMudFoam");
    EXPECT_TRUE(t[2].isPunctuation(';'));
    EXPECT_TRUE(t[4].isPunctuation('('));
    EXPECT_EQ(t[5].type, Token::Type::Number);
    EXPECT_TRUE(t[5].isInteger);
    EXPECT_EQ(t[6].number, -9.81);
    EXPECT_FALSE(t[6].isInteger);
    EXPECT_TRUE(t[7].isPunctuation(')'));
    EXPECT_EQ(t[9].type, Token::Type::String);
    EXPECT_EQ(t[9].text, "a b");
    EXPECT_TRUE(t[10].isPunctuation('{'));
    EXPECT_TRUE(t[11].isPunctuation('}'));
    EXPECT_TRUE(t[12].isPunctuation('['));
    EXPECT_TRUE(t[13].isPunctuation(']'));
    for (const Token& token : t)
    {
        EXPECT_EQ(token.file, "f");
        EXPECT_EQ(token.line, 1);
    }
}

TEST(Tokenizer, WordCharacters)
{
    const auto t = tokens("a_b.c:d-e+f<g>h/i|j system/controlDict $x #include -inf");
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t[0].text, "a_b.c:d-e+f<g>h/i|j");
    EXPECT_EQ(t[1].text, "system/controlDict");
    EXPECT_EQ(t[2].text, "$x");
    EXPECT_EQ(t[3].text, "#include");
    EXPECT_EQ(t[4].text, "-inf");
    for (const Token& token : t)
    {
        EXPECT_EQ(token.type, Token::Type::Word) << token.text;
    }
}

TEST(Tokenizer, Numbers)
{
    struct Case
    {
        const char* text;
        double value;
        bool isInteger;
    };
    const Case cases[] = {{"10", 10, true},      {"-3", -3, true},       {"+4", 4, true},
                          {"1e-3", 1e-3, false}, {".5", 0.5, false},     {"-.5e+2", -50, false},
                          {"1.", 1, false},      {"2.5E3", 2500, false}, {"0", 0, true},
                          {"007", 7, true}};
    for (const Case& c : cases)
    {
        const auto t = tokens(c.text);
        ASSERT_EQ(t.size(), 1u) << c.text;
        EXPECT_EQ(t[0].type, Token::Type::Number) << c.text;
        EXPECT_EQ(t[0].number, c.value) << c.text;
        EXPECT_EQ(t[0].isInteger, c.isInteger) << c.text;
        EXPECT_EQ(t[0].text, c.text);
    }
    // Things that start like a number but are not one are words.
    for (const char* text : {"2D", "1.2.3", "1e", "1e+", "-", "+", ".", "-.", "0x10", "1,5"})
    {
        const auto t = tokens(text);
        ASSERT_EQ(t.size(), 1u) << text;
        EXPECT_EQ(t[0].type, Token::Type::Word) << text;
    }
    // Out-of-range exponents still tokenize (the typed getter reports them).
    EXPECT_TRUE(std::isinf(tokens("1e999")[0].number));
    EXPECT_EQ(tokens("1e-999")[0].type, Token::Type::Number);
}

TEST(Tokenizer, CountedListAndDimensionSet)
{
    const auto t = tokens("3(1 2 3) [0 1 -2 0 0 0 0]");
    ASSERT_EQ(t.size(), 15u);
    EXPECT_EQ(t[0].type, Token::Type::Number);
    EXPECT_TRUE(t[1].isPunctuation('('));
    EXPECT_TRUE(t[5].isPunctuation(')'));
    EXPECT_TRUE(t[6].isPunctuation('['));
    EXPECT_EQ(t[9].number, -2);
    EXPECT_TRUE(t[14].isPunctuation(']'));
}

TEST(Tokenizer, CommentsAndLineNumbers)
{
    const auto t = tokens("a // comment ; {\n"
                          "/* block\n"
                          "   comment */ b\n"
                          "c/*x*/d e//f\n"
                          "\"one line\"\n g\n");
    ASSERT_EQ(t.size(), 7u);
    EXPECT_EQ(t[0].text, "a");
    EXPECT_EQ(t[0].line, 1);
    EXPECT_EQ(t[1].text, "b");
    EXPECT_EQ(t[1].line, 3);
    EXPECT_EQ(t[2].text, "c");
    EXPECT_EQ(t[3].text, "d");
    EXPECT_EQ(t[4].text, "e");
    EXPECT_EQ(t[4].line, 4);
    EXPECT_EQ(t[5].text, "one line");
    EXPECT_EQ(t[5].line, 5);
    EXPECT_EQ(t[6].text, "g");
    EXPECT_EQ(t[6].line, 6);
}

TEST(Tokenizer, StringEscapes)
{
    const auto t = tokens(R"("a \"b\" \\ c \n")");
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].text, "a \"b\" \\ c \\n");
    EXPECT_EQ(Tokenizer::render(t[0]), R"("a \"b\" \\ c \\n")");
    EXPECT_EQ(tokens(Tokenizer::render(t[0]))[0].text, t[0].text);
}

TEST(Tokenizer, BracedMacroIsOneWord)
{
    const auto t = tokens("${water.rho} $a");
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].text, "${water.rho}");
    EXPECT_TRUE(contains(fatalMessage([] { tokens("x\n${a b}"); }), "f:2: unterminated '${'"));
}

TEST(Tokenizer, UnterminatedStringNamesOpeningLine)
{
    const std::string message = fatalMessage([] { tokens("a 1;\nb \"open"); });
    EXPECT_TRUE(startsWith(message, "f:2: "));
    EXPECT_TRUE(contains(message, "unterminated string"));
}

// A string ends on its own line: a newline inside it is an error at the opening line, so that
// no message spans several lines.
TEST(Tokenizer, StringAcrossLinesIsRefused)
{
    const std::string message = fatalMessage([] { tokens("a 1;\nb \"open\nclose\";\n"); });
    EXPECT_TRUE(startsWith(message, "f:2: "));
    EXPECT_TRUE(contains(message, "must end on the line it starts"));
}

// A NUL (or another control character) inside a string would cut it, e.g. #include
// "inc1<NUL>junk" including inc1, and cut the messages that quote it.
TEST(Tokenizer, ControlCharacterInStringIsRefused)
{
    for (const char control : {'\0', '\t', '\x01', '\x7f'})
    {
        std::string text = "a 1;\n#include \"inc1";
        text += control;
        text += "junk\"\n";
        const std::string message = fatalMessage([&] { tokens(text); });
        EXPECT_TRUE(startsWith(message, "f:2: ")) << message;
        EXPECT_TRUE(contains(message, "control character (code " +
                                          std::to_string(static_cast<unsigned char>(control))))
            << message;
    }
}

TEST(Tokenizer, UnterminatedCommentNamesOpeningLine)
{
    const std::string message = fatalMessage([] { tokens("a 1;\n\n/* open\n\n"); });
    EXPECT_TRUE(startsWith(message, "f:3: "));
    EXPECT_TRUE(contains(message, "unterminated comment"));
    // "*/" alone is just a word, "/*/" is not a closed comment.
    EXPECT_TRUE(contains(fatalMessage([] { tokens("/*/"); }), "unterminated comment"));
}

TEST(Tokenizer, ControlCharacterIsAnError)
{
    const std::string message = fatalMessage([] { tokens(std::string("a\n b\x01", 5)); });
    EXPECT_TRUE(startsWith(message, "f:2: "));
    EXPECT_TRUE(contains(message, "invalid character"));
    // Bytes above 127 (UTF-8) are word characters.
    EXPECT_EQ(tokens("r\xc3\xa9sum\xc3\xa9")[0].type, Token::Type::Word);
}

TEST(Tokenizer, RenderSpacing)
{
    EXPECT_EQ(Tokenizer::render(tokens("( 0  -9.81 )")), "(0 -9.81)");
    EXPECT_EQ(Tokenizer::render(tokens("3 ( a b c )")), "3(a b c)");
    EXPECT_EQ(Tokenizer::render(tokens("uniform [ 0 1 ] ( 1 2 ) \"s\"")),
              "uniform [0 1] (1 2) \"s\"");
}
