#include "ISPH/case/TimeRange.hpp"

#include "ISPH/core/Error.hpp"

#include <cmath>

namespace ISPH
{

namespace
{

scalar parseTime(const std::string& text, const std::string& range)
{
    std::size_t used = 0;
    scalar value = 0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
    {
        throw FatalError("option -time: '" + range + "' is not a time range (a:b, a:, :b or a)");
    }
    return value;
}

} // namespace

TimeRange parseTimeRange(const std::string& text)
{
    TimeRange range;
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos)
    {
        const scalar t = parseTime(text, text);
        const scalar tolerance = 1e-9 * std::max(std::abs(t), scalar(1));
        range.from = t - tolerance;
        range.to = t + tolerance;
        return range;
    }
    const std::string from = text.substr(0, colon);
    const std::string to = text.substr(colon + 1);
    if (from.empty() && to.empty())
    {
        throw FatalError("option -time: '" + text + "' is not a time range (a:b, a:, :b or a)");
    }
    if (!from.empty())
    {
        range.from = parseTime(from, text);
    }
    if (!to.empty())
    {
        range.to = parseTime(to, text);
    }
    if (range.from > range.to)
    {
        throw FatalError("option -time: '" + text + "' ends before it starts");
    }
    return range;
}

} // namespace ISPH
