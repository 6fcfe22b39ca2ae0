#pragma once
// The paper's pressure solver (section 2, after eq. 10): Sparse Gauss-Seidel sweeps with
// successive over-relaxation,
//   x_i <- x_i + omega (b_i - sum_j A_ij x_j) / A_ii,   rows in order, newest values used,
// stopped when max_i |x_i^{k+1} - x_i^k| <= tolerance (absolute, in pressure units; the paper
// uses 1e-6) or after maxIter sweeps. The paper's omega is 1.85 to 1.96.
// Dictionary keyword: relaxationFactor (default 1.9, in (0, 2)).

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/linearSolvers/LinearSolver.hpp"

namespace ISPH
{

class SORSolver final : public LinearSolver
{
public:
    /// Throws FatalError unless 0 < relaxationFactor < 2 (and as LinearSolver).
    SORSolver(scalar tolerance, int maxIter, scalar relaxationFactor);

    /// `symmetric` is not used. SolveResult::residual is the last sweep's max |x^{k+1} - x^k|.
    /// Throws FatalError if a diagonal entry is zero.
    SolveResult solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                      bool symmetric) override;
    word type() const override { return "SOR"; }
    word method() const override { return type() + " " + formatScalar(omega_); }

    scalar relaxationFactor() const { return omega_; }

private:
    scalar omega_;
    Eigen::VectorXd invDiagonal_; // 1 / A_ii, kept between calls to reuse the allocation
};

} // namespace ISPH
