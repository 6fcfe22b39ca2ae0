#include "ISPH/rheology/NewtonianViscosity.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

namespace
{
const bool registered = ViscosityModelRegistry::add(
    "Newtonian",
    [](const Dictionary& dict, scalar rho) -> std::unique_ptr<ViscosityModel>
    { return std::make_unique<NewtonianViscosity>(dict, rho); });
} // namespace

NewtonianViscosity::NewtonianViscosity(const Dictionary& phaseDict, scalar rho)
    : ViscosityModel(phaseDict, rho), mu_(rho * readCoefficient(phaseDict, "nu"))
{
}

} // namespace ISPH
