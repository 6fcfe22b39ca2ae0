#include "ISPH/analysis/MassTransport.hpp"

#include "ISPH/analysis/Gnuplot.hpp"
#include "ISPH/analysis/ParticleTracksRecord.hpp"
#include "ISPH/analysis/WaveMudCase.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/io/AtomicFile.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/particles/Phases.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <unordered_map>

namespace ISPH
{

namespace fs = std::filesystem;

void chooseWholePeriods(const std::vector<scalar>& times, scalar period, std::size_t& a,
                        std::size_t& b, int& periods)
{
    if (times.size() < 2 || !(period > 0))
    {
        throw FatalError("mass transport: needs two time folders and a period > 0");
    }
    a = 0;
    periods = 0;
    for (std::size_t j = times.size() - 1; j > 0; --j)
    {
        const scalar cycles = (times[j] - times[0]) / period;
        const scalar whole = std::round(cycles);
        if (whole >= 1 && std::abs(cycles - whole) <= 0.02)
        {
            b = j;
            periods = static_cast<int>(whole);
            return;
        }
    }
    std::ostringstream message;
    message << "mass transport: no time folder lies a whole number of periods T = " << period
            << " s (to 2 %) after t = " << times[0]
            << " s; write time folders at multiples of T or choose -time";
    throw FatalError(message.str());
}

namespace
{

// The fluid particles of a time folder's particles.vtp.
TrackSnapshot fluidParticles(const std::string& path, scalar time)
{
    const ParticleSet set = readParticles(path);
    TrackSnapshot s;
    s.time = time;
    for (std::size_t i = 0; i < set.size(); ++i)
    {
        if (set.kind[i] == ParticleKind::fluid)
        {
            s.id.push_back(set.id[i]);
            s.phase.push_back(set.phase[i]);
            s.x.push_back(set.x[i]);
            s.z.push_back(set.z[i]);
        }
    }
    return s;
}

} // namespace

MassTransportProfile runMassTransport(const MassTransportOptions& options)
{
    MassTransportProfile profile;
    const scalar period =
        options.window.period > 0 ? options.window.period : readWavePeriod(options.caseDir);
    const std::string tracksFolder =
        options.timeFolders ? "" : findParticleTracks(options.caseDir, options.tracks);
    std::vector<scalar> times;
    std::vector<std::size_t> index; // into the record's times or the folders
    std::vector<TimeFolder> folders;
    std::unique_ptr<ParticleTracksRecord> tracks;
    if (!tracksFolder.empty())
    {
        tracks = std::make_unique<ParticleTracksRecord>(tracksFolder);
        for (std::size_t i = 0; i < tracks->times().size(); ++i)
        {
            if (options.window.times.contains(tracks->times()[i]))
            {
                times.push_back(tracks->times()[i]);
                index.push_back(i);
            }
        }
        profile.source = tracksFolder;
        if (times.size() < 2)
        {
            throw FatalError("mass transport: fewer than two particleTracks records in " +
                             tracksFolder +
                             (options.window.times.bounded() ? " within -time" : ""));
        }
    }
    else
    {
        for (const TimeFolder& folder : listTimeFolders(options.caseDir, "particles.vtp"))
        {
            if (options.window.times.contains(folder.value))
            {
                times.push_back(folder.value);
                index.push_back(folders.size());
                folders.push_back(folder);
            }
        }
        profile.source = "time folders";
        if (folders.size() < 2)
        {
            throw FatalError(
                "mass transport: no particleTracks function object and fewer than two time "
                "folders with particles.vtp in " +
                fs::absolute(options.caseDir).lexically_normal().string() +
                (options.window.times.bounded() ? " within -time" : ""));
        }
    }
    if (!(period > 0))
    {
        throw FatalError("mass transport: no wave period: give -T or constant/waveProperties");
    }
    std::size_t a = 0, b = 0;
    chooseWholePeriods(times, period, a, b, profile.periods);
    const auto load = [&](std::size_t k)
    {
        return tracks ? tracks->snapshot(index[k])
                      : fluidParticles(options.caseDir + "/" + folders[k].name + "/particles.vtp",
                                       folders[k].value);
    };
    const TrackSnapshot first = load(a);
    const TrackSnapshot last = load(b);
    const std::string nameA = tracks ? formatScalar(times[a]) : folders[a].name;
    const std::string nameB = tracks ? formatScalar(times[b]) : folders[b].name;
    profile.ta = times[a];
    profile.tb = times[b];

    std::size_t phases = 0;
    const fs::path transport = fs::path(options.caseDir) / "constant/transportProperties";
    if (fs::exists(transport))
    {
        const Phases list(Dictionary::readFile(transport.string()));
        for (std::size_t p = 0; p < list.size(); ++p)
        {
            profile.phaseNames.push_back(list[p].name);
        }
    }
    for (std::size_t i = 0; i < first.size(); ++i)
    {
        phases = std::max<std::size_t>(phases, first.phase[i] + 1u);
    }
    for (std::size_t p = profile.phaseNames.size(); p < phases; ++p)
    {
        profile.phaseNames.push_back("phase" + std::to_string(p));
    }
    phases = profile.phaseNames.size();

    // Drift and mean elevation of each fluid particle in the x window.
    std::unordered_map<label, std::size_t> later;
    for (std::size_t j = 0; j < last.size(); ++j)
    {
        later.emplace(last.id[j], j);
    }
    struct Sample
    {
        scalar z, drift;
        std::size_t phase;
    };
    std::vector<Sample> samples;
    const scalar duration = profile.tb - profile.ta;
    for (std::size_t i = 0; i < first.size(); ++i)
    {
        if (first.x[i] < options.window.xMin || first.x[i] > options.window.xMax)
        {
            continue;
        }
        const auto match = later.find(first.id[i]);
        if (match == later.end())
        {
            continue;
        }
        const std::size_t j = match->second;
        samples.push_back(
            {0.5 * (first.z[i] + last.z[j]), (last.x[j] - first.x[i]) / duration, first.phase[i]});
    }
    if (samples.empty())
    {
        throw FatalError("mass transport: no fluid particle of t = " + nameA +
                         " in the x window and in t = " + nameB + " (" + profile.source + ")");
    }
    scalar zLow = std::numeric_limits<scalar>::max(), zHigh = -zLow;
    for (const Sample& s : samples)
    {
        zLow = std::min(zLow, s.z);
        zHigh = std::max(zHigh, s.z);
    }
    const scalar dz = options.dz > 0 ? options.dz : std::max((zHigh - zLow) / 20, scalar(1e-12));
    const std::size_t nBins = static_cast<std::size_t>(std::floor((zHigh - zLow) / dz + 1e-9)) + 1;
    profile.bins.resize(nBins);
    for (std::size_t k = 0; k < nBins; ++k)
    {
        profile.bins[k].z = 0;
        profile.bins[k].drift.assign(phases + 1, 0);
        profile.bins[k].count.assign(phases + 1, 0);
    }
    for (const Sample& s : samples)
    {
        // A particle on a bin edge (lattice rows are) goes to the upper bin, whatever rounding.
        const auto k = static_cast<std::size_t>(std::floor((s.z - zLow) / dz + 1e-9));
        DriftBin& bin = profile.bins[std::min(nBins - 1, k)];
        for (const std::size_t column : {s.phase, phases})
        {
            bin.drift[column] += s.drift;
            ++bin.count[column];
        }
        bin.z += s.z;
    }
    for (std::size_t k = 0; k < nBins; ++k)
    {
        DriftBin& bin = profile.bins[k];
        bin.z = bin.count[phases] ? bin.z / bin.count[phases] : zLow + (k + 0.5) * dz;
    }
    const auto bound = [](scalar x) { return std::abs(x) < 1e300 ? formatScalar(x) : "any"; };
    std::ostringstream out;
    out.precision(8);
    out << "# massTransport: Lagrangian mean drift (x(t_b) - x(t_a)) / (t_b - t_a), t_a = "
        << profile.ta << " s, t_b = " << profile.tb << " s (" << profile.periods
        << " periods of T = " << period << " s) from " << profile.source << ", x(t_a) in ["
        << bound(options.window.xMin) << ", " << bound(options.window.xMax) << "] m, bins of " << dz
        << " m by mean elevation from " << zLow << " m\n# z (the bin's mean elevation) [m]";
    for (const std::string& name : profile.phaseNames)
    {
        out << "  u_" << name << " [m/s]";
    }
    out << "  u_all [m/s]";
    for (const std::string& name : profile.phaseNames)
    {
        out << "  n_" << name;
    }
    out << "  n_all\n";
    for (DriftBin& bin : profile.bins)
    {
        for (std::size_t c = 0; c <= phases; ++c)
        {
            bin.drift[c] = bin.count[c] ? bin.drift[c] / bin.count[c]
                                        : std::numeric_limits<scalar>::quiet_NaN();
        }
        out << bin.z;
        for (const scalar d : bin.drift)
        {
            out << ' ' << d;
        }
        for (const long n : bin.count)
        {
            out << ' ' << n;
        }
        out << '\n';
    }
    const std::string outputDir =
        (fs::path(options.caseDir) / "postProcessing/massTransport").string();
    fs::create_directories(outputDir);
    profile.output = outputDir + "/massTransport.dat";
    writeTextAtomically(profile.output, out.str());

    std::ostringstream gp;
    gp << "# gnuplot script written by massTransport; run `gnuplot massTransport.gp` here\n"
       << "set terminal pngcairo size 700,900 noenhanced\nset output 'massTransport.png'\n"
       << "set xlabel 'Lagrangian mean drift u_L [m/s]'\nset ylabel 'z [m]'\n"
       << "set title 'mass transport over " << profile.periods << " periods'\nset grid\nplot ";
    for (std::size_t c = 0; c < phases; ++c)
    {
        gp << (c ? ", " : "") << "'massTransport.dat' using " << c + 2
           << ":1 with linespoints title '" << profile.phaseNames[c] << "'";
    }
    gp << "\n";
    profile.plotted = plotWithGnuplot(outputDir, "massTransport.gp", gp.str());
    return profile;
}

} // namespace ISPH
