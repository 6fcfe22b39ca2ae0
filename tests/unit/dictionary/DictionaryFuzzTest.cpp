// Robustness of the reader: truncated, mutated and random inputs must parse or throw
// ISPH::FatalError (never another exception, a crash or a hang). Fixed seeds.

#include "DictionaryTestSupport.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

using namespace ISPH;
using ISPH::test::inputPath;

namespace
{

std::string sampleText()
{
    std::ifstream in(inputPath("controlDict"));
    std::ostringstream text;
    text << in.rdbuf();
    // Extra syntax beyond the sample file.
    text << "\nextra\n{\n    value nonuniform List<scalar> 2(1 2);\n    s ${pressure.solver};\n"
            "    w \"esc \\\" \\\\\";\n    d $..defaults;\n    $..defaults;\n"
            "    l ( a { x 1; } b { y (1 2); } );\n    n -.5e+3;\n}\n";
    return text.str();
}

// Parses `text`; on success also exercises look-ups, the writer and reportUnused.
// Returns false (after recording a failure) when something other than FatalError escaped.
bool parseOrFatal(const std::string& text, const std::string& directory, const std::string& what)
{
    try
    {
        const Dictionary d = Dictionary::readString(text, "fuzz", directory);
        for (const std::string& keyword : d.toc())
        {
            try
            {
                d.get<scalar>(keyword);
            }
            catch (const FatalError&)
            {
            }
            try
            {
                d.get<std::vector<vector>>(keyword);
            }
            catch (const FatalError&)
            {
            }
            try
            {
                d.getWord(keyword, {"a", "b"});
            }
            catch (const FatalError&)
            {
            }
        }
        const Dictionary back = Dictionary::readString(d.toString("dictionary"), "back", directory);
        if (back.toc() != d.toc())
        {
            ADD_FAILURE() << what << ": round trip changed the keywords";
            return false;
        }
        std::ostringstream unused;
        d.reportUnused(unused);
    }
    catch (const FatalError&)
    {
    }
    catch (const std::exception& error)
    {
        ADD_FAILURE() << what << ": " << error.what() << "\ninput:\n" << text;
        return false;
    }
    return true;
}

} // namespace

TEST(DictionaryFuzz, EveryPrefix)
{
    const std::string text = sampleText();
    const std::string directory = std::string(ISPH_TEST_INPUTS) + "/dictionary";
    int parsed = 0;
    for (std::size_t length = 0; length <= text.size(); ++length)
    {
        ASSERT_TRUE(parseOrFatal(text.substr(0, length), directory,
                                 "prefix of length " + std::to_string(length)));
        parsed += 1;
    }
    EXPECT_GT(parsed, 1000);
    // The whole text is valid.
    EXPECT_NO_THROW(Dictionary::readString(text, "fuzz", directory));
}

TEST(DictionaryFuzz, RandomMutations)
{
    const std::string text = sampleText();
    const std::string directory = std::string(ISPH_TEST_INPUTS) + "/dictionary";
    const std::string interesting = "(){}[];\"$#/*.:-+e0123456789 \n\t\\";
    std::mt19937 random(12345);
    for (int trial = 0; trial < 3000; ++trial)
    {
        std::string mutated = text;
        const int edits = 1 + static_cast<int>(random() % 4);
        for (int e = 0; e < edits; ++e)
        {
            const std::size_t at = random() % (mutated.size() + 1);
            const char c = random() % 3 == 0 ? static_cast<char>(random() % 256)
                                             : interesting[random() % interesting.size()];
            switch (random() % 3)
            {
            case 0: // replace
                if (at < mutated.size())
                {
                    mutated[at] = c;
                }
                break;
            case 1: // insert
                mutated.insert(mutated.begin() + static_cast<std::ptrdiff_t>(at), c);
                break;
            default: // delete a few characters
                mutated.erase(at, random() % 8);
                break;
            }
        }
        ASSERT_TRUE(parseOrFatal(mutated, directory, "mutation " + std::to_string(trial)));
    }
}

TEST(DictionaryFuzz, RandomTokenSoup)
{
    const std::vector<std::string> vocabulary = {"{",
                                                 "}",
                                                 "(",
                                                 ")",
                                                 "[",
                                                 "]",
                                                 ";",
                                                 "a",
                                                 "b",
                                                 "c",
                                                 "$a",
                                                 "$b",
                                                 "$:a.b",
                                                 "$a.b",
                                                 "$..a",
                                                 "${a}",
                                                 "$",
                                                 "#include",
                                                 "#includeIfPresent",
                                                 "#foo",
                                                 "\"s\"",
                                                 "\"x",
                                                 "/*",
                                                 "*/",
                                                 "//",
                                                 "\n",
                                                 "1",
                                                 "2.5",
                                                 "-3",
                                                 "1e999",
                                                 "3(",
                                                 "0(",
                                                 "FoamFile",
                                                 "on",
                                                 "\\",
                                                 "'",
                                                 "$.a",
                                                 "${"};
    std::mt19937 random(6789);
    for (int trial = 0; trial < 3000; ++trial)
    {
        std::string soup;
        const int length = 1 + static_cast<int>(random() % 40);
        for (int i = 0; i < length; ++i)
        {
            soup += vocabulary[random() % vocabulary.size()];
            soup += random() % 4 == 0 ? "" : " ";
        }
        ASSERT_TRUE(parseOrFatal(soup, ".", "soup " + std::to_string(trial)));
    }
}

TEST(DictionaryFuzz, SetWithRandomValues)
{
    const std::vector<std::string> vocabulary = {"{",  "}", "(",     ")",        ";", "a",
                                                 "$a", "1", "\"s\"", "#include", "x"};
    std::mt19937 random(42);
    for (int trial = 0; trial < 1000; ++trial)
    {
        Dictionary d = Dictionary::readString("a 1; s { t 2; }", "d");
        std::string value;
        const int length = static_cast<int>(random() % 10);
        for (int i = 0; i < length; ++i)
        {
            value += vocabulary[random() % vocabulary.size()] + " ";
        }
        try
        {
            d.set("k", value);
            EXPECT_TRUE(d.found("k"));
            EXPECT_EQ(Dictionary::readString(d.toString(), "b").toc(), d.toc()) << value;
        }
        catch (const FatalError&)
        {
        }
    }
}
