// LinearSolver::New: selection by name from a sub-dictionary of `solvers` in
// system/isphSolution, the defaults, and the errors for bad values (which must name the keyword).

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/linearSolvers/BiCGSTABSolver.hpp"
#include "ISPH/linearSolvers/CGSolver.hpp"
#include "ISPH/linearSolvers/SORSolver.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace ISPH;

namespace
{

std::unique_ptr<LinearSolver> solverFrom(const std::string& text)
{
    const Dictionary solution = Dictionary::readString("solvers { " + text + " }", "system/isphSolution");
    return LinearSolver::New(solution.subDict("solvers").subDict("p"));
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

TEST(LinearSolverNew, defaultsAreBiCGSTABJacobiTolerance1e8MaxIter1000)
{
    const auto solver = solverFrom("p { }");
    EXPECT_EQ(solver->type(), "BiCGSTAB");
    EXPECT_EQ(dynamic_cast<const BiCGSTABSolver&>(*solver).preconditioner(), "Jacobi");
    EXPECT_DOUBLE_EQ(solver->tolerance(), 1e-8);
    EXPECT_EQ(solver->maxIter(), 1000);
}

TEST(LinearSolverNew, SORReadsRelaxationFactorAndControls)
{
    const auto solver =
        solverFrom("p { solver SOR; relaxationFactor 1.85; tolerance 1e-6; maxIter 200; }");
    EXPECT_EQ(solver->type(), "SOR");
    EXPECT_DOUBLE_EQ(dynamic_cast<const SORSolver&>(*solver).relaxationFactor(), 1.85);
    EXPECT_DOUBLE_EQ(solver->tolerance(), 1e-6);
    EXPECT_EQ(solver->maxIter(), 200);

    const auto byDefault = solverFrom("p { solver SOR; }");
    EXPECT_DOUBLE_EQ(dynamic_cast<const SORSolver&>(*byDefault).relaxationFactor(), 1.9);
}

TEST(LinearSolverNew, KrylovSolversReadPreconditioner)
{
    const auto cg = solverFrom("p { solver CG; preconditioner incompleteCholesky; }");
    EXPECT_EQ(cg->type(), "CG");
    EXPECT_EQ(dynamic_cast<const CGSolver&>(*cg).preconditioner(), "incompleteCholesky");

    const auto bicgstab = solverFrom("p { solver BiCGSTAB; preconditioner ILUT; }");
    EXPECT_EQ(dynamic_cast<const BiCGSTABSolver&>(*bicgstab).preconditioner(), "ILUT");
}

TEST(LinearSolverNew, badValuesAreFatalNamingTheKeyword)
{
    const std::string omega = errorFrom("p { solver SOR; relaxationFactor 2.5; }");
    EXPECT_NE(omega.find("relaxationFactor"), std::string::npos) << omega;

    const std::string unknown = errorFrom("p { solver GMRES; }");
    EXPECT_NE(unknown.find("solver"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("GMRES"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("BiCGSTAB"), std::string::npos) << unknown; // lists valid solvers

    const std::string preconditioner = errorFrom("p { solver CG; preconditioner ILUT; }");
    EXPECT_NE(preconditioner.find("preconditioner"), std::string::npos) << preconditioner;

    const std::string tolerance = errorFrom("p { tolerance -1; }");
    EXPECT_NE(tolerance.find("tolerance"), std::string::npos) << tolerance;

    const std::string maxIter = errorFrom("p { solver SOR; maxIter 0; }");
    EXPECT_NE(maxIter.find("maxIter"), std::string::npos) << maxIter;
}

} // namespace
