#pragma once
// Measured surge-front positions of the collapse of a water column of width a and height 2a,
// in Z = x / a (front distance from the column's back wall over a) against T = t sqrt(2 g / a):
// - Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, experiments with n^2 = 2, a = 2.25 in,
//   their Fig. 3 as digitised in PySPH's db_exp_data.py;
// - Koshizuka & Oka (1996), Nucl. Sci. Eng. 123, from the same source.

#include "ISPH/core/Types.hpp"

#include <array>

namespace ISPH
{

/// One measured point: dimensionless time T and front position Z.
struct SurgeFrontPoint
{
    scalar T;
    scalar Z;
};

/// Martin & Moyce (1952) Fig. 3, n^2 = 2, increasing in T.
extern const std::array<SurgeFrontPoint, 10> martinMoyce1952SurgeFront;

/// Koshizuka & Oka (1996), increasing in T.
extern const std::array<SurgeFrontPoint, 9> koshizukaOka1996SurgeFront;

/// Martin & Moyce's Z at T, interpolated linearly between the measured points. Throws
/// FatalError for T outside the measured range [0.832, 6.306].
scalar martinMoyceSurgeFront(scalar T);

} // namespace ISPH
