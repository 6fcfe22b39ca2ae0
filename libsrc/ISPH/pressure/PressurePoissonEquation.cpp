#include "ISPH/pressure/PressurePoissonEquation.hpp"

#include "ISPH/boundaries/FreeSurfaceMirror.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/sph/InterParticleAverage.hpp"
#include "ISPH/sph/InterfaceColour.hpp"

#include <algorithm>
#include <cmath>

namespace ISPH
{

namespace
{
bool isUnknown(const ParticleSet& particles, const ParticleFields& fields, std::size_t i)
{
    return particles.kind[i] == ParticleKind::fluid && !fields.freeSurface[i];
}

bool isDirichlet(const ParticleSet& particles, const ParticleFields& fields, std::size_t i)
{
    return particles.kind[i] == ParticleKind::fluid && fields.freeSurface[i];
}

/// w_ij = -A_ij (1 + k) / (r_ij (k rho_i + rho_j)) > 0 at distance r of fluid particle j
/// (or of its mirror image) from i, with eq. 24's interface distance ratio k (eq. 9: k = 1).
inline scalar laplacianWeight(const ParticleSet& particles, const ParticleFields& fields,
                              std::size_t i, std::size_t j, scalar r, scalar dWdr)
{
    const scalar k = interfaceDistanceRatio(particles, fields, i, j);
    return -pairCoefficient(fields.sigma[i], fields.sigma[j], dWdr) *
           interfaceInverseDensity(k, particles.rho[i], particles.rho[j]) / r;
}

/// The weight of a pair with a boundary particle (no interface, k = 1), pair k of the list.
inline scalar boundaryLaplacianWeight(const NeighbourList& list, const ParticleSet& particles,
                                      const ParticleFields& fields, std::size_t i, int k)
{
    const auto j = static_cast<std::size_t>(list.neighbour[k]);
    return -2 * pairCoefficient(fields.sigma[i], fields.sigma[j], list.dWdr[k]) /
           (list.r[k] * (particles.rho[i] + particles.rho[j]));
}

/// The same for pair k of the list; a boundary neighbour is no interface (k = 1).
inline scalar laplacianWeight(const NeighbourList& list, const ParticleSet& particles,
                              const ParticleFields& fields, std::size_t i, int k)
{
    const auto j = static_cast<std::size_t>(list.neighbour[k]);
    return particles.kind[j] == ParticleKind::fluid
               ? laplacianWeight(particles, fields, i, j, list.r[k], list.dWdr[k])
               : boundaryLaplacianWeight(list, particles, fields, i, k);
}
} // namespace

bool PressurePoissonEquation::inRow(const ParticleSet& particles, bool boundaryRow, int j) const
{
    const bool fluid = particles.kind[j] == ParticleKind::fluid;
    return boundaryRow ? fluid && hasColumn(j) : fluid || rowOf_[j] >= 0;
}

PressurePoissonEquation::PressurePoissonEquation(const Dictionary& solvers,
                                                 WallPressure wallPressure)
    : solver_(LinearSolver::New(solvers.subDict("p"))), wallPressure_(wallPressure)
{
    controls_ = solver_->controls();
    correctionControls_ = controls_;
    if (solvers.isDict("pCorr"))
    {
        auto correction = LinearSolver::New(solvers.subDict("pCorr"));
        correctionControls_ = correction->controls();
        if (correction->method() != solver_->method())
        {
            correctionSolver_ = std::move(correction);
        }
    }
}

void PressurePoissonEquation::assemble(const NeighbourList& list, const ParticleSet& particles,
                                       const ParticleFields& fields, const FreeSurface* freeSurface)
{
    const bool mirrors = freeSurface && freeSurface->mirrorParticles();
    const std::size_t n = particles.size();
    rowOf_.resize(n);
    dirichletRow_.assign(n, 0);
    particleOf_.clear();
    surface_.clear();
    rows_ = 0;
    bool dirichlet = false;
    // A solver that reuses its set-up across matrices needs the numbering fixed: the surface
    // particles then keep identity rows (P = 0), and a particle's row changes only when the
    // particles are reordered.
    const bool fixedNumbering = solver_->reusesAcrossMatrices();
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool surface = isDirichlet(particles, fields, i);
        if (isUnknown(particles, fields, i) || (surface && fixedNumbering))
        {
            rowOf_[i] = rows_++;
            particleOf_.push_back(static_cast<int>(i));
            dirichletRow_[i] = surface ? 1 : 0;
        }
        else
        {
            rowOf_[i] = -1;
        }
        if (surface)
        {
            surface_.push_back(static_cast<int>(i));
            dirichlet = true;
        }
    }
    // The boundary rows (wallPressure solved): a wall or dummy particle with fluid particles in
    // its support, none of them on the free surface. The others keep P = 0 (the gradient gives
    // them the pairwise pressure).
    fluidRows_ = rows_;
    unsolvedBoundary_.clear();
    for (std::size_t b = 0; b < n && wallPressure_ == WallPressure::solved; ++b)
    {
        if (particles.kind[b] == ParticleKind::fluid)
        {
            continue;
        }
        bool unknown = false, surface = false;
        for (int k = list.start[b]; k < list.start[b + 1]; ++k)
        {
            const int f = list.neighbour[k];
            if (particles.kind[f] == ParticleKind::fluid)
            {
                (fields.freeSurface[f] ? surface : unknown) = true;
            }
        }
        if (unknown && !surface)
        {
            rowOf_[b] = rows_++;
            particleOf_.push_back(static_cast<int>(b));
        }
        else
        {
            unsolvedBoundary_.push_back(static_cast<int>(b));
        }
    }
    singular_ = !dirichlet;
    dirichlet_ = dirichlet;
    // The same unknowns as the last assembly, in the same order (by particle id); only a
    // solver that reuses its set-up asks.
    bool sameUnknowns = fixedNumbering && unknownIds_.size() == static_cast<std::size_t>(rows_);
    if (fixedNumbering)
    {
        unknownIds_.resize(static_cast<std::size_t>(rows_));
        for (int row = 0; row < rows_; ++row)
        {
            const label id = particles.id[particleOf_[row]];
            sameUnknowns = sameUnknowns && unknownIds_[row] == id;
            unknownIds_[row] = id;
        }
    }
    sameUnknowns_ = sameUnknowns;
    identityRows_ = fixedNumbering ? surface_.size() : 0;
    solvedSinceAssembly_ = false;
    correctedSinceAssembly_ = false;
    surfaceSource_.setZero(rows_);
    surfaceValue_.resize(surface_.size());
    for (std::size_t s = 0; s < surface_.size(); ++s)
    {
        surfaceValue_[s] = fields.surfacePressure[surface_[s]];
    }

    // Pass 1: row lengths (the diagonal plus the unknown neighbours).
    rowLength_.resize(static_cast<std::size_t>(rows_));
#pragma omp parallel for schedule(static)
    for (int row = 0; row < rows_; ++row)
    {
        const int i = particleOf_[row];
        const bool boundaryRow = row >= fluidRows_;
        int length = 1;
        for (int k = list.start[i]; k < list.start[i + 1] && !dirichletRow_[i]; ++k)
        {
            const int j = list.neighbour[k];
            length += inRow(particles, boundaryRow, j) && hasColumn(j) ? 1 : 0;
        }
        rowLength_[row] = length;
    }
    matrix_.resize(rows_, rows_);
    int* outer = matrix_.outerIndexPtr();
    outer[0] = 0;
    for (int row = 0; row < rows_; ++row)
    {
        outer[row + 1] = outer[row] + rowLength_[row];
    }
    matrix_.resizeNonZeros(outer[rows_]);
    outer = matrix_.outerIndexPtr();
    int* inner = matrix_.innerIndexPtr();
    scalar* value = matrix_.valuePtr();

    // Pass 2: weights w_ij; Dirichlet neighbours (P = 0) add to the diagonal only; boundary
    // neighbours (Neumann) go to the right-hand side.
#pragma omp parallel for schedule(static)
    for (int row = 0; row < rows_; ++row)
    {
        const int i = particleOf_[row];
        int at = outer[row];
        const int diagonalAt = at++;
        if (dirichletRow_[i])
        {
            // A free-surface particle in the fixed numbering: P = P_s.
            inner[diagonalAt] = row;
            value[diagonalAt] = 1.0;
            surfaceSource_[row] = fields.surfacePressure[i];
            continue;
        }
        scalar diagonal = 0;
        scalar surfaceSource = 0; // the Dirichlet values' terms, moved to the right-hand side
        const bool boundaryRow = row >= fluidRows_;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (!inRow(particles, boundaryRow, j))
            {
                continue;
            }
            const scalar weight = boundaryRow
                                      ? boundaryLaplacianWeight(list, particles, fields, i, k)
                                      : laplacianWeight(list, particles, fields, i, k);
            diagonal += weight;
            if (hasColumn(j))
            {
                inner[at] = rowOf_[j];
                value[at] = -weight;
                ++at;
            }
            else
            {
                surfaceSource += weight * fields.surfacePressure[j]; // w (P_i - P_s)
            }
        }
        // Mirror particles beyond the free surface (eqs. 17, 19): the image j' of neighbour j
        // through the plane of surface particle s has P_j' = 2 P_s - P_j, so its term
        // w (P_i + P_j - 2 P_s) adds w to the diagonal, +w to column j and 2 w P_s to the
        // right-hand side.
        if (mirrors && !boundaryRow)
        {
            forEachMirror(
                list, particles, fields, i,
                [&](std::size_t j, scalar, scalar, scalar d, scalar, scalar dWdr, std::size_t plane)
                {
                    const scalar weight = laplacianWeight(particles, fields, i, j, d, dWdr);
                    surfaceSource += 2 * weight * fields.surfacePressure[plane];
                    diagonal += weight;
                    if (j == static_cast<std::size_t>(i))
                    {
                        diagonal += weight;
                        return;
                    }
                    const int column = hasColumn(static_cast<int>(j)) ? rowOf_[j] : -1;
                    for (int a = diagonalAt + 1; a < at && column >= 0; ++a)
                    {
                        if (inner[a] == column)
                        {
                            value[a] += weight;
                            break;
                        }
                    }
                });
        }
        inner[diagonalAt] = row;
        value[diagonalAt] = diagonal > 0 ? diagonal : 1.0; // an isolated unknown: P_i = 0
        surfaceSource_[row] = diagonal > 0 ? surfaceSource : 0.0;
        // Eigen expects increasing column indices within a row: insertion sort (short rows).
        for (int a = outer[row] + 1; a < outer[row + 1]; ++a)
        {
            const int column = inner[a];
            const scalar v = value[a];
            int b = a - 1;
            while (b >= outer[row] && inner[b] > column)
            {
                inner[b + 1] = inner[b];
                value[b + 1] = value[b];
                --b;
            }
            inner[b + 1] = column;
            value[b + 1] = v;
        }
    }
    // A singular system for a solver that cannot take one (BoomerAMG diverges): fix the first
    // unknown at 0, its row the identity and its column out of the other rows. The other rows
    // then give the solution of the consistent singular system with P_0 = 0 (A 1 = 0), and the
    // mean is removed after the solve as for the other solvers.
    pinned_ = singular_ && rows_ > 0 &&
              (!solver_->acceptsSingular() ||
               (correctionSolver_ && !correctionSolver_->acceptsSingular()));
    if (pinned_)
    {
        for (int row = 0; row < rows_; ++row)
        {
            for (int a = outer[row]; a < outer[row + 1]; ++a)
            {
                if (row == 0 || inner[a] == 0)
                {
                    value[a] = row == inner[a] ? 1.0 : 0.0;
                }
            }
        }
    }
}

void PressurePoissonEquation::setSource(const NeighbourList& list, const ParticleSet& particles,
                                        const ParticleFields& fields, const std::vector<scalar>& u,
                                        const std::vector<scalar>& w, scalar dt, vector g,
                                        const DensityInvariance* density)
{
    const scalar relaxation = density ? density->relaxation : 0.0;
    const scalar sigma0 = density ? density->sigma0 : 1.0;
    rhs_.resize(rows_);
    scalar sumSquares = 0;
    scalar sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : sumSquares, sum)
    for (int row = 0; row < rows_; ++row)
    {
        const int i = particleOf_[row];
        if (dirichletRow_[i])
        {
            rhs_[row] = 0;
            continue;
        }
        if (row >= fluidRows_)
        {
            // A boundary row: sum_f w_bf (P_b - P_f) = sum_f w_bf G_fb . (r_b - r_f).
            scalar neumann = 0;
            for (int k = list.start[i]; k < list.start[i + 1]; ++k)
            {
                const int f = list.neighbour[k];
                if (inRow(particles, true, f))
                {
                    neumann += boundaryLaplacianWeight(list, particles, fields, i, k) *
                               neumannPressureDifference(particles, u, w, dt, g, f, i, list.dx[k],
                                                         list.dz[k]);
                }
            }
            rhs_[row] = neumann;
            sum += neumann;
            continue;
        }
        // Velocity gradient sums and the correction matrix (eq. 35) over the fluid support:
        // M = sum_j V_j grad W_ij (x) (r_j - r_i), grad u = M^-1 sum_j V_j (u_j - u_i) grad W_ij.
        scalar mxx = 0, mxz = 0, mzx = 0, mzz = 0;
        scalar dudx = 0, dudz = 0, dwdx = 0, dwdz = 0;
        scalar neumann = 0;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] != ParticleKind::fluid)
            {
                if (rowOf_[j] < 0)
                {
                    neumann += laplacianWeight(list, particles, fields, i, k) *
                               neumannPressureDifference(list, particles, u, w, dt, g, i, k);
                }
                continue;
            }
            const scalar volume = 1 / fields.sigma[j];
            // Eq. 8's (26's) viscosity weight of the inter-particle velocity across an
            // interface; a pair of one phase (whose apparent viscosities differ with a
            // non-Newtonian model) takes the plain average, as the paper says after eq. 8.
            const scalar share =
                particles.phase[i] != particles.phase[j]
                    ? interfaceVelocityShare(interfaceDistanceRatio(particles, fields, i, j),
                                             fields.mu[i], fields.mu[j])
                    : 1.0;
            const scalar c = volume * list.dWdr[k] / list.r[k]; // grad W = c (dx, dz)
            const scalar du = share * (u[j] - u[i]);
            const scalar dw = share * (w[j] - w[i]);
            mxx -= c * list.dx[k] * list.dx[k];
            mxz -= c * list.dx[k] * list.dz[k];
            mzx -= c * list.dz[k] * list.dx[k];
            mzz -= c * list.dz[k] * list.dz[k];
            dudx += c * du * list.dx[k];
            dudz += c * du * list.dz[k];
            dwdx += c * dw * list.dx[k];
            dwdz += c * dw * list.dz[k];
        }
        scalar divergence = dudx + dwdz; // uncorrected (lattice-normalised) form
        const scalar det = mxx * mzz - mxz * mzx;
        if (det > 0.05)
        {
            // div u = tr(grad u M^-1): (grad u)_ab = sum_c B_ac (M^-1)_cb.
            const scalar ixx = mzz / det, ixz = -mxz / det, izx = -mzx / det, izz = mxx / det;
            divergence = dudx * ixx + dudz * izx + dwdx * ixz + dwdz * izz;
        }
        // Eq. 10 is eq. 9 divided by sigma_i: the row holds div(u)_i / sigma_i, less the
        // divergence that density invariance asks for.
        const scalar target = relaxation * (fields.sigma[i] - sigma0) / (sigma0 * dt);
        rhs_[row] = -(divergence - target) / (dt * fields.sigma[i]) - neumann;
        sumSquares += divergence * divergence;
        sum += rhs_[row];
    }
    const int divergenceRows = fluidRows_ - static_cast<int>(identityRows_);
    divergenceRms_ = divergenceRows > 0 ? std::sqrt(sumSquares / divergenceRows) : 0.0;
    if (singular_ && rows_ > 0)
    {
        // Without a Dirichlet node the matrix has the constants as null space: make the
        // system consistent by removing the source's mean.
        rhs_.array() -= sum / rows_;
        if (pinned_)
        {
            rhs_[0] = 0;
        }
    }
}

void PressurePoissonEquation::addSurfacePressure()
{
    rhs_ += surfaceSource_;
}

LinearSolver::SolveResult PressurePoissonEquation::solve(std::vector<scalar>& pressure)
{
    return solveWith(*solver_, solvedSinceAssembly_, controls_, pressure, true);
}

LinearSolver::SolveResult PressurePoissonEquation::solveCorrection(std::vector<scalar>& increment)
{
    return correctionSolver_
               ? solveWith(*correctionSolver_, correctedSinceAssembly_, correctionControls_,
                           increment, false)
               : solveWith(*solver_, solvedSinceAssembly_, correctionControls_, increment, false);
}

LinearSolver::SolveResult PressurePoissonEquation::solveWith(LinearSolver& solver,
                                                             bool& solvedThisMatrix,
                                                             const LinearSolver::Controls& controls,
                                                             std::vector<scalar>& pressure,
                                                             bool surfaceValues)
{
    if (solvedThisMatrix)
    {
        solver.keepPreconditioner(); // the matrix is the one of this solver's last solve
    }
    else if (sameUnknowns_)
    {
        solver.sameUnknowns();
    }
    solvedThisMatrix = true;
    solver.setControls(controls);
    x_.resize(rows_);
    for (int row = 0; row < rows_; ++row)
    {
        x_[row] = pressure[particleOf_[row]];
    }
    // The mirror terms make the rows next to the free surface slightly non-symmetric.
    const auto result = solver.solve(matrix_, rhs_, x_, !dirichlet_);
    const scalar mean = singular_ && rows_ > 0 ? x_.mean() : 0.0;
    for (int row = 0; row < rows_; ++row)
    {
        pressure[particleOf_[row]] = x_[row] - mean;
    }
    for (std::size_t s = 0; s < surface_.size(); ++s)
    {
        pressure[surface_[s]] = surfaceValues ? surfaceValue_[s] : 0.0;
    }
    for (int b : unsolvedBoundary_)
    {
        pressure[b] = 0;
    }
    return result;
}

void addPressureAcceleration(const NeighbourList& list, const ParticleSet& particles,
                             const ParticleFields& fields, const PressureGradientOptions& options,
                             const std::vector<scalar>& pressure, const std::vector<scalar>& u,
                             const std::vector<scalar>& w, scalar dt, vector g,
                             std::vector<scalar>& ax, std::vector<scalar>& az,
                             PressureGradientWork* work)
{
    const auto n = static_cast<long>(particles.size());
    const bool consistent = options.consistent;
    if (consistent && work == nullptr)
    {
        throw FatalError("addPressureAcceleration: the consistent form needs its work arrays");
    }
    if (consistent)
    {
        // Every fluid particle's entries are written below, and only those are read.
        work->latticeX.resize(particles.size());
        work->latticeZ.resize(particles.size());
        work->symmetricLayer.resize(particles.size());
    }
    const bool smoothWall = options.smoothWallPairs && options.wallSpacing > 0;
    const scalar spacing = options.wallSpacing;
    const scalar support = list.kernel().supportRadius();
    const scalar scale = list.gradientScale();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        const bool surface = fields.freeSurface[i];
        const scalar curvature = surface ? fields.curvature[i] : 1.0;
        const scalar sigmaI = fields.sigma[i];
        const scalar rhoI = particles.rho[i];
        // The Neumann ghosts continue the hydrostatic column along a wall (g . t); a surface
        // particle with no fluid below it (a film or a drop running along the wall) has no
        // column, and with it would not fall.
        vector wallGravity = g;
        if (surface)
        {
            const scalar gMag = std::max(mag(g), 1e-300);
            bool column = false;
            for (int k = list.start[i]; k < list.start[i + 1] && !column; ++k)
            {
                // r_j - r_i = -(dx, dz); deeper along g by more than half a particle spacing.
                column = particles.kind[list.neighbour[k]] == ParticleKind::fluid &&
                         -(list.dx[k] * g.x + list.dz[k] * g.z) / gMag > 0.5 * list.r[k];
            }
            wallGravity = column ? g : vector{};
        }
        scalar gx = 0;
        scalar gz = 0;
        // The consistent form's difference part and its moment matrix N.
        scalar differenceX = 0, differenceZ = 0;
        scalar nxx = 0, nxz = 0, nzx = 0, nzz = 0;
        bool symmetricLayer = surface;
        const auto addDifference =
            [&](scalar coefficient, scalar share, scalar difference, scalar ex, scalar ez)
        {
            // coefficient (P_ij_bar - P_i) e with P_ij_bar - P_i = share (P_j - P_i); for the
            // moment matrix P_j - P_i = -e . r_ij, e = r_ij / |r_ij| scaled by the distance.
            differenceX += coefficient * difference * ex;
            differenceZ += coefficient * difference * ez;
            nxx -= coefficient * share * ex * ex;
            nxz -= coefficient * share * ex * ez;
            nzx -= coefficient * share * ez * ex;
            nzz -= coefficient * share * ez * ez;
        };
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            const bool boundary = particles.kind[j] != ParticleKind::fluid;
            // On the surface the wall carries no hydrostatic column (g left out): an isolated
            // particle running along a wall must still fall.
            const bool pairwise = boundary && (!options.wallRows || (*options.wallRows)[j] < 0);
            const scalar pj = pairwise
                                  ? pressure[i] - neumannPressureDifference(list, particles, u, w,
                                                                            dt, wallGravity, i, k)
                                  : pressure[j];
            const scalar rhoJ = boundary ? rhoI : particles.rho[j];
            const scalar ratio = boundary ? 1.0 : interfaceDistanceRatio(particles, fields, i, j);
            // Eq. 7's (25's) inter-particle pressure (on the surface P_i = 0: eq. 16); with
            // smooth wall pairs the P_i part of a wall pair is taken out here and added back
            // below.
            const bool smooth = boundary && smoothWall;
            const scalar pairPressure = interfacePressure(ratio, rhoI, rhoJ, pressure[i], pj);
            // A_ij / |r_ij|: r_ij / |r_ij| = (dx, dz) / r.
            const scalar coefficient =
                curvature * pairCoefficient(sigmaI, fields.sigma[j], list.dWdr[k]) / list.r[k];
            const scalar c = coefficient * (pairPressure - (smooth ? pressure[i] : 0.0));
            gx += c * list.dx[k];
            gz += c * list.dz[k];
            if (consistent)
            {
                symmetricLayer =
                    symmetricLayer || (!boundary && (fields.freeSurface[j] ||
                                                     particles.phase[j] != particles.phase[i]));
                // The moment terms carry the distance r in (dx, dz).
                addDifference(coefficient, interfacePressure(ratio, rhoI, rhoJ, 0.0, 1.0),
                              pairPressure - pressure[i], list.dx[k], list.dz[k]);
            }
            if (smooth)
            {
                // The P_i part of the wall pair, taken back as if i stood in line with the wall
                // columns (spaced `spacing` along the wall tangent t): its component along the
                // wall normal n from the pair itself, which holds i off the wall, and its
                // tangential component from the pair's in-line image (the pair moved along t
                // to the nearest column), which for a wall row complete in the support cancels
                // between the columns on either side, whatever i's offset along the wall, and
                // so does not pin i to the wall particles' columns. An image is taken only
                // where the pair that gives it is in the support for every offset (the column
                // within 2h by half a spacing more), so that no image comes or goes with a pair
                // crossing the support's edge: with every image taken, a fluid row sliding 0.4
                // dp along the bed lost a column at once, a jump of 1 m/s^2 in the bed row's
                // horizontal acceleration at dp = h/20 that stopped the bed row of the h/50
                // standing wave at 0.12 s. At rest in line with the wall columns the images
                // taken are the pairs themselves.
                const scalar nx = particles.wallNormalX[j], nz = particles.wallNormalZ[j];
                const scalar tx = -nz, tz = nx;
                const scalar across = list.dx[k] * nx + list.dz[k] * nz;
                const scalar normal = coefficient * pressure[i] * across;
                gx += normal * nx;
                gz += normal * nz;
                // Rounded half up with a margin, so that the particles of a row at exactly
                // half a spacing go to distinct columns despite rounding errors.
                const scalar along = list.dx[k] * tx + list.dz[k] * tz;
                const scalar column = spacing * std::floor(along / spacing + 0.5 + 1e-9);
                const scalar farthest = std::abs(column) + 0.5 * spacing;
                const scalar d = std::sqrt(column * column + across * across);
                if (column != 0 && farthest * farthest + across * across < support * support)
                {
                    scalar W, dWdr;
                    list.kernel().evaluate(d, W, dWdr);
                    const scalar tangential =
                        curvature * pairCoefficient(sigmaI, fields.sigma[j], dWdr * scale) *
                        pressure[i] * column / d;
                    gx += tangential * tx;
                    gz += tangential * tz;
                }
            }
        }
        // Mirror particles beyond the free surface (eqs. 16, 18), pressure -P_j.
        if (options.mirrorParticles)
        {
            forEachMirror(
                list, particles, fields, i,
                [&](std::size_t j, scalar ex, scalar ez, scalar d, scalar, scalar dWdr,
                    std::size_t plane)
                {
                    const scalar ratio = interfaceDistanceRatio(particles, fields, i, j);
                    // P_j' = 2 P_s - P_j (an increment is 0 on the surface: -P_j, eq. 16).
                    const scalar average =
                        interfacePressure(ratio, rhoI, particles.rho[j], pressure[i],
                                          2 * pressure[plane] - pressure[j]);
                    const scalar c = curvature * pairCoefficient(sigmaI, fields.sigma[j], dWdr);
                    gx += c * average * ex;
                    gz += c * average * ez;
                    if (consistent)
                    {
                        addDifference(c / d,
                                      interfacePressure(ratio, rhoI, particles.rho[j], 0.0, 1.0),
                                      average - pressure[i], d * ex, d * ez);
                    }
                });
        }
        if (consistent)
        {
            work->symmetricLayer[i] = symmetricLayer ? 1 : 0;
            work->latticeX[i] = -(gx - differenceX) / particles.mass[i];
            work->latticeZ[i] = -(gz - differenceZ) / particles.mass[i];
            if (!symmetricLayer)
            {
                // N ~ V_i I on a full support; a nearly singular N (a splash) keeps the
                // uncorrected difference.
                const scalar volume = particles.mass[i] / rhoI;
                const scalar det = nxx * nzz - nxz * nzx;
                gx = differenceX;
                gz = differenceZ;
                if (det > 0.05 * volume * volume)
                {
                    gx = volume * (nzz * differenceX - nxz * differenceZ) / det;
                    gz = volume * (-nzx * differenceX + nxx * differenceZ) / det;
                }
            }
        }
        ax[i] -= gx / particles.mass[i];
        az[i] -= gz / particles.mass[i];
    }
    if (!consistent)
    {
        return;
    }
    // Off the surface layer: the lattice part less its Shepard average over the fluid support
    // (the surface layer's lattice parts included).
    scalar W0, dW0;
    list.kernel().evaluate(0, W0, dW0);
    const std::vector<scalar>& latticeX = work->latticeX;
    const std::vector<scalar>& latticeZ = work->latticeZ;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid || work->symmetricLayer[i])
        {
            continue; // the surface and interface layers keep the symmetric form
        }
        scalar weight = W0 / fields.sigma[i];
        scalar meanX = weight * latticeX[i], meanZ = weight * latticeZ[i];
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] == ParticleKind::fluid)
            {
                const scalar wj = list.W[k] / fields.sigma[j];
                weight += wj;
                meanX += wj * latticeX[j];
                meanZ += wj * latticeZ[j];
            }
        }
        ax[i] += latticeX[i] - meanX / weight;
        az[i] += latticeZ[i] - meanZ / weight;
    }
}

} // namespace ISPH
