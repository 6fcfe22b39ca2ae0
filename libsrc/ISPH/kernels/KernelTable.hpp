#pragma once
// A kernel tabulated on [0, 2h] for the particle-pair loops: W and dW/dr by linear
// interpolation, no virtual call per pair. Built once from any Kernel.

#include "ISPH/kernels/Kernel.hpp"

#include <algorithm>
#include <vector>

namespace ISPH
{

class KernelTable
{
public:
    /// Samples `kernel` at intervals+1 equally spaced radii on [0, 2h]; throws FatalError
    /// unless intervals >= 1. With 4096 intervals the interpolation error is below 1e-6 of
    /// W(0) for the kernels of this library.
    explicit KernelTable(const Kernel& kernel, int intervals = 4096);

    /// W and dW/dr at distance r >= 0; both zero for r >= 2h.
    void evaluate(scalar r, scalar& W, scalar& dWdr) const
    {
        if (r >= support_)
        {
            W = 0;
            dWdr = 0;
            return;
        }
        const scalar s = r * invDelta_;
        // Rounding may put r just below 2h into the (non-existent) interval past the end.
        const std::size_t i = std::min(static_cast<std::size_t>(s), last_);
        const scalar t = s - static_cast<scalar>(i);
        const Interval& c = intervals_[i];
        W = c.W + t * c.dW;
        dWdr = c.dWdr + t * c.ddWdr;
    }

    /// W(0), the self contribution of a particle.
    scalar W0() const { return W0_; }
    scalar h() const { return h_; }
    scalar supportRadius() const { return support_; }
    /// The type of the tabulated kernel.
    const word& type() const { return type_; }

private:
    /// One interval: values at its start and their increments over it.
    struct Interval
    {
        scalar W, dW, dWdr, ddWdr;
    };

    std::vector<Interval> intervals_;
    std::size_t last_;
    scalar h_;
    scalar support_;
    scalar invDelta_;
    scalar W0_;
    word type_;
};

} // namespace ISPH
