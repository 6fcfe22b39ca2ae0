#pragma once
// Parser of the dictionary reader: builds a Dictionary from Tokens, handling sub-dictionaries,
// lists, overrides, $macros and #include. Internal to the dictionary reader.

#include "ISPH/dictionary/Dictionary.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ISPH
{

class DictionaryParser
{
public:
    static Dictionary parseFile(const std::string& path);
    static Dictionary parseString(const std::string& text, const std::string& name,
                                  const std::string& directory);
    /// The work of Dictionary::set(): `valueText` is a value or a "{ ... }" sub-dictionary.
    static void parseSetValue(Dictionary& dictionary, const std::string& keyword,
                              const std::string& valueText);

    /// Limits that keep hostile or broken input from exhausting the stack or the memory.
    static constexpr int maxNesting = 100;             // sub-dictionaries inside each other
    static constexpr std::size_t maxIncludeDepth = 32; // files open inside each other
    static constexpr std::size_t maxIncludes = 1000;   // #include directives per read
    static constexpr std::size_t maxCopies = 250000;   // tokens and entries copied by macros

private:
    /// The tokens of one file (or string) being parsed.
    struct Source
    {
        std::vector<Token> tokens;
        std::size_t position = 0;
        std::string file;      // name for messages
        std::string directory; // where its #include files are looked for

        bool atEnd() const { return position >= tokens.size(); }
        const Token& peek() const { return tokens[position]; }
        const Token& next() { return tokens[position++]; }
    };

    // Files being read, outermost first: name for messages and canonical path.
    std::vector<std::pair<std::string, std::string>> includeChain_;
    std::size_t includes_ = 0;
    std::size_t copies_ = 0;

    Dictionary parseTop(Source& source, const std::string& key);
    void parseBody(Dictionary& dictionary, Source& source, const Token* openBrace);
    void parseEntry(Dictionary& dictionary, Source& source, const Token& keyword,
                    bool mergeDictionaries);
    void parseDirective(Dictionary& dictionary, Source& source, const Token& directive);
    void mergeMacro(Dictionary& dictionary, Source& source, const Token& macro);
    std::vector<Token> collectValue(Source& source, const Token& keyword);
    std::vector<Token> expandMacros(const Dictionary& dictionary, const std::vector<Token>& raw);
    const Entry& resolveMacro(const Dictionary& dictionary, const Token& macro);
    /// A deep copy of `source` (fresh used flags), to become a sub-dictionary of `parent`.
    std::shared_ptr<Dictionary> copyForMacro(const Dictionary& source, const Dictionary& parent,
                                             const Token& macro);
    void countCopies(std::size_t count, const Token& at);
    /// Number of dictionaries above `dictionary`.
    static int nesting(const Dictionary& dictionary);
};

} // namespace ISPH
