#pragma once
// What the benchmarks that run tutorials share (bench/speedVsError, bench/stability): a
// dictionary edit of a tutorial's copy, the line of a log that says why a run stopped, and the
// facts of the machine and the commit that a results file records.

#include "ISPH/core/Error.hpp"
#include "ISPH/core/Types.hpp"
#include "TutorialCase.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace ISPH::bench
{

/// A dictionary edit: the entry (a dotted path) of a case file set to `value` (created when
/// absent), or removed when `value` is empty.
struct Edit
{
    std::string file, entry, value;
};

inline const std::string blockDict = "system/blockParticlesDict", control = "system/controlDict",
                         solution = "system/isphSolution", schemes = "system/isphSchemes",
                         transport = "constant/transportProperties",
                         waves = "constant/waveProperties";

inline void applyEdits(testing::TutorialCase& tutorial, const std::vector<Edit>& edits)
{
    for (const Edit& edit : edits)
    {
        if (edit.value.empty())
        {
            tutorial.remove(edit.file, edit.entry);
        }
        else
        {
            tutorial.add(edit.file, edit.entry, edit.value);
        }
    }
}

/// The line of a log that says why the run stopped (its last non-empty line).
inline std::string lastLine(const std::string& log)
{
    std::istringstream in(log);
    std::string line, last;
    while (std::getline(in, line))
    {
        if (line.find_first_not_of(" \t") != std::string::npos)
        {
            last = line;
        }
    }
    const auto first = last.find_first_not_of(" \t");
    return last.substr(first == std::string::npos ? 0 : first, 160);
}

/// The standard output of a shell command, trailing line breaks and blanks removed.
inline std::string commandOutput(const std::string& command)
{
    std::string text;
    if (FILE* pipe = ::popen(command.c_str(), "r"))
    {
        char buffer[256];
        while (std::fgets(buffer, sizeof buffer, pipe))
        {
            text += buffer;
        }
        ::pclose(pipe);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
        text.pop_back();
    }
    return text;
}

inline std::string cpuModel()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
    {
        if (line.rfind("model name", 0) == 0)
        {
            return line.substr(line.find(':') + 2);
        }
    }
    return "unknown";
}

inline std::string loadAverage()
{
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

inline std::string nowUtc()
{
    const std::time_t now = std::time(nullptr);
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return text;
}

/// The commit of the source tree (`git describe`, "-dirty" with uncommitted changes).
inline std::string sourceCommit()
{
    return commandOutput("git -C '" + std::string(ISPH_SOURCE_DIR) +
                         "' describe --always --dirty --tags 2>/dev/null");
}

/// The command line every such benchmark takes: --case NAME (repeated), --jobs N (runs at
/// once, default 1), --threads N (OMP_NUM_THREADS of each run, default 1), --output DIR
/// (default the source's bench/), --list; and its own flags and valued options.
struct BenchOptions
{
    std::vector<std::string> cases; // empty: all
    int jobs = 1, threads = 1;
    bool list = false;
    std::string output = std::string(ISPH_SOURCE_DIR) + "/bench";
    std::set<std::string> flags;
    std::map<std::string, std::string> values;

    bool selected(const std::string& name) const
    {
        return cases.empty() || std::find(cases.begin(), cases.end(), name) != cases.end();
    }
};

/// Parses the command line; throws FatalError with `usage` for an unknown argument.
inline BenchOptions parseBenchOptions(int argc, char** argv, const std::string& usage,
                                      const std::set<std::string>& flags = {},
                                      const std::set<std::string>& valued = {})
{
    BenchOptions options;
    for (int i = 1; i < argc; ++i)
    {
        const std::string argument = argv[i];
        const auto value = [&]
        {
            if (i + 1 >= argc)
            {
                throw FatalError(argument + " needs a value");
            }
            return std::string(argv[++i]);
        };
        if (argument == "--case")
        {
            options.cases.push_back(value());
        }
        else if (argument == "--jobs")
        {
            options.jobs = std::max(1, std::atoi(value().c_str()));
        }
        else if (argument == "--threads")
        {
            options.threads = std::max(1, std::atoi(value().c_str()));
        }
        else if (argument == "--output")
        {
            options.output = value();
        }
        else if (argument == "--list")
        {
            options.list = true;
        }
        else if (flags.count(argument))
        {
            options.flags.insert(argument);
        }
        else if (valued.count(argument))
        {
            options.values[argument] = value();
        }
        else
        {
            throw FatalError("usage: " + usage);
        }
    }
    return options;
}

/// Calls work(0), ..., work(count - 1), `jobs` at once, in that order of starting.
inline void runInParallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& work)
{
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j)
    {
        pool.emplace_back(
            [&]
            {
                for (std::size_t i = next++; i < count; i = next++)
                {
                    work(i);
                }
            });
    }
    for (std::thread& thread : pool)
    {
        thread.join();
    }
}

/// The sections of a results file (RESULTS.md, STABILITY.md) by case name ("## name" up to the next
/// "## "); none when the file is missing.
inline std::map<std::string, std::string> readSections(const std::string& path)
{
    std::map<std::string, std::string> sections;
    std::ifstream in(path);
    std::string line, name;
    while (std::getline(in, line))
    {
        if (line.rfind("## ", 0) == 0)
        {
            name = line.substr(3);
        }
        if (!name.empty())
        {
            sections[name] += line + "\n";
        }
    }
    return sections;
}

/// The command line as typed (argv joined by blanks), for a results file.
inline std::string commandLine(int argc, char** argv)
{
    std::string command = argc > 0 ? argv[0] : "";
    for (int i = 1; i < argc; ++i)
    {
        command += std::string(" ") + argv[i];
    }
    return command;
}

inline std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

} // namespace ISPH::bench
