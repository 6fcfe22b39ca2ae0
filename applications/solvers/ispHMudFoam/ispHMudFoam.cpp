// ispHMudFoam: projection ISPH solver for free-surface flow over (fluid) mud.

#include "ISPH/case/Arguments.hpp"
#include "ISPH/case/Case.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/solver/IsphSolver.hpp"

#include <iostream>

int main(int argc, char** argv)
{
    using namespace ISPH;
    namespace po = boost::program_options;
    long steps = 0;
    po::options_description options;
    options.add_options()("steps", po::value<long>(&steps),
                          "stop after this many steps of the run: write the state and exit "
                          "(continue with startFrom latestTime)");
    const Arguments args(argc, argv, "ispHMudFoam",
                         "Incompressible SPH solver for waves over fluid mud (Hejazi et al. 2024).",
                         options);
    try
    {
        printBanner("ispHMudFoam", args.caseDir());
        const Case runCase(args.caseDir());
        if (steps < 0)
        {
            throw FatalError("option -steps: expected a positive number of steps, got " +
                             std::to_string(steps));
        }
        IsphSolver solver(runCase, std::cout);
        solver.run(steps);
        std::cout << "\nEnd\n";
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
