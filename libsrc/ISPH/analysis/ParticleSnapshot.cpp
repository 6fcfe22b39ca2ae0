#include "ISPH/analysis/ParticleSnapshot.hpp"

#include "ISPH/analysis/Gnuplot.hpp"
#include "ISPH/case/TimeFolders.hpp"
#include "ISPH/core/Error.hpp"
#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/io/AtomicFile.hpp"
#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/particles/Phases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace ISPH
{

namespace
{

namespace fs = std::filesystem;

// The field's values at the particles of `path`, and the key's label.
std::vector<scalar> fieldValues(const std::string& path, const ParticleSet& particles,
                                const std::string& field, std::string& label)
{
    std::vector<scalar> values(particles.size());
    if (field == "phase" || field == "kind")
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            values[i] = field == "phase" ? particles.phase[i]
                                         : static_cast<scalar>(static_cast<int>(particles.kind[i]));
        }
        label = field;
    }
    else if (field == "p" || field == "rho")
    {
        values = field == "p" ? particles.p : particles.rho;
        label = field == "p" ? "p [Pa]" : "rho [kg/m3]";
    }
    else if (field == "U")
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            values[i] = std::hypot(particles.u[i], particles.w[i]);
        }
        label = "|U| [m/s]";
    }
    else
    {
        values = readParticleArray(path, field);
        if (values.size() != particles.size())
        {
            throw FatalError(path + ": no field '" + field +
                             "' (particleSnapshot draws phase, p, U, rho, kind or a scalar array "
                             "of the file, such as mu and strainRate when a rheology is on)");
        }
        label = field;
    }
    return values;
}

std::string gnuplotString(const std::string& text)
{
    std::string quoted = "'";
    for (const char c : text)
    {
        quoted += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return quoted + "'";
}

} // namespace

ParticleSnapshotResult runParticleSnapshot(const ParticleSnapshotOptions& options)
{
    std::vector<TimeFolder> folders;
    for (const TimeFolder& folder : listTimeFolders(options.caseDir, "particles.vtp"))
    {
        if (options.times.contains(folder.value))
        {
            folders.push_back(folder);
        }
    }
    const std::string where = fs::absolute(options.caseDir).lexically_normal().string();
    if (folders.empty())
    {
        throw FatalError("particleSnapshot: no time folder with particles.vtp in " + where +
                         (options.times.bounded() ? " within -time" : "") +
                         ": run blockParticles (and ispHMudFoam) first");
    }
    if (options.latestTime || !options.times.bounded())
    {
        folders.erase(folders.begin(), folders.end() - 1);
    }
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    {
        throw FatalError("particleSnapshot: gnuplot is not on PATH: install the Debian package "
                         "gnuplot-nox (./Allwmake does)");
    }
    std::vector<std::string> phaseNames;
    const fs::path transport = fs::path(options.caseDir) / "constant/transportProperties";
    if (fs::exists(transport))
    {
        const Phases list(Dictionary::readFile(transport.string()));
        for (std::size_t p = 0; p < list.size(); ++p)
        {
            phaseNames.push_back(list[p].name);
        }
    }

    ParticleSnapshotResult result;
    for (const TimeFolder& folder : folders)
    {
        const std::string path =
            (fs::path(options.caseDir) / folder.name / "particles.vtp").string();
        const ParticleSet particles = readParticles(path);
        std::string label;
        const std::vector<scalar> values = fieldValues(path, particles, options.field, label);

        scalar xMin = std::numeric_limits<scalar>::max(), xMax = -xMin, zMin = xMin, zMax = -xMin;
        scalar vMin = std::numeric_limits<scalar>::max(), vMax = -vMin;
        std::size_t fluid = 0;
        std::ostringstream data, walls;
        data.precision(7);
        walls.precision(7);
        data << "# particleSnapshot: " << path << ", t = " << folder.name << " s\n# x [m]  z [m]  "
             << label << "  (fluid particles; the boundary particles after the blank line)\n";
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            xMin = std::min(xMin, particles.x[i]);
            xMax = std::max(xMax, particles.x[i]);
            zMin = std::min(zMin, particles.z[i]);
            zMax = std::max(zMax, particles.z[i]);
            if (particles.kind[i] == ParticleKind::fluid || options.field == "kind")
            {
                data << particles.x[i] << ' ' << particles.z[i] << ' ' << values[i] << '\n';
                vMin = std::min(vMin, values[i]);
                vMax = std::max(vMax, values[i]);
                ++fluid;
            }
            else
            {
                walls << particles.x[i] << ' ' << particles.z[i] << '\n';
            }
        }
        data << "\n\n" << walls.str();
        const std::string dir =
            (fs::path(options.caseDir) / "postProcessing/particleSnapshot" / folder.name).string();
        fs::create_directories(dir);
        writeTextAtomically(dir + "/" + options.field + ".dat", data.str());

        // The picture keeps the case's aspect ratio unless that would make it thinner than
        // 1/6 of its width (a long flume): then z is stretched, and the title says so.
        const scalar xSpan = std::max(xMax - xMin, scalar(1e-9));
        const scalar zSpan = std::max(zMax - zMin, scalar(1e-9));
        const scalar aspect = zSpan / xSpan;
        const bool trueAspect = aspect >= 1.0 / 6 && aspect <= 3;
        const int plotWidth = options.width - 250;
        const int height =
            trueAspect ? static_cast<int>(plotWidth * aspect) + 160 : plotWidth / 6 + 160;
        // Point size from the mean spacing: sqrt(area / particles) in pixels (pngcairo's point
        // type 7 of size 1 is about 6 pixels across).
        const scalar spacing =
            std::sqrt(xSpan * zSpan / std::max<std::size_t>(particles.size(), 1));
        const scalar pixels = spacing / xSpan * plotWidth;
        const scalar pointSize = std::clamp(pixels / 6, scalar(0.05), scalar(1.5));
        std::ostringstream gp;
        gp << "# gnuplot script written by particleSnapshot; run `gnuplot " << options.field
           << ".gp` here\nset terminal pngcairo size " << options.width << "," << height
           << " noenhanced\nset output '" << options.field << ".png'\n"
           << "set xlabel 'x [m]'\nset ylabel 'z [m]'\n"
           << "set title "
           << gnuplotString("t = " + folder.name + " s: " + label + ", " + std::to_string(fluid) +
                            " particles" + (trueAspect ? "" : " (vertical scale stretched)"))
           << "\n"
           << "set xrange [" << xMin - 0.01 * xSpan << ":" << xMax + 0.01 * xSpan << "]\n"
           << "set yrange [" << zMin - 0.02 * zSpan << ":" << zMax + 0.02 * zSpan << "]\n"
           << (trueAspect ? "set size ratio -1\n" : "") << "unset key\nset cblabel "
           << gnuplotString(label) << "\n";
        if (options.field == "phase" || options.field == "kind")
        {
            const int named = options.field == "phase" ? static_cast<int>(phaseNames.size()) : 3;
            const int levels = std::max({1, named, static_cast<int>(std::round(vMax)) + 1});
            const char* colours[] = {"#1f77b4", "#8c564b", "#2ca02c", "#d62728", "#9467bd"};
            gp << "set palette defined (";
            for (int p = 0; p < levels; ++p) // one flat colour per level
            {
                gp << (p ? ", " : "") << p - 0.5 << " '" << colours[p % 5] << "', " << p + 0.5
                   << " '" << colours[p % 5] << "'";
            }
            gp << ")\n"
               << "set cbrange [-0.5:" << levels - 0.5 << "]\nset cbtics (";
            for (int p = 0; p < levels; ++p)
            {
                std::string name = std::to_string(p);
                if (options.field == "phase" && p < static_cast<int>(phaseNames.size()))
                {
                    name = phaseNames[p];
                }
                else if (options.field == "kind")
                {
                    name = p == 0 ? "fluid" : p == 1 ? "wall" : "dummy";
                }
                gp << (p ? ", " : "") << gnuplotString(name) << " " << p;
            }
            gp << ")\n";
        }
        else
        {
            gp << "set palette rgb 33,13,10\n";
            if (vMax > vMin)
            {
                gp << "set cbrange [" << vMin << ":" << vMax << "]\n";
            }
        }
        gp << "plot '" << options.field << ".dat' index 0 using 1:2:3 with points pt 7 ps "
           << pointSize << " lc palette";
        if (!walls.str().empty())
        {
            gp << ", \\\n     '' index 1 using 1:2 with points pt 7 ps " << pointSize
               << " lc rgb '#999999'";
        }
        gp << "\n";
        if (!plotWithGnuplot(dir, options.field + ".gp", gp.str()))
        {
            throw FatalError("particleSnapshot: gnuplot failed on " + dir + "/" + options.field +
                             ".gp (see " + options.field + ".gp.log there)");
        }
        result.images.push_back(dir + "/" + options.field + ".png");
        result.times.push_back(folder.value);
        result.particles = particles.size();
    }
    return result;
}

} // namespace ISPH
