// ispHMudFoam on system/isphSolution files of the layout before `solvers { }`: the old
// keywords are refused with the file, line and keyword and the place the setting moved to,
// exit status 1, and no time folder written.

#include "TutorialCase.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using ISPH::testing::TutorialCase;

namespace
{

/// Runs the hydrostatic tank with `solution` as system/isphSolution; returns the log.
std::string runWith(const std::string& solution, int& status)
{
    TutorialCase tutorial("verification/hydrostaticTank");
    EXPECT_EQ(tutorial.run("blockParticles"), 0) << tutorial.log("blockParticles");
    std::ofstream(tutorial.path("system/isphSolution")) << solution;
    status = tutorial.run("ispHMudFoam");
    EXPECT_EQ(tutorial.times().size(), 1u); // only 0/
    return tutorial.log("ispHMudFoam");
}

} // namespace

TEST(SolutionDictionary, OldPressureDictionaryPointsToSolvers)
{
    int status = 0;
    const std::string log = runWith("pressure\n{\n    solver CG;\n}\n", status);
    EXPECT_EQ(status, 1) << log;
    EXPECT_NE(log.find("system/isphSolution:1: keyword 'pressure'"), std::string::npos) << log;
    EXPECT_NE(log.find("solvers { p {"), std::string::npos) << log;
}

TEST(SolutionDictionary, OldSolverToleranceOfTheSweepsPointsToPCorr)
{
    int status = 0;
    const std::string log = runWith("solvers { p { solver BiCGSTAB; } }\n"
                                    "incompressibility\n{\n    solverTolerance 1e-2;\n}\n",
                                    status);
    EXPECT_EQ(status, 1) << log;
    EXPECT_NE(log.find("system/isphSolution:4: keyword 'solverTolerance'"), std::string::npos)
        << log;
    EXPECT_NE(log.find("pCorr"), std::string::npos) << log;
}
