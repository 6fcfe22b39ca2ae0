#include "ISPH/corrections/CollisionCorrection.hpp"

#include "ISPH/corrections/PairwiseVelocityChange.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

namespace
{
const bool registered = ParticleModelRegistry::add(
    "collision",
    [](const ModelSetup& setup) -> std::unique_ptr<ParticleModel>
    { return std::make_unique<CollisionCorrection>(setup.dict, setup.discretisation.dp()); });
} // namespace

CollisionCorrection::CollisionCorrection(const Dictionary& dict, scalar dp)
    : ParticleModel("collision", correctVelocityHook),
      restitution_(dict.getOrDefault<scalar>("restitution", 0.5)),
      distance_(dict.getOrDefault<scalar>("distance", 0.75) * dp)
{
    if (!(restitution_ >= 0 && restitution_ <= 1))
    {
        dict.error("restitution", "C_R of eq. 13 must lie in [0, 1] (0 inelastic, 1 elastic)");
    }
    if (!(distance_ > 0))
    {
        dict.error("distance", "the collision distance (in units of dp) must be positive");
    }
}

void CollisionCorrection::correctVelocity(StepContext& step)
{
    const NeighbourList& list = step.neighbours;
    const ParticleSet& particles = step.particles;
    applyPairwiseVelocityChange(
        step, 1.0, changeX_, changeZ_,
        [&](std::size_t i, int k, scalar* change)
        {
            if (list.r[k] >= distance_ || list.r[k] <= 0)
            {
                return;
            }
            const int j = list.neighbour[k];
            const scalar approach = (particles.u[i] - particles.u[j]) * list.dx[k] +
                                    (particles.w[i] - particles.w[j]) * list.dz[k];
            if (approach >= 0)
            {
                return;
            }
            const scalar ratio = particles.kind[j] == ParticleKind::fluid
                                     ? particles.mass[j] / (particles.mass[i] + particles.mass[j])
                                     : 1.0;
            const scalar c = ratio * (1 + restitution_) * approach / (list.r[k] * list.r[k]);
            change[0] -= c * list.dx[k];
            change[1] -= c * list.dz[k];
        });
}

} // namespace ISPH
