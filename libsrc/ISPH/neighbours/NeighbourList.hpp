#pragma once
// Cell-linked list and the neighbour list it produces.
//
// The particles are binned by a counting sort into a uniform grid of cells of size >= 2h
// (O(N)); each particle's neighbours are then searched in the 3 x 3 surrounding cells, with
// periodic images across periodic directions. The result is a compressed-row list of pairs
// (i, j != i, r_ij < 2h) holding what every pair loop needs: r_i - r_j (minimum image), |r_ij|,
// W_ij and dW/dr. Built in two parallel passes (count, fill); no allocation once grown.

#include "ISPH/case/Domain.hpp"
#include "ISPH/kernels/KernelTable.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <vector>

namespace ISPH
{

class NeighbourList
{
public:
    /// Throws FatalError when a periodic length is shorter than twice the support radius.
    NeighbourList(const Domain& domain, const KernelTable& kernel);

    /// Rebuilds the list for the current positions. Particles outside the domain are clamped
    /// into the border cells (the solver stops before that matters).
    void build(const ParticleSet& particles);

    /// Scales every stored dW/dr: the solver normalises the kernel gradient so that the
    /// operators are exact for a linear field on the initial lattice (see IsphSolver).
    void setGradientScale(scalar scale) { gradientScale_ = scale; }
    scalar gradientScale() const { return gradientScale_; }
    const KernelTable& kernel() const { return kernel_; }

    std::size_t size() const { return start.empty() ? 0 : start.size() - 1; }
    std::size_t pairs() const { return neighbour.size(); }

    /// Minimum-image separation of two positions.
    void separation(scalar xi, scalar zi, scalar xj, scalar zj, scalar& dx, scalar& dz) const
    {
        dx = xi - xj;
        dz = zi - zj;
        if (periodicX_)
        {
            dx -= lengthX_ * std::round(dx * invLengthX_);
        }
        if (periodicZ_)
        {
            dz -= lengthZ_ * std::round(dz * invLengthZ_);
        }
    }

    /// Bins the particles by cell (the counting sort of build(), without the pairs).
    void sortByCell(const ParticleSet& particles);

    /// Particle indices sorted by cell (after build() or sortByCell()): reordering the
    /// particles by it keeps neighbours close in memory.
    const std::vector<std::size_t>& cellOrder() const { return sorted_; }

    // Compressed rows: the pairs of particle i are start[i] .. start[i+1]-1.
    std::vector<int> start;
    std::vector<int> neighbour;    // j
    std::vector<scalar> dx, dz, r; // r_i - r_j and its length
    std::vector<scalar> W, dWdr;   // kernel and its radial derivative

private:
    template <class Visit>
    void forEachCandidate(std::size_t i, const ParticleSet& particles, Visit visit) const;
    int cellIndex(scalar x, scalar z) const;

    const KernelTable& kernel_;
    scalar gradientScale_ = 1;
    vector origin_;
    scalar cellSizeX_, cellSizeZ_;
    int cellsX_, cellsZ_;
    bool periodicX_, periodicZ_;
    scalar lengthX_, lengthZ_, invLengthX_, invLengthZ_;
    std::vector<int> cellOf_;
    std::vector<int> cellStart_;
    std::vector<std::size_t> sorted_;
    std::vector<int> count_;
};

} // namespace ISPH
