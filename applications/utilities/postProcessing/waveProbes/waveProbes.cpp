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
    auto add = options.add_options();
    add("time", po::value<std::string>(),
        "window a:b (s) of steady waves; default: the second "
        "half of the record");
    add("latestTime", "use only the latest start-time folder (the last restart)");
    add("name", po::value<std::string>(),
        "the surfaceElevation function object (its folder "
        "under postProcessing)");
    add("T", po::value<scalar>(),
        "wave period (s); default: constant/waveProperties, else the "
        "median zero-crossing period");
    add("xmin", po::value<scalar>(), "smallest gauge x in the k_i fit (m)");
    add("xmax", po::value<scalar>(), "largest gauge x in the k_i fit (m)");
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
        const auto& v = args.options();
        if (args.has("time"))
        {
            o.window = parseTimeRange(v["time"].as<std::string>());
        }
        o.latestTime = args.has("latestTime");
        o.name = args.has("name") ? v["name"].as<std::string>() : "";
        o.period = args.has("T") ? v["T"].as<scalar>() : 0;
        o.xMin = args.has("xmin") ? v["xmin"].as<scalar>() : o.xMin;
        o.xMax = args.has("xmax") ? v["xmax"].as<scalar>() : o.xMax;
        o.zeroCrossing = args.has("zeroCrossing");
        const WaveProbesResult r = runWaveProbes(o);
        if (args.has("theory"))
        {
            const WaveMudCase input = readWaveMudCase(o.caseDir, {{"T", r.period}});
            const WaveNumberRoot root = dalrympleLiuWaveNumber(input.fluid, r.period);
            std::printf("theory (Dalrymple & Liu 1978): k_i = %.4g 1/m\n", root.k.imag());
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
