// Morris, Fox & Zhu (1997) start-up Poiseuille and Couette flows; the formulas are in the header.

#include "ISPH/theory/StartupFlows.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <string>

namespace ISPH
{

namespace
{

constexpr int maxTerms = 1000;
constexpr scalar termTolerance = 1e-16;

void checkArguments(const char* flow, scalar y, scalar t, scalar nu, scalar L)
{
    if (!(nu > 0 && L > 0 && t >= 0 && y >= 0 && y <= L))
    {
        throw FatalError(std::string(flow) + " start-up flow: needs nu > 0, L > 0, t >= 0 and " +
                         "0 <= y <= L (nu = " + formatScalar(nu) + ", L = " + formatScalar(L) +
                         ", t = " + formatScalar(t) + ", y = " + formatScalar(y) + ")");
    }
}

} // namespace

scalar poiseuilleSteadyVelocity(scalar y, scalar F, scalar nu, scalar L)
{
    return F * y * (L - y) / (2 * nu);
}

scalar poiseuilleStartupVelocity(scalar y, scalar t, scalar F, scalar nu, scalar L)
{
    checkArguments("Poiseuille", y, t, nu, L);
    const scalar scale = std::abs(F) * L * L / (8 * nu);
    scalar transient = 0;
    for (int n = 0; n < maxTerms; ++n)
    {
        const scalar m = 2 * n + 1;
        const scalar amplitude = 4 * F * L * L / (nu * pi * pi * pi * m * m * m) *
                                 std::exp(-m * m * pi * pi * nu * t / (L * L));
        transient += amplitude * std::sin(m * pi * y / L);
        if (std::abs(amplitude) <= termTolerance * scale)
        {
            break;
        }
    }
    return poiseuilleSteadyVelocity(y, F, nu, L) - transient;
}

scalar couetteSteadyVelocity(scalar y, scalar v0, scalar L)
{
    return v0 * y / L;
}

scalar couetteStartupVelocity(scalar y, scalar t, scalar v0, scalar nu, scalar L)
{
    checkArguments("Couette", y, t, nu, L);
    const scalar scale = std::abs(v0);
    scalar transient = 0;
    for (int n = 1; n <= maxTerms; ++n)
    {
        const scalar sign = n % 2 == 0 ? 1 : -1;
        const scalar amplitude = 2 * v0 / (n * pi) * std::exp(-nu * n * n * pi * pi * t / (L * L));
        transient += sign * amplitude * std::sin(n * pi * y / L);
        if (std::abs(amplitude) <= termTolerance * scale)
        {
            break;
        }
    }
    return couetteSteadyVelocity(y, v0, L) + transient;
}

} // namespace ISPH
