// Parser of the dictionary reader: entries, sub-dictionaries, list structure checks, override,
// $macro substitution (at parse time, so macros never recurse) and #include (relative to the
// including file, with cycle and depth checks).

#include "ISPH/dictionary/DictionaryParser.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Tokenizer.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ISPH
{

namespace fs = std::filesystem;

namespace
{

[[noreturn]] void fail(const Token& at, const std::string& message)
{
    throw FatalError(Tokenizer::location(at) + message);
}

[[noreturn]] void failKeyword(const Token& keyword, const std::string& message)
{
    fail(keyword, "keyword '" + keyword.text + "': " + message);
}

bool isMacro(const Token& token)
{
    return token.type == Token::Type::Word && !token.text.empty() && token.text[0] == '$';
}

bool isDirective(const Token& token)
{
    return token.type == Token::Type::Word && !token.text.empty() && token.text[0] == '#';
}

bool isKnownDirective(const std::string& name)
{
    return name == "#include" || name == "#includeIfPresent";
}

// Reads a regular file (never a device or a FIFO, which could block or never end).
bool readText(const std::string& path, std::string& text)
{
    std::error_code error;
    if (!fs::is_regular_file(fs::path(path), error))
    {
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        return false;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    return !in.bad();
}

// Key identifying a file for include-cycle detection.
std::string canonicalKey(const std::string& path)
{
    std::error_code error;
    fs::path canonical = fs::weakly_canonical(fs::path(path), error);
    if (error)
    {
        canonical = fs::absolute(fs::path(path), error).lexically_normal();
    }
    return canonical.string();
}

std::string directoryOf(const std::string& path)
{
    const std::string directory = fs::path(path).parent_path().string();
    return directory.empty() ? std::string(".") : directory;
}

// The path of an #include file as it is named in messages.
std::string includePath(const std::string& directory, const std::string& name)
{
    const fs::path file(name);
    if (file.is_absolute() || directory.empty() || directory == ".")
    {
        return file.lexically_normal().string();
    }
    return (fs::path(directory) / file).lexically_normal().string();
}

[[noreturn]] void unknownMacro(const Token& macro)
{
    fail(macro, "unknown macro '" + macro.text + "'");
}

} // namespace

int DictionaryParser::nesting(const Dictionary& dictionary)
{
    int depth = 0;
    for (const Dictionary* d = dictionary.parent_; d; d = d->parent_)
    {
        ++depth;
    }
    return depth;
}

Dictionary DictionaryParser::parseFile(const std::string& path)
{
    std::string text;
    if (!readText(path, text))
    {
        std::error_code error;
        const bool directory = fs::is_directory(fs::path(path), error);
        throw FatalError(path + ": cannot open file" + (directory ? " (it is a directory)" : ""));
    }
    DictionaryParser parser;
    Source source{Tokenizer::tokenize(text, path), 0, path, directoryOf(path)};
    return parser.parseTop(source, canonicalKey(path));
}

Dictionary DictionaryParser::parseString(const std::string& text, const std::string& name,
                                         const std::string& directory)
{
    DictionaryParser parser;
    Source source{Tokenizer::tokenize(text, name), 0, name, directory.empty() ? "." : directory};
    return parser.parseTop(source, "<string>:" + name);
}

Dictionary DictionaryParser::parseTop(Source& source, const std::string& key)
{
    if (source.tokens.empty())
    {
        throw FatalError(Tokenizer::location(source.file, 1) + "file is empty");
    }
    Dictionary top;
    top.name_ = source.file;
    top.file_ = source.file;
    top.line_ = 1;
    includeChain_.emplace_back(source.file, key);
    parseBody(top, source, nullptr);
    includeChain_.pop_back();
    return top;
}

void DictionaryParser::parseSetValue(Dictionary& dictionary, const std::string& keyword,
                                     const std::string& valueText)
{
    const std::string file = dictionary.file_.empty() ? dictionary.name_ : dictionary.file_;
    const int line = std::max(dictionary.line_, 1);
    Token keywordToken;
    keywordToken.type = Token::Type::Word;
    keywordToken.text = keyword;
    keywordToken.file = file;
    keywordToken.line = line;
    if (keyword.empty())
    {
        fail(keywordToken, "set: empty keyword");
    }

    Source source{Tokenizer::tokenize(valueText, file), 0, file, "."};
    for (Token& token : source.tokens)
    {
        token.line = line;
    }
    Token end = keywordToken;
    end.type = Token::Type::Punctuation;
    end.text = ";";
    source.tokens.push_back(end);

    // Parsed into a scratch dictionary (whose scope continues in `dictionary`), so that a
    // failed set() leaves `dictionary` unchanged.
    Dictionary scratch;
    scratch.parent_ = &dictionary;
    scratch.name_ = dictionary.name_;
    scratch.file_ = dictionary.file_;
    scratch.line_ = dictionary.line_;
    DictionaryParser parser;
    parser.includeChain_.emplace_back(file, "<set>:" + file);
    parser.parseEntry(scratch, source, keywordToken, false);
    if (!source.atEnd() && source.peek().isPunctuation(';'))
    {
        source.next();
    }
    if (!source.atEnd())
    {
        failKeyword(keywordToken,
                    "set: unexpected '" + Tokenizer::render(source.peek()) + "' after the value");
    }
    scratch.forgetSpans(); // written in valueText, not in the dictionary's file
    dictionary.addEntry(std::move(scratch.entries_.front()), false);
}

void DictionaryParser::parseBody(Dictionary& dictionary, Source& source, const Token* openBrace)
{
    while (true)
    {
        if (source.atEnd())
        {
            if (openBrace)
            {
                fail(*openBrace, "unclosed '{' opened at line " + std::to_string(openBrace->line));
            }
            return;
        }
        const Token& token = source.next();
        if (token.isPunctuation('}'))
        {
            if (openBrace)
            {
                return;
            }
            fail(token, "unexpected '}'");
        }
        if (token.isPunctuation(';'))
        {
            continue; // a stray ';' is harmless
        }
        if (isDirective(token))
        {
            parseDirective(dictionary, source, token);
        }
        else if (isMacro(token))
        {
            mergeMacro(dictionary, source, token);
        }
        else if ((token.type == Token::Type::Word || token.type == Token::Type::String) &&
                 !token.text.empty())
        {
            parseEntry(dictionary, source, token, true);
        }
        else
        {
            fail(token, "expected a keyword, found '" + Tokenizer::render(token) + "'");
        }
    }
}

void DictionaryParser::parseEntry(Dictionary& dictionary, Source& source, const Token& keyword,
                                  bool mergeDictionaries)
{
    if (source.atEnd())
    {
        failKeyword(keyword, "missing ';'");
    }
    Entry entry;
    entry.keyword = keyword.text;
    entry.file = keyword.file;
    entry.line = keyword.line;
    entry.span.keyword = keyword.begin;
    entry.span.keywordEnd = keyword.end;
    entry.span.value = source.peek().begin;

    if (source.peek().isPunctuation('{'))
    {
        const Token& brace = source.next();
        if (nesting(dictionary) + 1 >= maxNesting)
        {
            fail(brace, "dictionaries nested more than " + std::to_string(maxNesting) + " deep");
        }
        auto sub = std::make_shared<Dictionary>();
        sub->parent_ = &dictionary;
        sub->name_ = dictionary.childName(keyword.text);
        sub->file_ = keyword.file;
        sub->line_ = keyword.line;
        parseBody(*sub, source, &brace);
        entry.span.end = source.tokens[source.position - 1].end; // after the closing '}'
        entry.dictionary = std::move(sub);
        dictionary.addEntry(std::move(entry), mergeDictionaries);
        return;
    }

    std::vector<Token> raw = collectValue(source, keyword);
    entry.span.end = source.tokens[source.position - 1].end; // after the ';'
    if (raw.size() == 1 && isMacro(raw[0]))
    {
        const Entry& target = resolveMacro(dictionary, raw[0]);
        if (target.isDictionary())
        {
            // `name $dict;` makes `name` a copy of the dictionary.
            entry.dictionary = copyForMacro(*target.dictionary, dictionary, raw[0]);
            dictionary.addEntry(std::move(entry), mergeDictionaries);
            return;
        }
    }
    entry.tokens = expandMacros(dictionary, raw);
    dictionary.addEntry(std::move(entry), mergeDictionaries);
}

std::vector<Token> DictionaryParser::collectValue(Source& source, const Token& keyword)
{
    std::vector<Token> value;
    std::vector<const Token*> open; // unclosed ( [ { inside the value
    while (true)
    {
        if (source.atEnd())
        {
            if (!open.empty())
            {
                fail(*open.back(), "unclosed '" + open.back()->text + "' opened at line " +
                                       std::to_string(open.back()->line));
            }
            failKeyword(keyword, "missing ';'");
        }
        const Token& token = source.peek();
        if (open.empty())
        {
            if (token.isPunctuation(';'))
            {
                source.next();
                return value;
            }
            // A '}' or '{' here, or a word starting a new line after a value, means that the
            // ';' of this entry was forgotten.
            const bool newLineWord =
                !value.empty() && token.line > value.back().line &&
                (token.type == Token::Type::Word || token.type == Token::Type::String);
            if (token.isPunctuation('}') || token.isPunctuation('{') || newLineWord)
            {
                failKeyword(keyword, "missing ';'");
            }
        }
        if (token.type == Token::Type::Punctuation)
        {
            const char c = token.text[0];
            if (c == '(' || c == '[' || c == '{')
            {
                open.push_back(&token);
            }
            else if (c == ')' || c == ']' || c == '}')
            {
                if (open.empty())
                {
                    fail(token, "unexpected '" + token.text + "'");
                }
                const char opener = open.back()->text[0];
                const char expected = opener == '(' ? ')' : opener == '[' ? ']' : '}';
                if (c != expected)
                {
                    fail(*open.back(), "unclosed '" + open.back()->text + "' opened at line " +
                                           std::to_string(open.back()->line));
                }
                open.pop_back();
            }
            else if (c == ';' && open.back()->text[0] != '{')
            {
                // ';' is only allowed inside a dictionary written in a list
                fail(*open.back(), "unclosed '" + open.back()->text + "' opened at line " +
                                       std::to_string(open.back()->line));
            }
        }
        else if (isDirective(token))
        {
            fail(token, isKnownDirective(token.text)
                            ? "directive '" + token.text + "' is not allowed inside a value"
                            : "unknown directive '" + token.text + "'");
        }
        value.push_back(source.next());
    }
}

std::vector<Token> DictionaryParser::expandMacros(const Dictionary& dictionary,
                                                  const std::vector<Token>& raw)
{
    std::vector<Token> value;
    value.reserve(raw.size());
    for (const Token& token : raw)
    {
        if (!isMacro(token))
        {
            value.push_back(token);
            continue;
        }
        const Entry& target = resolveMacro(dictionary, token);
        if (target.isDictionary())
        {
            fail(token, "macro '" + token.text +
                            "' names a dictionary; it can only be a whole value or an entry '" +
                            token.text + ";'");
        }
        countCopies(target.tokens.size(), token);
        for (Token copy : target.tokens)
        {
            // Substituted tokens are reported where the macro was written.
            copy.file = token.file;
            copy.line = token.line;
            copy.begin = token.begin;
            copy.end = token.end;
            value.push_back(std::move(copy));
        }
    }
    return value;
}

const Entry& DictionaryParser::resolveMacro(const Dictionary& dictionary, const Token& macro)
{
    std::string name = macro.text.substr(1);
    if (name.size() >= 2 && name.front() == '{' && name.back() == '}')
    {
        name = name.substr(1, name.size() - 2);
    }
    const Dictionary* start = &dictionary;
    bool searchParents = true;
    if (!name.empty() && name[0] == ':')
    {
        // $:a.b: absolute, from the top-level dictionary
        while (start->parent_)
        {
            start = start->parent_;
        }
        name = name.substr(1);
        searchParents = false;
    }
    else if (!name.empty() && name[0] == '.')
    {
        // $.a is this dictionary, $..a the parent, and so on
        std::size_t dots = 0;
        while (dots < name.size() && name[dots] == '.')
        {
            ++dots;
        }
        for (std::size_t up = 1; up < dots; ++up)
        {
            start = start->parent_;
            if (!start)
            {
                unknownMacro(macro);
            }
        }
        name = name.substr(dots);
        searchParents = false;
    }

    std::vector<std::string> path;
    std::size_t begin = 0;
    while (true)
    {
        const std::size_t dot = name.find('.', begin);
        path.push_back(name.substr(begin, dot == std::string::npos ? dot : dot - begin));
        if (path.back().empty())
        {
            unknownMacro(macro);
        }
        if (dot == std::string::npos)
        {
            break;
        }
        begin = dot + 1;
    }

    for (const Dictionary* scope = start; scope; scope = searchParents ? scope->parent_ : nullptr)
    {
        if (const Entry* whole = scope->findLocal(name))
        {
            whole->used = true;
            if (whole->isDictionary())
            {
                whole->dictionary->setUsed(true);
            }
            return *whole;
        }
        const Entry* entry = scope->findLocal(path[0]);
        if (!entry)
        {
            continue;
        }
        entry->used = true;
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            if (!entry->isDictionary())
            {
                unknownMacro(macro);
            }
            entry = entry->dictionary->findLocal(path[i]);
            if (!entry)
            {
                unknownMacro(macro);
            }
            entry->used = true;
        }
        if (entry->isDictionary())
        {
            entry->dictionary->setUsed(true);
        }
        return *entry;
    }
    unknownMacro(macro);
}

void DictionaryParser::mergeMacro(Dictionary& dictionary, Source& source, const Token& macro)
{
    const Entry& target = resolveMacro(dictionary, macro);
    if (!target.isDictionary())
    {
        fail(macro, "macro '" + macro.text +
                        "' is not a dictionary, so it cannot be merged in as an entry");
    }
    if (source.atEnd() || !source.peek().isPunctuation(';'))
    {
        fail(macro, "missing ';' after '" + macro.text + "'");
    }
    source.next();
    std::shared_ptr<Dictionary> copy = copyForMacro(*target.dictionary, dictionary, macro);
    for (Entry& entry : copy->entries_)
    {
        dictionary.addEntry(std::move(entry), true);
    }
}

std::shared_ptr<Dictionary> DictionaryParser::copyForMacro(const Dictionary& source,
                                                           const Dictionary& parent,
                                                           const Token& macro)
{
    // Guard the size of the copy and the nesting it creates.
    std::size_t size = 0;
    int depth = 0;
    std::vector<std::pair<const Dictionary*, int>> stack{{&source, 1}};
    while (!stack.empty())
    {
        auto [d, level] = stack.back();
        stack.pop_back();
        depth = std::max(depth, level);
        for (const Entry& entry : d->entries_)
        {
            size += 1 + entry.tokens.size();
            if (entry.isDictionary())
            {
                stack.emplace_back(entry.dictionary.get(), level + 1);
            }
        }
    }
    countCopies(size, macro);
    if (nesting(parent) + depth >= maxNesting)
    {
        fail(macro, "dictionaries nested more than " + std::to_string(maxNesting) + " deep");
    }
    auto copy = std::make_shared<Dictionary>(source);
    copy->setUsed(false);
    copy->forgetSpans(); // the copy is not written where it appears
    return copy;
}

void DictionaryParser::countCopies(std::size_t count, const Token& at)
{
    copies_ += count;
    if (copies_ > maxCopies)
    {
        fail(at, "macro expansion too large (more than " + std::to_string(maxCopies) +
                     " tokens copied)");
    }
}

void DictionaryParser::parseDirective(Dictionary& dictionary, Source& source,
                                      const Token& directive)
{
    if (!isKnownDirective(directive.text))
    {
        fail(directive, "unknown directive '" + directive.text + "'");
    }
    if (source.atEnd() ||
        (source.peek().type != Token::Type::String && source.peek().type != Token::Type::Word) ||
        source.peek().text.empty())
    {
        fail(directive, directive.text + ": expected a file name");
    }
    const Token& name = source.next();
    const std::string path = includePath(source.directory, name.text);
    const std::string key = canonicalKey(path);

    for (std::size_t i = 0; i < includeChain_.size(); ++i)
    {
        if (includeChain_[i].second == key)
        {
            std::string cycle;
            for (std::size_t j = i; j < includeChain_.size(); ++j)
            {
                cycle += includeChain_[j].first + " -> ";
            }
            fail(name, "#include cycle: " + cycle + path);
        }
    }
    if (includeChain_.size() >= maxIncludeDepth)
    {
        fail(name, "#include nested more than " + std::to_string(maxIncludeDepth) + " deep");
    }
    if (++includes_ > maxIncludes)
    {
        fail(name, "more than " + std::to_string(maxIncludes) + " #include directives");
    }
    std::string text;
    if (!readText(path, text))
    {
        if (directive.text == "#includeIfPresent")
        {
            return;
        }
        fail(name, "cannot open #include file '" + path + "'");
    }
    Source included{Tokenizer::tokenize(text, path), 0, path, directoryOf(path)};
    includeChain_.emplace_back(path, key);
    parseBody(dictionary, included, nullptr);
    includeChain_.pop_back();
}

} // namespace ISPH
