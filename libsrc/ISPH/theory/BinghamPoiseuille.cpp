// Bingham plane Poiseuille flow and the Papanastasiou viscosity; the formulas are in the header.

#include "ISPH/theory/BinghamPoiseuille.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/rheology/Papanastasiou.hpp"

#include <algorithm>
#include <string>

namespace ISPH
{

namespace
{

void checkChannel(scalar H, scalar G, scalar tauY)
{
    if (!(H > 0 && G > 0 && tauY >= 0))
    {
        throw FatalError(
            "Bingham Poiseuille flow: needs H > 0, G > 0 and tau_y >= 0 (H = " + formatScalar(H) +
            ", G = " + formatScalar(G) + ", tau_y = " + formatScalar(tauY) + ")");
    }
}

void checkChannel(scalar H, scalar G, scalar tauY, scalar muB)
{
    checkChannel(H, G, tauY);
    if (!(muB > 0))
    {
        throw FatalError("Bingham Poiseuille flow: needs mu_B > 0 (mu_B = " + formatScalar(muB) +
                         ")");
    }
}

} // namespace

scalar binghamPlugHalfWidth(scalar H, scalar G, scalar tauY)
{
    checkChannel(H, G, tauY);
    return std::min(tauY / G, H);
}

scalar binghamPlugVelocity(scalar H, scalar G, scalar tauY, scalar muB)
{
    checkChannel(H, G, tauY, muB);
    const scalar y0 = binghamPlugHalfWidth(H, G, tauY);
    return G * (H - y0) * (H - y0) / (2 * muB);
}

scalar binghamVelocity(scalar y, scalar H, scalar G, scalar tauY, scalar muB)
{
    checkChannel(H, G, tauY, muB);
    const scalar r = std::abs(y);
    if (!(r <= H))
    {
        throw FatalError("Bingham Poiseuille flow: y = " + formatScalar(y) +
                         " is outside the channel -H <= y <= H, H = " + formatScalar(H));
    }
    if (r <= binghamPlugHalfWidth(H, G, tauY))
    {
        return binghamPlugVelocity(H, G, tauY, muB);
    }
    return G * (H * H - r * r) / (2 * muB) - tauY * (H - r) / muB;
}

scalar binghamFlowRate(scalar H, scalar G, scalar tauY, scalar muB)
{
    checkChannel(H, G, tauY, muB);
    const scalar s = binghamPlugHalfWidth(H, G, tauY) / H;
    return 2 * G * H * H * H / (3 * muB) * (1 - 1.5 * s + 0.5 * s * s * s);
}

scalar papanastasiouViscosity(scalar gammaDot, scalar muB, scalar tauY, scalar m)
{
    if (!(gammaDot >= 0))
    {
        throw FatalError("Papanastasiou viscosity: the shear rate " + formatScalar(gammaDot) +
                         " is negative");
    }
    return muB + papanastasiouYieldViscosity(gammaDot, tauY, m);
}

} // namespace ISPH
