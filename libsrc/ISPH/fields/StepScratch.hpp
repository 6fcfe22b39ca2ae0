#pragma once
// The solver's own work arrays of one time step: the start-of-step state that the position
// update of eq. 12 needs, an acceleration, and the pressure increment of a correction sweep.
// Sized once per particle count; no stage outside the solver reads them.

#include "ISPH/core/Types.hpp"

#include <vector>

namespace ISPH
{

struct StepScratch
{
    std::vector<scalar> xOld, zOld;        // positions at the start of the step
    std::vector<scalar> uOld, wOld;        // velocities at the start of the step
    std::vector<scalar> ax, az;            // an acceleration
    std::vector<scalar> pressureIncrement; // delta P of a correction sweep (eq. 12)
    // With implicit viscosity only: the pressure acceleration -grad P / rho of the previous
    // step (projection and sweeps), which the viscous step carries (IsphSolver::predictor).
    // The one array here that outlives a step: it follows a reordering and is written with
    // the time folders, so that a restart continues exactly.
    std::vector<scalar> pressureAx, pressureAz;

    void resize(std::size_t n)
    {
        for (auto* array :
             {&xOld, &zOld, &uOld, &wOld, &ax, &az, &pressureIncrement, &pressureAx, &pressureAz})
        {
            array->resize(n, 0.0);
        }
    }
};

} // namespace ISPH
