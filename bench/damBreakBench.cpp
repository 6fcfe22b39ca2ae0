// Benchmark: the dam-break tutorial at about 20 000 and 80 000 particles, a fixed number of
// steps each; prints particle-steps per second, the stage table and the threads used.
//   damBreakBench [steps]      (default 100 steps; run from anywhere)

#include "ISPH/case/Case.hpp"
#include "ISPH/io/AtomicFile.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/setup/BlockParticles.hpp"
#include "ISPH/solver/IsphSolver.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <unistd.h>

using namespace ISPH;
namespace fs = std::filesystem;

namespace
{

void setEntry(const fs::path& file, const std::string& keyword, const std::string& value)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const std::regex entry("(^|\\n)(\\s*" + keyword + "\\s+)[^;\\n]*;");
    std::ofstream(file) << std::regex_replace(text.str(), entry, "$01$02" + value + ";");
}

void runAt(scalar dp, int steps)
{
    const fs::path dir = fs::temp_directory_path() / ("isphBench_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path source = fs::path(ISPH_SOURCE_DIR) / "tutorials/verification/damBreak";
    for (const char* sub : {"system", "constant"})
    {
        fs::copy(source / sub, dir / sub, fs::copy_options::recursive);
    }
    setEntry(dir / "system/blockParticlesDict", "dp", formatScalar(dp));
    setEntry(dir / "system/controlDict", "progressInterval", "1e9");
    {
        const Case runCase(dir.string());
        const Phases phases(runCase.readDict("constant/transportProperties"));
        const Dictionary dict = runCase.readDict("system/blockParticlesDict");
        BlockParticles builder(dict, phases, runCase.readGravity());
        const ParticleSet particles = builder.generate();
        fs::create_directories(dir / "0");
        writeParticles((dir / "0/particles.vtp").string(), particles, 0);
        writeTextAtomically((dir / "constant/domain").string(),
                            builder.domain().toDictionaryText());
    }
    const Case runCase(dir.string());
    std::ostringstream log;
    IsphSolver solver(runCase, log);
    const scalar dt = 0.1 * dp / std::sqrt(2 * 9.81 * 0.292); // maxCo 0.1 at the impact speed
    for (int s = 0; s < steps; ++s)
    {
        solver.step(dt);
    }
    std::printf("\n== dam break, dp = %g m: %zu particles, %d steps of %.2e s, %d threads\n", dp,
                solver.particles().size(), steps, dt, omp_get_max_threads());
    solver.report().summary(solver.particles().size());
    std::cout << log.str().substr(log.str().find("Run summary"));
    std::printf("    PPE solve share: %.1f%%\n", 100 *
                                                     solver.report().stageSeconds(Stage::ppeSolve) /
                                                     solver.report().wallSeconds());
    fs::remove_all(dir);
}

} // namespace

int main(int argc, char** argv)
{
    const int steps = argc > 1 ? std::atoi(argv[1]) : 100;
    try
    {
        std::cout.setf(std::ios::unitbuf);
        // Column a = 0.146 m wide, 2a high: a/100 gives 20 000 fluid particles, a/200 80 000.
        for (scalar dp : {0.146 / 100, 0.146 / 200})
        {
            runAt(dp, steps);
        }
    }
    catch (const std::exception& error)
    {
        std::cerr << "damBreakBench: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
