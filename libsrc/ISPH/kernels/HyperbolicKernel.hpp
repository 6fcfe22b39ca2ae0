#pragma once
// The hyperbolic-shaped kernel of Yang, Liu & Peng (2014) in 2D, used by Hejazi et al. (2023);
// W_H of the hybrid kernel, eq. 27. Its slope at r = 0 is not zero (dW/dr(0) = -6 alpha / h),
// which keeps close particle pairs apart.

#include "ISPH/kernels/Kernel.hpp"

namespace ISPH
{

class HyperbolicKernel final : public Kernel
{
public:
    explicit HyperbolicKernel(scalar h);

    /// q = r/h, alpha = 1/(3 pi h^2):
    /// W = alpha (q^3 - 6 q + 6) for q < 1, alpha (2 - q)^3 for 1 <= q < 2.
    scalar W(scalar r) const override;
    scalar dWdr(scalar r) const override;
    word type() const override { return "hyperbolic"; }

private:
    scalar invH_;
    scalar alpha_;
};

} // namespace ISPH
