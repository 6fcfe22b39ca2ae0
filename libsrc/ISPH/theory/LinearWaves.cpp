// Linear dispersion relation and Biesel's piston transfer function; the formulas are in the
// header.

#include "ISPH/theory/LinearWaves.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

scalar waveNumber(scalar omega, scalar h, scalar g)
{
    if (!(omega > 0 && h > 0 && g > 0))
    {
        throw FatalError("dispersion relation: needs omega > 0, h > 0 and g > 0 (omega = " +
                         formatScalar(omega) + ", h = " + formatScalar(h) +
                         ", g = " + formatScalar(g) + ")");
    }
    const scalar y = omega * omega * h / g;
    scalar x = y / std::sqrt(std::tanh(y));
    for (int iteration = 0; iteration < 50; ++iteration)
    {
        const scalar tanhX = std::tanh(x);
        const scalar coshX = std::cosh(x);
        const scalar dx = (x * tanhX - y) / (tanhX + x / (coshX * coshX));
        x -= dx;
        if (std::abs(dx) <= 1e-14 * x)
        {
            return x / h;
        }
    }
    throw FatalError("dispersion relation: Newton's method did not converge for omega = " +
                     formatScalar(omega) + ", h = " + formatScalar(h) + ", g = " + formatScalar(g));
}

scalar wavelength(scalar T, scalar h, scalar g)
{
    return 2 * pi / waveNumber(2 * pi / T, h, g);
}

scalar waveCelerity(scalar T, scalar h, scalar g)
{
    return wavelength(T, h, g) / T;
}

scalar groupVelocity(scalar omega, scalar k, scalar h)
{
    const scalar kh2 = 2 * k * h;
    return 0.5 * omega / k * (1 + kh2 / std::sinh(kh2));
}

scalar pistonHeightToStroke(scalar k, scalar h)
{
    const scalar kh = k * h;
    return 2 * std::tanh(kh) / (1 + 2 * kh / std::sinh(2 * kh));
}

} // namespace ISPH
