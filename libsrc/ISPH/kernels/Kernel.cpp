#include "ISPH/kernels/Kernel.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

Kernel::Kernel(scalar h) : h_(h)
{
    if (!(h > 0))
    {
        throw FatalError("Kernel: smoothing length h must be > 0, got " + formatScalar(h));
    }
}

std::unique_ptr<Kernel> Kernel::New(const Dictionary& dict, scalar dp)
{
    const word type = dict.getOrDefault<word>("type", "hybrid");
    if (!KernelRegistry::has(type))
    {
        dict.error("type",
                   "unknown kernel '" + type + "'; valid kernels are: " + KernelRegistry::names());
    }
    const scalar hOverDp = dict.getOrDefault<scalar>("hOverDp", 1.3);
    if (!(hOverDp > 0 && hOverDp <= 5))
    {
        // Above 5 the support spans 10 dp or more: over 300 neighbours per particle.
        dict.error("hOverDp", "must lie in (0, 5], got " + formatScalar(hOverDp));
    }
    if (!(dp > 0))
    {
        throw FatalError(dict.name() + ": particle spacing dp must be > 0, got " +
                         formatScalar(dp));
    }
    return KernelRegistry::create(type, dict.name() + ": keyword 'type'", dict, hOverDp * dp);
}

} // namespace ISPH
