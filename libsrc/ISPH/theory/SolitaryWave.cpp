// Boussinesq solitary wave, Laitone's celerity and Goring's paddle; the formulas are in the
// header.

#include "ISPH/theory/SolitaryWave.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

namespace
{

void checkWave(scalar a, scalar d, scalar g)
{
    if (!(a >= 0 && d > 0 && g > 0))
    {
        throw FatalError("solitary wave: needs a >= 0, d > 0 and g > 0 (a = " + formatScalar(a) +
                         ", d = " + formatScalar(d) + ", g = " + formatScalar(g) + ")");
    }
}

} // namespace

scalar solitaryWaveCelerity(scalar a, scalar d, scalar g)
{
    checkWave(a, d, g);
    return std::sqrt(g * (d + a));
}

scalar laitoneCelerity(scalar a, scalar d, scalar g)
{
    checkWave(a, d, g);
    const scalar eps = a / d;
    return std::sqrt(g * d) * (1 + 0.5 * eps - 0.15 * eps * eps);
}

scalar solitaryWaveElevation(scalar x, scalar t, scalar a, scalar d, scalar g)
{
    const scalar c = solitaryWaveCelerity(a, d, g);
    const scalar kappa = std::sqrt(3 * a / (4 * d * d * d));
    const scalar coshArgument = std::cosh(kappa * (x - c * t));
    return a / (coshArgument * coshArgument);
}

scalar goringPaddleVelocity(scalar X, scalar t, scalar a, scalar d, scalar g)
{
    const scalar eta = solitaryWaveElevation(X, t, a, d, g);
    return solitaryWaveCelerity(a, d, g) * eta / (d + eta);
}

} // namespace ISPH
