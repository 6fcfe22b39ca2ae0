// PoissonSolver::New: selection by name from the `pressure` sub-dictionary of
// system/isphSolution, the defaults, and the errors for bad values (which must name the keyword).

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/pressure/BiCGSTABSolver.hpp"
#include "ISPH/pressure/CGSolver.hpp"
#include "ISPH/pressure/SORSolver.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace ISPH;

namespace
{

std::unique_ptr<PoissonSolver> solverFrom(const std::string& text)
{
    const Dictionary solution = Dictionary::readString(text, "system/isphSolution");
    return PoissonSolver::New(solution.subDict("pressure"));
}

/// The message of the FatalError that creating the solver from `text` throws ("" if none).
std::string errorFrom(const std::string& text)
{
    try
    {
        solverFrom(text);
    }
    catch (const FatalError& error)
    {
        return error.what();
    }
    return "";
}

TEST(PoissonNew, defaultsAreBiCGSTABJacobiTolerance1e8MaxIter1000)
{
    const auto solver = solverFrom("pressure { }");
    EXPECT_EQ(solver->type(), "BiCGSTAB");
    EXPECT_EQ(dynamic_cast<const BiCGSTABSolver&>(*solver).preconditioner(), "Jacobi");
    EXPECT_DOUBLE_EQ(solver->tolerance(), 1e-8);
    EXPECT_EQ(solver->maxIter(), 1000);
}

TEST(PoissonNew, SORReadsRelaxationFactorAndControls)
{
    const auto solver =
        solverFrom("pressure { solver SOR; relaxationFactor 1.85; tolerance 1e-6; maxIter 200; }");
    EXPECT_EQ(solver->type(), "SOR");
    EXPECT_DOUBLE_EQ(dynamic_cast<const SORSolver&>(*solver).relaxationFactor(), 1.85);
    EXPECT_DOUBLE_EQ(solver->tolerance(), 1e-6);
    EXPECT_EQ(solver->maxIter(), 200);

    const auto byDefault = solverFrom("pressure { solver SOR; }");
    EXPECT_DOUBLE_EQ(dynamic_cast<const SORSolver&>(*byDefault).relaxationFactor(), 1.9);
}

TEST(PoissonNew, KrylovSolversReadPreconditioner)
{
    const auto cg = solverFrom("pressure { solver CG; preconditioner incompleteCholesky; }");
    EXPECT_EQ(cg->type(), "CG");
    EXPECT_EQ(dynamic_cast<const CGSolver&>(*cg).preconditioner(), "incompleteCholesky");

    const auto bicgstab = solverFrom("pressure { solver BiCGSTAB; preconditioner ILUT; }");
    EXPECT_EQ(dynamic_cast<const BiCGSTABSolver&>(*bicgstab).preconditioner(), "ILUT");
}

TEST(PoissonNew, badValuesAreFatalNamingTheKeyword)
{
    const std::string omega = errorFrom("pressure { solver SOR; relaxationFactor 2.5; }");
    EXPECT_NE(omega.find("relaxationFactor"), std::string::npos) << omega;

    const std::string unknown = errorFrom("pressure { solver GMRES; }");
    EXPECT_NE(unknown.find("solver"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("GMRES"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("BiCGSTAB"), std::string::npos) << unknown; // lists valid solvers

    const std::string preconditioner = errorFrom("pressure { solver CG; preconditioner ILUT; }");
    EXPECT_NE(preconditioner.find("preconditioner"), std::string::npos) << preconditioner;

    const std::string tolerance = errorFrom("pressure { tolerance -1; }");
    EXPECT_NE(tolerance.find("tolerance"), std::string::npos) << tolerance;

    const std::string maxIter = errorFrom("pressure { solver SOR; maxIter 0; }");
    EXPECT_NE(maxIter.find("maxIter"), std::string::npos) << maxIter;
}

} // namespace
