// waveProbes: wave heights at the surfaceElevation gauges and the damping coefficient k_i of
// H = H0 exp(-k_i x) (paper eq. 45); the library does the work (ISPH/analysis/WaveProbesCase).
// Last line: `k_i = 0.1234 1/m (+- 0.0012)`; with -reflection x1,x2[,x3...], the line before it
// gives the reflection coefficient at those gauges: `K_r = 0.052 (H_I = ..., H_R = ...)`.

#include "ISPH/analysis/WaveMudCase.hpp"
#include "ISPH/analysis/WaveProbesCase.hpp"
#include "ISPH/case/Arguments.hpp"
#include "ISPH/core/Error.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

namespace
{

// "8,8.1,8.25" -> {8, 8.1, 8.25}; throws FatalError on anything else.
std::vector<ISPH::scalar> parseScalarList(const std::string& text)
{
    std::vector<ISPH::scalar> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
    {
        std::size_t used = 0;
        try
        {
            values.push_back(std::stod(item, &used));
        }
        catch (const std::exception&)
        {
            used = 0;
        }
        if (used == 0 || item.find_first_not_of(" ", used) != std::string::npos)
        {
            throw ISPH::FatalError(
                "-reflection: expected gauge positions x1,x2[,...] in m, found '" + text + "'");
        }
    }
    return values;
}

} // namespace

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
    add("reflection", po::value<std::string>(),
        "x1,x2[,x3...]: separate the incident and reflected waves at these gauges (Goda & "
        "Suzuki with two, Mansard & Funke with more) and print K_r");
    add("reflectionDamping", po::value<scalar>(),
        "k_i (1/m) of both waves in the -reflection separation (default 0), e.g. the flume's "
        "numerical damping; K_r is then at the gauges' mean x");
    add("depth", po::value<scalar>(),
        "still-water depth (m) for the reflection's wave number; default: "
        "waveProperties' waveMaker { depth }");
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
        if (args.has("reflection"))
        {
            o.reflectionGauges = parseScalarList(args.options()["reflection"].as<std::string>());
        }
        o.reflectionDamping =
            args.has("reflectionDamping") ? args.options()["reflectionDamping"].as<scalar>() : 0;
        o.depth = args.has("depth") ? args.options()["depth"].as<scalar>() : 0;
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
        if (r.reflection)
        {
            std::printf("K_r = %.3f (H_I = %.4g m, H_R = %.4g m, k = %.4g rad/m, t = %g to %g s)\n",
                        r.separation.Kr, r.separation.incidentHeight, r.separation.reflectedHeight,
                        r.separation.k, r.t0, r.t1);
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
