#include "ISPH/core/KillPoint.hpp"

#include <csignal>
#include <cstdlib>
#include <string>

namespace ISPH
{

void killPoint(const char* point)
{
    // ISPH_KILL_AT read once: "<point>:<n>".
    static const auto target = []() -> std::pair<std::string, long>
    {
        const char* value = std::getenv("ISPH_KILL_AT");
        const std::string text = value ? value : "";
        const auto colon = text.rfind(':');
        if (colon == std::string::npos)
        {
            return {"", 0};
        }
        return {text.substr(0, colon), std::strtol(text.c_str() + colon + 1, nullptr, 10)};
    }();
    static long passes = 0;
    if (!target.first.empty() && target.first == point && ++passes == target.second)
    {
        std::raise(SIGKILL);
    }
}

} // namespace ISPH
