#include "ISPH/kernels/CubicSplineKernel.hpp"

#include <memory>

namespace ISPH
{

namespace
{
const bool registered =
    KernelRegistry::add("cubicSpline",
                        [](const Dictionary&, scalar h) -> std::unique_ptr<Kernel>
                        { return std::make_unique<CubicSplineKernel>(h); });
}

CubicSplineKernel::CubicSplineKernel(scalar h)
    : Kernel(h), invH_(1 / h), alpha_(10 / (7 * pi * h * h))
{
}

scalar CubicSplineKernel::W(scalar r) const
{
    const scalar q = r * invH_;
    if (q < 1)
    {
        return alpha_ * (1 - 1.5 * q * q + 0.75 * q * q * q);
    }
    if (q < 2)
    {
        const scalar s = 2 - q;
        return alpha_ * 0.25 * s * s * s;
    }
    return 0;
}

scalar CubicSplineKernel::dWdr(scalar r) const
{
    // dW/dr = (alpha / h) dW/dq of the formula above.
    const scalar q = r * invH_;
    if (q < 1)
    {
        return alpha_ * invH_ * (-3 * q + 2.25 * q * q);
    }
    if (q < 2)
    {
        const scalar s = 2 - q;
        return -alpha_ * invH_ * 0.75 * s * s;
    }
    return 0;
}

} // namespace ISPH
