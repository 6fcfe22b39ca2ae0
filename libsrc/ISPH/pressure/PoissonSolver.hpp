#pragma once
// Solvers of the pressure Poisson equation (eqs. 9-10) A p = b, behind one interface.
// A solver is chosen by name from the `pressure` sub-dictionary of system/isphSolution:
//   pressure { solver BiCGSTAB; preconditioner Jacobi; tolerance 1e-8; maxIter 1000; }
// Each model registers itself in its .cpp file (PoissonSolverRegistry), so adding a solver is
// adding a file. The caller assembles A directly in compressed row (CSR) form.

#include "ISPH/core/Registry.hpp"
#include "ISPH/core/Types.hpp"

#include <Eigen/SparseCore>

#include <memory>

namespace ISPH
{

class Dictionary;

class PoissonSolver
{
public:
    using SparseMatrix = Eigen::SparseMatrix<scalar, Eigen::RowMajor, int>;

    struct SolveResult
    {
        int iterations;  // sweeps (SOR) or Krylov iterations done
        scalar residual; // the quantity the stopping rule tested, see each solver
        bool converged;  // the stopping rule was met within maxIter
    };

    /// Throws FatalError unless tolerance > 0 and maxIter > 0.
    PoissonSolver(scalar tolerance, int maxIter);
    virtual ~PoissonSolver() = default;

    /// Reads `solver` (SOR | CG | BiCGSTAB; default BiCGSTAB) from `dict`, the `pressure`
    /// sub-dictionary; the models read `tolerance` (default 1e-8), `maxIter` (default 1000)
    /// and their own keywords.
    static std::unique_ptr<PoissonSolver> New(const Dictionary& dict);

    /// Solves A x = b. On entry x is the initial guess (warm start; a vector of the wrong
    /// size is replaced by zeros), on exit the solution. `symmetric` tells whether A is
    /// symmetric. A non-converged solve is reported in the result, not thrown.
    virtual SolveResult solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                              bool symmetric) = 0;

    /// The name the solver is selected by.
    virtual word type() const = 0;

    scalar tolerance() const { return tolerance_; }
    /// Changes the stopping tolerance of later solves (e.g. looser for correction sweeps).
    void setTolerance(scalar tolerance) { tolerance_ = tolerance; }

    /// Tells the solver that the next solve is of the same matrix object with the same values
    /// as the last one (the correction sweeps): it may keep its preconditioner. Otherwise
    /// every solve recomputes it.
    void keepPreconditioner() { keepPreconditioner_ = true; }
    int maxIter() const { return maxIter_; }

    /// The settings every solver has, for the models' factories.
    struct Controls
    {
        scalar tolerance;
        int maxIter;
    };
    /// Reads and checks `tolerance` and `maxIter` (errors point at the entry).
    static Controls readControls(const Dictionary& dict);

protected:
    /// Checks that A is square and matches b; sets x to zeros if its size is not A's.
    static void checkSystem(const word& solverType, const SparseMatrix& A, const Eigen::VectorXd& b,
                            Eigen::VectorXd& x);

    /// Set by keepPreconditioner() for one solve.
    bool keepPreconditioner_ = false;

private:
    scalar tolerance_;
    int maxIter_;
};

using PoissonSolverRegistry = Registry<PoissonSolver, const Dictionary&>;

} // namespace ISPH
