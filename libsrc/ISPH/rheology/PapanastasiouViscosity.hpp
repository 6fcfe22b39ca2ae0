#pragma once
// The yield-stress fluids of the mud, regularised by Papanastasiou (eq. 34's form):
//
//   BinghamPapanastasiou (the paper's Bingham plastic of eq. 28, regularised: eqs. 34, 40)
//     mu_BP(gammaDot) = mu_B + tau_y (1 - exp(-m gammaDot)) / gammaDot ,
//     coefficients `muB` (plastic viscosity, Pa s, >= 0), `tauY` (yield stress, Pa, >= 0) and
//     `m` (s, >= 0). m = 0 is the Newtonian fluid of viscosity mu_B; as m grows the stress
//     mu_BP gammaDot tends to Bingham's tau_y + mu_B gammaDot for every gammaDot > 0 (the paper:
//     m > 500 s behaves as Bingham). The largest value, at gammaDot = 0, is mu_B + tau_y m.
//
//   HerschelBulkleyPapanastasiou (shear-thinning beyond Bingham, as real muds are)
//     mu_HBP(gammaDot) = K gammaDot^(n-1) + tau_y (1 - exp(-m gammaDot)) / gammaDot ,
//     the stress tau = K gammaDot^n + tau_y (1 - exp(-m gammaDot)); coefficients the
//     consistency `K` (Pa s^n, >= 0), the flow index `n` (> 0; n < 1 shear-thinning),
//     `tauY` and `m`. n = 1 is BinghamPapanastasiou with mu_B = K. The power law is unbounded
//     (as gammaDot -> 0 for n < 1, as gammaDot -> infinity for n > 1), so the cap `nuMax` is
//     then required.
//
// One class: Bingham is the Herschel-Bulkley law with n = 1 and K = mu_B.

#include "ISPH/rheology/ViscosityModel.hpp"

namespace ISPH
{

class PapanastasiouViscosity final : public ViscosityModel
{
public:
    enum class Law
    {
        bingham,        // BinghamPapanastasiou: muB, tauY, m
        herschelBulkley // HerschelBulkleyPapanastasiou: K, n, tauY, m
    };

    PapanastasiouViscosity(const Dictionary& phaseDict, scalar rho, Law law);

    word type() const override;

protected:
    scalar uncapped(scalar gammaDot) const override;
    scalar uncappedMax() const override;

private:
    Law law_;
    scalar K_, n_, tauY_, m_; // K = mu_B and n = 1 for Bingham
};

} // namespace ISPH
