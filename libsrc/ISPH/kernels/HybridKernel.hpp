#pragma once
// The hybrid kernel of Hejazi et al. (2023), eq. 27 of Hejazi et al. (2024):
//   W = a W_S + (1 - a) W_H,
// W_S the cubic spline, W_H the hyperbolic kernel, a the `splineWeight` (0 to 0.2 in the paper).
// Dictionary keyword: splineWeight (default 0.1, accepted in [0, 1]).

#include "ISPH/kernels/CubicSplineKernel.hpp"
#include "ISPH/kernels/HyperbolicKernel.hpp"

namespace ISPH
{

class HybridKernel final : public Kernel
{
public:
    /// Throws FatalError unless 0 <= splineWeight <= 1.
    HybridKernel(scalar h, scalar splineWeight);

    scalar W(scalar r) const override;
    scalar dWdr(scalar r) const override;
    word type() const override { return "hybrid"; }

    scalar splineWeight() const { return a_; }

private:
    CubicSplineKernel spline_;
    HyperbolicKernel hyperbolic_;
    scalar a_;
};

} // namespace ISPH
