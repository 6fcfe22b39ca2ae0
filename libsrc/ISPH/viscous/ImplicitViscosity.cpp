#include "ISPH/viscous/ImplicitViscosity.hpp"

#include <algorithm>
#include <utility>

namespace ISPH
{

ImplicitViscosity::ImplicitViscosity(const Dictionary& solverDict)
    : solver_(LinearSolver::New(solverDict))
{
}

void ImplicitViscosity::assemble(const NeighbourList& list, const ParticleSet& particles,
                                 const ParticleFields& fields, const ViscousTerm& term, scalar dt)
{
    const std::size_t n = particles.size();
    rowOf_.resize(n);
    particleOf_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        rowOf_[i] =
            particles.kind[i] == ParticleKind::fluid ? static_cast<int>(particleOf_.size()) : -1;
        if (rowOf_[i] >= 0)
        {
            particleOf_.push_back(static_cast<int>(i));
        }
    }
    const int rows = static_cast<int>(particleOf_.size());
    matrix_.resize(rows, rows);
    // Row lengths: the diagonal plus the fluid neighbours.
    int* outer = matrix_.outerIndexPtr();
    outer[0] = 0;
    for (int row = 0; row < rows; ++row)
    {
        const int i = particleOf_[row];
        int length = 1;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            length += rowOf_[list.neighbour[k]] >= 0 ? 1 : 0;
        }
        outer[row + 1] = outer[row] + length;
    }
    matrix_.resizeNonZeros(outer[rows]);
    outer = matrix_.outerIndexPtr();
    int* inner = matrix_.innerIndexPtr();
    scalar* value = matrix_.valuePtr();
    rhsU_.resize(rows);
    rhsW_.resize(rows);
#pragma omp parallel for schedule(static)
    for (int row = 0; row < rows; ++row)
    {
        // The row's (column, value) pairs, sorted by column before they are stored (Eigen's
        // compressed format); the buffer keeps its storage from step to step.
        thread_local std::vector<std::pair<int, scalar>> entries;
        entries.clear();
        const int i = particleOf_[row];
        const scalar mass = particles.mass[i];
        scalar diagonal = mass;
        scalar bu = mass * particles.u[i];
        scalar bw = mass * particles.w[i];
        term.forEachPair(list, particles, fields, i,
                         [&](int j, scalar c, scalar beta)
                         {
                             const scalar a = -dt * c * beta; // a_ij beta_ij >= 0
                             diagonal += a;
                             if (rowOf_[j] >= 0)
                             {
                                 entries.emplace_back(rowOf_[j], -a);
                             }
                             else
                             {
                                 bu += a * particles.u[j];
                                 bw += a * particles.w[j];
                             }
                         });
        entries.emplace_back(row, diagonal);
        std::sort(entries.begin(), entries.end());
        for (std::size_t e = 0; e < entries.size(); ++e)
        {
            inner[outer[row] + e] = entries[e].first;
            value[outer[row] + e] = entries[e].second;
        }
        rhsU_[row] = bu;
        rhsW_[row] = bw;
    }
}

LinearSolver::SolveResult ImplicitViscosity::solve(const NeighbourList& list,
                                                   ParticleSet& particles,
                                                   const ParticleFields& fields,
                                                   const ViscousTerm& term, scalar dt)
{
    assemble(list, particles, fields, term, dt);
    const int rows = static_cast<int>(particleOf_.size());
    // mu_ij = mu_ji (k_ji = 1/k_ij up to rounding): symmetric.
    const bool symmetric = true;
    LinearSolver::SolveResult worst{0, 0, true};
    for (auto [velocity, rhs] : {std::pair{&particles.u, &rhsU_}, std::pair{&particles.w, &rhsW_}})
    {
        x_.resize(rows);
        for (int row = 0; row < rows; ++row)
        {
            x_[row] = (*velocity)[particleOf_[row]]; // u~ as the initial guess
        }
        if (velocity == &particles.w)
        {
            solver_->keepPreconditioner(); // the matrix of the u solve
        }
        const auto result = solver_->solve(matrix_, *rhs, x_, symmetric);
        for (int row = 0; row < rows; ++row)
        {
            (*velocity)[particleOf_[row]] = x_[row];
        }
        if (worst.converged && (!result.converged || result.iterations > worst.iterations))
        {
            worst = result;
        }
    }
    return worst;
}

} // namespace ISPH
