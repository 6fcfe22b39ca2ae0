#include "ISPH/forces/SurfaceTension.hpp"

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/sph/InterfaceColour.hpp"

#include <cmath>

namespace ISPH
{

namespace
{
const bool registered = ParticleModelRegistry::add(
    "surfaceTension",
    [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
    { return std::make_unique<SurfaceTension>(setup.dict, setup.discretisation); });
} // namespace

SurfaceTension::SurfaceTension(const Dictionary& dict, const Discretisation& discretisation)
    : ParticleModel("surfaceTension", addAccelerationHook),
      coefficient_(dict.get<scalar>("coefficient")), h_(discretisation.kernel().h())
{
    if (!(coefficient_ >= 0))
    {
        dict.error("coefficient", "the surface-tension coefficient alpha must not be negative");
    }
}

void SurfaceTension::addAcceleration(StepContext& step, std::vector<scalar>& ax,
                                     std::vector<scalar>& az)
{
    const NeighbourList& list = step.neighbours;
    const ParticleSet& particles = step.particles;
    const std::vector<scalar>& sigma = step.fields.sigma;
    const auto n = static_cast<long>(particles.size());
    for (auto* array : {&gradX_, &gradZ_, &normalX_, &normalZ_, &curvature_})
    {
        array->resize(particles.size());
    }
    computeInterfaceColour(list, particles, colour_);
    auto fluid = [&](long i) { return particles.kind[i] == ParticleKind::fluid; };
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        scalar gx = 0, gz = 0;
        for (int k = list.start[i]; k < list.start[i + 1] && fluid(i); ++k)
        {
            const int j = list.neighbour[k];
            if (fluid(j))
            {
                const scalar c = (colour_[j] - colour_[i]) * list.dWdr[k] / (sigma[j] * list.r[k]);
                gx += c * list.dx[k];
                gz += c * list.dz[k];
            }
        }
        const scalar size = std::sqrt(gx * gx + gz * gz);
        const bool normal = size * h_ > 0.01;
        gradX_[i] = gx;
        gradZ_[i] = gz;
        normalX_[i] = normal ? gx / size : 0.0;
        normalZ_[i] = normal ? gz / size : 0.0;
    }
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        scalar kappa = 0;
        const bool normal = normalX_[i] != 0 || normalZ_[i] != 0;
        for (int k = list.start[i]; k < list.start[i + 1] && normal; ++k)
        {
            const int j = list.neighbour[k];
            if (fluid(j) && (normalX_[j] != 0 || normalZ_[j] != 0))
            {
                kappa += ((normalX_[j] - normalX_[i]) * list.dx[k] +
                          (normalZ_[j] - normalZ_[i]) * list.dz[k]) *
                         list.dWdr[k] / (sigma[j] * list.r[k]);
            }
        }
        curvature_[i] = kappa;
        if (fluid(i))
        {
            ax[i] -= coefficient_ * kappa * gradX_[i] / particles.rho[i];
            az[i] -= coefficient_ * kappa * gradZ_[i] / particles.rho[i];
        }
    }
}

} // namespace ISPH
