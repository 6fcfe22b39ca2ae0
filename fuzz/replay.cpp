// fuzzReplay <dictionary|particleFile> [--refused|--accepted] <file or folder>...: runs every
// file (a folder: every regular file in it, in name order) through the fuzz target's entry
// point, without libFuzzer. Used by ctest on the regression corpus fuzz/regression/<target>/
// and the seed corpora. A crash or abort fails the test; with --refused every input must be
// refused with FatalError, with --accepted every input must be accepted (exit status 1
// otherwise, naming the input); exit status 0 when every input ran as required, 2 on a usage
// error.

#include "FuzzEntries.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    if (argc < 3)
    {
        std::fprintf(stderr, "usage: fuzzReplay <dictionary|particleFile> <file or folder>...\n");
        return 2;
    }
    const std::string target = argv[1];
    int (*entry)(const std::uint8_t*, std::size_t, bool*) = nullptr;
    if (target == "dictionary")
    {
        entry = ISPH::fuzz::dictionary;
    }
    else if (target == "particleFile")
    {
        entry = ISPH::fuzz::particleFile;
    }
    else
    {
        std::fprintf(stderr, "fuzzReplay: unknown target '%s'\n", target.c_str());
        return 2;
    }
    enum class Expect
    {
        anything,
        refused,
        accepted
    } expect = Expect::anything;
    std::vector<std::filesystem::path> inputs;
    for (int a = 2; a < argc; ++a)
    {
        if (std::string(argv[a]) == "--refused" || std::string(argv[a]) == "--accepted")
        {
            expect = std::string(argv[a]) == "--refused" ? Expect::refused : Expect::accepted;
            continue;
        }
        const std::filesystem::path path = argv[a];
        if (std::filesystem::is_directory(path))
        {
            std::vector<std::filesystem::path> files;
            for (const auto& item : std::filesystem::directory_iterator(path))
            {
                if (item.is_regular_file())
                {
                    files.push_back(item.path());
                }
            }
            std::sort(files.begin(), files.end());
            inputs.insert(inputs.end(), files.begin(), files.end());
        }
        else if (std::filesystem::is_regular_file(path))
        {
            inputs.push_back(path);
        }
        else
        {
            std::fprintf(stderr, "fuzzReplay: no file or folder '%s'\n", path.c_str());
            return 2;
        }
    }
    if (inputs.empty())
    {
        std::fprintf(stderr, "fuzzReplay: no inputs\n");
        return 2;
    }
    int unexpected = 0;
    for (const auto& path : inputs)
    {
        std::ifstream in(path, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
        std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
        std::fflush(stdout);
        bool refused = false;
        entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &refused);
        if ((expect == Expect::refused && !refused) || (expect == Expect::accepted && refused))
        {
            std::fprintf(stderr, "fuzzReplay: %s was %s, expected %s\n", path.c_str(),
                         refused ? "refused" : "accepted", refused ? "accepted" : "refused");
            ++unexpected;
        }
    }
    std::printf("fuzzReplay %s: %zu inputs ran, %d not as expected\n", target.c_str(),
                inputs.size(), unexpected);
    return unexpected == 0 ? 0 : 1;
}
