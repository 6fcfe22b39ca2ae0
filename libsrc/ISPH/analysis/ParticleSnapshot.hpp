#pragma once
// The particleSnapshot post-processor: a PNG of the particles of a time folder coloured by a
// field, drawn by gnuplot (pngcairo), for a look at a run without ParaView. For each chosen
// time folder it writes postProcessing/particleSnapshot/<time>/<field>.dat (x z value of the
// fluid particles, then a blank line and the x z of the boundary particles, which are drawn
// grey), <field>.gp and <field>.png.
// Fields: phase (the index in transportProperties' phases, named in the key), p (Pa), U (the
// velocity magnitude, m/s), rho (kg/m3), kind (0 fluid, 1 wall, 2 dummy), or any other scalar
// array of particles.vtp (e.g. mu and strainRate when a rheology is on).

#include "ISPH/case/TimeRange.hpp"
#include "ISPH/core/Types.hpp"

#include <string>
#include <vector>

namespace ISPH
{

struct ParticleSnapshotOptions
{
    std::string caseDir = ".";
    std::string field = "phase";
    TimeRange times;         // the time folders; unbounded: the latest only
    bool latestTime = false; // the latest of `times`
    int width = 1600;        // PNG width in pixels
};

struct ParticleSnapshotResult
{
    std::vector<std::string> images; // the PNGs written, in time order
    std::vector<scalar> times;
    std::size_t particles = 0; // in the last image
};

/// Throws FatalError with a clear message when there is no time folder with particles.vtp (in
/// the range), the field is not in a file, or gnuplot is missing or fails.
ParticleSnapshotResult runParticleSnapshot(const ParticleSnapshotOptions& options);

} // namespace ISPH
