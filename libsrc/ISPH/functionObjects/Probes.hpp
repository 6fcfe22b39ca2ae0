#pragma once
// Function object `probes`: velocity and pressure at fixed points, interpolated from the
// fluid particles with the Shepard-normalised kernel sum
//   f(r) = sum_j V_j f_j W(|r - r_j|) / sum_j V_j W(|r - r_j|) ,   V_j = m_j / rho_j ,
// (exact for a constant field; first order otherwise). A point whose support holds less than
// a tenth of a full support of fluid (sum_j V_j W < 0.1) reads NaN: it lies in the air or in a
// wall. Written to postProcessing/<name>/<startTime>/probes.dat, three columns per point
// (U_x, U_z in m/s, p in Pa):
//   functions { probes { type probes; points ((1 0.1) (2 0.15)); executeInterval 10; } }

#include "ISPH/functionObjects/FunctionObject.hpp"

namespace ISPH
{

class Probes final : public FunctionObject
{
public:
    /// Reads `points` (a list of (x z) vectors, at least one).
    explicit Probes(const FunctionObjectSetup& setup);

    void execute(const FlowState& state) override;

    struct Sample
    {
        scalar u, w, p; // NaN where the point holds no fluid
    };
    /// The interpolated velocity and pressure at r.
    Sample sample(const ParticleSet& particles, vector r) const;

private:
    const Discretisation& discretisation_;
    std::vector<vector> points_;
    std::ofstream* file_;
};

} // namespace ISPH
