#pragma once
// XSPH velocity correction (Monaghan 2005; paper section 2, after eq. 12), a model of the
// correctVelocity hook, switched on by `corrections { XSPH { coefficient 0.05; } }` in
// system/isphSolution:
//   u_i += eps sum_j (m_j / rho_ij) (u_j - u_i) W_ij over fluid neighbours,
// with rho_ij = (rho_i + rho_j)/2; it conserves linear and angular momentum.

#include "ISPH/models/ParticleModel.hpp"

namespace ISPH
{

class XSPHCorrection final : public ParticleModel
{
public:
    /// Reads `coefficient` (eps, default 0.05, in [0, 1]).
    explicit XSPHCorrection(const Dictionary& dict);

    void correctVelocity(StepContext& step) override;

private:
    scalar coefficient_;
    std::vector<scalar> changeX_, changeZ_; // sum_j (m_j / rho_ij) (u_j - u_i) W_ij
};

} // namespace ISPH
