#pragma once
// ispHMudFoam's time loop: the projection ISPH method of the paper (section 2), assembled
// from what the case declares. Reads system/controlDict, system/isphSchemes,
// system/isphSolution, constant/transportProperties, constant/g, constant/domain and the
// start time folder. Optional physics enters the step through the models' hook points
// (models/ParticleModels.hpp); run-time post-processing through the function objects of
// controlDict (functionObjects/FunctionObject.hpp).

#include "ISPH/boundaries/FreeSurface.hpp"
#include "ISPH/boundaries/FreeSurfaceVelocityFilter.hpp"
#include "ISPH/case/Case.hpp"
#include "ISPH/case/Domain.hpp"
#include "ISPH/case/RunReport.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/fields/StepScratch.hpp"
#include "ISPH/functionObjects/FunctionObject.hpp"
#include "ISPH/models/ParticleModels.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/pressure/PressurePoissonEquation.hpp"
#include "ISPH/rheology/Rheology.hpp"
#include "ISPH/solver/TimeStepControl.hpp"
#include "ISPH/sph/Discretisation.hpp"
#include "ISPH/sph/LatticeStiffness.hpp"
#include "ISPH/viscous/ImplicitViscosity.hpp"
#include "ISPH/viscous/LaminarViscosity.hpp"

#include <iosfwd>
#include <memory>
#include <optional>

namespace ISPH
{

class IsphSolver
{
public:
    /// Reads the case; every dictionary error is thrown as FatalError.
    IsphSolver(const Case& runCase, std::ostream& log);

    /// Runs to endTime, or until SIGINT/SIGTERM or after `stepLimit` steps (0: no limit),
    /// when the current state is written first. The time folders carry the step count, so
    /// that a restart continues the uninterrupted run exactly. Throws FatalError with a
    /// diagnosis when the run blows up; the time folders written before stay intact.
    void run(long stepLimit = 0);

    /// One time step of size dt (public for tests and benchmarks).
    void step(scalar dt);

    scalar time() const { return time_; }
    const ParticleSet& particles() const { return particles_; }
    const RunReport& report() const { return report_; }
    const ParticleFields& fields() const { return fields_; }

    /// Writes the current state as the time folder of time() and updates particles.pvd.
    /// The state is not changed (the wall pressure extrapolated for output goes to a copy).
    void write();

    /// Asks the run to stop after the current step (what the signal handler does).
    static void requestStop();

private:
    /// The stages of the step that are the solver's own, in the run summary.
    struct Stages
    {
        StageId neighbours, density, predictor, freeSurface, ppeAssembly, ppeSolve, corrector;
        StageId viscousSolve = -1;           // with implicit viscosity only
        StageId interfaceColour = -1;        // two phases, `interfaceTreatment modified`
        StageId functions = -1, output = -1; // after the models' stages
    };

    scalar nextDeltaT() const;
    /// Gives the start file the arrays that the solver writes at every write time
    /// (freeSurface, numberDensity) when it lacks them (blockParticles writes the particle
    /// state only), so that every time folder carries the same arrays; the particle state in
    /// it is left as it was. A file that cannot be rewritten only gives a warning.
    void completeStartFile() const;
    /// After a step of `dt`: ends the run with a diagnosis on a value that is not a number or
    /// a particle outside the domain, except the fluid particles that left it at no more than
    /// dp per step, which are excluded (DualSPHysics' excluded particles) unless the
    /// controlDict says `particlesOutsideDomain stop`.
    void checkState(scalar dt);
    /// Takes the particles at the indices `leaving` (increasing) out of the run, each named in
    /// the log and counted for the run summary.
    void excludeParticles(const std::vector<std::size_t>& leaving);
    void setViscosity();
    void updateNeighbours();
    /// u <- u - dt grad(pressure)/rho; `projection`: the step's projection (else a sweep).
    void correctVelocity(const std::vector<scalar>& pressure, vector g, scalar dt, bool projection);
    /// Eq. 2 without pressure, timed as the predictor (and the implicit viscous solve).
    void predictor(StepContext& step);
    void projection(scalar dt);
    void incompressibilityCorrection(scalar dt);
    void updatePositions(scalar dt);

    const Case& case_;
    std::ostream& log_;
    Dictionary schemes_, solution_;
    Phases phases_;
    vector g_;
    Domain domain_;
    Discretisation discretisation_;
    LatticeStiffness latticeStiffness_; // of the kernel: the time step's lattice limit
    ParticleSet particles_;
    ParticleFields fields_;
    StepScratch scratch_;
    std::unique_ptr<NeighbourList> neighbours_;
    std::unique_ptr<PressurePoissonEquation> ppe_;
    std::optional<FreeSurface> freeSurface_;
    std::optional<FreeSurfaceVelocityFilter> surfaceFilter_; // with a free surface only
    PressureGradientOptions pressureGradient_;
    PressureGradientWork pressureGradientWork_;
    bool implicitViscosity_; // isphSchemes `viscosity implicit`
    // isphSchemes `intermediatePositions`: the predictor moves the particles to
    // r* = r^n + intermediateStepFraction_ dt u* (1: endOfStep, the paper; 0.5: midStep).
    scalar intermediateStepFraction_ = 1;
    DensityInvariance densityInvariance_; // isphSolution `incompressibility { densityInvariance }`
    bool excludeOutside_ = true;          // controlDict `particlesOutsideDomain exclude`
    std::size_t excludedParticles_ = 0;   // by this run (not counting a run it restarts)
    scalar excludedMass_ = 0;             // kg/m
    TimeStepControl timeStep_;
    RunReport report_;
    Stages stages_;
    std::unique_ptr<ParticleModels> models_;
    std::unique_ptr<FunctionObjectList> functions_;
    bool viscous_ = false;
    ViscousTerm viscousTerm_;
    std::unique_ptr<ImplicitViscosity> viscousStep_; // null unless viscosity implicit
    const Rheology* rheology_ = nullptr;             // null when every phase is Newtonian
    int failedViscousSolves_ = 0;
    bool interfaceColour_ = false; // two phases, `interfaceTreatment modified`
    scalar nuMax_ = 0;
    int nCorrectors_ = 1;
    scalar correctionTolerance_ = 0;
    int reorderInterval_ = 20;
    std::string startFile_; // the particles.vtp the run starts from
    int maxFailedSolves_ = 5;
    int failedSolves_ = 0;
    scalar time_ = 0;
    long stepIndex_ = 0;
    int lastIterations_ = 0;
    scalar lastResidual_ = 0;
    std::size_t surfaceCount_ = 0;
    ParticleSet output_;                // the state as written (wall pressure extrapolated)
    std::vector<scalar> surfaceOutput_; // the free-surface flags as an output array
};

} // namespace ISPH
