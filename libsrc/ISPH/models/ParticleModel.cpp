#include "ISPH/models/ParticleModel.hpp"

namespace ISPH
{

std::unique_ptr<ParticleModel> ParticleModel::New(const word& type, const std::string& context,
                                                  const ModelSetup& setup)
{
    return ParticleModelRegistry::create(type, context, setup);
}

} // namespace ISPH
