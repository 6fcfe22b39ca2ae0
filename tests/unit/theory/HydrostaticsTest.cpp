// Hydrostatic pressure of a layered column: 0.2 m of water (1000 kg/m^3) over 0.1 m of mud
// (1300 kg/m^3), g = 9.81 m/s^2.

#include "ISPH/theory/Hydrostatics.hpp"
#include "ISPH/core/Error.hpp"

#include <gtest/gtest.h>

using namespace ISPH;

// p = 9.81 (1000 (0.3 - z)) in the water, 9.81 (200 + 1300 (0.1 - z)) in the mud: 3237.3 Pa at
// the base, 2599.65 Pa mid-mud, 1962 Pa at the interface, 0 at and above the surface
// (1e-12 relative to the base pressure).
TEST(TheoryHydrostatics, TwoLayerColumnTo1e12)
{
    const std::vector<FluidLayer> column{{0.2, 1000}, {0.1, 1300}};
    const scalar g = 9.81;
    const scalar scale = 3237.3;
    EXPECT_NEAR(hydrostaticPressure(column, 0, g), 3237.3, 1e-12 * scale) << "p at the base";
    EXPECT_NEAR(hydrostaticPressure(column, 0.05, g), 2599.65, 1e-12 * scale) << "p mid-mud";
    EXPECT_NEAR(hydrostaticPressure(column, 0.1, g), 1962, 1e-12 * scale) << "p at the interface";
    EXPECT_NEAR(hydrostaticPressure(column, 0.2, g), 981, 1e-12 * scale) << "p mid-water";
    EXPECT_NEAR(hydrostaticPressure(column, 0.3, g), 0, 1e-12 * scale) << "p at the surface";
    EXPECT_EQ(hydrostaticPressure(column, 0.5, g), 0) << "p above the surface";
    EXPECT_THROW(hydrostaticPressure(column, -0.01, g), FatalError);
}
