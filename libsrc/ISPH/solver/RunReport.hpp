#pragma once
// What a user sees of a run: a progress line at a steady wall-clock rate, and at the end a
// DualSPHysics-style summary (particles, steps, wall time, PPE iterations, particle-steps/s)
// with the time spent in each stage.

#include "ISPH/core/Types.hpp"

#include <array>
#include <chrono>
#include <ostream>
#include <string>

namespace ISPH
{

enum class Stage
{
    neighbours,
    density,
    predictor,
    freeSurface,
    ppeAssembly,
    ppeSolve,
    corrector,
    corrections,
    output,
    count
};

class RunReport
{
public:
    using Clock = std::chrono::steady_clock;

    RunReport(std::ostream& out, scalar startTime, scalar endTime, scalar progressInterval);

    /// Times a stage: auto t = report.time(Stage::ppeSolve); ... ; (ends with the scope).
    class Timer
    {
    public:
        Timer(RunReport& report, Stage stage) : report_(report), stage_(stage), start_(Clock::now())
        {
        }
        ~Timer()
        {
            report_.seconds_[static_cast<int>(stage_)] +=
                std::chrono::duration<double>(Clock::now() - start_).count();
        }

    private:
        RunReport& report_;
        Stage stage_;
        Clock::time_point start_;
    };
    Timer time(Stage stage) { return Timer(*this, stage); }

    /// Records a finished step; prints the progress line when progressInterval seconds of wall
    /// time have passed since the last one.
    void step(scalar time, scalar dt, int ppeIterations, scalar ppeResidual, std::size_t particles,
              std::size_t surfaceParticles);

    void summary(std::size_t particles) const;

    long steps() const { return steps_; }
    double wallSeconds() const;
    double meanPpeIterations() const { return steps_ ? double(ppeIterations_) / steps_ : 0.0; }
    double stageSeconds(Stage stage) const { return seconds_[static_cast<int>(stage)]; }
    static const char* stageName(Stage stage);

private:
    std::ostream& out_;
    scalar startTime_, endTime_, progressInterval_;
    Clock::time_point start_, lastPrint_;
    std::array<double, static_cast<int>(Stage::count)> seconds_{};
    long steps_ = 0;
    long ppeIterations_ = 0;
    double particleSteps_ = 0;
};

} // namespace ISPH
