#pragma once
// Hydrostatic pressure in a column of stacked fluid layers at rest (dp/dz = -rho g, p = 0 at the
// free surface): at the height z above the column's base,
//   p(z) = g sum_i rho_i * (the part of layer i's thickness above z).

#include "ISPH/core/Error.hpp"
#include "ISPH/core/Types.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <algorithm>
#include <vector>

namespace ISPH
{

/// One layer of the column: its thickness and density.
struct FluidLayer
{
    scalar thickness;
    scalar rho;
};

/// The gauge pressure at the height z above the base of the column `layersFromTop` (listed from
/// the free surface down) under gravity g > 0; 0 above the surface. Throws FatalError for z < 0.
inline scalar hydrostaticPressure(const std::vector<FluidLayer>& layersFromTop, scalar z, scalar g)
{
    if (!(z >= 0))
    {
        throw FatalError("hydrostatic pressure: z = " + formatScalar(z) +
                         " is below the base of the column (z = 0)");
    }
    scalar top = 0;
    for (const FluidLayer& layer : layersFromTop)
    {
        top += layer.thickness;
    }
    scalar weight = 0;
    for (const FluidLayer& layer : layersFromTop)
    {
        weight += layer.rho * std::clamp(top - z, scalar(0), layer.thickness);
        top -= layer.thickness;
    }
    return g * weight;
}

} // namespace ISPH
