#pragma once
// The errors of the verification tutorials against their references, as the verification
// tests and the benchmarks (bench/speedVsError, bench/damBreakTimeToSolution) both compute
// them, and the figures of ispHMudFoam's run summary. No test framework here: the benchmarks
// include it too.

#include "ISPH/io/ParticleIO.hpp"
#include "ISPH/theory/DamBreak.hpp"
#include "ISPH/theory/TaylorGreen.hpp"
#include "TutorialCase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ISPH::testing
{

/// A number of ispHMudFoam's run summary, e.g. summaryValue(log, "wall time") (s),
/// summaryValue(log, "steps") or summaryValue(log, "mean PPE iterations"); 0 when absent.
inline double summaryValue(const std::string& log, const std::string& name)
{
    const std::string key =
        name + std::string(21 - std::min<std::size_t>(21, name.size()), ' ') + "= ";
    const auto at = log.find(key);
    return at == std::string::npos ? 0.0 : std::atof(log.c_str() + at + key.size());
}

/// The data lines of a function object's .dat file: one row of numbers each (comment lines
/// skipped); none when the file is missing.
inline std::vector<std::vector<double>> readDataRows(const std::string& path)
{
    std::ifstream in(path);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream values(line);
        rows.emplace_back();
        for (double value; values >> value;)
        {
            rows.back().push_back(value);
        }
    }
    return rows;
}

/// Water at rest in a tank: the pressure against rho g (eta + dp/2 - z), eta the mean level of
/// the free-surface particles (the fluid particles within dp/2 of the highest one), whose
/// centres lie half a spacing below the free surface (their Dirichlet pressure rho g dp/2,
/// `freeSurface { surfacePressure halfSpacing; }`).
struct HydrostaticErrors
{
    scalar pressure = 0; // interior (z < eta - 2 dp) L2 error over rho g H
    scalar levelRms = 0; // RMS deviation of the surface particles from eta (m)
    scalar maxSpeed = 0; // largest |u| of the fluid (m/s)
};

inline HydrostaticErrors hydrostaticErrors(const ParticleSet& particles, scalar H, scalar dp,
                                           scalar rho = 1000, scalar g = 9.81)
{
    scalar top = -1;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid)
        {
            top = std::max(top, particles.z[i]);
        }
    }
    HydrostaticErrors errors;
    scalar levelSum = 0, levelSquares = 0;
    int surface = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        errors.maxSpeed = std::max(errors.maxSpeed, std::hypot(particles.u[i], particles.w[i]));
        if (particles.z[i] > top - 0.5 * dp)
        {
            levelSum += particles.z[i];
            levelSquares += particles.z[i] * particles.z[i];
            ++surface;
        }
    }
    const scalar eta = levelSum / std::max(surface, 1);
    errors.levelRms = std::sqrt(std::max(0.0, levelSquares / std::max(surface, 1) - eta * eta));
    scalar squares = 0;
    int interior = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.kind[i] == ParticleKind::fluid && particles.z[i] < eta - 2 * dp)
        {
            const scalar exact = rho * g * (eta + 0.5 * dp - particles.z[i]);
            squares += (particles.p[i] - exact) * (particles.p[i] - exact);
            ++interior;
        }
    }
    errors.pressure = std::sqrt(squares / std::max(interior, 1)) / (rho * g * H);
    return errors;
}

/// The Taylor-Green vortex: the kinetic-energy decay rate fitted (least squares of
/// log(E/E0) against t) over every written time of `tutorial`, and the number of times.
struct EnergyDecayFit
{
    scalar rate = 0;
    int times = 0;
};

inline EnergyDecayFit taylorGreenEnergyDecayRate(const TutorialCase& tutorial)
{
    scalar st = 0, sy = 0, stt = 0, sty = 0;
    int n = 0;
    scalar energy0 = 0;
    for (const auto& folder : tutorial.times())
    {
        scalar t = 0;
        const ParticleSet particles =
            readParticles(tutorial.path(folder.name + "/particles.vtp"), &t);
        // Energy per unit mass (the solver sets the masses from the kernel at its start).
        scalar energy = 0, mass = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            energy += 0.5 * particles.mass[i] *
                      (particles.u[i] * particles.u[i] + particles.w[i] * particles.w[i]);
            mass += particles.mass[i];
        }
        energy /= mass;
        energy0 = n == 0 ? energy : energy0;
        const scalar y = std::log(energy / energy0);
        st += t;
        sy += y;
        stt += t * t;
        sty += t * y;
        ++n;
    }
    EnergyDecayFit fit;
    fit.times = n;
    fit.rate = n > 1 ? -(n * sty - st * sy) / (n * stt - st * st) : 0.0;
    return fit;
}

/// Front x/a of the dam break (column width a) at every written time, with its
/// T = t sqrt(2 g / a).
inline std::vector<std::pair<scalar, scalar>> surgeFront(const TutorialCase& tutorial, scalar a,
                                                         scalar g = 9.81)
{
    std::vector<std::pair<scalar, scalar>> front;
    for (const auto& folder : tutorial.times())
    {
        scalar t = 0;
        const ParticleSet particles =
            readParticles(tutorial.path(folder.name + "/particles.vtp"), &t);
        scalar x = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] == ParticleKind::fluid)
            {
                x = std::max(x, particles.x[i]);
            }
        }
        front.emplace_back(t * std::sqrt(2 * g / a), x / a);
    }
    return front;
}

/// The surge front against Martin & Moyce (1952) over 0.832 <= T <= 2.5: mean and largest
/// |front / measured - 1|, over `times` written times.
struct SurgeFrontError
{
    scalar mean = 0, largest = 0;
    int times = 0;
};

inline SurgeFrontError surgeFrontError(const std::vector<std::pair<scalar, scalar>>& front)
{
    SurgeFrontError error;
    scalar sum = 0;
    for (const auto& [T, Z] : front)
    {
        if (T < 0.832 || T > 2.5)
        {
            continue;
        }
        const scalar e = std::abs(Z / martinMoyceSurgeFront(T) - 1);
        sum += e;
        error.largest = std::max(error.largest, e);
        ++error.times;
    }
    error.mean = sum / std::max(error.times, 1);
    return error;
}

} // namespace ISPH::testing
