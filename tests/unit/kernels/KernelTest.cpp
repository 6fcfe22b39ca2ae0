// Properties every kernel must have (normalisation, compact support, derivative, consistency on
// a lattice), the hybrid kernel's limits (eq. 27) and the KernelTable's accuracy.

#include "ISPH/core/Error.hpp"
#include "ISPH/kernels/CubicSplineKernel.hpp"
#include "ISPH/kernels/HybridKernel.hpp"
#include "ISPH/kernels/HyperbolicKernel.hpp"
#include "ISPH/kernels/KernelTable.hpp"
#include "ISPH/kernels/WendlandC2Kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

using namespace ISPH;

namespace
{

/// A kernel to test and what it measurably gives on the square lattice of spacing dp with
/// h = 1.3 dp: the tolerances on the lattice checks are the measured deviations, rounded up.
struct KernelCase
{
    std::string name;
    std::function<std::unique_ptr<Kernel>(scalar h)> make;
    scalar lattice0thTolerance; // |sum_j V_j W_ij - 1|
    scalar lattice1stTolerance; // relative error of the SPH gradient of a linear field
};

std::ostream& operator<<(std::ostream& out, const KernelCase& c)
{
    return out << c.name;
}

const scalar h = 0.0137; // arbitrary, not 1, so that the scaling with h is tested

class KernelProperties : public ::testing::TestWithParam<KernelCase>
{
protected:
    std::unique_ptr<Kernel> kernel = GetParam().make(h);
};

TEST_P(KernelProperties, normalisationIntegralIsOneTo1e6)
{
    // Integral of W over the plane = 2 pi int_0^2h W(r) r dr, by composite Simpson on [0, h]
    // and [h, 2h] separately (the piecewise kernels change formula at r = h).
    const int n = 2000; // even number of subintervals per piece
    scalar integral = 0;
    for (int piece = 0; piece < 2; ++piece)
    {
        const scalar a = piece * h;
        const scalar dr = h / n;
        scalar sum = 0;
        for (int k = 0; k <= n; ++k)
        {
            const scalar r = a + k * dr;
            const scalar weight = (k == 0 || k == n) ? 1 : (k % 2 == 1 ? 4 : 2);
            sum += weight * kernel->W(r) * r;
        }
        integral += 2 * pi * sum * dr / 3;
    }
    EXPECT_NEAR(integral, 1.0, 1e-6);
}

TEST_P(KernelProperties, compactSupportWAndDerivativeZeroFrom2h)
{
    EXPECT_DOUBLE_EQ(kernel->h(), h);
    EXPECT_DOUBLE_EQ(kernel->supportRadius(), 2 * h);
    for (scalar q : {2.0, 2.0 + 1e-12, 2.5, 10.0})
    {
        EXPECT_EQ(kernel->W(q * h), 0.0) << "q = " << q;
        EXPECT_EQ(kernel->dWdr(q * h), 0.0) << "q = " << q;
    }
    // Inside the support W is positive and does not increase with r.
    for (int k = 0; k < 200; ++k)
    {
        const scalar r = k * 0.01 * h;
        EXPECT_GT(kernel->W(r), 0.0) << "r/h = " << r / h;
        EXPECT_LE(kernel->dWdr(r), 0.0) << "r/h = " << r / h;
    }
}

TEST_P(KernelProperties, derivativeMatchesCentralDifferenceRel1e6)
{
    const scalar eps = 1e-5 * h;
    // Away from q = 0, 1, 2, where formulas or their higher derivatives change.
    for (scalar q : {0.05, 0.3, 0.7, 0.95, 1.05, 1.4, 1.8, 1.95})
    {
        const scalar r = q * h;
        const scalar difference = (kernel->W(r + eps) - kernel->W(r - eps)) / (2 * eps);
        const scalar dWdr = kernel->dWdr(r);
        EXPECT_NEAR(difference, dWdr, 1e-6 * std::abs(dWdr)) << "q = " << q;
    }
}

TEST_P(KernelProperties, latticeConsistencyZerothAndFirstOrder)
{
    // Particle i at the origin of a square lattice of spacing dp, volumes V = dp^2, h = 1.3 dp.
    const scalar dp = h / 1.3;
    const scalar V = dp * dp;
    const vector slope(2.0, -3.0); // f = slope . r
    scalar sumW = 0;
    vector sumGradW, gradF, sumAbsGradW;
    for (int a = -4; a <= 4; ++a)
    {
        for (int c = -4; c <= 4; ++c)
        {
            const vector rj(a * dp, c * dp);
            const scalar r = mag(rj);
            sumW += V * kernel->W(r);
            if (r == 0)
            {
                continue;
            }
            const vector rij = -rj; // r_i - r_j
            const vector gradW = kernel->dWdr(r) / r * rij;
            sumGradW += V * gradW;
            sumAbsGradW += V * vector(std::abs(gradW.x), std::abs(gradW.z));
            gradF += V * dot(slope, rj) * gradW; // V_j (f_j - f_i) grad_i W_ij
        }
    }
    const scalar tolerance0 = GetParam().lattice0thTolerance;
    const scalar tolerance1 = GetParam().lattice1stTolerance;
    EXPECT_NEAR(sumW, 1.0, tolerance0);
    // Zero by the lattice's symmetry, up to round-off.
    EXPECT_NEAR(sumGradW.x, 0.0, 1e-14 * sumAbsGradW.x);
    EXPECT_NEAR(sumGradW.z, 0.0, 1e-14 * sumAbsGradW.z);
    EXPECT_NEAR(gradF.x, slope.x, tolerance1 * std::abs(slope.x));
    EXPECT_NEAR(gradF.z, slope.z, tolerance1 * std::abs(slope.z));
}

TEST_P(KernelProperties, tableMatchesKernelTo1e6OfW0)
{
    const KernelTable table(*kernel);
    const scalar W0 = kernel->W(0);
    EXPECT_EQ(table.W0(), W0);
    EXPECT_EQ(table.h(), h);
    EXPECT_EQ(table.supportRadius(), 2 * h);
    EXPECT_EQ(table.type(), kernel->type());
    // Radii off the table's nodes (an odd count) up to beyond the support.
    const int samples = 10007;
    for (int k = 0; k <= samples; ++k)
    {
        const scalar r = 2.2 * h * k / samples;
        scalar W = -1, dWdr = -1;
        table.evaluate(r, W, dWdr);
        ASSERT_NEAR(W, kernel->W(r), 1e-6 * W0) << "r/h = " << r / h;
        ASSERT_NEAR(dWdr, kernel->dWdr(r), 1e-6 * W0 / h) << "r/h = " << r / h;
    }
    scalar W = -1, dWdr = -1;
    table.evaluate(2 * h, W, dWdr);
    EXPECT_EQ(W, 0.0);
    EXPECT_EQ(dWdr, 0.0);
}

// Measured on the lattice (h = 1.3 dp): sum V W - 1 and the gradient's relative error are
// cubic spline -5e-5 and 1.05e-2, hyperbolic 6.5e-2 and -2.6e-2, hybrid (a = 0.1) 5.9e-2 and
// -2.2e-2, Wendland C2 1.05e-2 and -2.6e-2. The hyperbolic kernel's large W(0) (its cusp at
// r = 0) is what puts its sum 6.5 % above one; this is a property of the kernel, not an error.
INSTANTIATE_TEST_SUITE_P(
    Kernel, KernelProperties,
    ::testing::Values(
        KernelCase{"cubicSpline", [](scalar hh) { return std::make_unique<CubicSplineKernel>(hh); },
                   1e-3, 1.2e-2},
        KernelCase{"hyperbolic", [](scalar hh) { return std::make_unique<HyperbolicKernel>(hh); },
                   7e-2, 3e-2},
        KernelCase{"hybrid", [](scalar hh) { return std::make_unique<HybridKernel>(hh, 0.1); },
                   6.5e-2, 3e-2},
        KernelCase{"WendlandC2", [](scalar hh) { return std::make_unique<WendlandC2Kernel>(hh); },
                   1.2e-2, 3e-2}),
    [](const ::testing::TestParamInfo<KernelCase>& info) { return info.param.name; });

TEST(KernelHybrid, weightZeroIsHyperbolicAndOneIsSpline)
{
    const HybridKernel hybrid0(h, 0), hybrid1(h, 1);
    const HyperbolicKernel hyperbolic(h);
    const CubicSplineKernel spline(h);
    EXPECT_EQ(hybrid0.type(), "hybrid");
    for (int k = 0; k <= 220; ++k)
    {
        const scalar r = k * 0.01 * h;
        EXPECT_DOUBLE_EQ(hybrid0.W(r), hyperbolic.W(r)) << "r/h = " << r / h;
        EXPECT_DOUBLE_EQ(hybrid0.dWdr(r), hyperbolic.dWdr(r)) << "r/h = " << r / h;
        EXPECT_DOUBLE_EQ(hybrid1.W(r), spline.W(r)) << "r/h = " << r / h;
        EXPECT_DOUBLE_EQ(hybrid1.dWdr(r), spline.dWdr(r)) << "r/h = " << r / h;
    }
}

TEST(KernelHybrid, weightIsEq27Combination)
{
    const scalar a = 0.15;
    const HybridKernel hybrid(h, a);
    const HyperbolicKernel hyperbolic(h);
    const CubicSplineKernel spline(h);
    EXPECT_EQ(hybrid.splineWeight(), a);
    for (scalar q : {0.0, 0.5, 1.0, 1.5})
    {
        const scalar r = q * h;
        EXPECT_DOUBLE_EQ(hybrid.W(r), a * spline.W(r) + (1 - a) * hyperbolic.W(r));
    }
}

TEST(KernelHybrid, splineWeightOutsideZeroOneIsFatal)
{
    EXPECT_THROW(HybridKernel(h, -0.01), FatalError);
    EXPECT_THROW(HybridKernel(h, 1.5), FatalError);
    EXPECT_NO_THROW(HybridKernel(h, 0.2));
}

TEST(KernelConstruction, nonPositiveSmoothingLengthIsFatal)
{
    EXPECT_THROW(CubicSplineKernel(0), FatalError);
    EXPECT_THROW(WendlandC2Kernel(-1), FatalError);
}

TEST(KernelTable, fewerThanOneIntervalIsFatal)
{
    const CubicSplineKernel spline(h);
    EXPECT_THROW(KernelTable(spline, 0), FatalError);
}

} // namespace
