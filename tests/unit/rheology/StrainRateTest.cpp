// The shear rate of eq. 29 on a lattice patch, in both of the paper's approaches (strainRate
// pairwise: eqs. 30-31; support: eqs. 38-39 with or without eq. 35's L), at the no-slip floor,
// and the rheology update that turns it into the apparent viscosity (fields.mu).

#include "../sph/LatticePatch.hpp"

#include "ISPH/rheology/Rheology.hpp"
#include "ISPH/rheology/StrainRate.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

using namespace ISPH;
using namespace ISPH::testing;

namespace
{

/// gammaDot of the velocity field (u, w)(x, z) on `patch` for every fluid particle.
template <class Velocity>
std::vector<scalar> strainRateOf(LatticePatch& patch, Velocity velocity,
                                 const StrainRateScheme& scheme)
{
    patch.particles.u = patch.sample([&](scalar x, scalar z) { return velocity(x, z).x; });
    patch.particles.w = patch.sample([&](scalar x, scalar z) { return velocity(x, z).z; });
    std::vector<scalar> gammaDot;
    const std::vector<std::uint8_t> everyPhase(patch.phases.size(), 1);
    computeStrainRate(patch.list, patch.particles, patch.fields.sigma, scheme, dp, everyPhase,
                      gammaDot);
    return gammaDot;
}

StrainRateScheme scheme(StrainRateScheme::Approach approach, bool correction)
{
    StrainRateScheme result;
    result.approach = approach;
    result.correction = correction;
    return result;
}

/// u = (a x + b z, c x - a z): divergence-free, with the exact shear rate of eq. 29
/// sqrt(2 a^2 + 2 a^2 + (b + c)^2) = sqrt(2 + 2 + 9) = 3.606 1/s everywhere.
vector linearFlow(scalar x, scalar z)
{
    const scalar a = 1, b = 2, c = 1;
    return {a * x + b * z, c * x - a * z};
}
const scalar linearFlowRate = std::sqrt(13.0);

} // namespace

// Approach II with L (the default) is exact for a linear velocity at every particle of the
// 24 x 24 patch, its edges and corners included (1e-10 relative; rounding only). Without L it
// is exact in the interior (lattice-normalised gradient) but reads low where the support is
// cut: at the edge particles by more than 10%.
TEST(StrainRate, SupportApproachIsExactForLinearVelocity)
{
    LatticePatch patch(waterSquare);
    const auto corrected =
        strainRateOf(patch, linearFlow, scheme(StrainRateScheme::Approach::support, true));
    const auto plain =
        strainRateOf(patch, linearFlow, scheme(StrainRateScheme::Approach::support, false));
    WorstError all, interior;
    scalar edgeWorst = 0;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        all.add(corrected[i], linearFlowRate);
        if (patch.interior(i))
        {
            interior.add(plain[i], linearFlowRate);
        }
        if (patch.edgeDistance(i) < dp)
        {
            edgeWorst = std::max(edgeWorst, std::abs(plain[i] / linearFlowRate - 1));
        }
    }
    EXPECT_EQ(all.count(), 24u * 24u);
    EXPECT_LT(all.relative(), 1e-10);
    EXPECT_LT(interior.relative(), 1e-10);
    EXPECT_GT(edgeWorst, 0.1);
}

// Approach I (pairwise, eqs. 30-31) on the simple shear u = S z, S = 3 1/s: a pair sees only
// the projection of the gradient on its direction, so the Shepard mean over the support reads
// less than S: 0.7307 S on an isotropic support (the angular mean of |e_z| sqrt(1 + e_x^2)),
// 0.606 S on the square lattice at h = 1.3 dp, where the four nearest neighbours (two of them
// horizontal, reading 0) weigh most; the test asks for [0.55, 0.7] S, the same at every
// interior particle (1e-12), while approach II gives S (1e-10).
TEST(StrainRate, PairwiseApproachReadsAboutThreeQuartersOfASimpleShear)
{
    const scalar S = 3;
    const auto shear = [&](scalar, scalar z) { return vector{S * z, 0}; };
    LatticePatch patch(waterSquare);
    const auto pairwise =
        strainRateOf(patch, shear, scheme(StrainRateScheme::Approach::pairwise, false));
    const auto support =
        strainRateOf(patch, shear, scheme(StrainRateScheme::Approach::support, true));
    scalar first = -1;
    WorstError spread, exact;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (patch.interior(i))
        {
            first = first < 0 ? pairwise[i] : first;
            spread.add(pairwise[i], first);
            exact.add(support[i], S);
        }
    }
    std::printf("pairwise shear rate on the lattice: %.4f S\n", first / S);
    EXPECT_GT(first, 0.55 * S);
    EXPECT_LT(first, 0.7 * S);
    EXPECT_LT(spread.relative(), 1e-12);
    EXPECT_LT(exact.relative(), 1e-10);
}

// At a no-slip floor (z = 0, wall row at -dp/2, two dummy rows) the boundary neighbours bring
// the velocity extrapolated through the wall, so the shear u = S z reads S in the rows next to
// the wall as in the interior (approach II with L, 1e-10 relative; every fluid particle).
TEST(StrainRate, NoSlipFloorKeepsALinearShearExact)
{
    LatticePatch patch("dp 0.01; domain { min (0 -0.05); max (0.2 0.15); periodic (x); }"
                       "fluid { water { type box; min (0 0); max (0.2 0.1); phase water; } }"
                       "walls { floor { type plate; start (0 0); end (0.2 0); normal (0 1); } }");
    const scalar S = 3;
    const auto gammaDot = strainRateOf(
        patch,
        [&](scalar, scalar z) {
            return vector{S * z, 0};
        },
        scheme(StrainRateScheme::Approach::support, true));
    WorstError nearFloor;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (patch.particles.kind[i] == ParticleKind::fluid && patch.particles.z[i] < 0.03)
        {
            nearFloor.add(gammaDot[i], S);
        }
        else if (patch.particles.kind[i] != ParticleKind::fluid)
        {
            EXPECT_EQ(gammaDot[i], 0);
        }
    }
    EXPECT_EQ(nearFloor.count(), 3u * 20u);
    EXPECT_LT(nearFloor.relative(), 1e-10);
}

// The rheology update on water below Bingham mud, sheared at S = 3 1/s: each interior mud
// particle gets mu_BP(S) = mu_B + tau_y (1 - e^{-m S}) / S (1e-10 relative), the water keeps
// rho nu exactly and gets no shear rate (its phase is Newtonian).
TEST(StrainRate, RheologySetsTheApparentViscosityOfTheNonNewtonianPhaseOnly)
{
    LatticePatch patch("dp 0.01; fluid { water { type box; min (0 0); max (0.24 0.12); "
                       "phase water; } mud { type box; min (0 0.12); max (0.24 0.24); "
                       "phase mud; } }",
                       "phases (water mud); water { rho 1000; nu 1e-6; } mud { rho 1240; "
                       "viscosityModel BinghamPapanastasiou; muB 0.1; tauY 2; m 100; }");
    const scalar S = 3;
    patch.particles.u = patch.sample([&](scalar, scalar z) { return S * z; });
    const Dictionary schemes = Dictionary::readString("strainRate support;", "system/isphSchemes");
    Rheology rheology(patch.phases, schemes, dp);
    EXPECT_EQ(rheology.hooks(), unsigned(ParticleModel::correctPropertiesHook));
    StepContext step{patch.list, patch.particles, patch.fields, 0.0, 1e-3};
    rheology.correctProperties(step);
    const scalar expected = patch.phases[1].viscosity->mu(S);
    EXPECT_NEAR(expected, 0.1 + 2 * (1 - std::exp(-300.0)) / 3, 1e-14);
    WorstError mud;
    for (std::size_t i = 0; i < patch.particles.size(); ++i)
    {
        if (patch.particles.phase[i] == 0)
        {
            EXPECT_EQ(patch.fields.mu[i], 1000 * 1e-6);
            EXPECT_EQ(rheology.strainRate()[i], 0);
        }
        else if (patch.interior(i))
        {
            mud.add(patch.fields.mu[i], expected);
        }
    }
    EXPECT_GT(mud.count(), 0u);
    EXPECT_LT(mud.relative(), 1e-10);
}
