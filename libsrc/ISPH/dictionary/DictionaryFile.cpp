// DictionaryFile: edits of one entry's text (set, add, remove), located by Entry::span and
// checked by parsing the edited text.

#include "ISPH/dictionary/DictionaryFile.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Tokenizer.hpp"
#include "ISPH/io/AtomicFile.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace ISPH
{

namespace
{

namespace fs = std::filesystem;

const std::string indentStep = "    "; // as Dictionary::toString() indents

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

std::string readText(const std::string& path)
{
    std::error_code error;
    if (!fs::is_regular_file(fs::path(path), error))
    {
        throw FatalError(path + ": cannot open file");
    }
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in)
    {
        throw FatalError(path + ": cannot read file");
    }
    return text.str();
}

std::string trimmed(const std::string& text)
{
    const std::size_t begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string::npos)
    {
        return "";
    }
    return text.substr(begin, text.find_last_not_of(" \t\r\n") + 1 - begin);
}

// Offset of the first character of the line holding `at`.
std::size_t lineStart(const std::string& text, std::size_t at)
{
    const std::size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    return newline == std::string::npos ? 0 : newline + 1;
}

// Every line of `lines` with `indent` in front.
std::string indented(const std::string& lines, const std::string& indent)
{
    std::string text;
    std::size_t begin = 0;
    while (begin < lines.size())
    {
        const std::size_t newline = lines.find('\n', begin);
        const std::size_t next = newline == std::string::npos ? lines.size() : newline + 1;
        text += indent + lines.substr(begin, next - begin);
        begin = next;
    }
    return text;
}

// The text to erase for the entry written at [begin, end): its whole lines (with a // comment
// after it) when nothing else is written on them, else the entry and the blanks after it.
std::pair<std::size_t, std::size_t> erasedRange(const std::string& text, std::size_t begin,
                                                std::size_t end)
{
    std::size_t after = end;
    while (after < text.size() && isBlank(text[after]))
    {
        ++after;
    }
    const std::size_t blanksEnd = after;
    if (text.compare(after, 2, "//") == 0)
    {
        after = std::min(text.find('\n', after), text.size());
    }
    const std::size_t start = lineStart(text, begin);
    const bool aloneOnItsLines = std::all_of(text.begin() + static_cast<long>(start),
                                             text.begin() + static_cast<long>(begin), isBlank) &&
                                 (after == text.size() || text[after] == '\n');
    if (aloneOnItsLines)
    {
        return {start, std::min(after + 1, text.size())};
    }
    return {begin, blanksEnd};
}

// The entry at `keywords`, or nullptr when one of them is absent or names no sub-dictionary.
const Entry* findEntry(const Dictionary& dictionary, const std::vector<std::string>& keywords)
{
    const Dictionary* scope = &dictionary;
    const Entry* entry = nullptr;
    for (const std::string& keyword : keywords)
    {
        entry = scope ? scope->findEntry(keyword) : nullptr;
        if (!entry)
        {
            return nullptr;
        }
        scope = entry->dictionary.get();
    }
    return entry;
}

// "file:line: keyword 'k': " of messages about `entry`.
std::string about(const Entry& entry)
{
    return Tokenizer::location(entry.file, entry.line) + "keyword '" + entry.keyword + "': ";
}

} // namespace

DictionaryFile::DictionaryFile(const std::string& path) : DictionaryFile(path, readText(path)) {}

DictionaryFile::DictionaryFile(const std::string& path, std::string text)
    : path_(path), text_(std::move(text)), dictionary_(parse(text_))
{
}

Dictionary DictionaryFile::parse(const std::string& text, const std::string& context) const
{
    const std::string directory = fs::path(path_).parent_path().string();
    try
    {
        return Dictionary::readString(text, path_, directory.empty() ? "." : directory);
    }
    catch (const FatalError& error)
    {
        if (context.empty())
        {
            throw;
        }
        throw FatalError(context + error.what());
    }
}

const Entry& DictionaryFile::writtenEntry(const Dictionary& dictionary,
                                          const std::string& dottedPath) const
{
    const Entry& entry = dictionary.lookupEntry(dottedPath);
    // A copy keeps the file and line of its original, which is where to edit it.
    if (!entry.isWritten())
    {
        throw FatalError(about(entry) + "'" + dottedPath +
                         "' is a copy made by a $macro; edit the entry here instead");
    }
    if (entry.file != path_)
    {
        throw FatalError(about(entry) + "'" + dottedPath + "' is written in an #include file of " +
                         path_ + "; edit it here instead");
    }
    return entry;
}

void DictionaryFile::commit(std::string text, Dictionary dictionary)
{
    text_ = std::move(text);
    dictionary_ = std::move(dictionary);
}

void DictionaryFile::set(const std::string& dottedPath, const std::string& valueText)
{
    const Entry& entry = writtenEntry(dictionary_, dottedPath);
    const std::string value = trimmed(valueText);
    // A written value is replaced where it stands; a sub-dictionary block, an empty value or
    // an empty new value is replaced from the end of the keyword.
    const char written = text_[entry.span.value];
    const bool inPlace = !value.empty() && written != '{' && written != ';';
    const std::size_t from = inPlace ? entry.span.value : entry.span.keywordEnd;
    const std::string replacement = (inPlace || value.empty() ? "" : " ") + value + ";";
    const std::size_t end = from + replacement.size();
    const std::string context = about(entry) + "cannot set it to '" + value + "': ";

    std::string text = text_;
    text.replace(from, entry.span.end - from, replacement);
    Dictionary edited = parse(text, context);
    // The edited entry must end at the ';' written after the value (a value "1; b 2" would
    // not), and still start at its keyword.
    const Entry& result = edited.lookupEntry(dottedPath);
    if (result.file != path_ || result.span.keyword != entry.span.keyword || result.span.end != end)
    {
        throw FatalError(context + "it does not read back as one value");
    }
    commit(std::move(text), std::move(edited));
}

void DictionaryFile::add(const std::string& dottedPath, const std::string& valueText)
{
    const std::vector<std::string> keywords = splitDottedPath(dottedPath);
    // The deepest sub-dictionary on the path that exists: the new text goes before its '}'.
    const Dictionary* dictionary = &dictionary_;
    const Entry* parent = nullptr; // the entry of `dictionary`; nullptr at the top level
    std::size_t depth = 0;
    while (depth + 1 < keywords.size() && dictionary->found(keywords[depth]))
    {
        parent = dictionary->findEntry(keywords[depth]);
        dictionary = &dictionary->subDict(keywords[depth]); // error if it is not a dictionary
        ++depth;
    }
    if (keywords.empty() || (depth + 1 == keywords.size() && dictionary->found(keywords.back())))
    {
        set(dottedPath, valueText); // an existing entry, or a bad path that set() reports
        return;
    }

    const std::string value = trimmed(valueText);
    std::size_t from = text_.size();
    std::size_t to = text_.size();
    std::string indent;
    std::string before; // between the text kept and the new entry
    std::string after;  // between the new entry and the text kept
    if (parent)
    {
        if (!parent->isWritten() || parent->file != path_ || text_[parent->span.value] != '{')
        {
            throw FatalError(about(*parent) + "cannot add '" + dottedPath +
                             "': this sub-dictionary is not written as a block { } in " + path_ +
                             " (a $macro copies it, or an #include file holds it)");
        }
        const std::size_t brace = parent->span.end - 1;
        const std::size_t start = lineStart(text_, brace);
        std::size_t content = start;
        while (content < brace && isBlank(text_[content]))
        {
            ++content;
        }
        const std::string braceIndent = text_.substr(start, content - start);
        indent = braceIndent + indentStep;
        if (content == brace)
        {
            from = to = start; // the '}' stands on its own line: the new lines go above it
        }
        else
        {
            // "name { ... }" on one line: the '}' moves to a line of its own.
            from = to = brace;
            while (from > start && isBlank(text_[from - 1]))
            {
                --from;
            }
            before = "\n";
            after = braceIndent;
        }
    }
    else if (!text_.empty() && text_.back() != '\n')
    {
        before = "\n";
    }

    // The value as one token, so that entryText() writes it as given.
    Entry leaf;
    leaf.keyword = keywords.back();
    if (!value.empty())
    {
        Token token;
        token.text = value;
        leaf.tokens.push_back(token);
    }
    std::string block = Dictionary::entryText(leaf);
    for (std::size_t i = keywords.size() - 1; i-- > depth;)
    {
        block = keywords[i] + "\n{\n" + indented(block, indentStep) + "}\n";
    }
    const std::string lines = indented(block, indent);
    const std::size_t end = from + before.size() + lines.rfind(';') + 1;
    const std::string context = path_ + ": cannot add '" + dottedPath + "' as '" + value + "': ";

    std::string text = text_;
    text.replace(from, to - from, before + lines + after);
    Dictionary edited = parse(text, context);
    const Entry* result = findEntry(edited, keywords);
    if (!result || result->file != path_ || result->span.end != end)
    {
        throw FatalError(context + "it does not read back as one value");
    }
    commit(std::move(text), std::move(edited));
}

void DictionaryFile::remove(const std::string& dottedPath)
{
    const std::vector<std::string> keywords = splitDottedPath(dottedPath);
    std::string text = text_;
    Dictionary edited;
    const Entry* entry = &writtenEntry(dictionary_, dottedPath);
    do
    {
        const auto [begin, end] = erasedRange(text, entry->span.keyword, entry->span.end);
        const std::string context = about(*entry) + "cannot remove it: ";
        text.erase(begin, end - begin);
        edited = parse(text, context);
        entry = findEntry(edited, keywords);
        if (entry)
        {
            entry = &writtenEntry(edited, dottedPath); // an #include file may set it as well
        }
    } while (entry);
    commit(std::move(text), std::move(edited));
}

void DictionaryFile::write() const
{
    writeTextAtomically(path_, text_);
}

} // namespace ISPH
