#pragma once
// The repulsion of the artificial (dummy) rows (paper section 3.3), as a kinematic
// condition: a fluid particle that comes closer to a wall surface than minWallDistance (or
// crosses it) is put back at that distance and loses its velocity into the wall. The
// pressure's Neumann condition keeps particles off the walls in the mean; this stops the
// odd particle that a violent impact drives through the wall rows. A model of the
// constrainPositions hook that every case with walls has, reading from system/isphSolution
//   minWallDistance 0.25;   // in units of dp, in [0, 0.5)

#include "ISPH/models/ParticleModel.hpp"

namespace ISPH
{

/// Applies the condition to every fluid particle, using the boundary neighbours of the list
/// (built at nearby positions) with the current positions. Returns the number of particles
/// moved.
std::size_t keepOffWalls(const NeighbourList& list, ParticleSet& particles, scalar minDistance);

class WallGuard final : public ParticleModel
{
public:
    /// `solution` is system/isphSolution.
    WallGuard(const Dictionary& solution, scalar dp);

    void constrainPositions(StepContext& step) override;

private:
    scalar minDistance_; // in m
};

} // namespace ISPH
