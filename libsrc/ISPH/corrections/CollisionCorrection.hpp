#pragma once
// Particle collision (paper eqs. 13-14, Kruisbrink et al. 2018), a model of the
// correctVelocity hook, switched on by
// `corrections { collision { restitution 0.5; distance 0.75; } }` in system/isphSolution:
// pairs closer than distance * dp that approach each other exchange normal momentum,
//   u_i -= sum_j m_j/(m_i + m_j) (1 + C_R) (u_ij . r_ij) r_ij / r_ij^2 .
// The mass ratio is m_j/(m_i + m_j) by momentum conservation (the paper's m_i is the same for
// equal masses). A boundary neighbour acts as an infinite mass (ratio 1).

#include "ISPH/models/ParticleModel.hpp"

namespace ISPH
{

class CollisionCorrection final : public ParticleModel
{
public:
    /// Reads `restitution` (C_R, default 0.5, in [0, 1]) and `distance` (default 0.75, in
    /// units of dp, > 0).
    CollisionCorrection(const Dictionary& dict, scalar dp);

    void correctVelocity(StepContext& step) override;

private:
    scalar restitution_;
    scalar distance_;
    std::vector<scalar> changeX_, changeZ_; // the velocity change of each particle
};

} // namespace ISPH
