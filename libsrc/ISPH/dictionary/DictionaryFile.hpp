#pragma once
// A dictionary file to print and edit by dotted entry path ("corrections.shifting.coefficient"),
// for isphDictionary and the tests. An edit replaces the text of one entry and leaves the rest of
// the file as written: layout, comments, $macros and #include lines. (Writing the parsed
// Dictionary back with toString() would lose them, and would freeze every $macro at its old
// value.) Every edit is checked by parsing the new text, so a failed edit changes nothing.

#include "ISPH/dictionary/Dictionary.hpp"

#include <string>

namespace ISPH
{

class DictionaryFile
{
public:
    /// Reads and parses `path`; FatalError naming file and line on malformed input.
    explicit DictionaryFile(const std::string& path);
    /// `text` as the content of `path` (which names it in messages and resolves #include).
    DictionaryFile(const std::string& path, std::string text);

    const std::string& path() const { return path_; }
    const std::string& text() const { return text_; }
    /// The parsed text, with $macros and #include expanded.
    const Dictionary& dictionary() const { return dictionary_; }

    /// Replaces the value of the entry at `dottedPath` by `valueText`, a value as written in a
    /// file ("10", "(0 -9.81)", "$L"); the text before the value (alignment) and after its ';'
    /// (a comment) stays. Errors name file, line and keyword: the entry is absent, it is not
    /// written in this file (a $macro copies it in, or an #include file holds it), or
    /// `valueText` does not read back as the entry's one value.
    void set(const std::string& dottedPath, const std::string& valueText);

    /// As set(), but an absent entry is created, with the absent sub-dictionaries on its path,
    /// at the end of its dictionary and formatted by Dictionary::entryText().
    void add(const std::string& dottedPath, const std::string& valueText);

    /// Removes the entry at `dottedPath`, with its line when nothing else is written on it. A
    /// keyword written twice in its dictionary is removed both times, so that no earlier value
    /// takes over. Errors: the entry is absent or not written in this file, or other entries
    /// name it as a $macro.
    void remove(const std::string& dottedPath);

    /// Writes the text to path() atomically (io/AtomicFile).
    void write() const;

private:
    std::string path_;
    std::string text_;
    Dictionary dictionary_;

    /// Parses `text` as the content of this file; a parse error is reported after `context`
    /// (the edit that made the text), when one is given.
    Dictionary parse(const std::string& text, const std::string& context = "") const;
    /// The entry at `dottedPath` of `dictionary`, checked to be written in this file's text.
    const Entry& writtenEntry(const Dictionary& dictionary, const std::string& dottedPath) const;
    /// Takes `text` (and its parse) as the new content.
    void commit(std::string text, Dictionary dictionary);
};

} // namespace ISPH
