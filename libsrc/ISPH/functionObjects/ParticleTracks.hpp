#pragma once
// Function object `particleTracks`: the positions of the fluid particles of chosen phases every
// N steps, for Lagrangian post-processing (massTransport). One text file,
// postProcessing/<name>/<startTime>/particleTracks.dat: a header naming the phases and the
// columns, then one row per particle and record,
//   time [s]  id [-]  phase [-]  x [m]  z [m]
// the rows of one record together, in the particles' storage order (id is the particle's
// stable identifier, phase its index in transportProperties' `phases`). A restart writes a new
// start-time folder; readers join the folders, the later one winning from its first time on.
//   functions
//   {
//       mudTracks { type particleTracks; phase mud; writeInterval 20; }
//   }
// Keywords: `phase` (one phase name) or `phases` (a list), default every phase;
// `writeInterval` (steps between records, default 1; executeInterval is accepted instead).

#include "ISPH/functionObjects/FunctionObject.hpp"

namespace ISPH
{

class ParticleTracks final : public FunctionObject
{
public:
    explicit ParticleTracks(const FunctionObjectSetup& setup);

    void execute(const FlowState& state) override;

    /// Whether phase index p is recorded.
    bool records(std::size_t p) const { return p < selected_.size() && selected_[p]; }

private:
    std::vector<bool> selected_;
    std::ofstream* file_;
};

} // namespace ISPH
