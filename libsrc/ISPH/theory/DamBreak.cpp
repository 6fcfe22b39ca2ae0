// Martin & Moyce (1952) Fig. 3 and Koshizuka & Oka (1996) surge-front data, as digitised in
// PySPH's db_exp_data.py; see the header.

#include "ISPH/theory/DamBreak.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <algorithm>

namespace ISPH
{

const std::array<SurgeFrontPoint, 10> martinMoyce1952SurgeFront = {{{0.832, 1.217},
                                                                    {1.219, 1.474},
                                                                    {1.997, 2.292},
                                                                    {2.547, 2.995},
                                                                    {3.345, 4.134},
                                                                    {4.034, 4.944},
                                                                    {4.418, 5.881},
                                                                    {5.091, 6.980},
                                                                    {5.685, 7.945},
                                                                    {6.306, 8.966}}};

const std::array<SurgeFrontPoint, 9> koshizukaOka1996SurgeFront = {{{0, 1.000},
                                                                    {0.381, 1.111},
                                                                    {0.769, 1.252},
                                                                    {1.153, 1.505},
                                                                    {1.537, 1.892},
                                                                    {1.935, 2.241},
                                                                    {2.323, 2.615},
                                                                    {2.719, 3.003},
                                                                    {3.096, 3.624}}};

scalar martinMoyceSurgeFront(scalar T)
{
    const auto& data = martinMoyce1952SurgeFront;
    if (!(T >= data.front().T && T <= data.back().T))
    {
        throw FatalError("Martin & Moyce (1952) surge front: T = " + formatScalar(T) +
                         " is outside the measured range [" + formatScalar(data.front().T) + ", " +
                         formatScalar(data.back().T) + "]");
    }
    // The first point with a larger T (none at the last point: use the last interval).
    auto upper =
        std::upper_bound(data.begin(), data.end(), T,
                         [](scalar value, const SurgeFrontPoint& p) { return value < p.T; });
    if (upper == data.end())
    {
        --upper;
    }
    const SurgeFrontPoint& b = *upper;
    const SurgeFrontPoint& a = *(upper - 1);
    return a.Z + (T - a.T) / (b.T - a.T) * (b.Z - a.Z);
}

} // namespace ISPH
