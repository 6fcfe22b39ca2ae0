#pragma once
// Preconditioned stabilised bi-conjugate gradients (Eigen::BiCGSTAB) for a general (also
// non-symmetric) pressure matrix. Stops at relative residual |b - A x| / |b| <= tolerance.
// Dictionary keyword: preconditioner (none | Jacobi | ILUT; default Jacobi).

#include "ISPH/linearSolvers/KrylovSolve.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <variant>
#include <vector>

namespace ISPH
{

class BiCGSTABSolver final : public LinearSolver
{
public:
    /// Throws FatalError for a preconditioner not in preconditioners() (and as LinearSolver).
    BiCGSTABSolver(scalar tolerance, int maxIter, const word& preconditioner);

    /// The valid preconditioner names.
    static const std::vector<word>& preconditioners();

    /// `symmetric` is not used.
    SolveResult solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                      bool symmetric) override;
    word type() const override { return "BiCGSTAB"; }
    word method() const override { return type() + " " + preconditioner_; }

    const word& preconditioner() const { return preconditioner_; }

private:
    template <class Preconditioner> using Solver = Eigen::BiCGSTAB<SparseMatrix, Preconditioner>;
    using Unpreconditioned = Solver<Eigen::IdentityPreconditioner>;
    using Jacobi = Solver<Eigen::DiagonalPreconditioner<scalar>>;
    // Incomplete LU with dual threshold (Saad's ILUT): drop tolerance 1e-3, fill factor 1 (the
    // defaults keep nearly the full LU and cost more than the Jacobi-preconditioned solve).
    using ILUT = Solver<Eigen::IncompleteLUT<scalar, int>>;

    word preconditioner_;
    std::variant<Unpreconditioned, Jacobi, ILUT> solver_;
    MatrixPattern pattern_;
};

} // namespace ISPH
