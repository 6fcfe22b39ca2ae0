#pragma once
// The Bingham plastic of eq. 28 regularised by Papanastasiou (eqs. 34 and 40):
//   mu_BP(gammaDot) = mu_B + tau_y (1 - exp(-m gammaDot)) / gammaDot ,
// with the plastic viscosity `muB` (Pa s, >= 0), the yield stress `tauY` (Pa, >= 0) and the
// exponent `m` (s, >= 0). m = 0 is the Newtonian fluid of viscosity mu_B; as m grows the
// stress mu_BP gammaDot tends to Bingham's tau_y + mu_B gammaDot for every gammaDot > 0 (the
// paper: m > 500 s behaves as Bingham). The largest value, at gammaDot = 0, is mu_B + tau_y m.

#include "ISPH/rheology/ViscosityModel.hpp"

namespace ISPH
{

class BinghamPapanastasiou final : public ViscosityModel
{
public:
    BinghamPapanastasiou(const Dictionary& phaseDict, scalar rho);

    word type() const override { return "BinghamPapanastasiou"; }

protected:
    scalar uncapped(scalar gammaDot) const override;
    scalar uncappedMax() const override { return muB_ + tauY_ * m_; }

private:
    scalar muB_, tauY_, m_;
};

} // namespace ISPH
