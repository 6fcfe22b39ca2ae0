#pragma once
// A square lattice patch as the solver sets it up (dp = 0.01 m, by default the hybrid kernel at
// h = 1.3 dp),
// built by blockParticles from dictionary text, and the worst error of an operator over
// chosen particles: what the operator tests share (OperatorTest.cpp, the rheology tests).

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/Phases.hpp"
#include "ISPH/setup/BlockParticles.hpp"
#include "ISPH/sph/Discretisation.hpp"
#include "ISPH/sph/InterParticleAverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace ISPH::testing
{

constexpr scalar dp = 0.01;
constexpr scalar rho0 = 1000;  // water
constexpr scalar nu = 1e-6;    // water
constexpr scalar length = 0.1; // the length scale of the test fields (m)

const char* const waterTransport = "phases (water); water { rho 1000; nu 1e-6; }";

/// The tutorials' kernel (eq. 27 at h = 1.3 dp).
const char* const hybridKernel = "type hybrid; hOverDp 1.3; splineWeight 0.1;";

/// A 24 x 24 water patch on [0, 0.24]^2 without walls.
const char* const waterSquare =
    "dp 0.01; fluid { water { type box; min (0 0); max (0.24 0.24); phase water; } }";

/// A lattice patch built by blockParticles from dictionary text, as the solver sets it up:
/// masses m = rho0 / sigma0 of each particle's phase, the neighbour list with the normalised
/// kernel gradient, the number density sigma (and rho = m sigma), and mu = rho0 nu per phase.
struct LatticePatch
{
    Dictionary transport;
    Dictionary blocks;
    Dictionary kernelDict;
    Phases phases;
    BlockParticles builder;
    ParticleSet particles;
    Domain domain;
    Discretisation discretisation;
    NeighbourList list;
    ParticleFields fields;
    vector edgeMin, edgeMax; // the patch edge: the fluid cells' bounding box

    explicit LatticePatch(const std::string& blockText,
                          const std::string& transportText = waterTransport,
                          const std::string& kernelText = hybridKernel)
        : transport(Dictionary::readString(transportText, "constant/transportProperties")),
          blocks(Dictionary::readString(blockText, "system/blockParticlesDict")),
          kernelDict(Dictionary::readString(kernelText, "kernel")), phases(transport),
          builder(blocks, phases, vector{}), particles(builder.generate()),
          domain(builder.domain()), discretisation(kernelDict, domain.dp),
          list(domain, discretisation.table())
    {
        discretisation.setMasses(particles, phases);
        list.setGradientScale(discretisation.gradientScale());
        fields.resize(particles.size());
        const scalar huge = std::numeric_limits<scalar>::max();
        edgeMin = {huge, huge};
        edgeMax = {-huge, -huge};
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const Phase& phase = phases[particles.phase[i]];
            fields.mu[i] = phase.rho * phase.nu;
            if (particles.kind[i] == ParticleKind::fluid)
            {
                edgeMin = {std::min(edgeMin.x, particles.x[i] - dp / 2),
                           std::min(edgeMin.z, particles.z[i] - dp / 2)};
                edgeMax = {std::max(edgeMax.x, particles.x[i] + dp / 2),
                           std::max(edgeMax.z, particles.z[i] + dp / 2)};
            }
        }
        update();
    }

    /// The neighbour list and the number density at the current positions.
    void update()
    {
        list.build(particles);
        computeNumberDensity(list, discretisation.table(), discretisation.sigma0(), particles,
                             fields.sigma);
    }

    scalar support() const { return discretisation.kernel().supportRadius(); }

    /// Distance of particle i from the patch edge across the non-periodic directions.
    scalar edgeDistance(std::size_t i) const
    {
        scalar distance = std::numeric_limits<scalar>::max();
        if (!domain.periodicX)
        {
            distance = std::min({distance, particles.x[i] - edgeMin.x, edgeMax.x - particles.x[i]});
        }
        if (!domain.periodicZ)
        {
            distance = std::min({distance, particles.z[i] - edgeMin.z, edgeMax.z - particles.z[i]});
        }
        return distance;
    }

    /// A fluid particle whose support, and its neighbours' supports, lie inside the patch
    /// (more than 2 x 2h from the edge): the pair coefficients A_ij hold sigma_j as well as
    /// sigma_i, so an operator is exact only where its neighbours have the lattice sigma0 too.
    bool interior(std::size_t i) const
    {
        return particles.kind[i] == ParticleKind::fluid && edgeDistance(i) > 2 * support();
    }

    /// f(x, z) at the fluid particles, 0 at the boundary particles (walls at rest).
    template <class Function> std::vector<scalar> sample(Function f) const
    {
        std::vector<scalar> values(particles.size(), 0.0);
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.kind[i] == ParticleKind::fluid)
            {
                values[i] = f(particles.x[i], particles.z[i]);
            }
        }
        return values;
    }
};

/// The largest deviation |computed - exact| over the particles added, relative to the largest
/// |exact| (or to a scale given for an exact value of zero).
class WorstError
{
public:
    void add(vector computed, vector exact)
    {
        worst_ = std::max(worst_, mag(computed - exact));
        scale_ = std::max(scale_, mag(exact));
        ++count_;
    }
    void add(scalar computed, scalar exact) { add(vector{computed, 0}, vector{exact, 0}); }

    scalar relative() const { return worst_ / scale_; }
    scalar relativeTo(scalar scale) const { return worst_ / scale; }
    std::size_t count() const { return count_; }

private:
    scalar worst_ = 0;
    scalar scale_ = 0;
    std::size_t count_ = 0;
};

} // namespace ISPH::testing
