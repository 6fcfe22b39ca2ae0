#include "ISPH/solver/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ISPH
{

TimeStepControl::TimeStepControl(const Dictionary& dict, scalar deltaT, bool viscousLimit)
    : adjust_(dict.getOrDefault<bool>("adjustTimeStep", true)), viscousLimit_(viscousLimit),
      fixed_(deltaT), maxCo_(dict.getOrDefault<scalar>("maxCo", 0.1)),
      viscousNumber_(dict.getOrDefault<scalar>("viscousNumber", 0.1)),
      maxDeltaT_(dict.getOrDefault<scalar>("maxDeltaT", deltaT))
{
    if (!(maxCo_ > 0 && maxCo_ <= 1))
    {
        dict.error("maxCo", "must lie in (0, 1] (0.1 in eq. 11)");
    }
    if (!(viscousNumber_ > 0 && viscousNumber_ <= 0.5))
    {
        dict.error("viscousNumber", "alpha of eq. 11 must lie in (0, 0.5] (about 0.1)");
    }
    if (!(maxDeltaT_ > 0))
    {
        dict.error("maxDeltaT", "must be positive");
    }
}

scalar TimeStepControl::deltaT(scalar uMax, scalar nuMax, scalar gMag, scalar dp) const
{
    if (!adjust_)
    {
        return fixed_;
    }
    const scalar travel = maxCo_ * dp;
    scalar movement = std::numeric_limits<scalar>::max();
    if (gMag > 0)
    {
        movement = (-uMax + std::sqrt(uMax * uMax + 2 * gMag * travel)) / gMag;
    }
    else if (uMax > 0)
    {
        movement = travel / uMax;
    }
    const scalar viscous = viscousLimit_ && nuMax > 0 ? viscousNumber_ * dp * dp / nuMax
                                                      : std::numeric_limits<scalar>::max();
    return std::min({movement, viscous, maxDeltaT_});
}

} // namespace ISPH
