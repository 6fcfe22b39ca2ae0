// particleSnapshot: a PNG of the particles of a time folder coloured by a field (phase, p, U,
// rho, kind or a scalar array of particles.vtp), drawn with gnuplot; the library does the work
// (ISPH/analysis/ParticleSnapshot). One line of output: the PNG written.

#include "ISPH/analysis/ParticleSnapshot.hpp"
#include "ISPH/case/Arguments.hpp"
#include "ISPH/core/Error.hpp"

#include <cstdio>

int main(int argc, char** argv)
{
    using namespace ISPH;
    namespace po = boost::program_options;
    po::options_description options("particleSnapshot");
    auto add = options.add_options();
    add("field", po::value<std::string>(),
        "colour by: phase (default), p, U (magnitude), rho, kind, or a scalar array of "
        "particles.vtp (mu, strainRate, ...)");
    add("time", po::value<std::string>(), "time folders a:b (or one time a); default: the latest");
    add("latestTime", "only the latest time folder (of -time's, when given)");
    add("width", po::value<int>(), "PNG width in pixels (default 1600)");
    const Arguments args(argc, argv, "particleSnapshot",
                         "A PNG of the particles of the chosen time folders coloured by a field\n"
                         "(gnuplot); writes postProcessing/particleSnapshot/<time>/<field>.png.",
                         options);
    try
    {
        ParticleSnapshotOptions o;
        o.caseDir = args.caseDir();
        const auto& v = args.options();
        o.field = args.has("field") ? v["field"].as<std::string>() : o.field;
        if (args.has("time"))
        {
            o.times = parseTimeRange(v["time"].as<std::string>());
        }
        o.latestTime = args.has("latestTime");
        o.width = args.has("width") ? v["width"].as<int>() : o.width;
        if (o.width < 300 || o.width > 10000)
        {
            throw FatalError("-width: give 300 to 10000 pixels");
        }
        const ParticleSnapshotResult r = runParticleSnapshot(o);
        if (r.images.size() == 1)
        {
            std::printf("particleSnapshot: %s (t = %g s, %zu particles, coloured by %s)\n",
                        r.images.front().c_str(), r.times.front(), r.particles, o.field.c_str());
        }
        else
        {
            std::printf("particleSnapshot: %zu PNGs coloured by %s, t = %g to %g s, in "
                        "postProcessing/particleSnapshot\n",
                        r.images.size(), o.field.c_str(), r.times.front(), r.times.back());
        }
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
