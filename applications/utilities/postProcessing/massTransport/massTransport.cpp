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
    auto add = options.add_options();
    add("time", po::value<std::string>(),
        "time folders a:b to choose t_a (the first) and t_b "
        "from; default: all");
    add("T", po::value<scalar>(), "wave period (s); default: constant/waveProperties");
    add("xmin", po::value<scalar>(), "smallest x(t_a) of the particles averaged (m)");
    add("xmax", po::value<scalar>(), "largest x(t_a) of the particles averaged (m)");
    add("dz", po::value<scalar>(), "bin height (m); default: 20 bins");
    const Arguments args(
        argc, argv, "massTransport",
        "Lagrangian mean drift of the fluid particles over a whole number of wave\n"
        "periods, binned by elevation and averaged over an x window.",
        options);
    try
    {
        MassTransportOptions o;
        o.caseDir = args.caseDir();
        const auto& v = args.options();
        if (args.has("time"))
        {
            o.times = parseTimeRange(v["time"].as<std::string>());
        }
        o.period = args.has("T") ? v["T"].as<scalar>() : 0;
        o.xMin = args.has("xmin") ? v["xmin"].as<scalar>() : o.xMin;
        o.xMax = args.has("xmax") ? v["xmax"].as<scalar>() : o.xMax;
        o.dz = args.has("dz") ? v["dz"].as<scalar>() : 0;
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
