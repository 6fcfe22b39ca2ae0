// Herschel-Bulkley plane Poiseuille flow; the formulas are in the header.

#include "ISPH/theory/HerschelBulkleyPoiseuille.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>

namespace ISPH
{

namespace
{

void checkChannel(scalar H, scalar G, scalar tauY, scalar K, scalar n)
{
    if (!(H > 0 && G > 0 && tauY >= 0 && K > 0 && n > 0))
    {
        throw FatalError("Herschel-Bulkley Poiseuille flow: needs H, G, K, n > 0 and tau_y >= 0 "
                         "(H = " +
                         formatScalar(H) + ", G = " + formatScalar(G) +
                         ", tau_y = " + formatScalar(tauY) + ", K = " + formatScalar(K) +
                         ", n = " + formatScalar(n) + ")");
    }
}

/// (G s - tau_y)^a / (a G K^(1/n)) for the distance s from the centre (0 inside the plug).
scalar yieldedIntegral(scalar s, scalar G, scalar tauY, scalar K, scalar n)
{
    const scalar a = (n + 1) / n;
    const scalar excess = std::max(0.0, G * s - tauY);
    return std::pow(excess, a) / (a * G * std::pow(K, 1 / n));
}

} // namespace

scalar herschelBulkleyPlugVelocity(scalar H, scalar G, scalar tauY, scalar K, scalar n)
{
    checkChannel(H, G, tauY, K, n);
    return yieldedIntegral(H, G, tauY, K, n);
}

scalar herschelBulkleyVelocity(scalar y, scalar H, scalar G, scalar tauY, scalar K, scalar n)
{
    checkChannel(H, G, tauY, K, n);
    if (!(std::abs(y) <= H))
    {
        throw FatalError("Herschel-Bulkley Poiseuille flow: y = " + formatScalar(y) +
                         " is outside the channel -H <= y <= H, H = " + formatScalar(H));
    }
    return yieldedIntegral(H, G, tauY, K, n) - yieldedIntegral(std::abs(y), G, tauY, K, n);
}

} // namespace ISPH
