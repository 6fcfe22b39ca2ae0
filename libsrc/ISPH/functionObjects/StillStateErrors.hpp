#pragma once
// Function object `stillStateErrors`: how far a layered fluid at rest (water over mud, paper
// section 6.2 and Table 1) drifts from its still state, one line per execution in
// postProcessing/<name>/<startTime>/stillStateErrors.dat:
//   surface RMS     RMS over the particles of the free-surface row of z - z_still (eq. 44),
//                   z_still = surfaceLevel - dp/2
//   interface RMS   the same over the two rows next to the interface, z_still =
//                   interfaceLevel + dp/2 above it and - dp/2 below it
//   all RMS         the same over both sets together (Table 1's "All")
//   density error   per phase, RMS of (rho - rho_phase) / rho_phase over the particles off
//                   the free surface (whose support is cut), in percent
//   bed pressure    the mean relative error of the pressure of the bottom fluid row against the
//                   layered hydrostatic pressure rho_upper g (surfaceLevel - interfaceLevel) +
//                   rho_lower g (interfaceLevel - z), in percent
// The rows are the particles that lie in them at the first execution (by particle id), so the
// particles are followed as they move. The phase above the interface is the phase of the
// surface row, the one below it the phase of the bottom row.
//   functions { still { type stillStateErrors; surfaceLevel 0.2; interfaceLevel 0.1;
//                       executeInterval 100; } }

#include "ISPH/functionObjects/FunctionObject.hpp"

#include <unordered_map>
#include <unordered_set>

namespace ISPH
{

class StillStateErrors final : public FunctionObject
{
public:
    explicit StillStateErrors(const FunctionObjectSetup& setup);

    void execute(const FlowState& state) override;

    struct Errors
    {
        scalar surfaceRms = 0, interfaceRms = 0, allRms = 0, bedPressure = 0;
        std::vector<scalar> densityRms; // per phase, percent
    };
    Errors compute(const FlowState& state);

private:
    /// Picks the rows at the first execution: id -> still height.
    void selectRows(const FlowState& state);

    scalar surfaceLevel_, interfaceLevel_, dp_;
    std::unordered_map<label, scalar> surfaceStill_, interfaceStill_;
    std::unordered_set<label> bed_; // the bottom row
    std::size_t upperPhase_ = 0, lowerPhase_ = 0;
    bool selected_ = false;
    std::ofstream& file_;
};

} // namespace ISPH
