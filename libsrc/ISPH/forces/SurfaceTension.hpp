#pragma once
// Surface tension between the two phases of a case (paper eq. 3, the continuum-surface-force
// form with the colour function), a model of the addAcceleration hook, switched on by
//   corrections { surfaceTension { coefficient 0.072; } }    (alpha, N/m)
// in system/isphSolution; a case without it computes nothing of it:
//   f_s = -alpha kappa grad C ,   kappa = div(grad C / |grad C|) ,
// with C eq. 21's colour (phase 0 is 1, sph/InterfaceColour.hpp), per unit volume, so the
// particle's acceleration is f_s / rho_i. Discretised over the fluid support:
//   grad C_i = sum_j V_j (C_j - C_i) grad W_ij ,  n_i = grad C_i / |grad C_i| ,
//   kappa_i = sum_j V_j (n_j - n_i) . grad W_ij  over the neighbours that have a normal,
// a normal only where |grad C| h > 0.01 (far from the interface grad C is noise). With n the
// inward normal of a drop of phase 0, kappa = -1/R on a circle and the force points into the
// drop: the Laplace pressure jump alpha / R.

#include "ISPH/models/ParticleModel.hpp"

namespace ISPH
{

class SurfaceTension final : public ParticleModel
{
public:
    /// Reads `coefficient` (alpha, N/m, required, >= 0).
    SurfaceTension(const Dictionary& dict, const Discretisation& discretisation);

    void addAcceleration(StepContext& step, std::vector<scalar>& ax,
                         std::vector<scalar>& az) override;

    /// kappa_i (1/m) of the last addAcceleration; 0 where the particle has no normal.
    const std::vector<scalar>& curvature() const { return curvature_; }

private:
    scalar coefficient_;
    scalar h_;
    std::vector<scalar> colour_, gradX_, gradZ_, normalX_, normalZ_, curvature_;
};

} // namespace ISPH
