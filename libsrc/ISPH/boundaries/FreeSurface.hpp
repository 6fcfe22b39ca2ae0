#pragma once
// Free-surface detection (paper section 3.1, eq. 15): a particle whose density
// rho* = m sigma* at the intermediate positions satisfies rho* <= gamma rho0, i.e.
// sigma* <= gamma sigma0, is a free-surface particle and gets a Dirichlet condition on the
// pressure (`surfacePressure`, below).
// Only fluid particles are tested. The freeSurface sub-dictionary of system/isphSolution
// switches it on:
//   freeSurface { densityRatio 0.95; mirrorParticles true; clampNegativePressure true;
//                 curvatureFactor false; surfacePressure halfSpacing;
//                 velocityFilter quadratic; velocityFilterTime 0.02; }
// (the last two: FreeSurfaceVelocityFilter.hpp).

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <cstdint>
#include <vector>

namespace ISPH
{

class FreeSurface
{
public:
    /// Reads `densityRatio` (gamma of eq. 15, default 0.95, in (0, 1)), `mirrorParticles` and
    /// `clampNegativePressure` (default true) and `curvatureFactor` (default false; the paper's
    /// eq. 18 has it) from the freeSurface sub-dictionary of system/isphSolution.
    /// `surfacePressure` (default halfSpacing): the Dirichlet pressure of a surface particle,
    /// `halfSpacing` the hydrostatic pressure of the half spacing of fluid between its centre
    /// and the free surface, rho0 (-g . n) dp/2, or `zero`, the paper's P = 0 (eq. 16), which
    /// leaves the whole column dp/2 short: the still water-mud bed pressure 2.2% low at
    /// dp = 0.01 m (README.md, "Water over mud").
    FreeSurface(const Dictionary& dict, scalar sigma0, vector g, scalar dp);

    /// Flags the particles (fields.freeSurface) and gives the flagged ones their outward
    /// normal n = -grad sigma / |grad sigma| (fluid reflected through a wall completes it
    /// there) and their Dirichlet pressure (fields.surfacePressure); returns the number
    /// flagged.
    std::size_t detect(const NeighbourList& list, const ParticleSet& particles,
                       ParticleFields& fields) const;

    /// Completes the support cut by the free surface with the mirror particles
    /// (FreeSurfaceMirror.hpp): sigma_i += sum of the images' W (and rho = m sigma), so that
    /// the inter-particle averages see a complete support; and gives the surface particles
    /// eq. 18's curvature factor c_s = sum W_std / sum W = sigma0 / sigma_s (with the mirrors),
    /// 1 on a flat surface, clamped to [0.5, 2]. Without mirror particles only the
    /// curvature factor is set (from sigma alone). With `curvatureFactor false` (the default)
    /// it is 1: the factor follows the particles' disorder as much as the surface's curvature;
    /// on the periodicWave tutorial over 8 s (a/h = 0.1) the surface noise it feeds grew to
    /// 0.13 m/s, where without it the noise stays at 0.03 m/s, and on the h/50 standing wave
    /// the surface noise grew from 5 s with it and stayed at 3e-3 m/s over 8 s without it
    /// (README.md, "Standing wave").
    void completeSupport(const NeighbourList& list, ParticleSet& particles, ParticleFields& fields);

    scalar densityRatio() const { return gamma_; }
    /// Whether the mirror particles complete the support (eqs. 16-19).
    bool mirrorParticles() const { return mirrorParticles_; }
    /// Whether negative Poisson solutions are cut to zero: water at a free surface sustains
    /// no tension (without it a wall sucks at fluid leaving it and the dam break blows up).
    bool clampNegativePressure() const { return clampNegativePressure_; }

private:
    scalar gamma_;
    scalar sigma0_;
    vector g_;
    scalar surfaceDepth_; // of the surface particles' centres below the free surface (m)
    bool mirrorParticles_;
    bool clampNegativePressure_;
    bool curvatureFactor_; // eq. 18's factor on the surface particles' pressure gradient
    std::vector<scalar> completedSigma_; // sigma with the mirrors, before it replaces sigma
};

} // namespace ISPH
