// massTransport: the Lagrangian mean drift of the mud and water particles over a whole number of
// wave periods, binned by elevation (ISPH/analysis/MassTransport does the work). Writes
// postProcessing/massTransport/massTransport.dat.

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
    options.add_options()("dz", po::value<scalar>(), "bin height (m); default: 20 bins");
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
        const MassTransportProfile p = runMassTransport(o);
        std::cout << "mass transport over " << p.periods << " periods (t = " << p.ta << " to "
                  << p.tb << " s), " << p.bins.size() << " bins: " << p.output << "\n";
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
