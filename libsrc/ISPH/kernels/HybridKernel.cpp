#include "ISPH/kernels/HybridKernel.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

#include <memory>

namespace ISPH
{

namespace
{
bool validSplineWeight(scalar a)
{
    return a >= 0 && a <= 1;
}

const bool registered = KernelRegistry::add(
    "hybrid",
    [](const Dictionary& dict, scalar h) -> std::unique_ptr<Kernel>
    {
        const scalar a = dict.getOrDefault<scalar>("splineWeight", 0.1);
        if (!validSplineWeight(a))
        {
            dict.error("splineWeight",
                       "must be in [0, 1] (the paper uses 0 to 0.2), got " + formatScalar(a));
        }
        return std::make_unique<HybridKernel>(h, a);
    });
} // namespace

HybridKernel::HybridKernel(scalar h, scalar splineWeight)
    : Kernel(h), spline_(h), hyperbolic_(h), a_(splineWeight)
{
    if (!validSplineWeight(splineWeight))
    {
        throw FatalError("hybrid kernel: splineWeight must be in [0, 1], got " +
                         formatScalar(splineWeight));
    }
}

// Eq. 27, and its derivative term by term.
scalar HybridKernel::W(scalar r) const
{
    return a_ * spline_.W(r) + (1 - a_) * hyperbolic_.W(r);
}

scalar HybridKernel::dWdr(scalar r) const
{
    return a_ * spline_.dWdr(r) + (1 - a_) * hyperbolic_.dWdr(r);
}

} // namespace ISPH
