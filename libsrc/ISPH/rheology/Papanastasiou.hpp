#pragma once
// The Papanastasiou (1987) regularisation of the yield stress (paper eqs. 34 and 40):
//   tau = tau_y (1 - exp(-m gammaDot))   instead of   tau_y for gammaDot > 0,
// as an apparent viscosity tau_y (1 - exp(-m gammaDot)) / gammaDot, which tends to tau_y m
// (finite) as gammaDot -> 0 and to tau_y / gammaDot (Bingham) as m gammaDot grows.

#include "ISPH/core/Types.hpp"

#include <cmath>

namespace ISPH
{

/// tau_y (1 - exp(-m gammaDot)) / gammaDot for gammaDot >= 0, m >= 0; exactly tau_y m at
/// gammaDot = 0, and without cancellation for small m gammaDot ((1 - e^-x)/x = -expm1(-x)/x).
inline scalar papanastasiouYieldViscosity(scalar gammaDot, scalar tauY, scalar m)
{
    const scalar x = m * gammaDot;
    const scalar factor = x == 0 ? 1 : -std::expm1(-x) / x;
    return tauY * m * factor;
}

} // namespace ISPH
