#include "ISPH/functionObjects/PhaseTotals.hpp"

namespace ISPH
{

namespace
{
const bool registered = FunctionObjectRegistry::add(
    "phaseTotals",
    [](const FunctionObjectSetup& setup) -> std::unique_ptr<FunctionObject>
    { return std::make_unique<PhaseTotals>(setup); });

std::vector<std::string> header(const Phases& phases)
{
    std::string columns = "time [s]";
    for (std::size_t p = 0; p < phases.size(); ++p)
    {
        const std::string& name = phases[p].name;
        columns += "  " + name + ":mass [kg/m]  " + name + ":momentumX [kg/s]  " + name +
                   ":momentumZ [kg/s]  " + name + ":kinetic [J/m]  " + name + ":potential [J/m]";
    }
    return {"phaseTotals: totals over the fluid particles of each phase, per metre of width",
            columns};
}
} // namespace

PhaseTotals::PhaseTotals(const FunctionObjectSetup& setup)
    : FunctionObject(setup), file_(openFile("phaseTotals.dat", header(setup.phases)))
{
}

std::vector<PhaseTotals::Totals> PhaseTotals::compute(const FlowState& state)
{
    const ParticleSet& particles = state.particles;
    std::vector<Totals> totals(state.phases.size());
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        Totals& sum = totals[particles.phase[i]];
        const scalar m = particles.mass[i];
        sum.mass += m;
        sum.momentumX += m * particles.u[i];
        sum.momentumZ += m * particles.w[i];
        sum.kinetic +=
            0.5 * m * (particles.u[i] * particles.u[i] + particles.w[i] * particles.w[i]);
        sum.potential -= m * (state.g.x * particles.x[i] + state.g.z * particles.z[i]);
    }
    return totals;
}

void PhaseTotals::execute(const FlowState& state)
{
    file_ << state.time;
    for (const Totals& sum : compute(state))
    {
        file_ << ' ' << sum.mass << ' ' << sum.momentumX << ' ' << sum.momentumZ << ' '
              << sum.kinetic << ' ' << sum.potential;
    }
    file_ << '\n';
}

} // namespace ISPH
