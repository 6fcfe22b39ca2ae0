#include "ISPH/models/ParticleModels.hpp"

#include "ISPH/boundaries/Periodicity.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

ParticleModels::ParticleModels(const Dictionary& solution, const Discretisation& discretisation,
                               const Domain& domain, const ParticleSet& particles,
                               RunReport& report)
    : domain_(domain), report_(report)
{
    const Dictionary& corrections = solution.subDictOrEmpty("corrections");
    for (const std::string& type : corrections.toc())
    {
        if (!corrections.isDict(type))
        {
            corrections.error(type, "expected a sub-dictionary naming a correction model, e.g. " +
                                        type + " { }");
        }
        const Dictionary& dict = corrections.subDict(type);
        add(type, dict.file() + ":" + std::to_string(dict.line()) + ": keyword '" + type + "'",
            {dict, discretisation, particles});
    }
    // The wall guard belongs to every case with walls (boundaries/WallGuard.hpp).
    if (particles.count(ParticleKind::fluid) < particles.size())
    {
        add("wallGuard", solution.name(), {solution, discretisation, particles});
    }
}

void ParticleModels::add(const word& type, const std::string& context, const ModelSetup& setup)
{
    add(ParticleModel::New(type, context, setup));
}

void ParticleModels::add(std::unique_ptr<ParticleModel> model)
{
    const StageId stage = report_.addStage(model->type());
    models_.push_back({std::move(model), stage});
}

template <class Call> void ParticleModels::forEach(ParticleModel::Hook hook, Call call)
{
    for (Entry& entry : models_)
    {
        if (entry.model->hooks() & hook)
        {
            auto timer = report_.time(entry.stage);
            call(*entry.model);
        }
    }
}

void ParticleModels::correctProperties(StepContext& step)
{
    forEach(ParticleModel::correctPropertiesHook,
            [&](ParticleModel& model) { model.correctProperties(step); });
}

void ParticleModels::moveBoundaries(StepContext& step)
{
    forEach(ParticleModel::moveBoundariesHook,
            [&](ParticleModel& model) { model.moveBoundaries(step); });
}

void ParticleModels::addAcceleration(StepContext& step, std::vector<scalar>& ax,
                                     std::vector<scalar>& az)
{
    forEach(ParticleModel::addAccelerationHook,
            [&](ParticleModel& model) { model.addAcceleration(step, ax, az); });
}

void ParticleModels::correctVelocity(StepContext& step)
{
    forEach(ParticleModel::correctVelocityHook,
            [&](ParticleModel& model) { model.correctVelocity(step); });
}

void ParticleModels::constrainPositions(StepContext& step)
{
    forEach(ParticleModel::constrainPositionsHook,
            [&](ParticleModel& model)
            {
                model.constrainPositions(step);
                wrapPeriodic(domain_, step.particles);
            });
}

std::string ParticleModels::names() const
{
    std::string list;
    for (const Entry& entry : models_)
    {
        list += (list.empty() ? "" : ", ") + entry.model->type();
    }
    return list.empty() ? "none" : list;
}

} // namespace ISPH
