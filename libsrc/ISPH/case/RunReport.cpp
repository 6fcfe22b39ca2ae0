#include "ISPH/case/RunReport.hpp"

#include <cstdio>
#include <ctime>

namespace ISPH
{

RunReport::RunReport(std::ostream& out, scalar startTime, scalar endTime, scalar progressInterval)
    : out_(out), startTime_(startTime), endTime_(endTime), progressInterval_(progressInterval),
      start_(Clock::now()), lastPrint_(start_)
{
}

double RunReport::cpuSeconds()
{
    // The process's CPU time, all threads (OpenFOAM's ExecutionTime).
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double RunReport::wallSeconds() const
{
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

StageId RunReport::addStage(const std::string& name)
{
    for (std::size_t s = 0; s < stages_.size(); ++s)
    {
        if (stages_[s].name == name)
        {
            return static_cast<StageId>(s);
        }
    }
    stages_.push_back({name, 0.0});
    return static_cast<StageId>(stages_.size() - 1);
}

double RunReport::stageSeconds(const std::string& name) const
{
    for (const NamedStage& stage : stages_)
    {
        if (stage.name == name)
        {
            return stage.seconds;
        }
    }
    return 0.0;
}

void RunReport::step(scalar time, scalar dt, int ppeIterations, scalar ppeResidual,
                     std::size_t particles, std::size_t surfaceParticles)
{
    ++steps_;
    ppeIterations_ += ppeIterations;
    particleSteps_ += static_cast<double>(particles);
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - lastPrint_).count() < progressInterval_ &&
        time < endTime_)
    {
        return;
    }
    lastPrint_ = now;
    const double done = (time - startTime_) / (endTime_ - startTime_);
    const double elapsed = wallSeconds();
    const double eta = done > 0 ? elapsed * (1 - done) / done : 0.0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "Time = %-10.6g dt = %-9.3e step %-7ld PPE %4d it, res %8.2e  surface %6zu  "
                  "%5.1f%%  ExecutionTime %.0f s  ClockTime %.0f s  ETA %.0f s",
                  time, dt, steps_, ppeIterations, ppeResidual, surfaceParticles, 100 * done,
                  cpuSeconds(), elapsed, eta);
    out_ << line << std::endl;
}

void RunReport::summary(std::size_t particles, std::size_t excluded, double excludedMass) const
{
    const double wall = wallSeconds();
    char line[256];
    out_ << "\nRun summary\n";
    std::snprintf(line, sizeof line,
                  "    particles            = %zu\n    steps                = %ld\n", particles,
                  steps_);
    out_ << line;
    if (excluded > 0)
    {
        std::snprintf(line, sizeof line,
                      "    excluded particles   = %zu (%.6g kg/m; they left the domain)\n",
                      excluded, excludedMass);
        out_ << line;
    }
    std::snprintf(line, sizeof line, "    wall time            = %.3f s (%.3f ms per step)\n", wall,
                  steps_ ? 1e3 * wall / steps_ : 0.0);
    out_ << line;
    std::snprintf(line, sizeof line, "    mean PPE iterations  = %.1f\n", meanPpeIterations());
    out_ << line;
    std::snprintf(line, sizeof line, "particle-steps/s = %.3e\n",
                  wall > 0 ? particleSteps_ / wall : 0.0);
    out_ << line;
    out_ << "\n    stage                 seconds    share\n";
    double total = 0;
    for (const NamedStage& stage : stages_)
    {
        total += stage.seconds;
    }
    for (const NamedStage& stage : stages_)
    {
        std::snprintf(line, sizeof line, "    %-18s %10.3f   %5.1f%%\n", stage.name.c_str(),
                      stage.seconds, total > 0 ? 100 * stage.seconds / total : 0.0);
        out_ << line;
    }
    out_ << std::flush;
}

} // namespace ISPH
