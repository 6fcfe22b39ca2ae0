#pragma once
// The bookkeeping of bench/speedVsError, apart from running anything (so that a unit test can
// check it): one record per run, the Pareto front of error against wall time, the CSV file,
// the gnuplot script of the front and the table of the fastest setting per error level.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ISPH::bench
{

/// One run of a case: a setting at a resolution.
struct SweepRun
{
    std::string caseName, setting;
    double dp = 0;
    long particles = 0, steps = 0;
    double wallSeconds = 0;
    double meanPpeIterations = 0; // per step, the p solve and the pCorr sweeps together
    double error = std::numeric_limits<double>::quiet_NaN();
    std::string status = "ok"; // "ok", or why the run gave no error ("failed: ...")

    bool ok() const { return status == "ok" && std::isfinite(error); }
    double particleSteps() const { return double(particles) * double(steps); }
    double particleStepsPerSecond() const
    {
        return wallSeconds > 0 ? particleSteps() / wallSeconds : 0.0;
    }
    std::string label() const
    {
        char text[64];
        std::snprintf(text, sizeof text, "%s dp=%.3g", setting.c_str(), dp);
        return text;
    }
};

/// Errors closer than this (relative) count as equal: settings that change nothing of the
/// result (a tighter tolerance than the error needs) differ in the last digits only.
constexpr double sameError = 1e-3;

/// The indices of the runs on the Pareto front of (wall time, error), both to be small: the
/// successful runs that no other successful run beats in both (at least as fast and at least
/// as accurate, better in one; errors within sameError of each other are equal). Ordered by
/// wall time, so the errors fall along it.
inline std::vector<std::size_t> paretoFront(const std::vector<SweepRun>& runs)
{
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
        if (runs[i].ok())
        {
            order.push_back(i);
        }
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b)
              {
                  return runs[a].wallSeconds != runs[b].wallSeconds
                             ? runs[a].wallSeconds < runs[b].wallSeconds
                             : runs[a].error < runs[b].error;
              });
    std::vector<std::size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i : order)
    {
        if (runs[i].error < best * (1 - sameError))
        {
            front.push_back(i);
            best = runs[i].error;
        }
    }
    return front;
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
inline std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\n") == std::string::npos)
    {
        return text;
    }
    std::string quoted = "\"";
    for (char c : text)
    {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

inline const char* csvHeader()
{
    return "case,setting,dp,particles,steps,wall_s,particle_steps,particle_steps_per_s,"
           "mean_ppe_iterations,error,pareto,status";
}

/// The runs as CSV, one line each after csvHeader(); `pareto` is 1 for the front's runs.
inline void writeCsv(std::ostream& out, const std::vector<SweepRun>& runs)
{
    const std::vector<std::size_t> front = paretoFront(runs);
    out << csvHeader() << "\n";
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
        const SweepRun& r = runs[i];
        char numbers[256];
        std::snprintf(numbers, sizeof numbers, "%.6g,%ld,%ld,%.3f,%.6g,%.4g,%.2f,%.6g,%d", r.dp,
                      r.particles, r.steps, r.wallSeconds, r.particleSteps(),
                      r.particleStepsPerSecond(), r.meanPpeIterations, r.error,
                      std::find(front.begin(), front.end(), i) != front.end() ? 1 : 0);
        out << csvField(r.caseName) << "," << csvField(r.setting) << "," << numbers << ","
            << csvField(r.status) << "\n";
    }
}

/// `text` as a gnuplot single-quoted string (a quote inside is written twice).
inline std::string gnuplotQuoted(const std::string& text)
{
    std::string quoted = "'";
    for (const char c : text)
    {
        quoted += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return quoted + "'";
}

/// The gnuplot script of a case: every successful run as a point of error against wall time
/// (log-log), one colour per setting, the Pareto front as a line through its runs, each
/// labelled by its setting and dp. The data are inline, so the script stands alone.
inline std::string frontScript(const std::vector<SweepRun>& runs, const std::string& title,
                               const std::string& errorName, const std::string& png)
{
    std::vector<std::string> settings;
    for (const SweepRun& r : runs)
    {
        if (r.ok() && std::find(settings.begin(), settings.end(), r.setting) == settings.end())
        {
            settings.push_back(r.setting);
        }
    }
    std::ostringstream gp;
    gp << "# gnuplot script written by speedVsError; run `gnuplot " << png.substr(0, png.size() - 4)
       << ".gp` in this folder\n"
       << "set terminal pngcairo size 1000,750 noenhanced\nset output '" << png << "'\n"
       << "set logscale xy\nset grid\nset key outside below maxrows 3\n";
    // Ranges with room for the labels, to the right of the points.
    double wallLow = std::numeric_limits<double>::infinity(), wallHigh = 0;
    double errorLow = wallLow, errorHigh = 0;
    for (const SweepRun& r : runs)
    {
        if (r.ok() && r.wallSeconds > 0 && r.error > 0)
        {
            wallLow = std::min(wallLow, r.wallSeconds);
            wallHigh = std::max(wallHigh, r.wallSeconds);
            errorLow = std::min(errorLow, r.error);
            errorHigh = std::max(errorHigh, r.error);
        }
    }
    if (wallHigh > 0)
    {
        gp << "set xrange [" << wallLow / 1.5 << ":" << wallHigh * 4 << "]\nset yrange ["
           << errorLow / 1.5 << ":" << errorHigh * 1.5 << "]\n";
    }
    gp << "set xlabel 'wall time of ispHMudFoam [s]'\nset ylabel " << gnuplotQuoted(errorName)
       << "\nset title " << gnuplotQuoted(title) << "\n";
    for (std::size_t s = 0; s < settings.size(); ++s)
    {
        gp << "$setting" << s << " << EOD\n";
        for (const SweepRun& r : runs)
        {
            if (r.ok() && r.setting == settings[s])
            {
                gp << r.wallSeconds << " " << r.error << "\n";
            }
        }
        gp << "EOD\n";
    }
    gp << "$front << EOD\n";
    for (std::size_t i : paretoFront(runs))
    {
        gp << runs[i].wallSeconds << " " << runs[i].error << " \"" << runs[i].label() << "\"\n";
    }
    gp << "EOD\nplot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \\\n"
       << "     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle";
    for (std::size_t s = 0; s < settings.size(); ++s)
    {
        gp << ", \\\n     $setting" << s << " using 1:2 with points pt " << 5 + 2 * (s % 4)
           << " ps 1.3 lc " << s + 1 << " title '" << settings[s] << "'";
    }
    gp << "\n";
    return gp.str();
}

/// The error levels of a table: 7, 5, 3, 2, 1.5 and 1 times the powers of ten, descending from
/// the first at or above the largest successful error to the last at or above the smallest.
inline std::vector<double> errorLevels(const std::vector<SweepRun>& runs)
{
    double lowest = std::numeric_limits<double>::infinity(), highest = 0;
    for (const SweepRun& r : runs)
    {
        if (r.ok() && r.error > 0)
        {
            lowest = std::min(lowest, r.error);
            highest = std::max(highest, r.error);
        }
    }
    std::vector<double> levels;
    if (highest <= 0)
    {
        return levels;
    }
    // Descending 5, 2, 1 x 10^k; of those at or above the largest error only the smallest.
    for (int k = static_cast<int>(std::ceil(std::log10(highest)));
         k >= static_cast<int>(std::floor(std::log10(lowest))); --k)
    {
        for (double m : {7.0, 5.0, 3.0, 2.0, 1.5, 1.0})
        {
            const double level = m * std::pow(10.0, k);
            if (level < lowest)
            {
                continue;
            }
            if (level >= highest && !levels.empty() && levels.back() >= highest)
            {
                levels.back() = level;
                continue;
            }
            levels.push_back(level);
        }
    }
    return levels;
}

/// The fastest successful run with error <= `level` (runs.size() when none reaches it).
inline std::size_t fastestReaching(const std::vector<SweepRun>& runs, double level)
{
    std::size_t best = runs.size();
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
        if (runs[i].ok() && runs[i].error <= level &&
            (best == runs.size() || runs[i].wallSeconds < runs[best].wallSeconds))
        {
            best = i;
        }
    }
    return best;
}

/// The Markdown table of the fastest setting per error level (only the levels whose fastest
/// run differs from the next looser level's are kept, with the loosest one).
inline std::string fastestTable(const std::vector<SweepRun>& runs)
{
    std::ostringstream md;
    md << "| error at most | fastest setting | dp | particles | wall s | particle-steps | "
          "PPE it/step | its error |\n|---|---|---|---|---|---|---|---|\n";
    std::size_t previous = runs.size() + 1;
    for (double level : errorLevels(runs))
    {
        const std::size_t i = fastestReaching(runs, level);
        if (i == runs.size() || i == previous)
        {
            continue;
        }
        previous = i;
        const SweepRun& r = runs[i];
        char line[256];
        std::snprintf(line, sizeof line, "| %.3g | %s | %g | %ld | %.2f | %.3g | %.1f | %.3g |\n",
                      level, r.setting.c_str(), r.dp, r.particles, r.wallSeconds, r.particleSteps(),
                      r.meanPpeIterations, r.error);
        md << line;
    }
    return md.str();
}

} // namespace ISPH::bench
