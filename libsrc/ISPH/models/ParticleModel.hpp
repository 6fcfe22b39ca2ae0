#pragma once
// Optional physics of the time step. A model enters the step at a few fixed hook points, as
// OpenFOAM's fvModels and fvConstraints do, and never as a branch in the solver:
//   correctProperties   before the predictor (viscosity models)
//   moveBoundaries      before the predictor (prescribed wall motion: a piston)
//   addAcceleration     in the predictor, after gravity and viscosity (body forces, damping)
//   correctVelocity     after the projection and its sweeps (XSPH, collision)
//   constrainPositions  after the position update (shifting, the wall guard)
// A model is chosen by its type name through ParticleModelRegistry (registered in its .cpp
// file) from a sub-dictionary the case declares; a model the case does not declare is not
// built, so it costs nothing. ParticleModels (ParticleModels.hpp) holds the case's models
// and calls them at each hook in the order the case lists them.

#include "ISPH/core/Registry.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/sph/Discretisation.hpp"

#include <memory>
#include <vector>

namespace ISPH
{

class Dictionary;

/// What a model is built from.
struct ModelSetup
{
    const Dictionary& dict; // the model's own sub-dictionary
    const Discretisation& discretisation;
    const ParticleSet& particles; // the particles at the start of the run
};

/// What a hook sees of the step.
struct StepContext
{
    const NeighbourList& neighbours; // built at the positions the hook's stage works on
    ParticleSet& particles;
    ParticleFields& fields;
    scalar time; // at the start of the step
    scalar dt;
};

class ParticleModel
{
public:
    /// The hook points, as bits of hooks().
    enum Hook : unsigned
    {
        correctPropertiesHook = 1u << 0,
        moveBoundariesHook = 1u << 1,
        addAccelerationHook = 1u << 2,
        correctVelocityHook = 1u << 3,
        constrainPositionsHook = 1u << 4,
    };

    ParticleModel(word type, unsigned hooks) : type_(std::move(type)), hooks_(hooks) {}
    virtual ~ParticleModel() = default;
    ParticleModel(const ParticleModel&) = delete;
    ParticleModel& operator=(const ParticleModel&) = delete;

    /// The model `type` from `setup.dict`; an unknown type is an error naming `context` (the
    /// file, line and keyword that gave it) and listing the registered types.
    static std::unique_ptr<ParticleModel> New(const word& type, const std::string& context,
                                              const ModelSetup& setup);

    /// The name it is selected by, and shown under in the run summary.
    const word& type() const { return type_; }
    /// The hook points the model works at (bits of Hook).
    unsigned hooks() const { return hooks_; }

    virtual void correctProperties(StepContext&) {}
    virtual void moveBoundaries(StepContext&) {}
    /// Adds the model's acceleration of every particle to (ax, az).
    virtual void addAcceleration(StepContext&, std::vector<scalar>& /*ax*/,
                                 std::vector<scalar>& /*az*/)
    {
    }
    virtual void correctVelocity(StepContext&) {}
    virtual void constrainPositions(StepContext&) {}

private:
    word type_;
    unsigned hooks_;
};

using ParticleModelRegistry = Registry<ParticleModel, const ModelSetup&>;

} // namespace ISPH
