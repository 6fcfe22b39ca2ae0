#pragma once
// The velocity profile across a channel between plates (z from 0 to its width), periodic in x:
// the fluid particles' u averaged by lattice row, and the measurements of a yield-stress flow
// in it (plug speed, plug half-width, plug edge). Used by the rheology verification tests.

#include "ISPH/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ISPH::testing
{

struct ChannelProfile
{
    std::vector<scalar> z, u; // row centres and the rows' mean u, bottom to top

    /// Rows k (centre (k + 1/2) dp) of the fluid particles of `particles`, z measured from the
    /// bottom plate at z = 0.
    ChannelProfile(const ParticleSet& particles, scalar dp, scalar width)
    {
        const auto rows = static_cast<std::size_t>(std::lround(width / dp));
        std::vector<scalar> sum(rows, 0.0);
        std::vector<int> count(rows, 0);
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] != ParticleKind::fluid)
            {
                continue;
            }
            const long row = std::clamp<long>(std::lround(particles.z[i] / dp - 0.5), 0,
                                              static_cast<long>(rows) - 1);
            sum[row] += particles.u[i];
            ++count[row];
        }
        for (std::size_t row = 0; row < rows; ++row)
        {
            z.push_back((row + 0.5) * dp);
            u.push_back(count[row] ? sum[row] / count[row] : 0.0);
        }
    }

    scalar maxSpeed() const { return *std::max_element(u.begin(), u.end()); }

    /// The plug edge of a yield-stress flow, as a distance from the centre zc: where the
    /// profile, coming from a wall, first reaches within `fraction` of the largest row speed
    /// (linear between rows; the mean of the two walls).
    scalar plugEdge(scalar zc, scalar fraction) const
    {
        const scalar level = (1 - fraction) * maxSpeed();
        const auto edgeFrom = [&](long first, long step)
        {
            for (long k = first + step; k >= 0 && k < static_cast<long>(z.size()); k += step)
            {
                if (u[k] >= level)
                {
                    const scalar t = (level - u[k - step]) / (u[k] - u[k - step]);
                    return std::abs(zc - (z[k - step] + t * (z[k] - z[k - step])));
                }
            }
            return 0.0;
        };
        return 0.5 * (edgeFrom(0, 1) + edgeFrom(static_cast<long>(z.size()) - 1, -1));
    }
};

/// A yield-stress channel flow measured on its profile (centre zc): the plug speed and
/// half-width from the least-squares parabola u = a + b s + c s^2 (s = |z - zc|) through the
/// yielded rows, those with u below (1 - margin) of the largest row speed (off the plug and
/// its edge). For a Bingham fluid the yielded profile is exactly such a parabola with its
/// vertex at the plug edge: half-width y0 = -b / (2c), plug speed a - b^2 / (4c).
struct YieldedChannelFit
{
    scalar plugSpeed = 0, plugHalfWidth = 0;
    int rows = 0; // rows in the fit
};

inline YieldedChannelFit fitYieldedChannel(const ChannelProfile& profile, scalar zc, scalar margin)
{
    const scalar top = profile.maxSpeed();
    // Normal equations of the fit in s^0, s^1, s^2.
    scalar m[3][4] = {};
    YieldedChannelFit fit;
    for (std::size_t k = 0; k < profile.z.size(); ++k)
    {
        if (profile.u[k] >= (1 - margin) * top)
        {
            continue;
        }
        const scalar s = std::abs(profile.z[k] - zc);
        const scalar basis[3] = {1, s, s * s};
        for (int r = 0; r < 3; ++r)
        {
            for (int c = 0; c < 3; ++c)
            {
                m[r][c] += basis[r] * basis[c];
            }
            m[r][3] += basis[r] * profile.u[k];
        }
        ++fit.rows;
    }
    // Gaussian elimination (the 3 x 3 system is well conditioned for s ~ 1e-2 m).
    for (int p = 0; p < 3; ++p)
    {
        for (int r = p + 1; r < 3; ++r)
        {
            const scalar factor = m[r][p] / m[p][p];
            for (int c = p; c < 4; ++c)
            {
                m[r][c] -= factor * m[p][c];
            }
        }
    }
    scalar coefficient[3];
    for (int r = 2; r >= 0; --r)
    {
        scalar value = m[r][3];
        for (int c = r + 1; c < 3; ++c)
        {
            value -= m[r][c] * coefficient[c];
        }
        coefficient[r] = value / m[r][r];
    }
    const auto [a, b, c] = coefficient;
    fit.plugHalfWidth = -b / (2 * c);
    fit.plugSpeed = a - b * b / (4 * c);
    return fit;
}

} // namespace ISPH::testing
