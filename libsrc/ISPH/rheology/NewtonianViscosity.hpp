#pragma once
// A constant viscosity: `nu` (m2/s, >= 0), mu = rho nu (transportProperties, the default
// viscosityModel).

#include "ISPH/rheology/ViscosityModel.hpp"

namespace ISPH
{

class NewtonianViscosity final : public ViscosityModel
{
public:
    NewtonianViscosity(const Dictionary& phaseDict, scalar rho);

    word type() const override { return "Newtonian"; }
    bool newtonian() const override { return true; }

protected:
    scalar uncapped(scalar) const override { return mu_; }
    scalar uncappedMax() const override { return mu_; }

private:
    scalar mu_;
};

} // namespace ISPH
