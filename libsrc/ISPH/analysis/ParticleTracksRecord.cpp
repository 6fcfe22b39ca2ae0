#include "ISPH/analysis/ParticleTracksRecord.hpp"

#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ISPH
{

namespace
{

namespace fs = std::filesystem;
const char* const fileName = "particleTracks.dat";

struct Row
{
    scalar time;
    label id;
    int phase;
    scalar x, z;
};

// Parses `time id phase x z`; false for anything else.
bool parseRow(const std::string& line, Row& row)
{
    std::istringstream in(line);
    std::string extra;
    return static_cast<bool>(in >> row.time >> row.id >> row.phase >> row.x >> row.z) &&
           !(in >> extra) && row.phase >= 0 && row.phase < 256;
}

bool blankOrComment(const std::string& line)
{
    const std::size_t first = line.find_first_not_of(" \t\r");
    return first == std::string::npos || line[first] == '#';
}

} // namespace

ParticleTracksRecord::ParticleTracksRecord(const std::string& folder) : folder_(folder)
{
    const std::vector<TimeFolder> starts = listTimeFolders(folder, fileName);
    if (starts.empty())
    {
        throw FatalError("no " + std::string(fileName) + " in the start-time folders of " + folder);
    }
    for (std::size_t f = 0; f < starts.size(); ++f)
    {
        files_.push_back(folder + "/" + starts[f].name + "/" + fileName);
        std::ifstream in(files_.back(), std::ios::binary);
        if (!in)
        {
            throw FatalError(files_.back() + ": cannot be read");
        }
        std::vector<scalar> times;
        std::vector<Location> locations;
        std::string line;
        long lineNumber = 0;
        while (true)
        {
            const std::streamoff offset = in.tellg();
            if (!std::getline(in, line))
            {
                break;
            }
            ++lineNumber;
            if (blankOrComment(line))
            {
                continue;
            }
            Row row;
            if (!parseRow(line, row))
            {
                throw FatalError(files_.back() + ":" + std::to_string(lineNumber) +
                                 ": expected 'time id phase x z', found '" + line + "'");
            }
            if (times.empty() || row.time != times.back())
            {
                if (!times.empty() && row.time < times.back())
                {
                    throw FatalError(files_.back() + ":" + std::to_string(lineNumber) + ": time " +
                                     std::to_string(row.time) + " before the previous record's");
                }
                times.push_back(row.time);
                locations.push_back({f, offset});
            }
        }
        // A later start-time folder replaces this run's records from its first time on.
        while (!times_.empty() && !times.empty() && times_.back() >= times.front())
        {
            times_.pop_back();
            locations_.pop_back();
        }
        times_.insert(times_.end(), times.begin(), times.end());
        locations_.insert(locations_.end(), locations.begin(), locations.end());
    }
}

TrackSnapshot ParticleTracksRecord::snapshot(std::size_t index) const
{
    const Location& where = locations_.at(index);
    std::ifstream in(files_[where.file], std::ios::binary);
    in.seekg(where.offset);
    TrackSnapshot s;
    s.time = times_[index];
    std::string line;
    Row row;
    while (std::getline(in, line))
    {
        if (blankOrComment(line))
        {
            continue;
        }
        if (!parseRow(line, row) || row.time != s.time)
        {
            break;
        }
        s.id.push_back(row.id);
        s.phase.push_back(static_cast<std::uint8_t>(row.phase));
        s.x.push_back(row.x);
        s.z.push_back(row.z);
    }
    return s;
}

std::string findParticleTracks(const std::string& caseDir, const std::string& name)
{
    const fs::path root = fs::path(caseDir) / "postProcessing";
    if (!name.empty())
    {
        const fs::path folder = root / name;
        if (listTimeFolders(folder.string(), fileName).empty())
        {
            throw FatalError("no particleTracks data in " + folder.string() +
                             ": declare a particleTracks function object of that name in "
                             "system/controlDict's functions { } and run the solver");
        }
        return folder.string();
    }
    std::vector<std::string> found;
    if (fs::is_directory(root))
    {
        for (const auto& entry : fs::directory_iterator(root))
        {
            if (entry.is_directory() && !listTimeFolders(entry.path().string(), fileName).empty())
            {
                found.push_back(entry.path().string());
            }
        }
    }
    std::sort(found.begin(), found.end());
    if (found.size() > 1)
    {
        throw FatalError("several particleTracks function objects under " + root.string() + " (" +
                         found[0] + ", " + found[1] + (found.size() > 2 ? ", ..." : "") +
                         "): choose one with -tracks");
    }
    return found.empty() ? "" : found.front();
}

} // namespace ISPH
