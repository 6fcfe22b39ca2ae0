#include "ISPH/functionObjects/StillStateErrors.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

#include <cmath>
#include <limits>

namespace ISPH
{

namespace
{
const bool registered = FunctionObjectRegistry::add(
    "stillStateErrors",
    [](const FunctionObjectSetup& setup) -> std::unique_ptr<FunctionObject>
    { return std::make_unique<StillStateErrors>(setup); });

std::vector<std::string> header(const Phases& phases)
{
    std::string columns = "time [s]  surfaceRms [m]  interfaceRms [m]  allRms [m]";
    for (std::size_t p = 0; p < phases.size(); ++p)
    {
        columns += "  " + phases[p].name + ":densityRms [%]";
    }
    columns += "  bedPressure [%]";
    return {"stillStateErrors: drift of a layered fluid from its still state (paper eq. 44, "
            "Table 1)",
            columns};
}
} // namespace

StillStateErrors::StillStateErrors(const FunctionObjectSetup& setup)
    : FunctionObject(setup), surfaceLevel_(setup.dict.get<scalar>("surfaceLevel")),
      interfaceLevel_(setup.dict.get<scalar>("interfaceLevel")), dp_(setup.discretisation.dp()),
      file_(openFile("stillStateErrors.dat", header(setup.phases)))
{
    if (!(interfaceLevel_ < surfaceLevel_))
    {
        setup.dict.error("interfaceLevel", "the interface must lie below surfaceLevel");
    }
}

void StillStateErrors::selectRows(const FlowState& state)
{
    const ParticleSet& particles = state.particles;
    scalar bottom = std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid)
        {
            bottom = std::min(bottom, particles.z[i]);
        }
    }
    const scalar surfaceRow = surfaceLevel_ - 0.5 * dp_;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        const scalar z = particles.z[i];
        if (std::abs(z - surfaceRow) < 0.5 * dp_)
        {
            surfaceStill_[particles.id[i]] = surfaceRow;
            upperPhase_ = particles.phase[i];
        }
        else if (std::abs(z - interfaceLevel_) < dp_)
        {
            interfaceStill_[particles.id[i]] =
                interfaceLevel_ + (z > interfaceLevel_ ? 0.5 : -0.5) * dp_;
        }
        if (z < bottom + 0.5 * dp_)
        {
            bed_.insert(particles.id[i]);
            lowerPhase_ = particles.phase[i];
        }
    }
    selected_ = true;
}

StillStateErrors::Errors StillStateErrors::compute(const FlowState& state)
{
    if (!selected_)
    {
        selectRows(state);
    }
    const ParticleSet& particles = state.particles;
    const scalar g = std::abs(state.g.z);
    const scalar rhoUpper = state.phases[upperPhase_].rho;
    const scalar rhoLower = state.phases[lowerPhase_].rho;
    Errors errors;
    errors.densityRms.assign(state.phases.size(), 0.0);
    std::vector<std::size_t> phaseCount(state.phases.size(), 0);
    scalar surfaceSum = 0, interfaceSum = 0, bedSum = 0;
    std::size_t surfaceCount = 0, interfaceCount = 0, bedCount = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        if (!state.fields.freeSurface[i]) // the surface's support is cut: sigma is not rho/m
        {
            const scalar rho0 = state.phases[particles.phase[i]].rho;
            const scalar densityError = (particles.rho[i] - rho0) / rho0;
            errors.densityRms[particles.phase[i]] += densityError * densityError;
            ++phaseCount[particles.phase[i]];
        }
        const label id = particles.id[i];
        if (const auto s = surfaceStill_.find(id); s != surfaceStill_.end())
        {
            surfaceSum += (particles.z[i] - s->second) * (particles.z[i] - s->second);
            ++surfaceCount;
        }
        if (const auto s = interfaceStill_.find(id); s != interfaceStill_.end())
        {
            interfaceSum += (particles.z[i] - s->second) * (particles.z[i] - s->second);
            ++interfaceCount;
        }
        if (bed_.count(id))
        {
            const scalar hydrostatic = rhoUpper * g * (surfaceLevel_ - interfaceLevel_) +
                                       rhoLower * g * (interfaceLevel_ - particles.z[i]);
            bedSum += (particles.p[i] - hydrostatic) / hydrostatic;
            ++bedCount;
        }
    }
    auto rms = [](scalar sum, std::size_t count)
    { return count ? std::sqrt(sum / static_cast<scalar>(count)) : 0.0; };
    errors.surfaceRms = rms(surfaceSum, surfaceCount);
    errors.interfaceRms = rms(interfaceSum, interfaceCount);
    errors.allRms = rms(surfaceSum + interfaceSum, surfaceCount + interfaceCount);
    for (std::size_t p = 0; p < phaseCount.size(); ++p)
    {
        errors.densityRms[p] = 100 * rms(errors.densityRms[p], phaseCount[p]);
    }
    errors.bedPressure = bedCount ? 100 * bedSum / static_cast<scalar>(bedCount) : 0.0;
    return errors;
}

void StillStateErrors::execute(const FlowState& state)
{
    const Errors errors = compute(state);
    file_ << state.time << ' ' << errors.surfaceRms << ' ' << errors.interfaceRms << ' '
          << errors.allRms;
    for (const scalar density : errors.densityRms)
    {
        file_ << ' ' << density;
    }
    file_ << ' ' << errors.bedPressure << '\n';
}

} // namespace ISPH
