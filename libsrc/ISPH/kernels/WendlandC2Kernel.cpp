#include "ISPH/kernels/WendlandC2Kernel.hpp"

#include <memory>

namespace ISPH
{

namespace
{
const bool registered =
    KernelRegistry::add("WendlandC2",
                        [](const Dictionary&, scalar h) -> std::unique_ptr<Kernel>
                        { return std::make_unique<WendlandC2Kernel>(h); });
}

WendlandC2Kernel::WendlandC2Kernel(scalar h) : Kernel(h), invH_(1 / h), alpha_(7 / (4 * pi * h * h))
{
}

scalar WendlandC2Kernel::W(scalar r) const
{
    const scalar q = r * invH_;
    if (q < 2)
    {
        const scalar s = 1 - 0.5 * q;
        return alpha_ * s * s * s * s * (2 * q + 1);
    }
    return 0;
}

scalar WendlandC2Kernel::dWdr(scalar r) const
{
    // dW/dq = -5 q (1 - q/2)^3, so dW/dr = -5 (alpha / h) q (1 - q/2)^3.
    const scalar q = r * invH_;
    if (q < 2)
    {
        const scalar s = 1 - 0.5 * q;
        return -5 * alpha_ * invH_ * q * s * s * s;
    }
    return 0;
}

} // namespace ISPH
