#include "ISPH/kernels/KernelTable.hpp"

#include "ISPH/core/Error.hpp"

namespace ISPH
{

KernelTable::KernelTable(const Kernel& kernel, int intervals)
    : h_(kernel.h()), support_(kernel.supportRadius()), W0_(kernel.W(0)), type_(kernel.type())
{
    if (intervals < 1)
    {
        throw FatalError("KernelTable: the number of intervals must be >= 1, got " +
                         std::to_string(intervals));
    }
    const scalar delta = support_ / intervals;
    invDelta_ = 1 / delta;
    last_ = static_cast<std::size_t>(intervals) - 1;
    intervals_.resize(static_cast<std::size_t>(intervals));
    for (int i = 0; i < intervals; ++i)
    {
        const scalar r0 = i * delta;
        // The end of the last interval is the support radius itself, where W = dW/dr = 0.
        const scalar r1 = (i + 1 == intervals) ? support_ : (i + 1) * delta;
        Interval& c = intervals_[static_cast<std::size_t>(i)];
        c.W = kernel.W(r0);
        c.dW = kernel.W(r1) - c.W;
        c.dWdr = kernel.dWdr(r0);
        c.ddWdr = kernel.dWdr(r1) - c.dWdr;
    }
}

} // namespace ISPH
