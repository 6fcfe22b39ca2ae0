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
      maxDeltaT_(dict.getOrDefault<scalar>("maxDeltaT", deltaT)),
      maxLatticeNumber_(dict.getOrDefault<scalar>("maxLatticeNumber", 0.35))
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
    if (!(maxLatticeNumber_ > 0 && maxLatticeNumber_ < std::sqrt(2.0)))
    {
        dict.error("maxLatticeNumber", "omega dt of the lattice's stiffest mode must lie in "
                                       "(0, 1.414): the step is unstable above sqrt(2) (about 1)");
    }
}

scalar TimeStepControl::deltaT(scalar uMax, scalar nuMax, scalar gMag, scalar dp,
                               scalar latticeFrequency) const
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
    const scalar lattice = latticeFrequency > 0 ? maxLatticeNumber_ / latticeFrequency
                                                : std::numeric_limits<scalar>::max();
    return std::min({movement, viscous, lattice, maxDeltaT_});
}

} // namespace ISPH
