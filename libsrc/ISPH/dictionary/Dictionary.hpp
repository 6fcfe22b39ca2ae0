#pragma once
// Reader for OpenFOAM-format dictionaries, as users write them by hand:
//   FoamFile { ... } header, `keyword value;` entries, nested sub-dictionaries `name { ... }`,
//   lists `( ... )` and `N ( ... )`, vectors `(x z)`, words, "quoted strings", integers and
//   scalars with exponents, // and /* */ comments, $name and $sub.name macro substitution
//   (also $:top.name for an absolute path; a $name that names a sub-dictionary, used as
//   an entry of a dictionary, merges it in), #include "file" relative to the including file,
//   and override: a keyword given twice keeps its last value.
// Typed look-ups throw ISPH::FatalError with messages of the form
//   system/controlDict:12: keyword 'endTime': expected a number, found 'ten'
// Every look-up marks the entry as used and records the keyword as known, so that
// reportUnused() can warn about entries nobody read, with the closest known keyword.

#include "ISPH/core/Types.hpp"

#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace ISPH
{

/// One lexical token of a dictionary file.
struct Token
{
    enum class Type
    {
        Word,        // identifier-like: letters, digits, _ . : - + etc. not starting a number
        String,      // "quoted", value without quotes
        Number,      // integer or floating point
        Punctuation, // one of ( ) { } ; [ ]
    };
    Type type = Type::Word;
    std::string text;  // the token as written (without quotes for strings)
    scalar number = 0; // value, for Number
    bool isInteger = false;
    int line = 0;          // 1-based line in `file`
    std::string file;      // the file the token came from (after #include, the included file)
    std::size_t begin = 0; // byte offsets of the token in the text of `file`: [begin, end)
    std::size_t end = 0;

    bool isPunctuation(char c) const
    {
        return type == Type::Punctuation && text.size() == 1 && text[0] == c;
    }
};

class Dictionary;

/// A keyword's value: either a stream of tokens up to the closing ';' or a sub-dictionary.
struct Entry
{
    std::string keyword;
    std::vector<Token> tokens;              // value tokens, without the final ';'
    std::shared_ptr<Dictionary> dictionary; // set when the entry is a sub-dictionary
    std::string file;                       // where the keyword was written
    int line = 0;
    mutable bool used = false;

    /// Where the entry is written, as byte offsets into the text of `file`, so that an edit
    /// can replace it and leave the rest of the file as written (DictionaryFile). All 0 for an
    /// entry that is not written where it appears: a copy made by a $macro, or made by set().
    struct Span
    {
        std::size_t keyword = 0;    // first byte of the keyword
        std::size_t keywordEnd = 0; // one past the keyword
        std::size_t value = 0;      // first byte of the value: its first token, '{' or ';'
        std::size_t end = 0;        // one past the entry's ';' or '}'
    };
    Span span;

    bool isDictionary() const { return static_cast<bool>(dictionary); }
    bool isWritten() const { return span.end > 0; }
};

class Dictionary
{
public:
    Dictionary() = default;
    /// Copies are deep (sub-dictionaries are copied, not shared); moves keep the tree linked.
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(const Dictionary& other);
    Dictionary& operator=(Dictionary&& other) noexcept;
    ~Dictionary() = default;

    /// Reads and parses a file. Throws FatalError naming file and line on malformed input
    /// (unclosed brace or list, missing ';', unknown #directive, #include cycle or missing
    /// include file, unknown $macro, empty file) or when the file cannot be opened.
    static Dictionary readFile(const std::string& path);

    /// Parses text; `name` stands for the file name in messages, `directory` resolves
    /// #include (defaults to the current directory).
    static Dictionary readString(const std::string& text, const std::string& name,
                                 const std::string& directory = ".");

    /// Name for messages: the file path for a top-level dictionary, "file/sub" style
    /// scoped name (e.g. "system/isphSolution/pressure") for a sub-dictionary.
    const std::string& name() const { return name_; }
    const std::string& file() const { return file_; }
    int line() const { return line_; } // line where this (sub-)dictionary starts

    bool found(const std::string& keyword) const;
    bool isDict(const std::string& keyword) const;
    /// Keywords in the order they were first written (the FoamFile header is not listed).
    std::vector<std::string> toc() const;

    /// Typed look-up. Supported T: scalar (double), int, label, bool (true/false, on/off,
    /// yes/no), word (std::string: a bare word or a quoted string), vector ((x z)),
    /// std::vector<scalar>, std::vector<label>, std::vector<word>, std::vector<vector>.
    /// Lists may be written `(a b c)` or `3(a b c)` (count checked).
    /// Errors: missing keyword ("file:line: keyword 'k' not found in dictionary 'name'",
    /// line of the dictionary), wrong type ("file:line: keyword 'k': expected a number,
    /// found 'ten'"), trailing tokens ("... expected a single value, found 2 tokens").
    template <class T> T get(const std::string& keyword) const;

    /// As get(), but returns `fallback` when the keyword is absent (a present but malformed
    /// value is still an error).
    template <class T> T getOrDefault(const std::string& keyword, const T& fallback) const;

    /// Like get<word>, but checks that the value is one of `allowed`; the error lists them.
    word getWord(const std::string& keyword, const std::vector<word>& allowed) const;
    word getWordOrDefault(const std::string& keyword, const std::vector<word>& allowed,
                          const word& fallback) const;

    /// Sub-dictionary; error if absent or not a dictionary.
    const Dictionary& subDict(const std::string& keyword) const;
    /// Sub-dictionary, or an empty dictionary (named after it) when absent.
    const Dictionary& subDictOrEmpty(const std::string& keyword) const;

    /// The raw entry (marks it used); nullptr if absent.
    const Entry* findEntry(const std::string& keyword) const;

    /// The entry named by a dotted path: "corrections.shifting.coefficient" is the keyword
    /// coefficient of sub-dictionary shifting of sub-dictionary corrections; a path without a
    /// dot is a keyword of this dictionary (so keywords with a dot cannot be named). Marks the
    /// entries on the path used. Errors name file and line: the first keyword that is absent
    /// ("keyword 'k' not found in dictionary 'name'", with a suggestion), a keyword on the way
    /// that is not a sub-dictionary ("keyword 'k': expected a dictionary, found '1'"), or an
    /// empty keyword ("bad entry path 'a..b'").
    const Entry& lookupEntry(const std::string& dottedPath) const;

    /// Throws FatalError "file:line: keyword 'k': <message>" pointing at the entry (or at
    /// the dictionary when the keyword is absent). For checks done by readers, e.g. ranges.
    [[noreturn]] void error(const std::string& keyword, const std::string& message) const;

    /// Writes a warning for every entry (recursively) that no look-up used:
    /// "Warning: system/controlDict:14: unused keyword 'writeIntervall' (did you mean
    /// 'writeInterval'?)" — the suggestion is the known keyword (asked for by some look-up
    /// in the same dictionary) of smallest edit distance, given when the distance is at most
    /// max(2, length/3). Returns the number of warnings.
    int reportUnused(std::ostream& out) const;

    /// Adds or replaces an entry programmatically (used by writers and tests).
    void set(const std::string& keyword, const std::string& valueText);

    /// Serialises in OpenFOAM format (with a FoamFile header when `className` is given).
    /// Comments are not kept, and $macros and #include are written expanded.
    std::string toString(const std::string& className = "") const;

    /// One entry as toString() writes it: "keyword<spaces>value;" with the value from column
    /// 17, or a sub-dictionary "keyword\n{\n    ...\n}\n".
    static std::string entryText(const Entry& entry);
    /// The value of an entry as toString() writes it: "(0 -9.81)", or the lines of a
    /// sub-dictionary's entries.
    static std::string valueText(const Entry& entry);

private:
    friend class DictionaryParser;
    std::string name_;
    std::string file_;
    int line_ = 0;
    const Dictionary* parent_ = nullptr;
    std::vector<Entry> entries_; // in order of first appearance; override replaces in place
    mutable std::set<std::string> known_;
    std::map<std::string, std::size_t> index_;
    // Empty dictionaries handed out by subDictOrEmpty(), kept so the references stay valid.
    mutable std::map<std::string, std::shared_ptr<Dictionary>> emptyDictionaries_;
    Entry* findLocal(const std::string& keyword);
    const Entry* findLocal(const std::string& keyword) const;

    /// The entry for a look-up: records the keyword as known, marks the entry used.
    const Entry* lookUp(const std::string& keyword) const;
    /// Adds `entry`, or overrides the entry of the same keyword in place; with
    /// `mergeDictionaries`, a sub-dictionary given again is merged into the earlier one.
    void addEntry(Entry entry, bool mergeDictionaries);
    /// Re-points parent_ and scoped names of all sub-dictionaries below this one.
    void relinkChildren();
    std::string childName(const std::string& keyword) const;
    /// Marks every entry (recursively) used / unused.
    void setUsed(bool used) const;
    /// Marks every entry (recursively) as not written where it appears (Entry::span).
    void forgetSpans();
    [[noreturn]] void notFound(const std::string& keyword) const;
    /// The writer of toString() and entryText(), each line starting with `indent`.
    void writeEntries(std::ostream& out, const std::string& indent) const;
    static void writeEntry(std::ostream& out, const Entry& entry, const std::string& indent);
};

/// The keywords of a dotted entry path: "corrections.shifting.coefficient" gives corrections,
/// shifting, coefficient. Empty when the path or one of its keywords is empty ("a..b").
std::vector<std::string> splitDottedPath(const std::string& path);

/// Edit (Levenshtein) distance; used for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);

/// Formats a scalar the way dictionaries and time-folder names expect (shortest form that
/// reads back to the same double, e.g. 0.05, 1e-06, 12).
std::string formatScalar(scalar value);

} // namespace ISPH
