#include "ISPH/rheology/PapanastasiouViscosity.hpp"

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/rheology/Papanastasiou.hpp"

#include <cmath>

namespace ISPH
{

namespace
{
template <PapanastasiouViscosity::Law law> bool registerLaw(const char* name)
{
    return ViscosityModelRegistry::add(
        name,
        [](const Dictionary& dict, scalar rho) -> std::unique_ptr<ViscosityModel>
        { return std::make_unique<PapanastasiouViscosity>(dict, rho, law); });
}
const bool bingham = registerLaw<PapanastasiouViscosity::Law::bingham>("BinghamPapanastasiou");
const bool herschelBulkley =
    registerLaw<PapanastasiouViscosity::Law::herschelBulkley>("HerschelBulkleyPapanastasiou");
} // namespace

PapanastasiouViscosity::PapanastasiouViscosity(const Dictionary& phaseDict, scalar rho, Law law)
    : ViscosityModel(phaseDict, rho), law_(law)
{
    if (law == Law::bingham)
    {
        K_ = readCoefficient(phaseDict, "muB");
        n_ = 1;
    }
    else
    {
        K_ = readCoefficient(phaseDict, "K");
        n_ = readCoefficient(phaseDict, "n", true);
    }
    tauY_ = readCoefficient(phaseDict, "tauY");
    m_ = readCoefficient(phaseDict, "m");
    requireBounded(phaseDict, "K gammaDot^(n-1) is unbounded for n = " + formatScalar(n_));
}

word PapanastasiouViscosity::type() const
{
    return law_ == Law::bingham ? "BinghamPapanastasiou" : "HerschelBulkleyPapanastasiou";
}

scalar PapanastasiouViscosity::uncapped(scalar gammaDot) const
{
    // Eq. 40 (n = 1): mu_BP = mu_B + (tau_y / gammaDot) (1 - exp(-m gammaDot)). For n < 1
    // pow(0, n - 1) is infinity: the cap nuMax then applies.
    const scalar powerLaw = n_ == 1 ? K_ : K_ > 0 ? K_ * std::pow(gammaDot, n_ - 1) : 0.0;
    return powerLaw + papanastasiouYieldViscosity(gammaDot, tauY_, m_);
}

scalar PapanastasiouViscosity::uncappedMax() const
{
    return n_ == 1 || K_ == 0 ? K_ + tauY_ * m_ : unbounded;
}

} // namespace ISPH
