#pragma once
// Helpers shared by the dictionary reader tests: catching FatalError messages and temporary
// directories for #include tests.

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ISPH::test
{

/// Runs `action`; returns the FatalError message, or "<no error>" / "<other exception>".
template <class Action> std::string fatalMessage(Action action)
{
    try
    {
        action();
    }
    catch (const FatalError& error)
    {
        return error.what();
    }
    catch (const std::exception& error)
    {
        return std::string("<other exception: ") + error.what() + ">";
    }
    return "<no error>";
}

/// True when `message` contains `piece` (with a readable failure message).
inline ::testing::AssertionResult contains(const std::string& message, const std::string& piece)
{
    if (message.find(piece) != std::string::npos)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "'" << message << "' does not contain '" << piece << "'";
}

/// True when `message` starts with `prefix`.
inline ::testing::AssertionResult startsWith(const std::string& message, const std::string& prefix)
{
    if (message.compare(0, prefix.size(), prefix) == 0)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "'" << message << "' does not start with '" << prefix << "'";
}

/// The message of parsing `text` as file `name`.
inline std::string parseError(const std::string& text, const std::string& name = "test")
{
    return fatalMessage([&] { Dictionary::readString(text, name); });
}

inline std::string inputPath(const std::string& name)
{
    return std::string(ISPH_TEST_INPUTS) + "/dictionary/" + name;
}

/// A fresh temporary directory, removed with the object.
class TemporaryDirectory
{
public:
    TemporaryDirectory()
    {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "isphDictionaryTest.XXXXXX").string();
        if (!mkdtemp(pattern.data()))
        {
            throw std::runtime_error("cannot create a temporary directory");
        }
        path_ = pattern;
    }
    ~TemporaryDirectory()
    {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

    const std::filesystem::path& path() const { return path_; }

    /// Writes `text` to `relative` (creating directories); returns the full path.
    std::string write(const std::string& relative, const std::string& text) const
    {
        const std::filesystem::path file = path_ / relative;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file) << text;
        return file.string();
    }

private:
    std::filesystem::path path_;
};

} // namespace ISPH::test
