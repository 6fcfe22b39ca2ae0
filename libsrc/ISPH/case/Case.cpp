#include "ISPH/case/Case.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/io/ParticleIO.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace ISPH
{

TimeControl TimeControl::read(const Dictionary& dict)
{
    TimeControl t;
    t.application = dict.getOrDefault<word>("application", "");
    t.startFrom = dict.getWordOrDefault("startFrom", {"startTime", "latestTime"}, "latestTime");
    t.startTime = dict.getOrDefault<scalar>("startTime", 0.0);
    t.endTime = dict.get<scalar>("endTime");
    t.deltaT = dict.get<scalar>("deltaT");
    t.writeControl = dict.getWordOrDefault(
        "writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "adjustableRunTime");
    t.writeInterval = dict.get<scalar>("writeInterval");
    t.timePrecision = dict.getOrDefault<int>("timePrecision", 6);
    if (!(t.endTime > t.startTime))
    {
        dict.error("endTime", "must be larger than startTime (" + formatScalar(t.startTime) + ")");
    }
    if (!(t.deltaT > 0))
    {
        dict.error("deltaT", "must be positive");
    }
    if (!(t.writeInterval > 0))
    {
        dict.error("writeInterval", "must be positive");
    }
    if (t.writeControl == "timeStep" && std::floor(t.writeInterval) != t.writeInterval)
    {
        dict.error("writeInterval", "must be a whole number of steps with writeControl timeStep");
    }
    if (dict.found("progressInterval") && !(dict.get<scalar>("progressInterval") >= 0))
    {
        dict.error("progressInterval",
                   "must not be negative (wall-clock seconds between progress lines; 0 "
                   "prints every step)");
    }
    if (t.timePrecision < 1 || t.timePrecision > 17)
    {
        dict.error("timePrecision", "must be between 1 and 17");
    }
    // Two write times must not share a folder name (one would overwrite the other): raise
    // the precision as OpenFOAM does, and say so.
    if (t.writeControl != "timeStep")
    {
        const auto distinct = [&](int precision)
        {
            for (const scalar time : {t.startTime, t.endTime - t.writeInterval})
            {
                if (timeName(time, precision) == timeName(time + t.writeInterval, precision))
                {
                    return false;
                }
            }
            return true;
        };
        const int given = t.timePrecision;
        while (!distinct(t.timePrecision) && t.timePrecision < 17)
        {
            ++t.timePrecision;
        }
        if (!distinct(t.timePrecision))
        {
            dict.error("writeInterval", "is too small for the times of the run: two write times "
                                        "near endTime " +
                                            formatScalar(t.endTime) +
                                            " would share a folder name even with "
                                            "timePrecision 17");
        }
        if (t.timePrecision != given)
        {
            const Entry* entry = dict.findEntry("timePrecision");
            std::cerr << "Warning: " << (entry ? entry->file : dict.name()) << ":"
                      << (entry ? entry->line : dict.line()) << ": timePrecision " << given
                      << " gives two write times the same folder name (writeInterval "
                      << formatScalar(t.writeInterval) << "); raised to " << t.timePrecision
                      << "\n";
        }
    }
    return t;
}

Case::Case(const std::string& root) : root_(root)
{
    namespace fs = std::filesystem;
    if (!fs::is_directory(root))
    {
        throw FatalError("case directory '" + root + "' does not exist");
    }
    if (!exists("system/controlDict"))
    {
        throw FatalError("'" + root + "' is not a case directory: no " +
                         path("system/controlDict"));
    }
    controlDict_ = std::make_shared<Dictionary>(readDict("system/controlDict"));
    time_ = TimeControl::read(*controlDict_);
}

std::string Case::path(const std::string& relative) const
{
    if (root_ == "." || root_ == "./" || root_.empty())
    {
        return relative;
    }
    return (std::filesystem::path(root_) / relative).string();
}

bool Case::exists(const std::string& relative) const
{
    return std::filesystem::exists(path(relative));
}

Dictionary Case::readDict(const std::string& relative) const
{
    if (!exists(relative))
    {
        throw FatalError("cannot find " + path(relative));
    }
    return Dictionary::readFile(path(relative));
}

std::vector<TimeFolder> Case::timeFolders() const
{
    return listTimeFolders(root_, "particles.vtp");
}

TimeFolder Case::startFolder() const
{
    const auto folders = timeFolders();
    if (folders.empty())
    {
        throw FatalError("case '" + root_ +
                         "' has no time folder with particles.vtp: run blockParticles first");
    }
    if (time_.startFrom == "latestTime")
    {
        return folders.back();
    }
    for (const auto& folder : folders)
    {
        if (std::abs(folder.value - time_.startTime) <=
            1e-12 * std::max(1.0, std::abs(time_.startTime)))
        {
            return folder;
        }
    }
    controlDict_->error("startTime", "no time folder " + timeName(time_.startTime) +
                                         " with particles.vtp in the case");
}

vector Case::readGravity() const
{
    const Dictionary g = readDict("constant/g");
    g.findEntry("dimensions"); // accepted and ignored, as OpenFOAM users write it
    const vector value = g.get<vector>("value");
    g.reportUnused(std::cerr);
    return value;
}

int Case::tidyInterruptedWrites(std::ostream& warnings) const
{
    namespace fs = std::filesystem;
    int found = 0;
    const auto isTemporary = [](const std::string& name)
    { return name.size() > 1 && name[0] == '.' && name.find(".tmp") != std::string::npos; };
    std::vector<fs::path> directories{fs::path(root_)};
    for (const TimeFolder& folder : listTimeFolders(root_, ""))
    {
        directories.push_back(fs::path(root_) / folder.name);
        if (!fs::exists(fs::path(root_) / folder.name / "particles.vtp"))
        {
            warnings << "Warning: time folder " << path(folder.name)
                     << " has no particles.vtp (a write was interrupted); it is skipped\n";
            ++found;
        }
    }
    for (const fs::path& directory : directories)
    {
        for (const auto& item : fs::directory_iterator(directory))
        {
            if (item.is_regular_file() && isTemporary(item.path().filename().string()))
            {
                warnings << "Warning: removed " << item.path().string()
                         << ", left by an interrupted write\n";
                fs::remove(item.path());
                ++found;
            }
        }
    }
    writeCollection(root_); // a kill between a folder's rename and the .pvd's leaves it out
    return found;
}

} // namespace ISPH
