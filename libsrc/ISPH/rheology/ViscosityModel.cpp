#include "ISPH/rheology/ViscosityModel.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

ViscosityModel::ViscosityModel(const Dictionary& phaseDict, scalar rho)
{
    if (phaseDict.found("nuMax"))
    {
        muCap_ = rho * readCoefficient(phaseDict, "nuMax", true);
    }
}

std::unique_ptr<ViscosityModel> ViscosityModel::New(const Dictionary& phaseDict, scalar rho)
{
    const word type = phaseDict.getOrDefault<word>("viscosityModel", "Newtonian");
    if (!ViscosityModelRegistry::has(type))
    {
        phaseDict.error("viscosityModel",
                        "unknown viscosity model '" + type +
                            "'; valid models are: " + ViscosityModelRegistry::names());
    }
    return ViscosityModelRegistry::create(type, phaseDict.name() + ": keyword 'viscosityModel'",
                                          phaseDict, rho);
}

void ViscosityModel::requireBounded(const Dictionary& phaseDict, const std::string& why) const
{
    if (!(muMax() < unbounded))
    {
        phaseDict.error("viscosityModel", type() + " needs the cap nuMax (m2/s): " + why);
    }
}

scalar readCoefficient(const Dictionary& dict, const std::string& keyword, bool positive)
{
    const scalar value = dict.get<scalar>(keyword);
    if (positive ? !(value > 0) : !(value >= 0))
    {
        dict.error(keyword, positive ? "must be positive, got " + formatScalar(value)
                                     : "must not be negative, got " + formatScalar(value));
    }
    return value;
}

} // namespace ISPH
