#include "ISPH/functionObjects/Probes.hpp"

#include "ISPH/case/Case.hpp"
#include "ISPH/case/Domain.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace ISPH
{

namespace
{
const bool registered = FunctionObjectRegistry::add(
    "probes",
    [](const FunctionObjectSetup& setup) -> std::unique_ptr<FunctionObject>
    { return std::make_unique<Probes>(setup); });
} // namespace

Probes::Probes(const FunctionObjectSetup& setup)
    : FunctionObject(setup), discretisation_(setup.discretisation),
      points_(setup.dict.get<std::vector<vector>>("points"))
{
    if (points_.empty())
    {
        setup.dict.error("points", "give at least one point, e.g. points ((1 0.1));");
    }
    // A point outside the domain would sample nothing, and always the same nothing.
    if (setup.runCase.exists("constant/domain"))
    {
        const Domain domain = Domain::read(setup.runCase.readDict("constant/domain"));
        for (const vector& r : points_)
        {
            if (!domain.contains(r.x, r.z))
            {
                std::ostringstream message;
                message << "point (" << r.x << " " << r.z
                        << ") lies outside the domain of constant/domain, (" << domain.min.x << " "
                        << domain.min.z << ") to (" << domain.max.x << " " << domain.max.z << ")";
                setup.dict.error("points", message.str());
            }
        }
    }
    std::string columns = "time [s]";
    for (const vector& r : points_)
    {
        const std::string at = "(" + formatScalar(r.x) + " " + formatScalar(r.z) + ")";
        columns += "  U_x" + at + " [m/s]  U_z" + at + " [m/s]  p" + at + " [Pa]";
    }
    file_ = &openFile("probes.dat", {"probes: velocity and pressure at fixed points", columns});
}

Probes::Sample Probes::sample(const ParticleSet& particles, vector r) const
{
    const scalar support = discretisation_.kernel().supportRadius();
    scalar weight = 0, u = 0, w = 0, p = 0;
    for (std::size_t j = 0; j < particles.size(); ++j)
    {
        const scalar dx = r.x - particles.x[j], dz = r.z - particles.z[j];
        if (particles.kind[j] != ParticleKind::fluid || std::abs(dx) >= support ||
            std::abs(dz) >= support)
        {
            continue;
        }
        const scalar distance = std::sqrt(dx * dx + dz * dz);
        if (distance >= support)
        {
            continue;
        }
        scalar W, dWdr;
        discretisation_.table().evaluate(distance, W, dWdr);
        const scalar c = particles.mass[j] / particles.rho[j] * W;
        weight += c;
        u += c * particles.u[j];
        w += c * particles.w[j];
        p += c * particles.p[j];
    }
    if (weight < 0.1)
    {
        const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
        return {nan, nan, nan};
    }
    return {u / weight, w / weight, p / weight};
}

void Probes::execute(const FlowState& state)
{
    *file_ << state.time;
    for (const vector& r : points_)
    {
        const Sample s = sample(state.particles, r);
        *file_ << ' ' << s.u << ' ' << s.w << ' ' << s.p;
    }
    *file_ << '\n';
}

} // namespace ISPH
