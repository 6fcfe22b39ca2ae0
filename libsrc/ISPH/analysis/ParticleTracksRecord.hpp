#pragma once
// Reads what the particleTracks function object (functionObjects/ParticleTracks.hpp) writes:
// postProcessing/<name>/<startTime>/particleTracks.dat, rows `time id phase x z` grouped by
// time. The start-time folders (restarts) are joined in time order, a later folder replacing
// the records of the earlier ones at and after its first time. The file is scanned once for
// the record times; a snapshot is read back from its offset on demand, so a long record is not
// held in memory.

#include "ISPH/core/Types.hpp"

#include <cstdint>
#include <ios>
#include <string>
#include <vector>

namespace ISPH
{

/// The recorded particles at one time.
struct TrackSnapshot
{
    scalar time = 0;
    std::vector<label> id;
    std::vector<std::uint8_t> phase;
    std::vector<scalar> x, z;
    std::size_t size() const { return id.size(); }
};

class ParticleTracksRecord
{
public:
    /// Scans postProcessing/<name> (`folder`). Throws FatalError naming the file and line for a
    /// malformed row, and when no start-time folder holds particleTracks.dat.
    explicit ParticleTracksRecord(const std::string& folder);

    const std::string& folder() const { return folder_; }
    /// The record times, increasing.
    const std::vector<scalar>& times() const { return times_; }
    /// The particles recorded at times()[index].
    TrackSnapshot snapshot(std::size_t index) const;

private:
    struct Location
    {
        std::size_t file;
        std::streamoff offset;
    };
    std::string folder_;
    std::vector<std::string> files_;
    std::vector<scalar> times_;
    std::vector<Location> locations_;
};

/// postProcessing/<name> of a case's particleTracks function object: the named one (throws
/// FatalError when it holds no particleTracks.dat), else the one folder that holds
/// particleTracks.dat; "" when there is none. Throws when there are several and no name.
std::string findParticleTracks(const std::string& caseDir, const std::string& name = "");

} // namespace ISPH
