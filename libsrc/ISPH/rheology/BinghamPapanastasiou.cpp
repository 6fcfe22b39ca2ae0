#include "ISPH/rheology/BinghamPapanastasiou.hpp"

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/rheology/Papanastasiou.hpp"

namespace ISPH
{

namespace
{
const bool registered = ViscosityModelRegistry::add(
    "BinghamPapanastasiou",
    [](const Dictionary& dict, scalar rho) -> std::unique_ptr<ViscosityModel>
    { return std::make_unique<BinghamPapanastasiou>(dict, rho); });
} // namespace

BinghamPapanastasiou::BinghamPapanastasiou(const Dictionary& phaseDict, scalar rho)
    : ViscosityModel(phaseDict, rho), muB_(readCoefficient(phaseDict, "muB")),
      tauY_(readCoefficient(phaseDict, "tauY")), m_(readCoefficient(phaseDict, "m"))
{
}

scalar BinghamPapanastasiou::uncapped(scalar gammaDot) const
{
    // Eq. 40: mu_BP = mu_B + (tau_y / gammaDot) (1 - exp(-m gammaDot)).
    return muB_ + papanastasiouYieldViscosity(gammaDot, tauY_, m_);
}

} // namespace ISPH
