#pragma once
// Particles as VTK XML PolyData (<time>/particles.vtp: zlib-compressed binary arrays inline as
// base64, written through the VTK library) and the ParaView collection particles.pvd.

#include "ISPH/particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace ISPH
{

/// An extra per-particle array to write beside the particle state (e.g. a free-surface flag).
struct OutputField
{
    std::string name;
    const std::vector<scalar>* values;
};

/// How a particle file holds its (zlib-compressed) arrays.
enum class ParticleFileEncoding
{
    /// Base64 inside each <DataArray> (format="binary"): the file is XML. The default.
    inlineBase64,
    /// Raw bytes after the XML (<AppendedData encoding="raw">), as the suite wrote before
    /// 2026-12: a quarter smaller, but not XML, and the VTK of ParaView 5.11-5.12.0 (Debian
    /// 12's and Ubuntu 24.04's packages among them) cannot read it since expat 2.6's reparse
    /// deferral ("Error parsing XML in stream ... not well-formed (invalid token)"). Still
    /// read; written only to test that.
    appendedRaw
};

/// Writes the particles to `path` atomically. Points are (x, 0, z) so that ParaView shows
/// the vertical plane; arrays: U (u, 0, w), p, rho, mass, phase, kind, id, patch (Int32),
/// wallNormal, wallDistance, plus `extra`. `time` is stored as the field-data array TimeValue,
/// `timeIndex` (the number of steps the run has taken to `time`, which a restart continues)
/// as TimeIndex, and the patch names as the field-data string array patchNames.
void writeParticles(const std::string& path, const ParticleSet& particles, scalar time,
                    const std::vector<OutputField>& extra = {}, long timeIndex = 0,
                    ParticleFileEncoding encoding = ParticleFileEncoding::inlineBase64);

/// Reads a file written by writeParticles. Throws FatalError naming the file when it is
/// missing, unreadable or lacks an array, and naming the particle id when its patch is outside
/// patchNames. A file without patch and patchNames (written before they existed) reads with
/// patch noPatch everywhere and no patch names. `time`, when given, receives the stored
/// TimeValue (unchanged when the file has none), `timeIndex` the stored TimeIndex (0 when the
/// file has none).
ParticleSet readParticles(const std::string& path, scalar* time = nullptr,
                          long* timeIndex = nullptr);

/// The scalar point-data array `name` of a particle file (one of writeParticles' `extra`
/// arrays), in the file's particle order; empty when the file has none. Throws FatalError like
/// readParticles for a missing or unreadable file, or an array of more than one component.
std::vector<scalar> readParticleArray(const std::string& path, const std::string& name);

/// Rewrites <caseDir>/particles.pvd atomically listing every time folder of the case that
/// holds particles.vtp, in time order.
void writeCollection(const std::string& caseDir);

} // namespace ISPH
