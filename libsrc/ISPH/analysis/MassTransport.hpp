#pragma once
// Mass transport: the Lagrangian mean drift of the fluid particles, u_L = (x(t_b) - x(t_a)) /
// (t_b - t_a) over a whole number N of wave periods (t_b - t_a = N T), binned by the particles'
// mean elevation (z(t_a) + z(t_b)) / 2 and averaged over the particles whose x(t_a) lies in an x
// window; per phase and for all phases. The particles are matched by their stable id, in the
// records of a particleTracks function object (postProcessing/<name>/<startTime>/
// particleTracks.dat, analysis/ParticleTracksRecord.hpp) when the case has one, else in the
// time folders' particles.vtp. (A periodic wrap between t_a and t_b is not undone: use it on
// flumes.)

#include "ISPH/analysis/SampleWindow.hpp"
#include "ISPH/core/Types.hpp"

#include <string>
#include <vector>

namespace ISPH
{

struct MassTransportOptions
{
    std::string caseDir = ".";
    SampleWindow window;      // time folders to choose t_a and t_b from (default: all); period 0:
                              // waveProperties' waveMaker { period }; the window of x(t_a)
    scalar dz = 0;            // bin height; 0: 20 bins over the particles' elevations
    std::string tracks;       // particleTracks function object; empty: the one in the case, if any
    bool timeFolders = false; // read the time folders even when particleTracks exist
};

struct DriftBin
{
    scalar z = 0;              // mean elevation of the bin's particles; centre if empty (m)
    std::vector<scalar> drift; // per phase, then all phases (m/s); NaN for an empty bin
    std::vector<long> count;   // particles in the bin, same order
};

struct MassTransportProfile
{
    scalar ta = 0, tb = 0;
    int periods = 0;
    std::vector<std::string> phaseNames; // from transportProperties, else phase0, phase1, ...
    std::vector<DriftBin> bins;
    std::string source; // what was read: "time folders" or postProcessing/<name> (particleTracks)
    std::string output; // the profile file written
    bool plotted = false;
};

/// The two time folders: t_a the first in `times`, t_b the latest whose distance from t_a is
/// within 2 % of a period from a whole number N >= 1 of periods (the largest such N). Throws
/// FatalError when no such pair exists.
void chooseWholePeriods(const std::vector<scalar>& times, scalar period, std::size_t& a,
                        std::size_t& b, int& periods);

/// Computes the profile and writes postProcessing/massTransport/massTransport.dat (and a
/// gnuplot script, with its PNG when gnuplot is on PATH). Throws FatalError with a clear
/// message when the records (tracks or time folders), the period or the particles in the window
/// are missing.
MassTransportProfile runMassTransport(const MassTransportOptions& options);

} // namespace ISPH
