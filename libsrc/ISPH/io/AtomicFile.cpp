#include "ISPH/io/AtomicFile.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/core/KillPoint.hpp"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace ISPH
{

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write)
{
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp" +
                                                       std::to_string(getpid()));
    try
    {
        write(temporary.string());
    }
    catch (...)
    {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw;
    }
    killPoint("beforeRename"); // the kill tests: a complete temporary, the old file in place
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (ec)
    {
        fs::remove(temporary, ec);
        throw FatalError("cannot rename '" + temporary.string() + "' to '" + path +
                         "': " + ec.message());
    }
}

void writeTextAtomically(const std::string& path, const std::string& text)
{
    writeAtomically(path,
                    [&](const std::string& temporary)
                    {
                        std::ofstream out(temporary, std::ios::binary);
                        out << text;
                        out.close();
                        if (!out)
                        {
                            throw FatalError("cannot write file '" + temporary + "'");
                        }
                    });
}

} // namespace ISPH
