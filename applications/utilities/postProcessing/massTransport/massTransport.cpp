// massTransport: the Lagrangian mean drift of the mud and water particles over a whole number of
// wave periods, binned by elevation (ISPH/analysis/MassTransport does the work), from a
// particleTracks function object's records when the case has one, else from the time folders.
// Writes postProcessing/massTransport/massTransport.dat.

#include "ISPH/analysis/MassTransport.hpp"
#include "ISPH/case/Arguments.hpp"
#include "ISPH/core/Error.hpp"

#include <iostream>

int main(int argc, char** argv)
{
    using namespace ISPH;
    namespace po = boost::program_options;
    po::options_description options("massTransport");
    addSampleWindowOptions(options,
                           "time folders a:b to choose t_a (the first) and t_b from; default: all",
                           "the particles averaged, at t_a");
    auto add = options.add_options();
    add("dz", po::value<scalar>(), "bin height (m); default: 20 bins");
    add("tracks", po::value<std::string>(),
        "the particleTracks function object to read (its folder under postProcessing); "
        "default: the one in the case, else the time folders");
    add("timeFolders", "read the time folders' particles even when particleTracks exist");
    const Arguments args(
        argc, argv, "massTransport",
        "Lagrangian mean drift of the fluid particles over a whole number of wave\n"
        "periods, binned by elevation and averaged over an x window.",
        options);
    try
    {
        MassTransportOptions o;
        o.caseDir = args.caseDir();
        o.window = readSampleWindow(args);
        o.dz = args.has("dz") ? args.options()["dz"].as<scalar>() : 0;
        o.tracks = args.has("tracks") ? args.options()["tracks"].as<std::string>() : "";
        o.timeFolders = args.has("timeFolders");
        if (o.timeFolders && !o.tracks.empty())
        {
            throw FatalError("give -tracks or -timeFolders, not both");
        }
        const MassTransportProfile p = runMassTransport(o);
        std::cout << "mass transport over " << p.periods << " periods (t = " << p.ta << " to "
                  << p.tb << " s, " << p.source << "), " << p.bins.size() << " bins: " << p.output
                  << "\n";
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
