#pragma once
// The Wendland C2 kernel (Wendland 1995) in 2D, with support radius 2h.

#include "ISPH/kernels/Kernel.hpp"

namespace ISPH
{

class WendlandC2Kernel final : public Kernel
{
public:
    explicit WendlandC2Kernel(scalar h);

    /// q = r/h, alpha = 7/(4 pi h^2): W = alpha (1 - q/2)^4 (2 q + 1) for q < 2.
    scalar W(scalar r) const override;
    scalar dWdr(scalar r) const override;
    word type() const override { return "WendlandC2"; }

private:
    scalar invH_;
    scalar alpha_;
};

} // namespace ISPH
