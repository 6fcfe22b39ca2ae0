#include "ISPH/case/WriteSchedule.hpp"

#include <algorithm>
#include <cmath>

namespace ISPH
{

WriteSchedule::WriteSchedule(const TimeControl& control, scalar time)
    : control_(control), eps_(1e-9 * std::max(control.deltaT, 1e-12)),
      // The first multiple of writeInterval after the start.
      nextWrite_(control.startTime +
                 control.writeInterval *
                     (std::floor((time - control.startTime) / control.writeInterval + 1e-6) + 1))
{
}

scalar WriteSchedule::limitDeltaT(scalar time, scalar dt) const
{
    if (control_.writeControl != "adjustableRunTime")
    {
        return dt;
    }
    const scalar remaining = nextWrite_ - time;
    const scalar steps = std::ceil(remaining / dt - 1e-9);
    return std::min(dt, remaining / std::max(1.0, steps));
}

bool WriteSchedule::stepDone(scalar time)
{
    ++stepsSinceWrite_;
    if (control_.writeControl == "timeStep")
    {
        return stepsSinceWrite_ >= static_cast<long>(control_.writeInterval);
    }
    if (time < nextWrite_ - eps_ * 1e3)
    {
        return false;
    }
    while (nextWrite_ <= time + eps_ * 1e3)
    {
        nextWrite_ += control_.writeInterval;
    }
    return true;
}

} // namespace ISPH
