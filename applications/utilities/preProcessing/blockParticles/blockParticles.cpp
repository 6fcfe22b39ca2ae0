// blockParticles: builds the initial particles of a case from system/blockParticlesDict and
// writes them to 0/particles.vtp, particles.pvd and constant/domain.

#include "ISPH/setup/BlockParticles.hpp"
#include "ISPH/case/Arguments.hpp"
#include "ISPH/case/Case.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/AtomicFile.hpp"
#include "ISPH/io/ParticleIO.hpp"

#include <filesystem>
#include <iostream>

int main(int argc, char** argv)
{
    using namespace ISPH;
    const Arguments args(argc, argv, "blockParticles",
                         "Builds the initial particles of a case from system/blockParticlesDict.");
    try
    {
        printBanner("blockParticles", args.caseDir());
        const Case runCase(args.caseDir());
        const Dictionary transport = runCase.readDict("constant/transportProperties");
        const Phases phases(transport);
        const Dictionary dict = runCase.readDict("system/blockParticlesDict");
        BlockParticles builder(dict, phases, runCase.readGravity());
        const ParticleSet particles = builder.generate();
        dict.reportUnused(std::cerr);

        const std::string startName = runCase.timeName(runCase.time().startTime);
        std::filesystem::create_directories(runCase.path(startName));
        std::filesystem::create_directories(runCase.path("constant"));
        writeParticles(runCase.path(startName + "/particles.vtp"), particles,
                       runCase.time().startTime);
        writeTextAtomically(runCase.path("constant/domain"), builder.domain().toDictionaryText());
        writeCollection(args.caseDir());
        builder.printSummary(particles, std::cout);
        std::cout << "Wrote " << runCase.path(startName + "/particles.vtp") << ", "
                  << runCase.path("constant/domain") << "\n\nEnd\n";
    }
    catch (const std::exception& error)
    {
        printFatalError(error);
        return 1;
    }
    return 0;
}
