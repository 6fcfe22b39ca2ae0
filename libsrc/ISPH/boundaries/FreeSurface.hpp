#pragma once
// Free-surface detection (paper section 3.1, eq. 15): a particle whose density
// rho* = m sigma* at the intermediate positions satisfies rho* <= gamma rho0, i.e.
// sigma* <= gamma sigma0, is a free-surface particle and gets the Dirichlet condition P = 0.
// Only fluid particles are tested.

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/solver/FlowFields.hpp"

#include <cstdint>
#include <vector>

namespace ISPH
{

class FreeSurface
{
public:
    /// Reads `densityRatio` (gamma of eq. 15, default 0.95, in (0, 1)) from the freeSurface
    /// sub-dictionary of system/isphSolution.
    FreeSurface(const Dictionary& dict, scalar sigma0);

    /// Flags the particles and gives the flagged ones their outward normal
    /// n = -grad sigma / |grad sigma| (fluid reflected through a wall completes it there); returns
    /// the number flagged.
    std::size_t detect(const NeighbourList& list, const ParticleSet& particles,
                       const std::vector<scalar>& sigma, std::vector<std::uint8_t>& flag,
                       std::vector<scalar>& normalX, std::vector<scalar>& normalZ) const;

    /// Completes the support cut by the free surface with the mirror particles
    /// (FreeSurfaceMirror.hpp): sigma_i += sum of the images' W (and rho = m sigma), so that
    /// the inter-particle averages see a complete support; and gives the surface particles
    /// eq. 18's curvature factor c_s = sum W_std / sum W = sigma0 / sigma_s (with the mirrors),
    /// 1 on a flat surface, clamped to [0.5, 2].
    void completeSupport(const NeighbourList& list, ParticleSet& particles,
                         FlowFields& fields) const;

    scalar densityRatio() const { return gamma_; }

private:
    scalar gamma_;
    scalar sigma0_;
};

} // namespace ISPH
