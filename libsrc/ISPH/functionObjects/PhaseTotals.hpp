#pragma once
// Function object `phaseTotals`: per phase, the totals over its fluid particles that a
// conservative scheme keeps or exchanges in a known way, per metre of width (2D):
//   mass       sum m                        (kg/m)     conserved
//   momentum   sum m u, sum m w             (kg/s)     changed by gravity and walls only
//   kinetic    sum m |u|^2 / 2              (J/m)
//   potential  sum -m g . r                 (J/m)      relative to the origin
// written to postProcessing/<name>/<startTime>/phaseTotals.dat, one line per execution:
//   functions { energy { type phaseTotals; executeInterval 10; } }

#include "ISPH/functionObjects/FunctionObject.hpp"

namespace ISPH
{

class PhaseTotals final : public FunctionObject
{
public:
    explicit PhaseTotals(const FunctionObjectSetup& setup);

    void execute(const FlowState& state) override;

    /// The totals of one phase: mass, momentum x and z, kinetic, potential energy.
    struct Totals
    {
        scalar mass = 0, momentumX = 0, momentumZ = 0, kinetic = 0, potential = 0;
    };
    static std::vector<Totals> compute(const FlowState& state);

private:
    std::ofstream& file_;
};

} // namespace ISPH
