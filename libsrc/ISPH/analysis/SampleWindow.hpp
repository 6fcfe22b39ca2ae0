#pragma once
// What the wave post-processors (waveProbes, massTransport) sample: a time range, the wave
// period and an x window, with the command-line options -time A:B, -T, -xmin and -xmax.

#include "ISPH/case/Arguments.hpp"
#include "ISPH/case/TimeRange.hpp"

#include <string>

namespace ISPH
{

struct SampleWindow
{
    TimeRange times;      // -time; unbounded when not given
    scalar period = 0;    // -T (s); 0 when not given
    scalar xMin = -1e300; // -xmin, -xmax (m)
    scalar xMax = 1e300;
};

/// Adds -time (described by `timeHelp`), -T, -xmin and -xmax (both described by `xHelp`).
void addSampleWindowOptions(boost::program_options::options_description& options,
                            const std::string& timeHelp, const std::string& xHelp);

/// The window given on the command line. Throws FatalError for a malformed -time.
SampleWindow readSampleWindow(const Arguments& args);

} // namespace ISPH
