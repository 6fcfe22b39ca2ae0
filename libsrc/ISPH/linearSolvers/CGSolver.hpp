#pragma once
// Preconditioned conjugate gradients (Eigen::ConjugateGradient) for a symmetric positive
// definite pressure matrix. Stops at relative residual |b - A x| / |b| <= tolerance.
// Dictionary keyword: preconditioner (none | Jacobi | incompleteCholesky; default Jacobi).

#include "ISPH/linearSolvers/KrylovSolve.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <variant>
#include <vector>

namespace ISPH
{

class CGSolver final : public LinearSolver
{
public:
    /// Throws FatalError for a preconditioner not in preconditioners() (and as LinearSolver).
    CGSolver(scalar tolerance, int maxIter, const word& preconditioner);

    /// The valid preconditioner names.
    static const std::vector<word>& preconditioners();

    /// Throws FatalError when `symmetric` is false (CG needs a symmetric matrix).
    SolveResult solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                      bool symmetric) override;
    word type() const override { return "CG"; }
    word method() const override { return type() + " " + preconditioner_; }

    const word& preconditioner() const { return preconditioner_; }

private:
    // The whole matrix is stored, so both triangles are used (this also lets Eigen run the
    // row-major matrix-vector products in parallel).
    template <class Preconditioner>
    using Solver =
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner>;
    using Unpreconditioned = Solver<Eigen::IdentityPreconditioner>;
    using Jacobi = Solver<Eigen::DiagonalPreconditioner<scalar>>;
    using IncompleteCholesky =
        Solver<Eigen::IncompleteCholesky<scalar, Eigen::Lower, Eigen::AMDOrdering<int>>>;

    word preconditioner_;
    std::variant<Unpreconditioned, Jacobi, IncompleteCholesky> solver_;
    MatrixPattern pattern_;
};

} // namespace ISPH
