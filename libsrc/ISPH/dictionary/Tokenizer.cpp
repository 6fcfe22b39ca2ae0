// Tokenizer of the dictionary reader: turns file text into Tokens with file and line.

#include "ISPH/dictionary/Tokenizer.hpp"

#include "ISPH/core/Error.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace ISPH
{

namespace
{

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool isPunctuationChar(char c)
{
    return c == '(' || c == ')' || c == '{' || c == '}' || c == ';' || c == '[' || c == ']';
}

bool isControl(char c)
{
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && !isSpace(c)) || u == 0x7f;
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

// Value of a text that isNumber() accepted; overflow gives +-inf, underflow 0 or a denormal.
scalar numberValue(const std::string& text)
{
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (*begin == '+')
    {
        ++begin;
    }
    scalar value = 0;
    const auto result = std::from_chars(begin, end, value);
    if (result.ec == std::errc())
    {
        return value;
    }
    // Out of range: strtod saturates to HUGE_VAL or underflows towards zero.
    errno = 0;
    return std::strtod(text.c_str(), nullptr);
}

} // namespace

std::string Tokenizer::location(const std::string& file, int line)
{
    return (file.empty() ? std::string("<dictionary>") : file) + ":" + std::to_string(line) + ": ";
}

bool Tokenizer::isNumber(const std::string& text, bool& isInteger)
{
    std::size_t i = 0;
    const std::size_t n = text.size();
    if (i < n && (text[i] == '+' || text[i] == '-'))
    {
        ++i;
    }
    std::size_t digits = 0;
    while (i < n && isDigit(text[i]))
    {
        ++i;
        ++digits;
    }
    bool fraction = false;
    if (i < n && text[i] == '.')
    {
        fraction = true;
        ++i;
        while (i < n && isDigit(text[i]))
        {
            ++i;
            ++digits;
        }
    }
    if (digits == 0)
    {
        return false;
    }
    bool exponent = false;
    if (i < n && (text[i] == 'e' || text[i] == 'E'))
    {
        exponent = true;
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-'))
        {
            ++i;
        }
        std::size_t exponentDigits = 0;
        while (i < n && isDigit(text[i]))
        {
            ++i;
            ++exponentDigits;
        }
        if (exponentDigits == 0)
        {
            return false;
        }
    }
    isInteger = !fraction && !exponent;
    return i == n;
}

std::vector<Token> Tokenizer::tokenize(const std::string& text, const std::string& file)
{
    std::vector<Token> tokens;
    const std::size_t n = text.size();
    std::size_t i = 0;
    int line = 1;

    auto fail = [&](int at, const std::string& message)
    { throw FatalError(location(file, at) + message); };

    while (i < n)
    {
        const char c = text[i];
        if (c == '\n')
        {
            ++line;
            ++i;
            continue;
        }
        if (isSpace(c))
        {
            ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && text[i + 1] == '/')
        {
            while (i < n && text[i] != '\n')
            {
                ++i;
            }
            continue;
        }
        if (c == '/' && i + 1 < n && text[i + 1] == '*')
        {
            const int start = line;
            i += 2;
            while (i < n && !(text[i] == '*' && i + 1 < n && text[i + 1] == '/'))
            {
                if (text[i] == '\n')
                {
                    ++line;
                }
                ++i;
            }
            if (i >= n)
            {
                fail(start, "unterminated comment: '/*' opened at line " + std::to_string(start) +
                                " has no '*/'");
            }
            i += 2;
            continue;
        }
        if (isControl(c))
        {
            fail(line,
                 "invalid character (code " + std::to_string(static_cast<unsigned char>(c)) + ")");
        }

        Token token;
        token.file = file;
        token.line = line;
        token.begin = i;
        if (isPunctuationChar(c))
        {
            token.type = Token::Type::Punctuation;
            token.text = std::string(1, c);
            ++i;
        }
        else if (c == '"')
        {
            token.type = Token::Type::String;
            ++i;
            bool closed = false;
            while (i < n)
            {
                const char s = text[i];
                if (s == '"')
                {
                    closed = true;
                    ++i;
                    break;
                }
                if (s == '\\' && i + 1 < n && (text[i + 1] == '"' || text[i + 1] == '\\'))
                {
                    token.text += text[i + 1];
                    i += 2;
                    continue;
                }
                // A string stays on its line and holds printable text only: a NUL would cut it
                // (and the messages that quote it), a newline would spread an error over lines.
                if (s == '\n')
                {
                    fail(token.line, "a string must end on the line it starts: '\"' opened at "
                                     "line " +
                                         std::to_string(token.line) + " is not closed there");
                }
                if (isControl(s) || s == '\t' || s == '\r')
                {
                    fail(token.line, "control character (code " +
                                         std::to_string(static_cast<unsigned char>(s)) +
                                         ") inside a string");
                }
                token.text += s;
                ++i;
            }
            if (!closed)
            {
                fail(token.line, "unterminated string: '\"' opened at line " +
                                     std::to_string(token.line) + " is never closed");
            }
        }
        else
        {
            const std::size_t start = i;
            if (c == '$' && i + 1 < n && text[i + 1] == '{')
            {
                // ${scoped.name}: the braces belong to the macro.
                i += 2;
                while (i < n && text[i] != '}' && !isSpace(text[i]) && !isControl(text[i]))
                {
                    ++i;
                }
                if (i >= n || text[i] != '}')
                {
                    fail(line, "unterminated '${': expected '}'");
                }
                ++i;
            }
            else
            {
                while (i < n)
                {
                    const char w = text[i];
                    if (isSpace(w) || isPunctuationChar(w) || w == '"' || isControl(w))
                    {
                        break;
                    }
                    if (w == '/' && i + 1 < n && (text[i + 1] == '/' || text[i + 1] == '*'))
                    {
                        break;
                    }
                    ++i;
                }
            }
            token.text = text.substr(start, i - start);
            bool isInteger = false;
            if (isNumber(token.text, isInteger))
            {
                token.type = Token::Type::Number;
                token.isInteger = isInteger;
                token.number = numberValue(token.text);
            }
            else
            {
                token.type = Token::Type::Word;
            }
        }
        token.end = i;
        tokens.push_back(std::move(token));
    }
    return tokens;
}

std::string Tokenizer::render(const Token& token)
{
    if (token.type != Token::Type::String)
    {
        return token.text;
    }
    std::string quoted = "\"";
    for (const char c : token.text)
    {
        if (c == '"' || c == '\\')
        {
            quoted += '\\';
        }
        quoted += c;
    }
    return quoted + "\"";
}

std::string Tokenizer::render(const std::vector<Token>& tokens, std::size_t begin, std::size_t end)
{
    end = std::min(end, tokens.size());
    std::string text;
    for (std::size_t i = begin; i < end; ++i)
    {
        const Token& token = tokens[i];
        if (i > begin)
        {
            const Token& previous = tokens[i - 1];
            const bool afterOpen = previous.isPunctuation('(') || previous.isPunctuation('[');
            const bool beforeClose =
                token.isPunctuation(')') || token.isPunctuation(']') || token.isPunctuation(';');
            const bool countedList = previous.type == Token::Type::Number && previous.isInteger &&
                                     token.isPunctuation('(');
            if (!afterOpen && !beforeClose && !countedList)
            {
                text += ' ';
            }
        }
        text += render(token);
    }
    return text;
}

} // namespace ISPH
