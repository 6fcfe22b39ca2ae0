#pragma once
// The models a case declares (ParticleModel.hpp), called at the hook points of the step in
// the order the case lists them, each timed under its own name in the run summary. Read from
// system/isphSolution:
//   corrections { XSPH { ... } collision { ... } shifting { ... } }   // each: a model type
//   minWallDistance 0.25;   // the wall guard, built when the case has walls
// Adding a model is adding a file that registers it (ParticleModelRegistry) and naming it in
// the dictionary.

#include "ISPH/case/Domain.hpp"
#include "ISPH/case/RunReport.hpp"
#include "ISPH/models/ParticleModel.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ISPH
{

class ParticleModels
{
public:
    /// `solution` is system/isphSolution.
    ParticleModels(const Dictionary& solution, const Discretisation& discretisation,
                   const Domain& domain, const ParticleSet& particles, RunReport& report);

    void correctProperties(StepContext& step);
    void moveBoundaries(StepContext& step);
    void addAcceleration(StepContext& step, std::vector<scalar>& ax, std::vector<scalar>& az);
    void correctVelocity(StepContext& step);
    /// Each model's constraint, with the periodic wrap after it.
    void constrainPositions(StepContext& step);

    /// Adds a model the solver builds itself (one that needs more than ModelSetup, e.g. the
    /// rheology of the phases), timed under its type name.
    void add(std::unique_ptr<ParticleModel> model);

    /// The models' types in calling order, separated by ", " ("none" without models).
    std::string names() const;
    std::size_t size() const { return models_.size(); }

private:
    struct Entry
    {
        std::unique_ptr<ParticleModel> model;
        StageId stage;
    };
    void add(const word& type, const std::string& context, const ModelSetup& setup);
    template <class Call> void forEach(ParticleModel::Hook hook, Call call);

    const Domain& domain_;
    RunReport& report_;
    std::vector<Entry> models_;
};

} // namespace ISPH
