#pragma once
// Splits the text of a dictionary file into Tokens (words, numbers, "strings", punctuation),
// dropping whitespace and // and /* */ comments. Internal to the dictionary reader.

#include "ISPH/dictionary/Dictionary.hpp"

#include <string>
#include <vector>

namespace ISPH
{

class Tokenizer
{
public:
    /// Tokenizes `text`; `file` names it in messages and in every Token. Throws FatalError
    /// "file:line: ..." for an unterminated string, block comment or ${...}, or a control
    /// character.
    static std::vector<Token> tokenize(const std::string& text, const std::string& file);

    /// True when `text` is a complete number: [+-] digits [. digits] [e [+-] digits], with at
    /// least one digit before the exponent. `isInteger` tells whether it has no '.' or exponent.
    static bool isNumber(const std::string& text, bool& isInteger);

    /// "file:line: " prefix of error messages.
    static std::string location(const std::string& file, int line);
    static std::string location(const Token& token) { return location(token.file, token.line); }

    /// The token as it is written in a file (strings quoted and escaped).
    static std::string render(const Token& token);
    /// Tokens written on one line with OpenFOAM-style spacing: "(0 -9.81)", "3(a b c)".
    static std::string render(const std::vector<Token>& tokens, std::size_t begin = 0,
                              std::size_t end = std::string::npos);
};

} // namespace ISPH
