#pragma once
// The Herschel-Bulkley fluid (shear-thinning beyond Bingham, as real muds are) with the
// Papanastasiou regularisation of its yield stress (eq. 34's form):
//   mu_HBP(gammaDot) = K gammaDot^(n-1) + tau_y (1 - exp(-m gammaDot)) / gammaDot ,
// the stress tau = K gammaDot^n + tau_y (1 - exp(-m gammaDot)). Coefficients: the consistency
// `K` (Pa s^n, >= 0), the flow index `n` (> 0; n < 1 shear-thinning, n = 1 is
// BinghamPapanastasiou with mu_B = K), `tauY` (Pa, >= 0), `m` (s, >= 0). The power law is
// unbounded (as gammaDot -> 0 for n < 1, as gammaDot -> infinity for n > 1), so the cap
// `nuMax` is required unless n = 1.

#include "ISPH/rheology/ViscosityModel.hpp"

namespace ISPH
{

class HerschelBulkleyPapanastasiou final : public ViscosityModel
{
public:
    HerschelBulkleyPapanastasiou(const Dictionary& phaseDict, scalar rho);

    word type() const override { return "HerschelBulkleyPapanastasiou"; }

protected:
    scalar uncapped(scalar gammaDot) const override;
    scalar uncappedMax() const override;

private:
    scalar K_, n_, tauY_, m_;
};

} // namespace ISPH
