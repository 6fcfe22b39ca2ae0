#pragma once
// Mirror particles of the free-surface treatment (paper section 3.1, Fig. 1, eqs. 16-19).
//
// A particle i next to the free surface misses the part of its support that lies beyond the
// surface. Mirror particles fill it: the fluid neighbours j of i (and i itself) reflected
// through the surface plane of the nearest free-surface particle s (the plane through r_s
// with its outward normal n_s), carrying the pressure antisymmetric about the plane's,
// P_j' = 2 P_s - P_j (eq. 16's -P_j where P_s = 0), so that P = P_s holds on the plane and a
// linear pressure (hydrostatics) is continued exactly. Only
// images of particles below the plane that land inside the support of i, and not behind the
// surface of the nearest wall, count (surface particles themselves lie on the surface and are
// not imaged). The Poisson row
// (eqs. 17, 19) and the pressure gradient (eq. 18) of i then see a complete support.

#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <cmath>

namespace ISPH
{

/// Calls visit(j, ex, ez, d, W, dWdr, s) for every mirror image j' of particle i (j == i for
/// the image of i itself), with e = (r_i - r_j') / d, d = |r_i - r_j'|, the (normalised) kernel
/// value and derivative at d, and s the surface particle whose plane reflects. Nothing is visited
/// when i has no surface neighbour and is not on the surface itself (a surface particle is
/// reflected through its own plane, without an image of itself: its P_s holds there). Callers visit
/// only when the case has mirror particles on (FreeSurface::mirrorParticles).
template <class Visit>
void forEachMirror(const NeighbourList& list, const ParticleSet& particles,
                   const ParticleFields& fields, std::size_t i, Visit visit)
{
    if (particles.kind[i] != ParticleKind::fluid)
    {
        return;
    }
    // The plane: through i itself when i is on the surface (eq. 16), else through the nearest
    // surface neighbour (eq. 17).
    const bool onSurface = fields.freeSurface[i];
    int nearest = -1;
    for (int k = list.start[i]; k < list.start[i + 1] && !onSurface; ++k)
    {
        const int j = list.neighbour[k];
        if (fields.freeSurface[j] && (nearest < 0 || list.r[k] < list.r[nearest]))
        {
            nearest = k;
        }
    }
    if (!onSurface && nearest < 0)
    {
        return;
    }
    const std::size_t s = onSurface ? i : static_cast<std::size_t>(list.neighbour[nearest]);
    const scalar nx = fields.surfaceNormalX[s];
    const scalar nz = fields.surfaceNormalZ[s];
    const scalar ax = onSurface ? 0.0 : list.dx[nearest]; // r_i - r_s
    const scalar az = onSurface ? 0.0 : list.dz[nearest];
    const scalar support = list.kernel().supportRadius();
    const scalar scale = list.gradientScale();
    // The nearest wall of i: images behind its surface would double the wall's own Neumann
    // ghosts (a thin layer on a floor, a contact line).
    int wall = -1;
    for (int k = list.start[i]; k < list.start[i + 1]; ++k)
    {
        if (particles.kind[list.neighbour[k]] != ParticleKind::fluid &&
            (wall < 0 || list.r[k] < list.r[wall]))
        {
            wall = k;
        }
    }
    auto image = [&](std::size_t j, scalar rijX, scalar rijZ)
    {
        // b = r_j - r_s, its signed distance h from the plane, r_i - r_j' = r_ij + 2 h n.
        const scalar h = (ax - rijX) * nx + (az - rijZ) * nz;
        if (h >= -1e-3 * support)
        {
            return; // on or beyond the plane: no image
        }
        const scalar ex = rijX + 2 * h * nx;
        const scalar ez = rijZ + 2 * h * nz;
        const scalar d = std::sqrt(ex * ex + ez * ez);
        if (d >= support || d <= 0)
        {
            return;
        }
        if (wall >= 0)
        {
            const int b = list.neighbour[wall];
            // r_j' - r_b = (r_i - r_b) - (r_i - r_j'); behind the wall surface if negative.
            const scalar behind = (list.dx[wall] - ex) * particles.wallNormalX[b] +
                                  (list.dz[wall] - ez) * particles.wallNormalZ[b] -
                                  particles.wallDistance[b];
            if (behind < 0)
            {
                return;
            }
        }
        scalar W, dWdr;
        list.kernel().evaluate(d, W, dWdr);
        visit(j, ex / d, ez / d, d, W, dWdr * scale, s);
    };
    if (!onSurface)
    {
        image(i, 0.0, 0.0);
    }
    for (int k = list.start[i]; k < list.start[i + 1]; ++k)
    {
        const int j = list.neighbour[k];
        // Surface particles lie on the surface: their images would double them.
        if (particles.kind[j] == ParticleKind::fluid && !fields.freeSurface[j])
        {
            image(static_cast<std::size_t>(j), list.dx[k], list.dz[k]);
        }
    }
}

} // namespace ISPH
