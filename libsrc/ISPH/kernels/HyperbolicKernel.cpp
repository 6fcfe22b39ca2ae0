#include "ISPH/kernels/HyperbolicKernel.hpp"

#include <memory>

namespace ISPH
{

namespace
{
const bool registered =
    KernelRegistry::add("hyperbolic",
                        [](const Dictionary&, scalar h) -> std::unique_ptr<Kernel>
                        { return std::make_unique<HyperbolicKernel>(h); });
}

HyperbolicKernel::HyperbolicKernel(scalar h) : Kernel(h), invH_(1 / h), alpha_(1 / (3 * pi * h * h))
{
}

scalar HyperbolicKernel::W(scalar r) const
{
    const scalar q = r * invH_;
    if (q < 1)
    {
        return alpha_ * (q * q * q - 6 * q + 6);
    }
    if (q < 2)
    {
        const scalar s = 2 - q;
        return alpha_ * s * s * s;
    }
    return 0;
}

scalar HyperbolicKernel::dWdr(scalar r) const
{
    // dW/dr = (alpha / h) dW/dq of the formula above.
    const scalar q = r * invH_;
    if (q < 1)
    {
        return alpha_ * invH_ * (3 * q * q - 6);
    }
    if (q < 2)
    {
        const scalar s = 2 - q;
        return -3 * alpha_ * invH_ * s * s;
    }
    return 0;
}

} // namespace ISPH
