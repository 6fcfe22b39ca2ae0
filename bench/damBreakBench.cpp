// Benchmark: the dam-break tutorial at about 20 000 and 80 000 particles, a fixed number of
// steps each; prints particle-steps per second, the stage table and the threads used.
//   damBreakBench [steps]      (default 100 steps; run from anywhere)

#include "ISPH/case/Case.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/solver/IsphSolver.hpp"
#include "TutorialCase.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

using namespace ISPH;

namespace
{

void runAt(scalar dp, int steps)
{
    ISPH::testing::TutorialCase tutorial("verification/damBreak");
    tutorial.set("system/blockParticlesDict", "dp", formatScalar(dp));
    tutorial.set("system/controlDict", "progressInterval", "1e9");
    if (tutorial.run("blockParticles") != 0)
    {
        throw FatalError(tutorial.log("blockParticles"));
    }
    const Case runCase(tutorial.path());
    std::ostringstream log;
    IsphSolver solver(runCase, log);
    const scalar dt = 0.1 * dp / std::sqrt(2 * 9.81 * 0.292); // maxCo 0.1 at the impact speed
    for (int s = 0; s < steps; ++s)
    {
        solver.step(dt);
    }
    std::printf("\n== dam break, dp = %g m: %zu particles, %d steps of %.2e s, %d threads\n", dp,
                solver.particles().size(), steps, dt, omp_get_max_threads());
    solver.report().summary(solver.particles().size());
    std::cout << log.str().substr(log.str().find("Run summary"));
    std::printf("    PPE solve share: %.1f%%\n",
                100 * solver.report().stageSeconds("PPE solve") / solver.report().wallSeconds());
}

} // namespace

int main(int argc, char** argv)
{
    const int steps = argc > 1 ? std::atoi(argv[1]) : 100;
    try
    {
        std::cout.setf(std::ios::unitbuf);
        // Column a = 0.146 m wide, 2a high: a/100 gives 20 000 fluid particles, a/200 80 000.
        for (scalar dp : {0.146 / 100, 0.146 / 200})
        {
            runAt(dp, steps);
        }
    }
    catch (const std::exception& error)
    {
        std::cerr << "damBreakBench: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
