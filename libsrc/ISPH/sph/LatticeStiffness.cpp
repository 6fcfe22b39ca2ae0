#include "ISPH/sph/LatticeStiffness.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ISPH
{

scalar latticeStiffness(const Discretisation& discretisation, vector waveNumber, vector direction)
{
    const Kernel& kernel = discretisation.kernel();
    const scalar dp = discretisation.dp();
    const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / dp));
    const scalar step = 1e-6 * dp; // W'' by central differences of W'
    scalar sum = 0;
    scalar densitySum = 0; // S of the number-density change
    for (int a = -reach; a <= reach; ++a)
    {
        for (int b = -reach; b <= reach; ++b)
        {
            const scalar r = dp * std::sqrt(scalar(a * a + b * b));
            if (r <= 0 || r >= kernel.supportRadius())
            {
                continue;
            }
            const scalar along = (direction.x * a + direction.z * b) * dp / r; // e . e_j
            const scalar dWdr = kernel.dWdr(r);
            const scalar d2Wdr2 = (kernel.dWdr(r + step) - kernel.dWdr(r - step)) / (2 * step);
            const scalar phase = waveNumber.x * a + waveNumber.z * b;
            sum +=
                (1 - std::cos(phase)) * (d2Wdr2 * along * along + dWdr / r * (1 - along * along));
            densitySum += dWdr * along * std::sin(phase);
        }
    }
    // In units of dp (sigma0 dp^2, the sums dp^4 and dp^3; a = -K (P/rho) d / dp^2).
    const scalar sigma0 = discretisation.sigma0();
    return 2 * discretisation.gradientScale() / sigma0 * (sum - densitySum * densitySum / sigma0) *
           dp * dp;
}

LatticeStiffness latticeStiffnessSummary(const Discretisation& discretisation)
{
    LatticeStiffness result;
    result.minimum = 1e300;
    const int steps = 24;
    for (int i = 0; i <= steps; ++i)
    {
        for (int j = 0; j <= steps; ++j)
        {
            if (i == 0 && j == 0)
            {
                continue;
            }
            const vector k{pi * i / steps, pi * j / steps};
            const scalar length = std::sqrt(k.x * k.x + k.z * k.z);
            const vector e{-k.z / length, k.x / length}; // transverse: no divergence
            const scalar K = latticeStiffness(discretisation, k, e);
            result.maximum = std::max(result.maximum, K);
            if (K < result.minimum)
            {
                result.minimum = K;
                result.minimumWaveNumber = k;
                result.minimumDirection = e;
            }
        }
    }
    const scalar k = 0.05;
    const scalar diagonal = std::sqrt(0.5);
    result.shear = latticeStiffness(discretisation, {k, 0}, {0, 1}) / (k * k);
    result.diagonalShear =
        latticeStiffness(discretisation, {k * diagonal, k * diagonal}, {-diagonal, diagonal}) /
        (k * k);
    return result;
}

scalar latticeGrowthRate(const LatticeStiffness& stiffness, scalar pressureOverRho, scalar dp)
{
    return stiffness.minimum < 0 ? std::sqrt(-stiffness.minimum * pressureOverRho) / dp : 0.0;
}

scalar latticeFrequency(const LatticeStiffness& stiffness, scalar pressureOverRho, scalar dp)
{
    return std::sqrt(std::max(stiffness.maximum * pressureOverRho, 0.0)) / dp;
}

std::string latticeStabilityWarning(const Discretisation& discretisation,
                                    const LatticeStiffness& stiffness, scalar pressureOverRho)
{
    if (stiffness.minimum >= 0)
    {
        return {};
    }
    std::ostringstream message;
    message.precision(3);
    message << "kernel " << discretisation.kernel().type() << " at hOverDp "
            << discretisation.kernel().h() / discretisation.dp()
            << " leaves the particle lattice unstable under the pressure gradient of eq. 7: the "
               "shear mode k = ("
            << stiffness.minimumWaveNumber.x << " " << stiffness.minimumWaveNumber.z
            << ")/dp has the stiffness " << stiffness.minimum;
    const scalar rate = latticeGrowthRate(stiffness, pressureOverRho, discretisation.dp());
    if (rate > 0)
    {
        message << ", so at this case's hydrostatic pressure a disturbance grows e-fold in about "
                << 1 / rate << " s, at rest as in motion";
    }
    message << " (README \"Lattice stiffness\"; the hybrid kernel at hOverDp 1.3 is stable)";
    return message.str();
}

} // namespace ISPH
