#pragma once
// Smoothing kernels W(r, h) of 2D SPH, with support radius 2h (Hejazi et al. 2024, section 4).
// A kernel is chosen by name from the `kernel` sub-dictionary of system/isphSchemes:
//   kernel { type hybrid; hOverDp 1.3; splineWeight 0.1; }
// Each model registers itself in its .cpp file (KernelRegistry), so adding a kernel is adding a
// file. The virtual W / dWdr are for set-up and tests; hot loops use a KernelTable.

#include "ISPH/core/Registry.hpp"
#include "ISPH/core/Types.hpp"

#include <memory>

namespace ISPH
{

class Dictionary;

class Kernel
{
public:
    /// `h` is the smoothing length; throws FatalError unless h > 0.
    explicit Kernel(scalar h);
    virtual ~Kernel() = default;

    /// Reads `type` (cubicSpline | hyperbolic | hybrid | WendlandC2; default hybrid) and
    /// `hOverDp` (default 1.3, > 0) from `dict` and builds the kernel with h = hOverDp * dp;
    /// the models read their own further keywords (hybrid: `splineWeight`).
    static std::unique_ptr<Kernel> New(const Dictionary& dict, scalar dp);

    /// Kernel value at distance r >= 0 (zero for r >= 2h).
    virtual scalar W(scalar r) const = 0;
    /// Derivative dW/dr at distance r >= 0; <= 0, zero for r >= 2h.
    virtual scalar dWdr(scalar r) const = 0;
    /// The name the kernel is selected by.
    virtual word type() const = 0;

    scalar h() const { return h_; }
    scalar supportRadius() const { return 2 * h_; }

private:
    scalar h_;
};

/// Factories take the kernel dictionary (for model-specific keywords) and the smoothing length.
using KernelRegistry = Registry<Kernel, const Dictionary&, scalar>;

} // namespace ISPH
