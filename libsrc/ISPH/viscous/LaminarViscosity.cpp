#include "ISPH/viscous/LaminarViscosity.hpp"

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

ViscousTerm ViscousTerm::read(const Dictionary& schemes, scalar dp)
{
    ViscousTerm term;
    term.average = schemes.getWordOrDefault("viscosityAverage", {"harmonic", "arithmetic"},
                                            "harmonic") == "arithmetic"
                       ? Average::arithmetic
                       : Average::harmonic;
    term.dp = dp;
    return term;
}

void addViscousAcceleration(const NeighbourList& list, const ParticleSet& particles,
                            const ParticleFields& fields, const ViscousTerm& term,
                            std::vector<scalar>& ax, std::vector<scalar>& az)
{
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        if (particles.kind[i] != ParticleKind::fluid)
        {
            continue;
        }
        scalar sumX = 0;
        scalar sumZ = 0;
        term.forEachPair(list, particles, fields, i,
                         [&](int j, scalar c, scalar beta)
                         {
                             sumX += c * (beta * (particles.u[i] - particles.u[j]));
                             sumZ += c * (beta * (particles.w[i] - particles.w[j]));
                         });
        ax[i] += sumX / particles.mass[i];
        az[i] += sumZ / particles.mass[i];
    }
}

} // namespace ISPH
