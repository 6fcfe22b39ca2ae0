#include "ISPH/rheology/StrainRate.hpp"

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/viscous/NoSlipWall.hpp"

#include <cmath>

namespace ISPH
{

StrainRateScheme StrainRateScheme::read(const Dictionary& schemes)
{
    StrainRateScheme scheme;
    scheme.approach =
        schemes.getWordOrDefault("strainRate", {"pairwise", "support"}, "support") == "pairwise"
            ? Approach::pairwise
            : Approach::support;
    if (scheme.approach == Approach::support)
    {
        scheme.correction = schemes.getOrDefault<bool>("strainRateCorrection", true);
    }
    return scheme;
}

namespace
{
/// Eq. 29 from the four velocity derivatives.
inline scalar shearRate(scalar dudx, scalar dudz, scalar dwdx, scalar dwdz)
{
    const scalar shear = dudz + dwdx;
    return std::sqrt(2 * dudx * dudx + 2 * dwdz * dwdz + shear * shear);
}
} // namespace

void computeStrainRate(const NeighbourList& list, const ParticleSet& particles,
                       const std::vector<scalar>& sigma, const StrainRateScheme& scheme, scalar dp,
                       const std::vector<std::uint8_t>& selected, std::vector<scalar>& gammaDot)
{
    const auto n = static_cast<long>(particles.size());
    gammaDot.resize(particles.size());
    const bool pairwise = scheme.approach == StrainRateScheme::Approach::pairwise;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        gammaDot[i] = 0;
        if (particles.kind[i] != ParticleKind::fluid || !selected[particles.phase[i]])
        {
            continue;
        }
        // Approach I: sum_j W_ij gammaDot_ij and sum_j W_ij. Approach II: B = sum_j V_j
        // (u_j - u_i) (x) grad W_ij and M = sum_j V_j grad W_ij (x) (r_j - r_i).
        scalar weighted = 0, weights = 0;
        scalar bxx = 0, bxz = 0, bzx = 0, bzz = 0;
        scalar mxx = 0, mxz = 0, mzz = 0;
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            const scalar beta = particles.kind[j] == ParticleKind::fluid
                                    ? 1.0
                                    : noSlipFactor(list, particles, k, dp);
            const scalar du = beta * (particles.u[i] - particles.u[j]); // u_i - u_j
            const scalar dw = beta * (particles.w[i] - particles.w[j]);
            const scalar r = list.r[k];
            if (pairwise)
            {
                // Eqs. 30-31: du/dx|_ij = (u_i - u_j)/r_ij (x_i - x_j)/r_ij, and so on.
                const scalar ex = list.dx[k] / r, ez = list.dz[k] / r;
                weighted +=
                    list.W[k] * shearRate(du * ex / r, du * ez / r, dw * ex / r, dw * ez / r);
                weights += list.W[k];
                continue;
            }
            // Eqs. 38-39: grad_i W_ij = (dW/dr / r) (r_i - r_j) = c (dx, dz).
            const scalar c = list.dWdr[k] / (sigma[j] * r);
            bxx -= c * du * list.dx[k];
            bxz -= c * du * list.dz[k];
            bzx -= c * dw * list.dx[k];
            bzz -= c * dw * list.dz[k];
            mxx -= c * list.dx[k] * list.dx[k];
            mxz -= c * list.dx[k] * list.dz[k];
            mzz -= c * list.dz[k] * list.dz[k];
        }
        if (pairwise)
        {
            gammaDot[i] = weights > 0 ? weighted / weights : 0.0;
            continue;
        }
        // grad u = B L with L = M^-1 (eq. 35; M is symmetric), where the support allows it.
        const scalar det = mxx * mzz - mxz * mxz;
        if (scheme.correction && det > 0.05)
        {
            const scalar lxx = mzz / det, lxz = -mxz / det, lzz = mxx / det;
            gammaDot[i] = shearRate(bxx * lxx + bxz * lxz, bxx * lxz + bxz * lzz,
                                    bzx * lxx + bzz * lxz, bzx * lxz + bzz * lzz);
        }
        else
        {
            gammaDot[i] = shearRate(bxx, bxz, bzx, bzz);
        }
    }
}

} // namespace ISPH
