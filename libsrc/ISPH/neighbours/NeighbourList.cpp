#include "ISPH/neighbours/NeighbourList.hpp"

#include "ISPH/core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace ISPH
{

NeighbourList::NeighbourList(const Domain& domain, const KernelTable& kernel)
    : kernel_(kernel), origin_(domain.min), periodicX_(domain.periodicX),
      periodicZ_(domain.periodicZ)
{
    const scalar support = kernel.supportRadius();
    const vector size = domain.size();
    lengthX_ = size.x;
    lengthZ_ = size.z;
    invLengthX_ = 1 / size.x;
    invLengthZ_ = 1 / size.z;
    if ((periodicX_ && size.x < 2 * support) || (periodicZ_ && size.z < 2 * support))
    {
        throw FatalError("constant/domain: a periodic length is shorter than twice the kernel "
                         "support 2h = " +
                         formatScalar(support) + " m");
    }
    cellsX_ = std::max(1, static_cast<int>(std::floor(size.x / support)));
    cellsZ_ = std::max(1, static_cast<int>(std::floor(size.z / support)));
    cellSizeX_ = size.x / cellsX_;
    cellSizeZ_ = size.z / cellsZ_;
    cellStart_.assign(static_cast<std::size_t>(cellsX_) * cellsZ_ + 1, 0);
}

int NeighbourList::cellIndex(scalar x, scalar z) const
{
    const int cx =
        std::clamp(static_cast<int>(std::floor((x - origin_.x) / cellSizeX_)), 0, cellsX_ - 1);
    const int cz =
        std::clamp(static_cast<int>(std::floor((z - origin_.z) / cellSizeZ_)), 0, cellsZ_ - 1);
    return cz * cellsX_ + cx;
}

template <class Visit>
void NeighbourList::forEachCandidate(std::size_t i, const ParticleSet& particles, Visit visit) const
{
    const int cell = cellOf_[i];
    const int cx = cell % cellsX_;
    const int cz = cell / cellsX_;
    // The distinct neighbouring cells in each direction (fewer than 3 on small periodic grids).
    int columns[3], rows[3];
    int nColumns = 0, nRows = 0;
    for (int d = -1; d <= 1; ++d)
    {
        int c = cx + d;
        if (periodicX_)
        {
            c = (c + cellsX_) % cellsX_;
        }
        if (c >= 0 && c < cellsX_ &&
            std::find(columns, columns + nColumns, c) == columns + nColumns)
        {
            columns[nColumns++] = c;
        }
        int r = cz + d;
        if (periodicZ_)
        {
            r = (r + cellsZ_) % cellsZ_;
        }
        if (r >= 0 && r < cellsZ_ && std::find(rows, rows + nRows, r) == rows + nRows)
        {
            rows[nRows++] = r;
        }
    }
    const scalar support2 = kernel_.supportRadius() * kernel_.supportRadius();
    const scalar xi = particles.x[i];
    const scalar zi = particles.z[i];
    for (int a = 0; a < nRows; ++a)
    {
        for (int b = 0; b < nColumns; ++b)
        {
            const int c = rows[a] * cellsX_ + columns[b];
            for (int s = cellStart_[c]; s < cellStart_[c + 1]; ++s)
            {
                const std::size_t j = sorted_[s];
                if (j == i)
                {
                    continue;
                }
                scalar dx, dz;
                separation(xi, zi, particles.x[j], particles.z[j], dx, dz);
                const scalar r2 = dx * dx + dz * dz;
                if (r2 < support2)
                {
                    visit(j, dx, dz, r2);
                }
            }
        }
    }
}

void NeighbourList::sortByCell(const ParticleSet& particles)
{
    const std::size_t n = particles.size();
    const std::size_t nCells = static_cast<std::size_t>(cellsX_) * cellsZ_;
    // Counting sort of the particles by cell.
    cellOf_.resize(n);
    sorted_.resize(n);
    std::fill(cellStart_.begin(), cellStart_.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        cellOf_[i] = cellIndex(particles.x[i], particles.z[i]);
        ++cellStart_[cellOf_[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    count_.assign(nCells, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const int c = cellOf_[i];
        sorted_[cellStart_[c] + count_[c]++] = i;
    }
}

void NeighbourList::build(const ParticleSet& particles)
{
    const std::size_t n = particles.size();
    sortByCell(particles);

    // Pass 1: neighbours per particle.
    start.resize(n + 1);
    start[0] = 0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        int found = 0;
        forEachCandidate(i, particles, [&](std::size_t, scalar, scalar, scalar) { ++found; });
        start[i + 1] = found;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        start[i + 1] += start[i];
    }

    // Pass 2: fill the pairs.
    const std::size_t total = static_cast<std::size_t>(start[n]);
    neighbour.resize(total);
    dx.resize(total);
    dz.resize(total);
    r.resize(total);
    W.resize(total);
    dWdr.resize(total);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        int k = start[i];
        forEachCandidate(i, particles,
                         [&](std::size_t j, scalar ddx, scalar ddz, scalar r2)
                         {
                             neighbour[k] = static_cast<int>(j);
                             dx[k] = ddx;
                             dz[k] = ddz;
                             r[k] = std::max(std::sqrt(r2), 1e-9 * kernel_.h());
                             kernel_.evaluate(r[k], W[k], dWdr[k]);
                             dWdr[k] *= gradientScale_;
                             ++k;
                         });
    }
}

} // namespace ISPH
