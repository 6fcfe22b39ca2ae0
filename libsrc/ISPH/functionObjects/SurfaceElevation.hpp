#pragma once
// Function object `surfaceElevation`: wave gauges. At each gauge x_g the free-surface height
// is where the kernel-interpolated fluid fraction along the vertical line through x_g,
//   C(z) = sum_j V_j W(|(x_g, z) - r_j|),   V_j = m_j / rho_j   (1 inside the fluid),
// falls through 1/2, searched from the top down in steps of dp/4 and interpolated linearly
// between the two samples around it (as a resistance gauge reads the wetted height; the
// top particle row lies dp/2 below the surface, where C is about 1/2 for a flat surface).
// Written to postProcessing/<name>/<startTime>/surfaceElevation.dat, one column per gauge
// (the height z of the surface, in m; NaN where the line meets no fluid). A gauge closer than
// the support radius to a wall reads low: the wall cuts the sum.
//   functions { gauges { type surfaceElevation; x (0.02 1.98); executeInterval 5; } }

#include "ISPH/functionObjects/FunctionObject.hpp"

namespace ISPH
{

class SurfaceElevation final : public FunctionObject
{
public:
    /// Reads `x` (the gauge positions, a list of scalars, at least one).
    explicit SurfaceElevation(const FunctionObjectSetup& setup);

    void execute(const FlowState& state) override;

    /// The surface height at x (NaN if the vertical line through x meets no fluid).
    scalar elevation(const ParticleSet& particles, scalar x) const;

private:
    const Discretisation& discretisation_;
    std::vector<scalar> gauges_;
    std::ofstream* file_;
    mutable std::vector<std::size_t> near_; // the fluid particles near a gauge's line
};

} // namespace ISPH
