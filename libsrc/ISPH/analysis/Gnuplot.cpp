#include "ISPH/analysis/Gnuplot.hpp"

#include "ISPH/io/AtomicFile.hpp"

#include <cstdlib>
#include <filesystem>

namespace ISPH
{

bool plotWithGnuplot(const std::string& directory, const std::string& name,
                     const std::string& script)
{
    writeTextAtomically((std::filesystem::path(directory) / name).string(), script);
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    {
        return false;
    }
    const std::string command =
        "cd '" + directory + "' && gnuplot '" + name + "' > '" + name + ".log' 2>&1";
    return std::system(command.c_str()) == 0;
}

} // namespace ISPH
