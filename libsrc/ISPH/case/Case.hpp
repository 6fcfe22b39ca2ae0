#pragma once
// A case directory: system/ (controlDict, blockParticlesDict, isphSchemes, isphSolution),
// constant/ (transportProperties, g, domain) and time folders holding particles.vtp.

#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace ISPH
{

/// The settings of system/controlDict that every application shares.
struct TimeControl
{
    word application;
    word startFrom = "latestTime"; // startTime | latestTime
    scalar startTime = 0;
    scalar endTime = 0;
    scalar deltaT = 0;
    word writeControl = "adjustableRunTime"; // timeStep | runTime | adjustableRunTime
    scalar writeInterval = 0;
    int timePrecision = 6;

    /// Reads and checks the keywords (endTime > startTime, deltaT > 0, writeInterval > 0,
    /// timePrecision in 1..17), errors naming file, line and keyword.
    static TimeControl read(const Dictionary& controlDict);
};

class Case
{
public:
    /// Opens the case at `root`; throws FatalError if it is no directory or has no
    /// system/controlDict.
    explicit Case(const std::string& root);

    const std::string& root() const { return root_; }

    /// Path of a file in the case, as shown in messages: "system/controlDict" for the case
    /// in the current directory, "<root>/system/controlDict" otherwise.
    std::string path(const std::string& relative) const;

    /// Reads a dictionary of the case; a missing file is an error naming it.
    Dictionary readDict(const std::string& relative) const;
    bool exists(const std::string& relative) const;

    const Dictionary& controlDict() const { return *controlDict_; }

    /// constant/g: `value (gx gz);` (an optional `dimensions [...]` entry is accepted).
    vector readGravity() const;
    const TimeControl& time() const { return time_; }

    /// Time folders holding particles.vtp, in time order.
    std::vector<TimeFolder> timeFolders() const;

    /// The folder to start from, by controlDict's startFrom (startTime: the folder whose value
    /// equals startTime; latestTime: the last). Error when there is none.
    TimeFolder startFolder() const;

    /// What a run killed while writing leaves behind, tidied before a solver starts: stale
    /// temporaries of atomic writes (".<file>.tmp<pid>" in the case root and the time
    /// folders) are removed, time folders without particles.vtp reported (a restart skips
    /// them), and particles.pvd rebuilt from the time folders. Writes one warning line per
    /// thing found to `warnings`; returns their number.
    int tidyInterruptedWrites(std::ostream& warnings) const;

    /// Name of the time folder for time t, with controlDict's timePrecision.
    std::string timeName(scalar t) const { return ISPH::timeName(t, time_.timePrecision); }

private:
    std::string root_;
    std::shared_ptr<Dictionary> controlDict_;
    TimeControl time_;
};

} // namespace ISPH
