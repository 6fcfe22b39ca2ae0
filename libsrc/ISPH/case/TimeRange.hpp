#pragma once
// The -time RANGE option of the post-processors, as OpenFOAM writes one range: "a:b" (a <= t <=
// b), "a:" (from a), ":b" (to b), or "a" (the time a alone, to a relative 1e-9).

#include "ISPH/core/Types.hpp"

#include <limits>
#include <string>

namespace ISPH
{

struct TimeRange
{
    scalar from = -std::numeric_limits<scalar>::max();
    scalar to = std::numeric_limits<scalar>::max();

    bool contains(scalar t) const { return t >= from && t <= to; }
    bool bounded() const
    {
        return from > -std::numeric_limits<scalar>::max() ||
               to < std::numeric_limits<scalar>::max();
    }
};

/// Throws FatalError for a malformed range or from > to.
TimeRange parseTimeRange(const std::string& text);

} // namespace ISPH
