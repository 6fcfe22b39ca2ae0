// ispHMudFoam: projection ISPH solver for free-surface flow over (fluid) mud.

#include "ISPH/case/Arguments.hpp"
#include "ISPH/case/Case.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/solver/IsphSolver.hpp"

#include <iostream>

int main(int argc, char** argv)
{
    using namespace ISPH;
    const Arguments args(
        argc, argv, "ispHMudFoam",
        "Incompressible SPH solver for waves over fluid mud (Hejazi et al. 2024).");
    try
    {
        printBanner("ispHMudFoam", args.caseDir());
        const Case runCase(args.caseDir());
        IsphSolver solver(runCase, std::cout);
        solver.run();
        std::cout << "\nEnd\n";
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
