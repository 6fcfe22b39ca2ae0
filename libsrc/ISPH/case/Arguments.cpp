#include "ISPH/case/Arguments.hpp"
#include "ISPH/BuildId.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <omp.h>
#include <unistd.h>

namespace ISPH
{

namespace po = boost::program_options;

Arguments::Arguments(int argc, char** argv, const std::string& application,
                     const std::string& purpose, const po::options_description& extra,
                     const std::vector<std::string>& positional)
{
    po::options_description options("Options");
    options.add_options()("case", po::value<std::string>(&caseDir_)->default_value("."),
                          "case directory")("help", "print this usage and exit");
    options.add(extra);
    po::options_description words;
    po::positional_options_description order;
    std::string usage;
    for (const std::string& name : positional)
    {
        words.add_options()(name.c_str(), po::value<std::string>());
        order.add(name.c_str(), 1);
        usage += " <" + name + ">";
    }
    po::options_description all;
    all.add(options).add(words);
    const int style =
        po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
    const auto fail = [&](const std::string& message)
    {
        std::cerr << application << ": " << message << "\nTry '" << application << " -help'.\n";
        std::exit(1);
    };
    try
    {
        po::store(
            po::command_line_parser(argc, argv).options(all).positional(order).style(style).run(),
            options_);
        po::notify(options_);
    }
    catch (const po::too_many_positional_options_error&)
    {
        fail(positional.empty() ? "unexpected argument: " + application + " takes options only"
                                : "unexpected argument after" + usage);
    }
    catch (const po::error& error)
    {
        fail(error.what());
    }
    if (options_.count("help"))
    {
        std::cout << "Usage: " << application << usage << " [OPTIONS]\n"
                  << purpose << "\n\n"
                  << options;
        std::exit(0);
    }
    for (const std::string& name : positional)
    {
        if (!options_.count(name))
        {
            fail("missing argument <" + name + ">");
        }
    }
    if (caseDir_.empty())
    {
        fail("option -case: the case directory must not be empty");
    }
}

void printBanner(const std::string& application, const std::string& caseDir)
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    char host[256] = "unknown";
    ::gethostname(host, sizeof host - 1);
    std::cout
        << "/*---------------------------------------------------------------------------*\\\n"
        << "  ISPH suite: incompressible SPH for waves over fluid mud\n"
        << "  Application : " << application << "\n"
        << "  Case        : " << std::filesystem::absolute(caseDir).lexically_normal().string()
        << "\n"
        << "  Build       : " << ISPH_BUILD << "\n"
        << "  Date        : " << date << "\n"
        << "  Host        : " << host << "\n"
        << "  PID         : " << ::getpid() << "\n"
        << "  Threads     : " << omp_get_max_threads() << "\n"
        << "\\*---------------------------------------------------------------------------*/\n"
        << std::endl;
}

} // namespace ISPH
