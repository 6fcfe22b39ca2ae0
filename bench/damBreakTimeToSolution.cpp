// Time to solution, the figure users feel: the dam-break tutorial (a = 0.146 m) at dp = a/N
// run to T = t sqrt(2 g / a) = 8.86 (t = 0.764 s) as a user runs it (blockParticles, then
// ispHMudFoam with the threads OMP_NUM_THREADS gives), with the pressure solver named on the
// command line; prints the wall time of ispHMudFoam and the surge-front error against
// Martin & Moyce (1952), mean and largest over 0.83 <= T <= 2.5. It asserts nothing.
//   damBreakTimeToSolution [N = 50] [solver = BoomerAMG | BiCGSTAB] [reuseHierarchy = 1]
//                          [maxCo = the tutorial's]
// A maxCo given also lifts the tutorial's maxDeltaT, so that maxCo alone sets the step.

#include "CaseMeasures.hpp"
#include "ISPH/core/Error.hpp"
#include "TutorialCase.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

using namespace ISPH;
using namespace ISPH::testing;

int main(int argc, char** argv)
{
    const int across = argc > 1 ? std::atoi(argv[1]) : 50;
    const std::string solver = argc > 2 ? argv[2] : "BoomerAMG";
    const int reuse = argc > 3 ? std::atoi(argv[3]) : 1;
    const std::string maxCo = argc > 4 ? argv[4] : "";
    try
    {
        if (argc > 5 || across < 5 || (solver != "BoomerAMG" && solver != "BiCGSTAB") ||
            reuse < 1 || (reuse > 1 && solver != "BoomerAMG") ||
            (!maxCo.empty() && !(std::atof(maxCo.c_str()) > 0)))
        {
            throw FatalError("usage: damBreakTimeToSolution [N >= 5] [BoomerAMG | BiCGSTAB] "
                             "[reuseHierarchy >= 1, BoomerAMG only] [maxCo > 0]");
        }
        const scalar a = 0.146, g = 9.81;
        const scalar scale = std::sqrt(2 * g / a); // T = t scale
        ISPH::testing::TutorialCase tutorial("verification/damBreak");
        tutorial.set("system/blockParticlesDict", "dp", formatScalar(a / across));
        tutorial.set("system/controlDict", "endTime", formatScalar(8.86 / scale));
        tutorial.set("system/controlDict", "writeInterval", "0.01");
        if (!maxCo.empty())
        {
            tutorial.set("system/controlDict", "maxCo", maxCo);
            tutorial.set("system/controlDict", "maxDeltaT", "1");
        }
        if (solver == "BoomerAMG")
        {
            tutorial.remove("system/isphSolution", "solvers.p.preconditioner");
            tutorial.set("system/isphSolution", "solvers.p.solver", solver);
            if (reuse > 1)
            {
                tutorial.add("system/isphSolution", "solvers.p.reuseHierarchy",
                             std::to_string(reuse));
            }
        }
        if (tutorial.run("blockParticles") != 0)
        {
            throw FatalError(tutorial.log("blockParticles"));
        }
        const auto start = std::chrono::steady_clock::now();
        if (tutorial.run("ispHMudFoam") != 0)
        {
            throw FatalError(tutorial.log("ispHMudFoam"));
        }
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const SurgeFrontError front = surgeFrontError(surgeFront(tutorial, a, g));
        const std::string log = tutorial.log("ispHMudFoam");
        std::printf("dam break to T = 8.86, dp = a/%d (%zu particles), %s%s, OMP_NUM_THREADS=%s: "
                    "%.1f s of wall time (%ld steps, maxCo %s); surge front vs Martin & Moyce over "
                    "0.83 <= T <= 2.5: mean |error| %.1f%%, largest %.1f%% (%d times)\n",
                    across, static_cast<std::size_t>(summaryValue(log, "particles")),
                    solver.c_str(),
                    reuse > 1 ? (" reuseHierarchy " + std::to_string(reuse)).c_str() : "",
                    std::getenv("OMP_NUM_THREADS") ? std::getenv("OMP_NUM_THREADS") : "unset", wall,
                    static_cast<long>(summaryValue(log, "steps")),
                    maxCo.empty() ? "as the tutorial" : maxCo.c_str(), 100 * front.mean,
                    100 * front.largest, front.times);
    }
    catch (const std::exception& error)
    {
        std::cerr << "damBreakTimeToSolution: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
