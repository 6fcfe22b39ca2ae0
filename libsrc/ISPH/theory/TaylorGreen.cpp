// The Taylor-Green vortex; the formulas are in the header.

#include "ISPH/theory/TaylorGreen.hpp"

namespace ISPH
{

scalar taylorGreenVelocityDecay(scalar t, scalar L, scalar nu)
{
    const scalar k = 2 * pi / L;
    return std::exp(-2 * nu * k * k * t);
}

scalar taylorGreenEnergyDecay(scalar t, scalar L, scalar nu)
{
    const scalar k = 2 * pi / L;
    return std::exp(-4 * nu * k * k * t);
}

vector taylorGreenVelocity(const vector& position, scalar t, scalar U, scalar L, scalar nu)
{
    const scalar k = 2 * pi / L;
    const scalar amplitude = U * taylorGreenVelocityDecay(t, L, nu);
    return {-amplitude * std::cos(k * position.x) * std::sin(k * position.z),
            amplitude * std::sin(k * position.x) * std::cos(k * position.z)};
}

scalar taylorGreenPressure(const vector& position, scalar t, scalar U, scalar L, scalar nu,
                           scalar rho)
{
    const scalar k = 2 * pi / L;
    return -0.25 * rho * U * U * (std::cos(2 * k * position.x) + std::cos(2 * k * position.z)) *
           taylorGreenEnergyDecay(t, L, nu);
}

} // namespace ISPH
