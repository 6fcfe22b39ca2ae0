#include "ISPH/waves/WaveModels.hpp"

#include "ISPH/case/Case.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/waves/PistonWaveMaker.hpp"
#include "ISPH/waves/WaveAbsorber.hpp"

#include <ostream>

namespace ISPH
{

void addWaveModels(const Case& runCase, const ParticleSet& particles, scalar g,
                   ParticleModels& models, std::ostream& log, std::ostream& warnings)
{
    const std::string file = "constant/waveProperties";
    if (!runCase.exists(file))
    {
        return;
    }
    const Dictionary dict = runCase.readDict(file);
    if (dict.found("waveMaker"))
    {
        auto maker = std::make_unique<PistonWaveMaker>(dict.subDict("waveMaker"), particles, g,
                                                       runCase.path("."));
        log << maker->summary() << "\n";
        models.add(std::move(maker));
    }
    if (dict.found("absorber"))
    {
        auto absorber = std::make_unique<WaveAbsorber>(dict.subDict("absorber"));
        log << absorber->summary() << "\n";
        models.add(std::move(absorber));
    }
    dict.reportUnused(warnings);
}

} // namespace ISPH
