#include "ISPH/functionObjects/ParticleTracks.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

namespace
{
const bool registered = FunctionObjectRegistry::add(
    "particleTracks",
    [](const FunctionObjectSetup& setup) -> std::unique_ptr<FunctionObject>
    { return std::make_unique<ParticleTracks>(setup); });
} // namespace

ParticleTracks::ParticleTracks(const FunctionObjectSetup& setup)
    : FunctionObject(setup), selected_(setup.phases.size(), false)
{
    const Dictionary& dict = setup.dict;
    if (dict.found("writeInterval"))
    {
        if (dict.found("executeInterval"))
        {
            dict.error("writeInterval", "give writeInterval or executeInterval, not both");
        }
        const int steps = dict.get<int>("writeInterval");
        if (steps < 1)
        {
            dict.error("writeInterval", "must be at least 1 (steps between records)");
        }
        setExecuteInterval(steps);
    }
    if (dict.found("phase") && dict.found("phases"))
    {
        dict.error("phases", "give phase or phases, not both");
    }
    std::vector<word> names;
    if (dict.found("phase"))
    {
        names.push_back(dict.get<word>("phase"));
    }
    else if (dict.found("phases"))
    {
        names = dict.get<std::vector<word>>("phases");
    }
    else
    {
        for (std::size_t p = 0; p < setup.phases.size(); ++p)
        {
            names.push_back(setup.phases[p].name);
        }
    }
    const std::string keyword = dict.found("phase") ? "phase" : "phases";
    for (const word& phase : names)
    {
        selected_[setup.phases.index(phase, dict, keyword)] = true;
    }
    std::string list;
    for (std::size_t p = 0; p < setup.phases.size(); ++p)
    {
        list += (p ? ", " : "") + std::to_string(p) + " = " + setup.phases[p].name +
                (selected_[p] ? "" : " (not recorded)");
    }
    file_ = &openFile("particleTracks.dat",
                      {"particleTracks: positions of the fluid particles every " +
                           std::to_string(executeInterval()) + " steps; phases " + list,
                       "time [s]  id [-]  phase [-]  x [m]  z [m]"});
}

void ParticleTracks::execute(const FlowState& state)
{
    const ParticleSet& particles = state.particles;
    std::ofstream& out = *file_;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid && records(particles.phase[i]))
        {
            out << state.time << ' ' << particles.id[i] << ' ' << int(particles.phase[i]) << ' '
                << particles.x[i] << ' ' << particles.z[i] << '\n';
        }
    }
}

} // namespace ISPH
