#pragma once
// What the Eigen-based Krylov solvers (CGSolver, BiCGSTABSolver) share: one solve with an
// Eigen iterative solver object kept between calls, so that its preconditioner's storage and
// symbolic analysis are reused while the matrix pattern stays the same.

#include "ISPH/core/Error.hpp"
#include "ISPH/linearSolvers/LinearSolver.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace ISPH
{

/// The size and number of non-zeros of the matrix last analysed; a change of either triggers
/// a new analyzePattern (e.g. the fill-reducing ordering of an incomplete factorisation). A
/// pattern that changes at equal size and count keeps the old ordering, which is still a valid
/// permutation, so the solve stays correct.
struct MatrixPattern
{
    Eigen::Index rows = -1;
    Eigen::Index nonZeros = -1;

    /// Records A's pattern; returns whether it differs from the one recorded before.
    bool update(const LinearSolver::SparseMatrix& A)
    {
        const bool changed = A.rows() != rows || A.nonZeros() != nonZeros;
        rows = A.rows();
        nonZeros = A.nonZeros();
        return changed;
    }
};

/// Solves A x = b with `solver` (an Eigen ConjugateGradient or BiCGSTAB), x in: guess, out:
/// solution; stops at relative residual |b - A x| / |b| <= tolerance or maxIter iterations.
/// SolveResult::residual is Eigen's estimate of that relative residual. The preconditioner is
/// recomputed unless keepPreconditioner is set (same matrix as the last solve).
template <class EigenSolver>
LinearSolver::SolveResult krylovSolve(EigenSolver& solver, MatrixPattern& pattern,
                                      const word& solverType, scalar tolerance, int maxIter,
                                      const LinearSolver::SparseMatrix& A, const Eigen::VectorXd& b,
                                      Eigen::VectorXd& x, bool& keepPreconditioner)
{
    // A new pattern is analysed and factorised in one compute(): Eigen's analyzePattern() alone
    // copies the preconditioner's info(), which IncompleteLUT leaves uninitialised until its
    // first factorisation (UBSan: invalid load of ComputationInfo, IncompleteLUT.h:145).
    if (pattern.update(A))
    {
        solver.compute(A);
    }
    else if (!keepPreconditioner)
    {
        solver.factorize(A);
    }
    keepPreconditioner = false;
    if (solver.info() != Eigen::Success)
    {
        throw FatalError(solverType + ": the preconditioner could not be computed for the " +
                         "pressure matrix (" + std::to_string(A.rows()) + " rows)");
    }
    solver.setTolerance(tolerance);
    solver.setMaxIterations(maxIter);
    x = solver.solveWithGuess(b, x);
    return {static_cast<int>(solver.iterations()), solver.error(), solver.info() == Eigen::Success};
}

} // namespace ISPH
