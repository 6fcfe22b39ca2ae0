#include "ISPH/rheology/HerschelBulkleyPapanastasiou.hpp"

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/rheology/Papanastasiou.hpp"

#include <cmath>

namespace ISPH
{

namespace
{
const bool registered = ViscosityModelRegistry::add(
    "HerschelBulkleyPapanastasiou",
    [](const Dictionary& dict, scalar rho) -> std::unique_ptr<ViscosityModel>
    { return std::make_unique<HerschelBulkleyPapanastasiou>(dict, rho); });
} // namespace

HerschelBulkleyPapanastasiou::HerschelBulkleyPapanastasiou(const Dictionary& phaseDict, scalar rho)
    : ViscosityModel(phaseDict, rho), K_(readCoefficient(phaseDict, "K")),
      n_(readCoefficient(phaseDict, "n", true)), tauY_(readCoefficient(phaseDict, "tauY")),
      m_(readCoefficient(phaseDict, "m"))
{
    requireBounded(phaseDict, "K gammaDot^(n-1) is unbounded for n = " + formatScalar(n_));
}

scalar HerschelBulkleyPapanastasiou::uncapped(scalar gammaDot) const
{
    // pow(0, n - 1) is infinity for n < 1: the cap nuMax then applies.
    const scalar powerLaw = K_ > 0 ? K_ * std::pow(gammaDot, n_ - 1) : 0.0;
    return powerLaw + papanastasiouYieldViscosity(gammaDot, tauY_, m_);
}

scalar HerschelBulkleyPapanastasiou::uncappedMax() const
{
    return n_ == 1 || K_ == 0 ? K_ + tauY_ * m_ : unbounded;
}

} // namespace ISPH
