// Dictionary: look-ups (by keyword and by dotted path) with typed conversion and file:line error
// messages, override and merge of entries, the unused-keyword report, the writer
// (set/toString/entryText/valueText) and formatScalar. Parsing is in DictionaryParser.cpp,
// tokenizing in Tokenizer.cpp, edits of a file's text in DictionaryFile.cpp.

#include "ISPH/dictionary/Dictionary.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/DictionaryParser.hpp"
#include "ISPH/dictionary/Tokenizer.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace ISPH
{

namespace
{

const char* const headerKeyword = "FoamFile";

// The closest candidate within edit distance max(2, length/3) of `keyword`, or "".
template <class Range> std::string closest(const std::string& keyword, const Range& candidates)
{
    const std::size_t limit = std::max<std::size_t>(2, keyword.size() / 3);
    std::string best;
    std::size_t bestDistance = limit + 1;
    for (const std::string& candidate : candidates)
    {
        if (candidate == keyword || candidate == headerKeyword)
        {
            continue;
        }
        const std::size_t distance = editDistance(keyword, candidate);
        if (distance < bestDistance)
        {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

std::string didYouMean(const std::string& suggestion)
{
    return suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)";
}

// Quoted, shortened text of tokens[begin, end) for "found '...'" in messages.
std::string quoteTokens(const std::vector<Token>& tokens, std::size_t begin, std::size_t end)
{
    if (begin >= end || begin >= tokens.size())
    {
        return "nothing";
    }
    std::string text = Tokenizer::render(tokens, begin, end);
    if (text.size() > 60)
    {
        text = text.substr(0, 57) + "...";
    }
    return "'" + text + "'";
}

// Index one past the bracket group starting at `begin` (or begin + 1 for a plain token).
std::size_t groupEnd(const std::vector<Token>& tokens, std::size_t begin)
{
    int depth = 0;
    std::size_t i = begin;
    do
    {
        const Token& token = tokens[i];
        if (token.isPunctuation('(') || token.isPunctuation('[') || token.isPunctuation('{'))
        {
            ++depth;
        }
        else if (token.isPunctuation(')') || token.isPunctuation(']') || token.isPunctuation('}'))
        {
            --depth;
        }
        ++i;
    } while (i < tokens.size() && depth > 0);
    return i;
}

// Reads typed values from the tokens of one entry, reporting errors with file:line.
class ValueReader
{
public:
    explicit ValueReader(const Entry& entry) : entry_(entry), tokens_(entry.tokens)
    {
        // An optional dimension set, `[0 1 -2 0 0 0 0] value`, or old-style `name [..] value`.
        std::size_t start = 0;
        if (tokens_.size() >= 2 && tokens_[0].type == Token::Type::Word &&
            tokens_[1].isPunctuation('['))
        {
            start = 1;
        }
        if (start < tokens_.size() && tokens_[start].isPunctuation('['))
        {
            position_ = begin_ = groupEnd(tokens_, start);
        }
    }

    [[noreturn]] void fail(const Token* at, const std::string& message) const
    {
        const std::string where =
            at ? Tokenizer::location(*at) : Tokenizer::location(entry_.file, entry_.line);
        throw FatalError(where + "keyword '" + entry_.keyword + "': " + message);
    }

    const Token* current() const
    {
        return position_ < tokens_.size() ? &tokens_[position_] : nullptr;
    }

    // What stands at the current position, for "found ...".
    std::string found() const
    {
        if (!current())
        {
            return "nothing";
        }
        return quoteTokens(tokens_, position_, groupEnd(tokens_, position_));
    }

    scalar readScalar(const std::string& context)
    {
        const Token* token = current();
        if (!token || token->type != Token::Type::Number)
        {
            fail(token, context + "expected a number, found " + found());
        }
        if (!std::isfinite(token->number))
        {
            fail(token, context + "expected a number, found " + found() + " (out of range)");
        }
        ++position_;
        return token->number;
    }

    label readLabel(const std::string& context)
    {
        const Token* token = current();
        if (!token || token->type != Token::Type::Number)
        {
            fail(token, context + "expected an integer, found " + found());
        }
        label value = 0;
        if (token->isInteger)
        {
            errno = 0;
            const long long parsed = std::strtoll(token->text.c_str(), nullptr, 10);
            if (errno == ERANGE)
            {
                fail(token, context + "expected an integer, found " + found() + " (out of range)");
            }
            value = static_cast<label>(parsed);
        }
        else
        {
            // 1e6 or 10.0 are accepted when they are whole numbers.
            const scalar number = token->number;
            if (!std::isfinite(number) || number != std::floor(number) ||
                std::fabs(number) >= 9.2e18)
            {
                fail(token, context + "expected an integer, found " + found());
            }
            value = static_cast<label>(number);
        }
        ++position_;
        return value;
    }

    int readInt(const std::string& context)
    {
        const Token* token = current();
        const label value = readLabel(context);
        if (value < INT_MIN || value > INT_MAX)
        {
            fail(token,
                 context + "expected an integer, found '" + token->text + "' (out of range)");
        }
        return static_cast<int>(value);
    }

    bool readBool(const std::string& context)
    {
        const Token* token = current();
        if (token && token->type == Token::Type::Word)
        {
            const std::string& t = token->text;
            if (t == "true" || t == "on" || t == "yes")
            {
                ++position_;
                return true;
            }
            if (t == "false" || t == "off" || t == "no")
            {
                ++position_;
                return false;
            }
        }
        fail(token, context + "expected true/false, on/off or yes/no, found " + found());
    }

    word readWord(const std::string& context)
    {
        const Token* token = current();
        if (!token || (token->type != Token::Type::Word && token->type != Token::Type::String))
        {
            fail(token, context + "expected a word, found " + found());
        }
        ++position_;
        return token->text;
    }

    vector readVector(const std::string& context)
    {
        const std::size_t start = position_;
        const bool ok = start + 3 < tokens_.size() && tokens_[start].isPunctuation('(') &&
                        tokens_[start + 1].type == Token::Type::Number &&
                        tokens_[start + 2].type == Token::Type::Number &&
                        tokens_[start + 3].isPunctuation(')');
        if (!ok)
        {
            fail(current(), context + "expected a vector (x z), found " + found());
        }
        ++position_;
        const scalar x = readScalar(context);
        const scalar z = readScalar(context);
        ++position_;
        return {x, z};
    }

    // `(a b c)` or `N(a b c)`; `element(context)` reads one element.
    template <class Element> auto readList(const std::string& context, Element element)
    {
        std::vector<decltype(element(std::string()))> list;
        const Token* count = nullptr;
        if (current() && current()->type == Token::Type::Number && position_ + 1 < tokens_.size() &&
            tokens_[position_ + 1].isPunctuation('('))
        {
            count = current();
            if (!count->isInteger || count->number < 0)
            {
                fail(count, context + "invalid list count '" + count->text + "'");
            }
            ++position_;
        }
        if (!current() || !current()->isPunctuation('('))
        {
            fail(current(), context + "expected a list, found " + found());
        }
        const Token* open = current();
        ++position_;
        while (true)
        {
            if (!current())
            {
                fail(open, "unclosed '(' opened at line " + std::to_string(open->line));
            }
            if (current()->isPunctuation(')'))
            {
                ++position_;
                break;
            }
            list.push_back(
                element(context + "list element " + std::to_string(list.size() + 1) + ": "));
        }
        if (count && count->number != static_cast<scalar>(list.size()))
        {
            fail(count, context + "list count " + count->text + " does not match its " +
                            std::to_string(list.size()) + " elements");
        }
        return list;
    }

    // After the value: nothing may follow.
    void finish() const
    {
        if (position_ != tokens_.size())
        {
            fail(&tokens_[begin_], "expected a single value, found " +
                                       std::to_string(tokens_.size() - begin_) + " tokens");
        }
    }

private:
    const Entry& entry_;
    const std::vector<Token>& tokens_;
    std::size_t begin_ = 0; // after a dimension set
    std::size_t position_ = 0;
};

template <class T> struct Tag
{
};

void rejectDictionary(const Entry& entry, const std::string& expected)
{
    if (entry.isDictionary())
    {
        throw FatalError(Tokenizer::location(entry.file, entry.line) + "keyword '" + entry.keyword +
                         "': expected " + expected + ", found a dictionary");
    }
}

// Reads a whole value with `read` (expected: name of the type for messages).
template <class Read> auto readWhole(const Entry& entry, const std::string& expected, Read read)
{
    rejectDictionary(entry, expected);
    ValueReader reader(entry);
    auto value = read(reader);
    reader.finish();
    return value;
}

scalar convert(const Entry& e, Tag<scalar>)
{
    return readWhole(e, "a number", [](ValueReader& r) { return r.readScalar(""); });
}
int convert(const Entry& e, Tag<int>)
{
    return readWhole(e, "an integer", [](ValueReader& r) { return r.readInt(""); });
}
label convert(const Entry& e, Tag<label>)
{
    return readWhole(e, "an integer", [](ValueReader& r) { return r.readLabel(""); });
}
bool convert(const Entry& e, Tag<bool>)
{
    return readWhole(e, "true/false, on/off or yes/no",
                     [](ValueReader& r) { return r.readBool(""); });
}
word convert(const Entry& e, Tag<word>)
{
    return readWhole(e, "a word", [](ValueReader& r) { return r.readWord(""); });
}
vector convert(const Entry& e, Tag<vector>)
{
    return readWhole(e, "a vector (x z)", [](ValueReader& r) { return r.readVector(""); });
}
std::vector<scalar> convert(const Entry& e, Tag<std::vector<scalar>>)
{
    return readWhole(
        e, "a list",
        [](ValueReader& r)
        { return r.readList("", [&r](const std::string& c) { return r.readScalar(c); }); });
}
std::vector<int> convert(const Entry& e, Tag<std::vector<int>>)
{
    return readWhole(e, "a list",
                     [](ValueReader& r) {
                         return r.readList("", [&r](const std::string& c) { return r.readInt(c); });
                     });
}
std::vector<label> convert(const Entry& e, Tag<std::vector<label>>)
{
    return readWhole(
        e, "a list",
        [](ValueReader& r)
        { return r.readList("", [&r](const std::string& c) { return r.readLabel(c); }); });
}
std::vector<word> convert(const Entry& e, Tag<std::vector<word>>)
{
    return readWhole(
        e, "a list",
        [](ValueReader& r)
        { return r.readList("", [&r](const std::string& c) { return r.readWord(c); }); });
}
std::vector<vector> convert(const Entry& e, Tag<std::vector<vector>>)
{
    return readWhole(
        e, "a list",
        [](ValueReader& r)
        { return r.readList("", [&r](const std::string& c) { return r.readVector(c); }); });
}

// A keyword as written: bare when it reads back as the same single word, else quoted.
std::string keywordText(const std::string& keyword)
{
    try
    {
        const std::vector<Token> tokens = Tokenizer::tokenize(keyword, "");
        if (tokens.size() == 1 && tokens[0].type == Token::Type::Word &&
            tokens[0].text == keyword && keyword[0] != '#' && keyword[0] != '$')
        {
            return keyword;
        }
    }
    catch (const FatalError&)
    {
    }
    Token quoted;
    quoted.type = Token::Type::String;
    quoted.text = keyword;
    return Tokenizer::render(quoted);
}

} // namespace

// ---- construction -----------------------------------------------------------------------------

Dictionary::Dictionary(const Dictionary& other)
    : name_(other.name_), file_(other.file_), line_(other.line_), entries_(other.entries_),
      known_(other.known_), index_(other.index_)
{
    for (Entry& entry : entries_)
    {
        if (entry.isDictionary())
        {
            entry.dictionary = std::make_shared<Dictionary>(*entry.dictionary);
        }
    }
    relinkChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : name_(std::move(other.name_)), file_(std::move(other.file_)), line_(other.line_),
      entries_(std::move(other.entries_)), known_(std::move(other.known_)),
      index_(std::move(other.index_)), emptyDictionaries_(std::move(other.emptyDictionaries_))
{
    relinkChildren();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        *this = Dictionary(other);
    }
    return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    if (this != &other)
    {
        name_ = std::move(other.name_);
        file_ = std::move(other.file_);
        line_ = other.line_;
        parent_ = nullptr;
        entries_ = std::move(other.entries_);
        known_ = std::move(other.known_);
        index_ = std::move(other.index_);
        emptyDictionaries_ = std::move(other.emptyDictionaries_);
        relinkChildren();
    }
    return *this;
}

Dictionary Dictionary::readFile(const std::string& path)
{
    return DictionaryParser::parseFile(path);
}

Dictionary Dictionary::readString(const std::string& text, const std::string& name,
                                  const std::string& directory)
{
    return DictionaryParser::parseString(text, name, directory);
}

// ---- structure ---------------------------------------------------------------------------------

std::string Dictionary::childName(const std::string& keyword) const
{
    return name_.empty() ? keyword : name_ + "/" + keyword;
}

void Dictionary::relinkChildren()
{
    for (Entry& entry : entries_)
    {
        if (entry.isDictionary())
        {
            entry.dictionary->parent_ = this;
            entry.dictionary->name_ = childName(entry.keyword);
            entry.dictionary->relinkChildren();
        }
    }
    for (auto& [keyword, empty] : emptyDictionaries_)
    {
        empty->parent_ = this;
        empty->name_ = childName(keyword);
    }
}

void Dictionary::addEntry(Entry entry, bool mergeDictionaries)
{
    const auto found = index_.find(entry.keyword);
    if (found == index_.end())
    {
        index_.emplace(entry.keyword, entries_.size());
        entries_.push_back(std::move(entry));
    }
    else
    {
        Entry& old = entries_[found->second];
        if (mergeDictionaries && old.isDictionary() && entry.isDictionary())
        {
            for (Entry& sub : entry.dictionary->entries_)
            {
                old.dictionary->addEntry(std::move(sub), true);
            }
            return;
        }
        old = std::move(entry); // override in place: keeps the position of the first one
    }
    relinkChildren();
}

void Dictionary::setUsed(bool used) const
{
    for (const Entry& entry : entries_)
    {
        entry.used = used;
        if (entry.isDictionary())
        {
            entry.dictionary->setUsed(used);
        }
    }
}

void Dictionary::forgetSpans()
{
    for (Entry& entry : entries_)
    {
        entry.span = Entry::Span();
        if (entry.isDictionary())
        {
            entry.dictionary->forgetSpans();
        }
    }
}

Entry* Dictionary::findLocal(const std::string& keyword)
{
    const auto found = index_.find(keyword);
    return found == index_.end() ? nullptr : &entries_[found->second];
}

const Entry* Dictionary::findLocal(const std::string& keyword) const
{
    const auto found = index_.find(keyword);
    return found == index_.end() ? nullptr : &entries_[found->second];
}

const Entry* Dictionary::lookUp(const std::string& keyword) const
{
    known_.insert(keyword);
    const Entry* entry = findLocal(keyword);
    if (entry)
    {
        entry->used = true;
    }
    return entry;
}

// ---- look-ups ----------------------------------------------------------------------------------

bool Dictionary::found(const std::string& keyword) const
{
    return lookUp(keyword) != nullptr;
}

bool Dictionary::isDict(const std::string& keyword) const
{
    const Entry* entry = lookUp(keyword);
    return entry && entry->isDictionary();
}

std::vector<std::string> Dictionary::toc() const
{
    std::vector<std::string> keywords;
    for (const Entry& entry : entries_)
    {
        if (entry.keyword != headerKeyword)
        {
            keywords.push_back(entry.keyword);
        }
    }
    return keywords;
}

void Dictionary::notFound(const std::string& keyword) const
{
    throw FatalError(Tokenizer::location(file_, line_) + "keyword '" + keyword +
                     "' not found in dictionary '" + name_ + "'" +
                     didYouMean(closest(keyword, toc())));
}

template <class T> T Dictionary::get(const std::string& keyword) const
{
    const Entry* entry = lookUp(keyword);
    if (!entry)
    {
        notFound(keyword);
    }
    return convert(*entry, Tag<T>());
}

template <class T> T Dictionary::getOrDefault(const std::string& keyword, const T& fallback) const
{
    const Entry* entry = lookUp(keyword);
    return entry ? convert(*entry, Tag<T>()) : fallback;
}

#define ISPH_DICTIONARY_INSTANTIATE(T)                                                             \
    template T Dictionary::get<T>(const std::string&) const;                                       \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&) const;

ISPH_DICTIONARY_INSTANTIATE(scalar)
ISPH_DICTIONARY_INSTANTIATE(int)
ISPH_DICTIONARY_INSTANTIATE(label)
ISPH_DICTIONARY_INSTANTIATE(bool)
ISPH_DICTIONARY_INSTANTIATE(word)
ISPH_DICTIONARY_INSTANTIATE(vector)
ISPH_DICTIONARY_INSTANTIATE(std::vector<scalar>)
ISPH_DICTIONARY_INSTANTIATE(std::vector<int>)
ISPH_DICTIONARY_INSTANTIATE(std::vector<label>)
ISPH_DICTIONARY_INSTANTIATE(std::vector<word>)
ISPH_DICTIONARY_INSTANTIATE(std::vector<vector>)

#undef ISPH_DICTIONARY_INSTANTIATE

word Dictionary::getWord(const std::string& keyword, const std::vector<word>& allowed) const
{
    const word value = get<word>(keyword);
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    {
        std::string list;
        for (const word& option : allowed)
        {
            list += (list.empty() ? "" : " ") + option;
        }
        error(keyword,
              "'" + value + "' is not one of: " + list + didYouMean(closest(value, allowed)));
    }
    return value;
}

word Dictionary::getWordOrDefault(const std::string& keyword, const std::vector<word>& allowed,
                                  const word& fallback) const
{
    if (!findLocal(keyword))
    {
        known_.insert(keyword);
        return fallback;
    }
    return getWord(keyword, allowed);
}

const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    const Entry* entry = lookUp(keyword);
    if (!entry)
    {
        notFound(keyword);
    }
    if (!entry->isDictionary())
    {
        error(keyword, "expected a dictionary, found " +
                           quoteTokens(entry->tokens, 0, entry->tokens.size()));
    }
    return *entry->dictionary;
}

const Dictionary& Dictionary::subDictOrEmpty(const std::string& keyword) const
{
    if (findLocal(keyword))
    {
        return subDict(keyword);
    }
    known_.insert(keyword);
    std::shared_ptr<Dictionary>& empty = emptyDictionaries_[keyword];
    if (!empty)
    {
        empty = std::make_shared<Dictionary>();
        empty->name_ = childName(keyword);
        empty->file_ = file_;
        empty->line_ = line_;
        empty->parent_ = this;
    }
    return *empty;
}

const Entry* Dictionary::findEntry(const std::string& keyword) const
{
    return lookUp(keyword);
}

const Entry& Dictionary::lookupEntry(const std::string& dottedPath) const
{
    const std::vector<std::string> keywords = splitDottedPath(dottedPath);
    if (keywords.empty())
    {
        throw FatalError(Tokenizer::location(file_, line_) + "bad entry path '" + dottedPath +
                         "': it has an empty keyword");
    }
    const Dictionary* dictionary = this;
    for (std::size_t i = 0; i + 1 < keywords.size(); ++i)
    {
        dictionary = &dictionary->subDict(keywords[i]);
    }
    const Entry* entry = dictionary->lookUp(keywords.back());
    if (!entry)
    {
        dictionary->notFound(keywords.back());
    }
    return *entry;
}

void Dictionary::error(const std::string& keyword, const std::string& message) const
{
    const Entry* entry = findLocal(keyword);
    const std::string where =
        entry ? Tokenizer::location(entry->file, entry->line) : Tokenizer::location(file_, line_);
    throw FatalError(where + "keyword '" + keyword + "': " + message);
}

int Dictionary::reportUnused(std::ostream& out) const
{
    int warnings = 0;
    for (const Entry& entry : entries_)
    {
        if (entry.keyword == headerKeyword)
        {
            continue;
        }
        if (!entry.used)
        {
            // An unused sub-dictionary is one warning, not one per entry inside it.
            out << "Warning: " << Tokenizer::location(entry.file, entry.line) << "unused keyword '"
                << entry.keyword << "'" << didYouMean(closest(entry.keyword, known_)) << "\n";
            ++warnings;
        }
        else if (entry.isDictionary())
        {
            warnings += entry.dictionary->reportUnused(out);
        }
    }
    return warnings;
}

// ---- writing -----------------------------------------------------------------------------------

void Dictionary::set(const std::string& keyword, const std::string& valueText)
{
    DictionaryParser::parseSetValue(*this, keyword, valueText);
}

std::string Dictionary::toString(const std::string& className) const
{
    std::ostringstream out;
    if (!className.empty())
    {
        const std::string object = std::filesystem::path(name_).filename().string();
        out << "FoamFile\n{\n"
            << "    version     2.0;\n"
            << "    format      ascii;\n"
            << "    class       " << keywordText(className) << ";\n";
        if (!object.empty())
        {
            out << "    object      " << keywordText(object) << ";\n";
        }
        out << "}\n\n";
    }
    writeEntries(out, "");
    return out.str();
}

std::string Dictionary::entryText(const Entry& entry)
{
    std::ostringstream out;
    writeEntry(out, entry, "");
    return out.str();
}

std::string Dictionary::valueText(const Entry& entry)
{
    if (!entry.isDictionary())
    {
        return Tokenizer::render(entry.tokens);
    }
    std::ostringstream out;
    entry.dictionary->writeEntries(out, "");
    return out.str();
}

void Dictionary::writeEntries(std::ostream& out, const std::string& indent) const
{
    for (const Entry& entry : entries_)
    {
        if (entry.keyword != headerKeyword)
        {
            writeEntry(out, entry, indent);
        }
    }
}

void Dictionary::writeEntry(std::ostream& out, const Entry& entry, const std::string& indent)
{
    const std::string keyword = keywordText(entry.keyword);
    if (entry.isDictionary())
    {
        out << indent << keyword << "\n" << indent << "{\n";
        entry.dictionary->writeEntries(out, indent + "    ");
        out << indent << "}\n";
    }
    else if (entry.tokens.empty())
    {
        out << indent << keyword << ";\n";
    }
    else
    {
        const std::size_t pad = keyword.size() < 16 ? 16 - keyword.size() : 1;
        out << indent << keyword << std::string(pad, ' ') << Tokenizer::render(entry.tokens)
            << ";\n";
    }
}

// ---- free functions ----------------------------------------------------------------------------

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> previous(b.size() + 1);
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        previous[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({previous[j] + 1, row[j - 1] + 1, substitute});
        }
        std::swap(previous, row);
    }
    return previous[b.size()];
}

std::vector<std::string> splitDottedPath(const std::string& path)
{
    std::vector<std::string> keywords;
    std::size_t begin = 0;
    while (true)
    {
        const std::size_t dot = path.find('.', begin);
        keywords.push_back(path.substr(begin, dot == std::string::npos ? dot : dot - begin));
        if (keywords.back().empty())
        {
            return {};
        }
        if (dot == std::string::npos)
        {
            return keywords;
        }
        begin = dot + 1;
    }
}

std::string formatScalar(scalar value)
{
    char buffer[64];
    for (int precision = 1; precision <= 17; ++precision)
    {
        std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value)
        {
            // %g writes a round number with fewer digits than its integer part in exponent
            // form (10 as 1e+01); below a million, write it out (the same value).
            const char* exponent = std::strchr(buffer, 'e');
            const int decimalExponent = exponent ? std::atoi(exponent + 1) : -1;
            if (decimalExponent >= 0 && decimalExponent < 6)
            {
                std::snprintf(buffer, sizeof(buffer), "%.*g", decimalExponent + 1, value);
            }
            break;
        }
    }
    return buffer;
}

} // namespace ISPH
