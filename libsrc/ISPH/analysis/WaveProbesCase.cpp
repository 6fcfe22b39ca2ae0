#include "ISPH/analysis/WaveProbesCase.hpp"

#include "ISPH/analysis/Gnuplot.hpp"
#include "ISPH/analysis/WaveMudCase.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/io/AtomicFile.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace ISPH
{

namespace
{

namespace fs = std::filesystem;

// postProcessing/<name> of the surfaceElevation function object.
std::string recordsFolder(const WaveProbesOptions& options)
{
    const fs::path root = fs::path(options.caseDir) / "postProcessing";
    const std::string hint = ": declare a surfaceElevation function object in "
                             "system/controlDict's functions { } and run the solver";
    if (!options.name.empty())
    {
        const fs::path folder = root / options.name;
        if (listTimeFolders(folder.string(), "surfaceElevation.dat").empty())
        {
            throw FatalError("no surfaceElevation data in " + folder.string() + hint);
        }
        return folder.string();
    }
    std::vector<std::string> found;
    if (fs::is_directory(root))
    {
        for (const auto& entry : fs::directory_iterator(root))
        {
            if (entry.is_directory() &&
                !listTimeFolders(entry.path().string(), "surfaceElevation.dat").empty())
            {
                found.push_back(entry.path().string());
            }
        }
    }
    if (found.empty())
    {
        throw FatalError("no surfaceElevation data under " + root.string() + hint);
    }
    if (found.size() > 1)
    {
        std::sort(found.begin(), found.end());
        throw FatalError("several surfaceElevation function objects under " + root.string() + " (" +
                         found.front() + ", ...): choose one with -name");
    }
    return found.front();
}

std::string format(scalar value)
{
    std::ostringstream out;
    out.precision(8);
    out << value;
    return out.str();
}

std::string plotScript(const WaveProbesResult& r, const std::string& etaFile)
{
    std::ostringstream gp;
    gp << "# gnuplot script written by waveProbes; run `gnuplot waveProbes.gp` in this folder\n"
       << "set terminal pngcairo size 1000,700 noenhanced\n"
       << "set output 'eta.png'\nset xlabel 't [s]'\nset ylabel 'eta [m]'\n"
       << "set title 'surface elevation at the gauges'\nplot ";
    for (std::size_t g = 0; g < r.records.x.size(); ++g)
    {
        gp << (g ? ", \\\n     " : "") << "'" << etaFile << "' using 1:" << g + 2
           << " with lines title 'x = " << r.records.x[g] << " m'";
    }
    gp << "\nset output 'waveHeight.png'\nset xlabel 'x [m]'\nset ylabel 'H [m]'\n"
       << "set title 'wave height envelope'\n"
       << "plot 'waveHeights.dat' using 1:" << 3 << " with points pt 7 title 'first harmonic', \\\n"
       << "     'waveHeights.dat' using 1:2 with points pt 6 title 'zero crossing', \\\n"
       << "     'decayFit.dat' using 1:2 with lines title 'H0 exp(-k_i x), k_i = "
       << format(r.fit.ki) << " +- " << format(r.fit.kiError) << " 1/m'\n";
    return gp.str();
}

} // namespace

WaveProbesResult runWaveProbes(const WaveProbesOptions& options)
{
    WaveProbesResult r;
    r.sourceDir = recordsFolder(options);
    std::vector<TimeFolder> starts = listTimeFolders(r.sourceDir, "surfaceElevation.dat");
    if (options.latestTime)
    {
        starts.erase(starts.begin(), starts.end() - 1);
    }
    for (const TimeFolder& start : starts)
    {
        appendRecords(r.records, readSurfaceElevation(r.sourceDir + "/" + start.name +
                                                      "/surfaceElevation.dat"));
    }
    if (r.records.time.size() < 3)
    {
        throw FatalError(r.sourceDir + ": fewer than 3 samples of surfaceElevation");
    }
    const scalar first = r.records.time.front();
    const scalar last = r.records.time.back();
    r.t0 = options.window.times.bounded() ? std::max(options.window.times.from, first)
                                          : 0.5 * (first + last);
    r.t1 = options.window.times.bounded() ? std::min(options.window.times.to, last) : last;
    if (!(r.t1 > r.t0))
    {
        throw FatalError("the window t = [" + format(r.t0) + ", " + format(r.t1) +
                         "] s holds no surfaceElevation samples (records span " + format(first) +
                         " to " + format(last) + " s)");
    }

    std::vector<scalar> t, eta;
    std::vector<scalar> periods;
    for (std::size_t g = 0; g < r.records.x.size(); ++g)
    {
        windowSamples(r.records, g, r.t0, r.t1, t, eta);
        r.zeroCrossing.push_back(zeroCrossingWaves(t, eta));
        if (r.zeroCrossing.back().waves > 0)
        {
            periods.push_back(r.zeroCrossing.back().period);
        }
    }
    r.period = options.window.period > 0 ? options.window.period : readWavePeriod(options.caseDir);
    if (!(r.period > 0))
    {
        if (periods.empty())
        {
            throw FatalError("no whole wave in the window t = [" + format(r.t0) + ", " +
                             format(r.t1) + "] s: give -T or a longer window");
        }
        std::nth_element(periods.begin(), periods.begin() + periods.size() / 2, periods.end());
        r.period = periods[periods.size() / 2];
    }
    std::vector<scalar> zeroCrossingHeights;
    for (std::size_t g = 0; g < r.records.x.size(); ++g)
    {
        windowSamples(r.records, g, r.t0, r.t1, t, eta);
        r.firstHarmonic.push_back(t.size() >= 3 ? firstHarmonicHeight(t, eta, 2 * pi / r.period)
                                                : 0);
        zeroCrossingHeights.push_back(r.zeroCrossing[g].height);
    }
    r.fit = fitExponentialDecay(r.records.x,
                                options.zeroCrossing ? zeroCrossingHeights : r.firstHarmonic,
                                options.window.xMin, options.window.xMax);

    r.outputDir = (fs::path(options.caseDir) / "postProcessing/waveProbes").string();
    fs::create_directories(r.outputDir);
    std::ostringstream heights;
    heights.precision(8);
    heights << "# waveProbes: wave heights of " << r.sourceDir << ", window t = [" << r.t0 << ", "
            << r.t1 << "] s, T = " << r.period << " s\n"
            << "# x [m]  H_zeroCrossing [m]  H_firstHarmonic [m]  waves  T_zeroCrossing [s]\n";
    for (std::size_t g = 0; g < r.records.x.size(); ++g)
    {
        heights << r.records.x[g] << ' ' << r.zeroCrossing[g].height << ' ' << r.firstHarmonic[g]
                << ' ' << r.zeroCrossing[g].waves << ' ' << r.zeroCrossing[g].period << '\n';
    }
    writeTextAtomically(r.outputDir + "/waveHeights.dat", heights.str());

    std::ostringstream fit;
    fit.precision(8);
    fit << "# waveProbes: H = H0 exp(-k_i x) fitted to the "
        << (options.zeroCrossing ? "zero-crossing" : "first-harmonic") << " heights of "
        << r.fit.points << " gauges: k_i = " << r.fit.ki << " 1/m, standard error " << r.fit.kiError
        << " 1/m, H0 = " << r.fit.H0 << " m\n# x [m]  H_fit [m]\n";
    const scalar xa = r.records.x.front(), xb = r.records.x.back();
    for (int i = 0; i <= 100; ++i)
    {
        const scalar x = xa + (xb - xa) * i / 100.0;
        fit << x << ' ' << r.fit.H0 * std::exp(-r.fit.ki * x) << '\n';
    }
    writeTextAtomically(r.outputDir + "/decayFit.dat", fit.str());

    const std::string etaFile =
        fs::relative(fs::path(r.sourceDir) / starts.back().name / "surfaceElevation.dat",
                     r.outputDir)
            .string();
    r.plotted = plotWithGnuplot(r.outputDir, "waveProbes.gp", plotScript(r, etaFile));
    return r;
}

} // namespace ISPH
