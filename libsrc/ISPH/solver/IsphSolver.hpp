#pragma once
// ispHMudFoam's time loop: the projection ISPH method of the paper (section 2), assembled
// from what the case declares. Reads system/controlDict, system/isphSchemes,
// system/isphSolution, constant/transportProperties, constant/g, constant/domain and the
// start time folder.

#include "ISPH/boundaries/FreeSurface.hpp"
#include "ISPH/case/Case.hpp"
#include "ISPH/case/Domain.hpp"
#include "ISPH/corrections/Corrections.hpp"
#include "ISPH/kernels/Kernel.hpp"
#include "ISPH/kernels/KernelTable.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/pressure/PressurePoissonEquation.hpp"
#include "ISPH/solver/FlowFields.hpp"
#include "ISPH/solver/RunReport.hpp"
#include "ISPH/solver/TimeStepControl.hpp"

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

    /// Runs to endTime (or until SIGINT/SIGTERM, when the current state is written first).
    /// Throws FatalError with a diagnosis when the run blows up; the time folders written
    /// before stay intact.
    void run();

    /// One time step of size dt (public for tests and benchmarks).
    void step(scalar dt);

    scalar time() const { return time_; }
    const ParticleSet& particles() const { return particles_; }
    const RunReport& report() const { return report_; }
    const FlowFields& fields() const { return fields_; }

    /// Writes the current state as the time folder of time() and updates particles.pvd.
    void write();

    /// Asks the run to stop after the current step (what the signal handler does).
    static void requestStop();

private:
    scalar nextDeltaT() const;
    void checkState() const;
    void wrapPeriodic();
    void setViscosity();
    void correctVelocity(const std::vector<scalar>& pressure, vector g, scalar dt);
    void predictor(scalar dt);
    void projection(scalar dt);
    void incompressibilityCorrection(scalar dt);
    void updatePositions(scalar dt);

    const Case& case_;
    std::ostream& log_;
    Phases phases_;
    vector g_;
    Domain domain_;
    std::unique_ptr<Kernel> kernel_;
    std::unique_ptr<KernelTable> table_;
    scalar sigma0_ = 0, gradientScale_ = 1;
    ParticleSet particles_;
    FlowFields fields_;
    std::unique_ptr<NeighbourList> neighbours_;
    std::unique_ptr<PressurePoissonEquation> ppe_;
    std::optional<FreeSurface> freeSurface_;
    std::optional<XSPHCorrection> xsph_;
    std::optional<CollisionCorrection> collision_;
    std::optional<ParticleShifting> shifting_;
    TimeStepControl timeStep_;
    RunReport report_;
    bool viscous_ = false;
    bool hasWalls_ = false;
    bool clampNegativePressure_ = false;
    scalar nuMax_ = 0;
    int nCorrectors_ = 1;
    scalar correctionTolerance_ = 0;
    scalar correctorSolverTolerance_ = 0;
    int reorderInterval_ = 20;
    scalar wallDistance_ = 0.25;
    int maxFailedSolves_ = 5;
    int failedSolves_ = 0;
    scalar time_ = 0;
    long stepIndex_ = 0;
    int lastIterations_ = 0;
    scalar lastResidual_ = 0;
    std::size_t surfaceCount_ = 0;
    std::vector<scalar> surfaceOutput_;
};

} // namespace ISPH
