#pragma once
// The cubic B-spline kernel (Monaghan & Lattanzio 1985) in 2D; W_S of the hybrid kernel, eq. 27.

#include "ISPH/kernels/Kernel.hpp"

namespace ISPH
{

class CubicSplineKernel final : public Kernel
{
public:
    explicit CubicSplineKernel(scalar h);

    /// q = r/h, alpha = 10/(7 pi h^2):
    /// W = alpha (1 - 1.5 q^2 + 0.75 q^3) for q < 1, alpha 0.25 (2 - q)^3 for 1 <= q < 2.
    scalar W(scalar r) const override;
    scalar dWdr(scalar r) const override;
    word type() const override { return "cubicSpline"; }

private:
    scalar invH_;
    scalar alpha_;
};

} // namespace ISPH
