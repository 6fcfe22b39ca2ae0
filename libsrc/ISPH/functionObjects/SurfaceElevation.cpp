#include "ISPH/functionObjects/SurfaceElevation.hpp"

#include <cmath>
#include <limits>

namespace ISPH
{

namespace
{
const bool registered = FunctionObjectRegistry::add(
    "surfaceElevation",
    [](const FunctionObjectSetup& setup) -> std::unique_ptr<FunctionObject>
    { return std::make_unique<SurfaceElevation>(setup); });
} // namespace

SurfaceElevation::SurfaceElevation(const FunctionObjectSetup& setup)
    : FunctionObject(setup), discretisation_(setup.discretisation),
      gauges_(setup.dict.get<std::vector<scalar>>("x"))
{
    if (gauges_.empty())
    {
        setup.dict.error("x", "give at least one gauge position, e.g. x (0.5 1.5);");
    }
    std::string columns = "time [s]";
    for (const scalar x : gauges_)
    {
        columns +=
            "  z(x=" + formatScalar(x) + ") [m]"; // the height itself, not z less still water
    }
    file_ = &openFile("surfaceElevation.dat",
                      {"surfaceElevation: height z of the free surface at each gauge", columns});
}

scalar SurfaceElevation::elevation(const ParticleSet& particles, scalar x) const
{
    const scalar support = discretisation_.kernel().supportRadius();
    // The fluid particles within the support of the line, and their vertical extent.
    std::vector<std::size_t>& near = near_;
    near.clear();
    scalar top = -std::numeric_limits<scalar>::max();
    scalar bottom = std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid && std::abs(particles.x[i] - x) < support)
        {
            near.push_back(i);
            top = std::max(top, particles.z[i]);
            bottom = std::min(bottom, particles.z[i]);
        }
    }
    if (near.empty())
    {
        return std::numeric_limits<scalar>::quiet_NaN();
    }
    auto fraction = [&](scalar z)
    {
        scalar sum = 0;
        for (const std::size_t j : near)
        {
            const scalar dx = x - particles.x[j];
            const scalar dz = z - particles.z[j];
            const scalar r = std::sqrt(dx * dx + dz * dz);
            if (r < support)
            {
                scalar W, dWdr;
                discretisation_.table().evaluate(r, W, dWdr);
                sum += particles.mass[j] / particles.rho[j] * W;
            }
        }
        return sum;
    };
    const scalar step = 0.25 * discretisation_.dp();
    scalar upper = top + support;
    scalar above = fraction(upper);
    for (scalar z = upper - step; z >= bottom - step; z -= step)
    {
        const scalar below = fraction(z);
        if (below >= 0.5)
        {
            return z + step * (below - 0.5) / std::max(below - above, 1e-300);
        }
        above = below;
    }
    return std::numeric_limits<scalar>::quiet_NaN();
}

void SurfaceElevation::execute(const FlowState& state)
{
    *file_ << state.time;
    for (const scalar x : gauges_)
    {
        *file_ << ' ' << elevation(state.particles, x);
    }
    *file_ << '\n';
}

} // namespace ISPH
