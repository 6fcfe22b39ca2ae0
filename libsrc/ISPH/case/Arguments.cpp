#include "ISPH/case/Arguments.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <omp.h>

namespace ISPH
{

namespace po = boost::program_options;

Arguments::Arguments(int argc, char** argv, const std::string& application,
                     const std::string& purpose, const po::options_description& extra)
{
    po::options_description options("Options");
    options.add_options()("case", po::value<std::string>(&caseDir_)->default_value("."),
                          "case directory")("help", "print this usage and exit");
    options.add(extra);
    const int style =
        po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
    try
    {
        po::store(po::command_line_parser(argc, argv).options(options).style(style).run(),
                  options_);
        po::notify(options_);
    }
    catch (const po::error& error)
    {
        std::cerr << application << ": " << error.what() << "\nTry '" << application
                  << " -help'.\n";
        std::exit(1);
    }
    if (options_.count("help"))
    {
        std::cout << "Usage: " << application << " [OPTIONS]\n" << purpose << "\n\n" << options;
        std::exit(0);
    }
}

void printBanner(const std::string& application, const std::string& caseDir)
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    std::cout
        << "/*---------------------------------------------------------------------------*\\\n"
        << "  ISPH suite: incompressible SPH for waves over fluid mud\n"
        << "  Application : " << application << "\n"
        << "  Case        : " << std::filesystem::absolute(caseDir).lexically_normal().string()
        << "\n"
        << "  Date        : " << date << "\n"
        << "  Threads     : " << omp_get_max_threads() << "\n"
        << "\\*---------------------------------------------------------------------------*/\n"
        << std::endl;
}

} // namespace ISPH
