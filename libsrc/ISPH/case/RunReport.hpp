#pragma once
// What a user sees of a run: a progress line at a steady wall-clock rate, and at the end a
// DualSPHysics-style summary (particles, steps, wall time, PPE iterations, particle-steps/s)
// with the time spent in each named stage (the solver's own and one per model).

#include "ISPH/core/Types.hpp"

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

namespace ISPH
{

/// A stage of the step, as registered with RunReport::addStage.
using StageId = int;

class RunReport
{
public:
    using Clock = std::chrono::steady_clock;

    RunReport(std::ostream& out, scalar startTime, scalar endTime, scalar progressInterval);

    /// The stage called `name` (a new one is added at the end of the table; a name given
    /// before returns that stage).
    StageId addStage(const std::string& name);

    /// Times a stage: auto t = report.time(solveStage); ... ; (ends with the scope).
    class Timer
    {
    public:
        Timer(RunReport& report, StageId stage)
            : report_(report), stage_(stage), start_(Clock::now())
        {
        }
        ~Timer()
        {
            report_.stages_[stage_].seconds +=
                std::chrono::duration<double>(Clock::now() - start_).count();
        }

    private:
        RunReport& report_;
        StageId stage_;
        Clock::time_point start_;
    };
    Timer time(StageId stage) { return Timer(*this, stage); }

    /// Records a finished step; prints the progress line when progressInterval seconds of wall
    /// time have passed since the last one.
    void step(scalar time, scalar dt, int ppeIterations, scalar ppeResidual, std::size_t particles,
              std::size_t surfaceParticles);

    /// The run summary: particles, steps, wall time, PPE iterations, particle-steps per second,
    /// the stage table; with `excluded` > 0 the count and mass (kg/m) of the fluid particles
    /// that left the domain.
    void summary(std::size_t particles, std::size_t excluded = 0, double excludedMass = 0) const;

    long steps() const { return steps_; }
    double wallSeconds() const;
    /// The CPU time of the process so far (all threads), s.
    static double cpuSeconds();
    double meanPpeIterations() const { return steps_ ? double(ppeIterations_) / steps_ : 0.0; }
    /// Seconds spent in the stage called `name` (0 if there is none).
    double stageSeconds(const std::string& name) const;

private:
    std::ostream& out_;
    scalar startTime_, endTime_, progressInterval_;
    Clock::time_point start_, lastPrint_;
    struct NamedStage
    {
        std::string name;
        double seconds = 0;
    };
    std::vector<NamedStage> stages_;
    long steps_ = 0;
    long ppeIterations_ = 0;
    double particleSteps_ = 0;
};

} // namespace ISPH
