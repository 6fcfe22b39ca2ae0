#pragma once
// A copy of a tutorial in a scratch directory, with dictionary entries changed, on which the
// tests and benchmarks run the applications (as a user would: blockParticles, then
// ispHMudFoam).

#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/dictionary/DictionaryFile.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ISPH::testing
{

class TutorialCase
{
public:
    /// Copies tutorials/<tutorial> (its system/ and constant/ only).
    explicit TutorialCase(const std::string& tutorial)
    {
        namespace fs = std::filesystem;
        static int counter = 0;
        const fs::path source = fs::path(ISPH_SOURCE_DIR) / "tutorials" / tutorial;
        dir_ = fs::temp_directory_path() /
               ("isph_" + fs::path(tutorial).filename().string() + "_" +
                std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        for (const char* sub : {"system", "constant"})
        {
            fs::copy(source / sub, dir_ / sub, fs::copy_options::recursive);
        }
        std::filesystem::remove(dir_ / "constant" / "domain");
    }
    ~TutorialCase() { std::filesystem::remove_all(dir_); }
    TutorialCase(const TutorialCase&) = delete;
    TutorialCase& operator=(const TutorialCase&) = delete;

    std::string path() const { return dir_.string(); }
    std::string path(const std::string& relative) const { return (dir_ / relative).string(); }

    /// Sets the value of the entry of `file` named by a dotted path: a top-level keyword, or
    /// "corrections.shifting.coefficient" in sub-dictionaries. The rest of the file stays as
    /// written, so entries that name the keyword as a $macro follow it. Throws FatalError when
    /// the entry is absent.
    void set(const std::string& file, const std::string& entry, const std::string& value)
    {
        DictionaryFile dictionary(path(file));
        dictionary.set(entry, value);
        dictionary.write();
    }

    /// As set(), but an absent entry is created (with the absent sub-dictionaries on its path).
    void add(const std::string& file, const std::string& entry, const std::string& value)
    {
        DictionaryFile dictionary(path(file));
        dictionary.add(entry, value);
        dictionary.write();
    }

    /// Removes the entry of `file` named by a dotted path (every occurrence of it).
    void remove(const std::string& file, const std::string& entry)
    {
        DictionaryFile dictionary(path(file));
        dictionary.remove(entry);
        dictionary.write();
    }

    /// Runs an application of the suite, with `arguments` (default: -case <this case>), its
    /// output in log.<application>; returns its exit status (-1 if it did not exit normally).
    int run(const std::string& application, const std::string& arguments = "") const
    {
        const std::string command = "'" + std::string(ISPH_BINARY_DIR) + "/bin/" + application +
                                    "' " +
                                    (arguments.empty() ? "-case '" + path() + "'" : arguments) +
                                    " > '" + path("log." + application) + "' 2>&1";
        const int status = std::system(command.c_str());
        return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    /// The text of a file of the case (empty if there is none).
    std::string text(const std::string& relative) const
    {
        std::ifstream in(dir_ / relative);
        std::stringstream content;
        content << in.rdbuf();
        return content.str();
    }

    std::string log(const std::string& application) const { return text("log." + application); }

    std::vector<TimeFolder> times() const { return listTimeFolders(path(), "particles.vtp"); }

private:
    std::filesystem::path dir_;
};

} // namespace ISPH::testing
