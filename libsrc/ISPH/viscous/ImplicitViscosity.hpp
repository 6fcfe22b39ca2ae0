#pragma once
// The viscous term of the predictor taken at the new time (backward Euler), for the stiff
// viscosities of mud: the apparent Bingham-Papanastasiou viscosity at low shear, mu_B + m
// tau_y, is 1e3-1e5 times water's, and the explicit limit dt <= alpha dp^2 / nu_max (eq. 11)
// would force steps far below the paper's 1e-3 s. isphSchemes `viscosity implicit;` selects
// it; the time step then has no viscous limit (solver/TimeStepControl.hpp).
//
// With the viscous term of LaminarViscosity.hpp, c_ij = mu_ij A_ij / r_ij <= 0, and u~ the
// velocity after gravity and the models' accelerations, each fluid particle i satisfies
//   m_i u*_i - dt sum_j c_ij beta_ij (u*_i - u*_j) = m_i u~_i ,
// where a boundary neighbour b keeps its prescribed velocity u_b (its term goes to the
// right-hand side). With a_ij = -dt c_ij >= 0 the system is
//   (m_i + sum_j a_ij beta_ij) u*_i - sum_{j fluid} a_ij u*_j = m_i u~_i + sum_b a_ib beta_ib u_b ,
// one matrix for both components, on the pattern of the pressure Poisson equation (the fluid
// neighbours). It is diagonally dominant and symmetric (mu_ij = mu_ji, also with the distance
// ratio, k_ji = 1/k_ij), so CG applies.
// The viscosity is the one of the start of the step (rheology/Rheology.hpp): the
// non-linearity is lagged by one step (Picard). The solver is `solvers { U { ... } }` of
// system/isphSolution (LinearSolver.hpp); its tolerance is relative to |m u~|.

#include "ISPH/linearSolvers/LinearSolver.hpp"
#include "ISPH/viscous/LaminarViscosity.hpp"

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace ISPH
{

class ImplicitViscosity
{
public:
    /// `solverDict` is solvers.U of system/isphSolution.
    explicit ImplicitViscosity(const Dictionary& solverDict);

    /// On entry the fluid velocities (u, w) of `particles` hold u~, on exit u*; boundary
    /// particles are left alone. Returns the result of the harder of the two solves (more
    /// iterations); a solve that does not converge is reported there, not thrown.
    LinearSolver::SolveResult solve(const NeighbourList& list, ParticleSet& particles,
                                    const ParticleFields& fields, const ViscousTerm& term,
                                    scalar dt);

    const LinearSolver& solver() const { return *solver_; }
    /// The assembled system of the last solve, for tests: matrix, particle -> row (-1 if none).
    const LinearSolver::SparseMatrix& matrix() const { return matrix_; }
    const std::vector<int>& rowOf() const { return rowOf_; }

private:
    void assemble(const NeighbourList& list, const ParticleSet& particles,
                  const ParticleFields& fields, const ViscousTerm& term, scalar dt);

    std::unique_ptr<LinearSolver> solver_;
    LinearSolver::SparseMatrix matrix_;
    Eigen::VectorXd rhsU_, rhsW_, x_;
    std::vector<int> rowOf_;      // particle -> row, -1 for boundary particles
    std::vector<int> particleOf_; // row -> particle
};

} // namespace ISPH
