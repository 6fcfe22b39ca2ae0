#pragma once
// The pressure Poisson equation of the projection step in inter-particle-average form,
// eqs. 9-10 (with eq. 24's interface factor k = 1 for one phase):
//   sum_j 2 A_ij / r_ij (P_i - P_j) / (rho_i + rho_j) = (1/dt) div(u*)_i / sigma_i
// The unknowns are the fluid particles off the free surface; free-surface particles are
// Dirichlet nodes (section 3.1) of pressure P_s = fields.surfacePressure: the paper's P = 0, or
// by default the hydrostatic pressure of the half spacing between the particle's centre and
// the free surface (boundaries/FreeSurface.hpp). The increments of eq. 12's sweeps are 0 there. For
// a solver that reuses its set-up across matrices (LinearSolver::reusesAcrossMatrices, BoomerAMG's
// reuseHierarchy) the numbering is kept fixed instead: every fluid particle has a row, a
// free-surface particle an identity row, so that a particle keeps its row from step to step until
// the particles are reordered. The wall and dummy particles (section 3.3) carry the Neumann
// condition of the projection, u^{n+1}.n = u_wall.n, i.e.
//   grad P . n = rho (u* - u_wall) . n / dt     (plus the hydrostatic rho (g.t) along the wall),
// G_fb for fluid f next to boundary particle b (neumannPressureDifference). Written with
// positive weights w_ij = -2 A_ij / (r_ij (rho_i + rho_j)) the rows are
//   sum_{j fluid} w_ij (P_i - P_j) + sum_{b boundary} w_ib (P_i - P_b) = -(1/dt) div(u*)_i /
//   sigma_i ,
// and the pressure P_b of a boundary neighbour is, by isphSchemes `wallPressure`:
//   - `pairwise` (the default; the paper's mirror of the wall condition): each fluid particle i
//     gives its boundary neighbour b its own pressure, P_b = P_i + G_ib . (r_b - r_i), so the
//     wall term moves to the right-hand side. The wall then shows no tangential variation of
//     P, and the bed row of a wave moved at 55-60 % of the wave's velocity.
//   - `solved` (beyond the paper): an unknown of its own, every boundary particle with fluid
//     particles in its support, none of them on the free surface, having the row
//       sum_f w_bf (P_b - P_f) = sum_f w_bf G_fb . (r_b - r_f) ,
//     the discrete Neumann condition: P_b is the w-weighted extrapolation of its fluid
//     neighbours along the target gradient (as Adami, Hu & Adams 2012 extrapolate wall
//     pressure in WCSPH). The wall pressure then varies along the wall as the fluid's does, so
//     the Laplacian and the gradient of the fluid next to a wall see the tangential variation
//     of P: a periodic wave of kh = 1.26 kept 0.956 of its amplitude per period over 3 s at
//     dp = h/10, where `pairwise` keeps 0.875. Not the default, because it is less robust:
//     with maxDeltaT 2.5e-4 s that wave blew up at 0.15 s (pairwise runs 8 s), and the closed
//     standing-wave tank gains energy after 4 s (README.md, "Standing wave"). A boundary
//     particle with a free-surface particle in reach keeps the pairwise pressure: extrapolated
//     from the fluid under the surface its pressure missed the surface particles' P = 0 by
//     about 0.4 Pa at dp = 0.01 m, and after 3 s the still tank's fluid next to the surface's
//     corners moved at 1.4e-3 m/s; with pairwise pressures there 3.8e-4 (pairwise everywhere:
//     5.6e-4).
// Either way the matrix stays symmetric (the mirror terms of the surface aside) and the
// hydrostatic state is an exact fixed point of the discrete scheme.
// The divergence is eq. 10's with the inter-particle velocity of eq. 8 in its consistent
// form, u_ij_bar - u_i = mu_j (u_j - u_i) / (mu_i + mu_j), over the fluid neighbours, with the
// correction matrix L_i of eq. 35 so that it stays exact for a linear field where the
// support is cut by a wall or the surface.

#include "ISPH/boundaries/FreeSurface.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/linearSolvers/LinearSolver.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace ISPH
{

/// How the pressure of the wall and dummy particles enters (isphSchemes `wallPressure`).
enum class WallPressure
{
    solved,
    pairwise
};

/// The density-invariance part of the projection's source (beyond the paper; Asai et al.
/// 2012's relaxed form): the projection asks for div u^{n+1} = relaxation (sigma - sigma0) /
/// (sigma0 dt) instead of 0, so that a region compacted by the discrete projection's drift
/// (sigma > sigma0) expands back over about 1/relaxation steps.
struct DensityInvariance
{
    scalar relaxation = 0; // isphSolution `incompressibility { densityInvariance }`
    scalar sigma0 = 0;     // the number density of the full lattice
};

class PressurePoissonEquation
{
public:
    /// `solvers` is the solvers dictionary of system/isphSolution: `p` (required) for the
    /// projection, `pCorr` (optional, default p's settings) for the correction sweeps of
    /// eq. 12. A pCorr of the same method as p (solver, preconditioner) shares p's solver
    /// object, so that the sweeps keep its preconditioner.
    explicit PressurePoissonEquation(const Dictionary& solvers,
                                     WallPressure wallPressure = WallPressure::pairwise);

    /// Assembles the matrix at the current positions (pattern and values; no allocation once
    /// the arrays have grown). `freeSurface` is null in a case without one.
    void assemble(const NeighbourList& list, const ParticleSet& particles,
                  const ParticleFields& fields, const FreeSurface* freeSurface);

    /// Right-hand side for the velocities (u, w) being projected; `g` is the body force of
    /// the hydrostatic wall term (the zero vector for a pressure increment). With `density`
    /// (the projection, not the sweeps) the fluid rows ask for its divergence instead of 0.
    void setSource(const NeighbourList& list, const ParticleSet& particles,
                   const ParticleFields& fields, const std::vector<scalar>& u,
                   const std::vector<scalar>& w, scalar dt, vector g,
                   const DensityInvariance* density = nullptr);

    /// Solves with the `p` solver, starting from `pressure` (warm start) and writing the
    /// solution back into it for the unknown particles; free-surface particles get their
    /// Dirichlet value P_s, and the boundary particles whose pressure is not solved 0.
    LinearSolver::SolveResult solve(std::vector<scalar>& pressure);
    /// The same for a pressure increment of a correction sweep, with the `pCorr` solver; the
    /// increment is 0 on the free surface.
    LinearSolver::SolveResult solveCorrection(std::vector<scalar>& increment);

    std::size_t unknowns() const { return static_cast<std::size_t>(rows_); }
    WallPressure wallPressure() const { return wallPressure_; }
    /// RMS of the divergence of the last setSource (1/s).
    scalar divergenceRms() const { return divergenceRms_; }
    const LinearSolver& solver() const { return *solver_; }
    const LinearSolver::Controls& correctionControls() const { return correctionControls_; }
    /// Adds the surface particles' Dirichlet values P_s (fields.surfacePressure at assembly)
    /// to the right-hand side of setSource: the projection's, whose pressure is P_s on the
    /// surface (solve), not the sweeps', whose increment is 0 there (solveCorrection).
    void addSurfacePressure();

    /// The assembled system, for tests: matrix, right-hand side, particle -> row (-1 if none).
    const LinearSolver::SparseMatrix& matrix() const { return matrix_; }
    const Eigen::VectorXd& rhs() const { return rhs_; }
    const std::vector<int>& rowOf() const { return rowOf_; }

private:
    /// Whether neighbour j enters a row (a boundary row if `boundaryRow`): a fluid row takes
    /// its fluid neighbours (a Dirichlet one on the diagonal only) and its solved boundary
    /// neighbours, a boundary row its unknown fluid neighbours. It has a column where
    /// rowOf_[j] >= 0.
    bool inRow(const ParticleSet& particles, bool boundaryRow, int j) const;
    /// Whether particle j is an unknown with a column (not a surface particle's identity row).
    bool hasColumn(int j) const { return rowOf_[j] >= 0 && !dirichletRow_[j]; }
    /// Solves with `solver`, which keeps its preconditioner when `solvedThisMatrix` says it
    /// has solved the current matrix before (and then records that it has).
    LinearSolver::SolveResult solveWith(LinearSolver& solver, bool& solvedThisMatrix,
                                        const LinearSolver::Controls& controls,
                                        std::vector<scalar>& pressure, bool surfaceValues);

    std::unique_ptr<LinearSolver> solver_;
    std::unique_ptr<LinearSolver> correctionSolver_; // null: the sweeps use solver_
    LinearSolver::Controls controls_{}, correctionControls_{};
    LinearSolver::SparseMatrix matrix_;
    Eigen::VectorXd rhs_, x_;
    // Per row: the terms of the surface particles' Dirichlet values (fields.surfacePressure)
    // and of the mirrors' 2 P_s (addSurfacePressure).
    Eigen::VectorXd surfaceSource_;
    std::vector<scalar> surfaceValue_;       // per surface_ entry: its Dirichlet value
    std::vector<int> rowOf_;                 // particle -> row, -1 when not an unknown
    std::vector<int> particleOf_;            // row -> particle
    std::vector<int> surface_;               // the Dirichlet (free-surface) fluid particles
    std::vector<std::uint8_t> dirichletRow_; // per particle: an identity row (fixed numbering)
    std::vector<label> unknownIds_;          // row -> particle id, of the last assembly
    bool sameUnknowns_ = false;              // the rows are the last assembly's (fixed numbering)
    std::size_t identityRows_ = 0;           // the surface particles' identity rows
    std::vector<int> unsolvedBoundary_;      // boundary particles without a row (P set to 0)
    std::vector<int> rowLength_;
    int rows_ = 0;
    int fluidRows_ = 0; // rows [0, fluidRows_) are fluid particles, the rest boundary ones
    WallPressure wallPressure_;
    bool singular_ = false;            // no Dirichlet node: pressure defined up to a constant
    bool pinned_ = false;              // singular, for a solver that needs the first unknown fixed
    bool dirichlet_ = false;           // a free surface: mirror terms, the matrix is not symmetric
    bool solvedSinceAssembly_ = false; // solver_ has solved the current matrix
    bool correctedSinceAssembly_ = false; // correctionSolver_ has
    scalar divergenceRms_ = 0;
};

/// The pressure acceleration -(grad P / rho)_i of every fluid particle, added to (ax, az).
/// Off the surface eq. 6 (with the density-weighted inter-particle pressure of eq. 7):
///   (grad P / rho)_i = (1/m_i) sum_j A_ij P_ij_bar e_ij ,  P_ij_bar = (rho_i P_j + rho_j
///   P_i)/(rho_i + rho_j).
/// On a free-surface particle s (P_s = 0) and next to it, the mirror particles complete the
/// support (eqs. 16-18, FreeSurfaceMirror.hpp): each image j' adds A_ij' P_ij'_bar e_ij' with
/// P_j' = -P_j; on the surface the sum is scaled by eq. 18's curvature factor
/// (FreeSurface::completeSupport). For a flat surface, point mirrors through s (the paper's
/// Fig. 1) and plane mirrors give the same normal gradient, (2/m_s) sum_j A_sj P_sj_bar e_sj.
/// A boundary neighbour b takes its solved pressure where `wallRows` (the PPE's rowOf()) gives it
/// a row (see above), else the pairwise Neumann pressure P_b = P_i + G_ib . (r_b - r_i) of
/// the projected velocity (u, w).
/// How the pressure gradient treats the surface and the walls: `mirrorParticles` whether the
/// case has them on (FreeSurface::mirrorParticles); `smoothWallPairs` (isphSchemes
/// `wallPressureGradient smooth`, the default) takes the P_i part of eq. 7's average for a wall
/// pair as if i stood in line with the wall columns, spaced `wallSpacing` (dp) apart: its
/// normal component from the pair, its tangential one from the pair's in-line image, and only
/// images whose pair is in the support for every offset of i along the wall. The pair still
/// holds i off the wall (the term depends on the distance from it) but no longer pins it to
/// the wall particles' positions along the wall, which held the fluid next to a wall like a
/// spring of stiffness ~ P_i and stopped the bottom row of a standing wave within 0.1 s
/// (`lattice` keeps eq. 7 as printed). On a lattice at rest in line with the walls both are
/// the same.
///
/// `consistent` (isphSchemes `pressureGradient consistent`; beyond the paper): the form above
/// is split into its difference part, (1/m_i) sum_j A_ij (P_ij_bar - P_i) e_ij, and its lattice
/// part, the rest (P_i times the arrangement's sum of kernel gradients, with the wall pairs'
/// in-line term). The lattice part holds the particles in order, but its long-wave response is
/// an elastic shear modulus ~ S P (sph/LatticeStiffness.hpp) that shortened the standing
/// wave's period by 9 %. So:
///   - the difference part is divided by its own moment matrix, N_i = -sum_j A_ij beta_ij e_ij
///     (x) (r_i - r_j) (walls and mirrors included, beta_ij = (P_ij_bar - P_i)/(P_j - P_i)),
///     which makes it exact for a linear pressure on any arrangement (kernel gradient
///     correction);
///   - the lattice part enters less its Shepard average over the fluid support (self
///     included): a smooth deformation of the arrangement, such as a wave's strain, gives a
///     smooth lattice force, which the average removes to O((k h)^2) (97-98 % of the longest
///     shear modes' stiffness on a 24 x 24 patch); the particle-scale modes keep most of theirs
///     (68-81 % at k dp = pi, LatticeStiffnessTest).
/// The surface layer (a free-surface particle in the support, or on it) and the interface layer
/// (a particle of another phase in the support) keep the symmetric form: with the split in the
/// surface layer too, its noise grew over 8 s of the standing wave (and where P is small its
/// elasticity is small); across an interface the pressure has a kink that the correction for a
/// linear field does not fit (the still water-mud interface drifted twice as far). On a
/// lattice at rest both forms give the same acceleration.
struct PressureGradientOptions
{
    bool mirrorParticles = false;
    bool smoothWallPairs = false;
    scalar wallSpacing = 0;
    bool consistent = false;
    const std::vector<int>* wallRows = nullptr; // the PPE's rowOf(); null: all pairwise
};

/// The lattice accelerations of the consistent form, kept between its two passes.
struct PressureGradientWork
{
    std::vector<scalar> latticeX, latticeZ;
    std::vector<char> symmetricLayer; // on the surface, or a surface particle or another phase
                                      // in the support
};

/// `work` is needed (and used) only with options.consistent.
void addPressureAcceleration(const NeighbourList& list, const ParticleSet& particles,
                             const ParticleFields& fields, const PressureGradientOptions& options,
                             const std::vector<scalar>& pressure, const std::vector<scalar>& u,
                             const std::vector<scalar>& w, scalar dt, vector g,
                             std::vector<scalar>& ax, std::vector<scalar>& az,
                             PressureGradientWork* work = nullptr);

/// P_i - P_b = G_ib . (dx, dz) for fluid i and boundary b at separation (dx, dz) = r_i - r_b,
/// G_ib = rho_i ((u_i - u_b).n_b / dt n_b + (g.t_b) t_b); with (dx, dz) = r_b - r_i it is
/// P_b - P_i.
inline scalar neumannPressureDifference(const ParticleSet& particles, const std::vector<scalar>& u,
                                        const std::vector<scalar>& w, scalar dt, vector g,
                                        std::size_t i, std::size_t b, scalar dx, scalar dz)
{
    const scalar nx = particles.wallNormalX[b];
    const scalar nz = particles.wallNormalZ[b];
    const scalar normal = ((u[i] - u[b]) * nx + (w[i] - w[b]) * nz) / dt;
    const scalar tangential = -g.x * nz + g.z * nx; // g . t with t = (-n_z, n_x)
    const scalar gx = normal * nx - tangential * nz;
    const scalar gz = normal * nz + tangential * nx;
    return particles.rho[i] * (gx * dx + gz * dz);
}

/// The same for the boundary neighbour b of fluid particle i, pair k of the list.
inline scalar neumannPressureDifference(const NeighbourList& list, const ParticleSet& particles,
                                        const std::vector<scalar>& u, const std::vector<scalar>& w,
                                        scalar dt, vector g, std::size_t i, int k)
{
    return neumannPressureDifference(particles, u, w, dt, g, i,
                                     static_cast<std::size_t>(list.neighbour[k]), list.dx[k],
                                     list.dz[k]);
}

} // namespace ISPH
