#pragma once
// The no-slip wall of the viscous terms (Morris, Fox & Zhu 1997): a boundary particle j at
// distance d_j behind the wall surface gives the fluid particle i (at d_i in front of it) the
// velocity extrapolated through the wall, so that the velocity vanishes (relative to the
// wall) at the surface itself:
//   u_i - u_j' = beta (u_i - u_j),  beta = 1 + d_j / d_i,  d_i >= dp/2.
// For a linear shear profile u = S d the image velocity u_j' = -S d_j is the profile
// continued through the wall.

#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <algorithm>

namespace ISPH
{

/// beta of pair k = (i, j) of the list, j a boundary particle.
inline scalar noSlipFactor(const NeighbourList& list, const ParticleSet& particles, int k,
                           scalar dp)
{
    const int j = list.neighbour[k];
    // Distance of i in front of the wall surface, seen from boundary particle j.
    const scalar di =
        std::max(0.5 * dp, list.dx[k] * particles.wallNormalX[j] +
                               list.dz[k] * particles.wallNormalZ[j] - particles.wallDistance[j]);
    return 1 + particles.wallDistance[j] / di;
}

} // namespace ISPH
