// waveProbes: wave heights at the surfaceElevation gauges and the damping coefficient k_i of
// H = H0 exp(-k_i x) (paper eq. 45); the library does the work (ISPH/analysis/WaveProbesCase).
// Last line: `k_i = 0.1234 1/m (+- 0.0012)`.

#include "ISPH/analysis/WaveMudCase.hpp"
#include "ISPH/analysis/WaveProbesCase.hpp"
#include "ISPH/case/Arguments.hpp"
#include "ISPH/core/Error.hpp"

#include <cstdio>

int main(int argc, char** argv)
{
    using namespace ISPH;
    namespace po = boost::program_options;
    po::options_description options("waveProbes");
    addSampleWindowOptions(options,
                           "window a:b (s) of steady waves; default: the second half of the record",
                           "the gauges in the k_i fit");
    auto add = options.add_options();
    add("latestTime", "use only the latest start-time folder (the last restart)");
    add("name", po::value<std::string>(),
        "the surfaceElevation function object (its folder "
        "under postProcessing)");
    add("zeroCrossing", "fit the zero-crossing heights (default: the first-harmonic heights)");
    add("theory", "also print the two-layer theory's k_i for the case (waveMudTheory)");
    const Arguments args(
        argc, argv, "waveProbes",
        "Wave heights at the surfaceElevation gauges over a window, the envelope\n"
        "H(x) and k_i from ln H = ln H0 - k_i x; writes postProcessing/waveProbes.",
        options);
    try
    {
        WaveProbesOptions o;
        o.caseDir = args.caseDir();
        o.window = readSampleWindow(args);
        o.latestTime = args.has("latestTime");
        o.name = args.has("name") ? args.options()["name"].as<std::string>() : "";
        o.zeroCrossing = args.has("zeroCrossing");
        const WaveProbesResult r = runWaveProbes(o);
        if (args.has("theory"))
        {
            try
            {
                const WaveMudCase input = readWaveMudCase(o.caseDir, {{"T", r.period}});
                const WaveNumberRoot root = dalrympleLiuWaveNumber(input.fluid, r.period);
                std::printf("theory (Dalrymple & Liu 1978): k_i = %.4g 1/m\n", root.k.imag());
            }
            catch (const FatalError& error)
            {
                std::fprintf(stderr, "waveProbes: no theory for this case: %s\n", error.what());
            }
        }
        std::printf("k_i = %.4g 1/m (+- %.2g)\n", r.fit.ki, r.fit.kiError);
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
