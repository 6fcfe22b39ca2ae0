#include "ISPH/analysis/WaveProbesCase.hpp"

#include "ISPH/analysis/Gnuplot.hpp"
#include "ISPH/analysis/WaveMudCase.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/io/AtomicFile.hpp"
#include "ISPH/theory/LinearWaves.hpp"
#include "ISPH/theory/SolitaryWave.hpp"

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

// eta(t) of every gauge drawn about its gauge's x (a waterfall: the vertical axis is x, each
// trace eta minus its window mean, scaled so that the largest height fills 0.8 of the smallest
// gauge spacing), then H(x) with the fit.
std::string plotScript(const WaveProbesResult& r)
{
    const std::vector<scalar>& x = r.records.x;
    scalar spacing = 0, largest = 0;
    for (std::size_t g = 0; g < x.size(); ++g)
    {
        largest = std::max(largest, r.firstHarmonic[g]);
        for (std::size_t h = 0; h < g; ++h)
        {
            const scalar d = std::abs(x[g] - x[h]);
            spacing = spacing == 0 || (d > 0 && d < spacing) ? d : spacing;
        }
    }
    const scalar scale = (spacing > 0 ? 0.8 * spacing : 1.0) / std::max(largest, scalar(1e-12));
    std::ostringstream gp;
    gp << "# gnuplot script written by waveProbes; run `gnuplot waveProbes.gp` in this folder\n"
       << "set terminal pngcairo size 1000,700 noenhanced\n"
       << "set output 'eta.png'\nset xlabel 't [s]'\nset ylabel 'gauge x [m]'\n"
       << "set title 'surface elevation at the gauges: x + " << format(scale)
       << " (eta - mean), window " << format(r.t0) << " to " << format(r.t1) << " s'\n"
       << "set arrow from " << r.t0 << ", graph 0 to " << r.t0 << ", graph 1 nohead dt 2\n"
       << "unset key\nplot ";
    std::vector<scalar> t, eta;
    for (std::size_t g = 0; g < x.size(); ++g)
    {
        windowSamples(r.records, g, r.t0, r.t1, t, eta);
        scalar mean = 0;
        for (const scalar e : eta)
        {
            mean += e / static_cast<scalar>(eta.size());
        }
        gp << (g ? ", \\\n     " : "") << "'eta.dat' using 1:(" << x[g] << " + " << format(scale)
           << " * ($" << g + 2 << " - " << format(mean) << ")) with lines lw 1";
    }
    gp << "\nunset arrow\nset key top right\nset output 'waveHeight.png'\nset xlabel 'x [m]'\n"
       << "set ylabel 'H [m]'\nset title 'wave height envelope'\n"
       << "plot 'waveHeights.dat' using 1:3 with points pt 7 title 'first harmonic', \\\n"
       << "     'waveHeights.dat' using 1:2 with points pt 6 title 'zero crossing', \\\n"
       << "     'decayFit.dat' using 1:2 with lines title sprintf('H0 exp(-k_i x), k_i = %.4g "
       << "+- %.2g 1/m', " << r.fit.ki << ", " << r.fit.kiError << ")\n";
    return gp.str();
}

// The still water of the case, from one reading of constant/waveProperties and constant/g.
struct StillWater
{
    scalar depth = 0;     // m
    scalar g = 9.81;      // |g| of constant/g (9.81 without it)
    scalar amplitude = 0; // waveMaker { amplitude } (a solitary wave maker); 0 without
};

// `depth` when > 0, else waveMaker { depth } (for the separation's wave number or the solitary
// wave's theory); `purpose` starts the messages.
StillWater readStillWater(const std::string& caseDir, const std::string& purpose, scalar depth)
{
    StillWater water;
    water.depth = depth;
    const fs::path waves = fs::path(caseDir) / "constant/waveProperties";
    if (fs::exists(waves))
    {
        const Dictionary dict = Dictionary::readFile(waves.string());
        const bool maker = dict.isDict("waveMaker");
        if (!(water.depth > 0))
        {
            if (!(maker && dict.subDict("waveMaker").found("depth")))
            {
                throw FatalError(purpose + ": " + waves.string() +
                                 " has no waveMaker { depth }: give -depth");
            }
            water.depth = dict.subDict("waveMaker").get<scalar>("depth");
        }
        if (maker && dict.subDict("waveMaker").found("amplitude"))
        {
            water.amplitude = dict.subDict("waveMaker").get<scalar>("amplitude");
        }
    }
    else if (!(water.depth > 0))
    {
        throw FatalError(purpose + ": no " + waves.string() + " for the depth: give -depth");
    }
    const fs::path gPath = fs::path(caseDir) / "constant/g";
    if (fs::exists(gPath))
    {
        const vector gv = Dictionary::readFile(gPath.string()).get<vector>("value");
        water.g = std::sqrt(gv.x * gv.x + gv.z * gv.z);
    }
    return water;
}

// The separation at the recorded gauges nearest the requested x (within 1e-6 m), over the window.
void separateWaves(const WaveProbesOptions& options, WaveProbesResult& r)
{
    std::vector<scalar> xs;
    std::vector<std::complex<scalar>> Z;
    std::vector<scalar> t, eta;
    for (const scalar xr : options.reflectionGauges)
    {
        std::size_t found = r.records.x.size();
        for (std::size_t g = 0; g < r.records.x.size(); ++g)
        {
            if (std::abs(r.records.x[g] - xr) <= 1e-6)
            {
                found = g;
            }
        }
        if (found == r.records.x.size())
        {
            std::string listed;
            for (const scalar xg : r.records.x)
            {
                listed += (listed.empty() ? "" : " ") + format(xg);
            }
            throw FatalError("reflection: no gauge at x = " + format(xr) + " m in " + r.sourceDir +
                             " (gauges: " + listed + ")");
        }
        windowSamples(r.records, found, r.t0, r.t1, t, eta);
        xs.push_back(r.records.x[found]);
        Z.push_back(firstHarmonicAmplitude(t, eta, 2 * pi / r.period));
    }
    const StillWater water = readStillWater(options.caseDir, "reflection", options.depth);
    const scalar depth = water.depth;
    r.separation = separateIncidentReflected(xs, Z, waveNumber(2 * pi / r.period, depth, water.g),
                                             options.reflectionDamping);
    r.reflection = true;

    std::ostringstream out;
    out.precision(8);
    out << "# waveProbes: incident and reflected waves at the gauges x =";
    for (const scalar x : xs)
    {
        out << ' ' << x;
    }
    out << " m, window t = [" << r.t0 << ", " << r.t1 << "] s, T = " << r.period << " s, depth "
        << depth << " m (" << (xs.size() == 2 ? "Goda & Suzuki 1976" : "Mansard & Funke 1980")
        << "), damping k_i = " << r.separation.ki << " 1/m, K_r at x = " << r.separation.reference
        << " m\n"
        << "# k [rad/m]  H_I [m]  H_R [m]  K_r [-]  residual [m]  conditioning [-]\n"
        << r.separation.k << ' ' << r.separation.incidentHeight << ' '
        << r.separation.reflectedHeight << ' ' << r.separation.Kr << ' ' << r.separation.residual
        << ' ' << r.separation.conditioning << '\n';
    writeTextAtomically(r.outputDir + "/reflection.dat", out.str());
}

// The solitary wave's crests over the window, and postProcessing/waveProbes/solitary.dat.
void measureSolitary(const WaveProbesOptions& options, WaveProbesResult& r)
{
    const StillWater water = readStillWater(options.caseDir, "solitary", options.depth);
    r.depth = water.depth;
    r.g = water.g;
    r.targetAmplitude = water.amplitude;
    r.solitaryWave = measureSolitaryWave(r.records, r.t0, r.t1, r.depth, r.g);
    r.solitary = true;
    const SolitaryWaveMeasure& m = r.solitaryWave;
    std::ostringstream out;
    out.precision(8);
    out << "# waveProbes -solitary: crests of " << r.sourceDir << ", window t = [" << r.t0 << ", "
        << r.t1 << "] s, depth " << r.depth << " m, g " << r.g << " m/s^2\n"
        << "# celerity " << m.celerity << " m/s (standard error " << m.celerityError
        << "), Boussinesq sqrt(g (d + a)) at the mean crest height " << m.meanAmplitude
        << " m: " << solitaryWaveCelerity(m.meanAmplitude, r.depth, r.g)
        << " m/s; amplitude lost per metre " << m.amplitudeLoss << "\n"
        << "# x [m]  t_crest [s]  a [m]  profileError [-]  found\n";
    for (const SolitaryCrest& crest : m.crests)
    {
        out << crest.x << ' ' << crest.time << ' ' << crest.amplitude << ' ' << crest.profileError
            << ' ' << (crest.found ? 1 : 0) << '\n';
    }
    writeTextAtomically(r.outputDir + "/solitary.dat", out.str());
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
                                          : (options.solitary ? first : 0.5 * (first + last));
    r.t1 = options.window.times.bounded() ? std::min(options.window.times.to, last) : last;
    if (!(r.t1 > r.t0))
    {
        throw FatalError("the window t = [" + format(r.t0) + ", " + format(r.t1) +
                         "] s holds no surfaceElevation samples (records span " + format(first) +
                         " to " + format(last) + " s)");
    }

    r.outputDir = (fs::path(options.caseDir) / "postProcessing/waveProbes").string();
    if (options.solitary)
    {
        fs::create_directories(r.outputDir);
        measureSolitary(options, r);
        return r;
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

    // The joined records (all start-time folders), for the plot and for scripts.
    std::ostringstream etaText;
    etaText.precision(10);
    etaText << "# waveProbes: surface elevation of " << r.sourceDir
            << ", start-time folders joined\n# time [s]";
    for (const scalar xg : r.records.x)
    {
        etaText << "  z(x=" << xg << ") [m]";
    }
    etaText << '\n';
    for (std::size_t i = 0; i < r.records.time.size(); ++i)
    {
        etaText << r.records.time[i];
        for (std::size_t g = 0; g < r.records.x.size(); ++g)
        {
            etaText << ' ' << r.records.eta[g][i];
        }
        etaText << '\n';
    }
    writeTextAtomically(r.outputDir + "/eta.dat", etaText.str());
    if (!options.reflectionGauges.empty())
    {
        separateWaves(options, r);
    }
    r.plotted = plotWithGnuplot(r.outputDir, "waveProbes.gp", plotScript(r));
    return r;
}

} // namespace ISPH
