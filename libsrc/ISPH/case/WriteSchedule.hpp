#pragma once
// When the time loop writes a time folder, by system/controlDict's writeControl:
//   timeStep            every writeInterval steps
//   runTime             at the first step at or past each multiple of writeInterval
//   adjustableRunTime   as runTime, with the step shortened so that the run lands on it
// (counted from startTime, as OpenFOAM does). The end of the run and a stop by signal are
// written whatever the schedule says (the time loop asks for those itself).

#include "ISPH/case/Case.hpp"

namespace ISPH
{

class WriteSchedule
{
public:
    /// For a run that is at `time` now (its start or restart time).
    WriteSchedule(const TimeControl& control, scalar time);

    /// The step to take from `time`: `dt`, or shorter to reach the next write time in whole
    /// steps no larger than dt (adjustableRunTime).
    scalar limitDeltaT(scalar time, scalar dt) const;

    /// After a step to `time`: whether it is a write time (and the schedule moves on).
    bool stepDone(scalar time);

    /// A time folder was written (for any reason): the step count starts again.
    void written() { stepsSinceWrite_ = 0; }

    /// Times within this of each other are the same (relative to deltaT).
    scalar tolerance() const { return eps_; }

private:
    const TimeControl& control_;
    scalar eps_;
    scalar nextWrite_;
    long stepsSinceWrite_ = 0;
};

} // namespace ISPH
