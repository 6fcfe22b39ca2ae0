#pragma once
// Fickian particle shifting (Lind et al. 2012, with the velocity-scaled coefficient of Xu et
// al. 2009; beyond the paper), a model of the constrainPositions hook, switched on by
// `corrections { shifting { coefficient 4; maxShift 0.1; } }` in system/isphSolution:
//   dr_i = -D grad C_i with D = min(A h U_max dt, F h^2) (U_max the largest fluid speed) and
//   grad C_i = sum_j V_j (1 + 0.2 (W_ij / W(dp))^4) grad_i W_ij ,
// limited to maxShift * dp. The shift is an explicit diffusion step of the concentration C, and
// like the viscous step it is stable only below a diffusion number: F = `maxDiffusionNumber`.
// Without the bound D grows with the time step (U_max dt is about maxCo dp), and at maxCo 0.25
// with A = 4 (D = 0.77 h^2) the dam break at a/50 drove its bed row into the wall, shot single
// particles out at 6-10 m/s and slowed the surge front by a tenth (README, "Speed"). At the free
// surface (and next to it) only the component tangential to the surface is kept (normal n = -grad C
// / |grad C| of the surface particle). Velocity is carried to the new position by a Taylor
// expansion, u += dr . grad u.

#include "ISPH/models/ParticleModel.hpp"

namespace ISPH
{

class ParticleShifting final : public ParticleModel
{
public:
    /// Reads `coefficient` (A, default 4, >= 0), `maxShift` (default 0.1, in (0, 0.5], in
    /// units of dp) and `maxDiffusionNumber` (F, default 0.35, in (0, 1]).
    ParticleShifting(const Dictionary& dict, const Discretisation& discretisation);

    /// Computes the shift at the positions of the step's neighbour list and adds it to the
    /// particle positions.
    void constrainPositions(StepContext& step) override;

private:
    scalar coefficient_;
    scalar maxShift_;
    scalar maxDiffusionNumber_;
    scalar h_;
    scalar dp_;
    scalar Wdp_;
    std::vector<scalar> shiftX_, shiftZ_;     // the displacement
    std::vector<scalar> normalX_, normalZ_;   // -grad C / |grad C|
    std::vector<scalar> shiftedU_, shiftedW_; // the velocity at the new position
};

} // namespace ISPH
