#include "ISPH/case/TimeFolders.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace ISPH
{

std::vector<TimeFolder> listTimeFolders(const std::string& caseDir, const std::string& withFile)
{
    namespace fs = std::filesystem;
    std::vector<TimeFolder> folders;
    std::error_code ec;
    for (const auto& item : fs::directory_iterator(caseDir, ec))
    {
        if (!item.is_directory())
        {
            continue;
        }
        const std::string name = item.path().filename().string();
        char* end = nullptr;
        const scalar value = std::strtod(name.c_str(), &end);
        // Decimal numbers only: strtod also reads "nan", "inf" and hexadecimal.
        if (name.empty() || end != name.c_str() + name.size() ||
            name.find_first_not_of("0123456789.eE+-") != std::string::npos)
        {
            continue;
        }
        if (!withFile.empty() && !fs::exists(item.path() / withFile))
        {
            continue;
        }
        folders.push_back({value, name});
    }
    std::sort(folders.begin(), folders.end(),
              [](const TimeFolder& a, const TimeFolder& b) { return a.value < b.value; });
    return folders;
}

std::string timeName(scalar time, int precision)
{
    if (std::abs(time) < 1e-15)
    {
        return "0";
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, time);
    return buffer;
}

} // namespace ISPH
