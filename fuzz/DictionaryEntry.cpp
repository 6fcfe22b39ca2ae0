#include "FuzzEntries.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

namespace ISPH::fuzz
{

namespace
{

/// The folder the relative #include of the inputs resolve in: one that does not exist, so that
/// every #include of a relative name is a missing file and nothing is left behind.
const std::string& includeFolder()
{
    static const std::string path =
        (std::filesystem::temp_directory_path() / "isph_fuzz_no_such_folder").string();
    return path;
}

template <class Lookup> void tryLookup(Lookup lookup)
{
    try
    {
        lookup();
    }
    catch (const FatalError&)
    {
    }
}

[[noreturn]] void inconsistent(const char* what)
{
    std::fprintf(stderr, "fuzz dictionary: %s\n", what);
    std::abort();
}

} // namespace

int dictionary(const std::uint8_t* data, std::size_t size, bool* refused)
{
    if (refused)
    {
        *refused = false;
    }
    const std::string text(reinterpret_cast<const char*>(data), size);
    try
    {
        const Dictionary d = Dictionary::readString(text, "fuzz", includeFolder());
        for (const std::string& keyword : d.toc())
        {
            tryLookup([&] { d.get<scalar>(keyword); });
            tryLookup([&] { d.get<label>(keyword); });
            tryLookup([&] { d.get<bool>(keyword); });
            tryLookup([&] { d.get<vector>(keyword); });
            tryLookup([&] { d.get<std::vector<vector>>(keyword); });
            tryLookup([&] { d.get<std::vector<word>>(keyword); });
            tryLookup([&] { d.getWord(keyword, {"a", "b"}); });
            tryLookup([&] { d.subDict(keyword).toc(); });
            tryLookup([&] { d.lookupEntry(keyword + ".a"); });
        }
        const std::string written = d.toString("dictionary");
        try
        {
            const Dictionary back = Dictionary::readString(written, "back", includeFolder());
            if (back.toc() != d.toc())
            {
                inconsistent("writing and reading back changed the keywords");
            }
        }
        catch (const FatalError& error)
        {
            std::fprintf(stderr, "%s\nwritten:\n%s\n", error.what(), written.c_str());
            inconsistent("what toString() wrote does not read back");
        }
        std::ostringstream unused;
        d.reportUnused(unused);
    }
    catch (const FatalError& error)
    {
        if (refused)
        {
            *refused = true;
        }
        if (std::getenv("ISPH_FUZZ_VERBOSE"))
        {
            std::fprintf(stderr, "FatalError: %s\n", error.what());
        }
    }
    return 0;
}

} // namespace ISPH::fuzz
