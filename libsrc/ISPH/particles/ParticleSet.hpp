#pragma once
// The particles as flat arrays (structure of arrays), DualSPHysics style.

#include "ISPH/core/Types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ISPH
{

/// What a particle is: fluid moves; wall is the paper's solid boundary row (section 3.3),
/// which takes part in the pressure Poisson equation; dummy are the artificial rows outside
/// it, giving kernel support and repulsion only.
enum class ParticleKind : std::uint8_t
{
    fluid = 0,
    wall = 1,
    dummy = 2
};

const char* kindName(ParticleKind kind);

/// Structure-of-arrays particle storage. Every per-particle array has size(); the boundary
/// geometry arrays (wallNormal, wallDistance) are zero and `patch` is noPatch for fluid particles.
class ParticleSet
{
public:
    /// The patch of a particle that belongs to no wall (every fluid particle).
    static constexpr std::int32_t noPatch = -1;

    std::vector<scalar> x, z;        // position (m)
    std::vector<scalar> u, w;        // velocity (m/s)
    std::vector<scalar> p;           // pressure (Pa)
    std::vector<scalar> rho;         // density (kg/m3)
    std::vector<scalar> mass;        // kg per unit width (2D)
    std::vector<std::uint8_t> phase; // index into the phase list of transportProperties
    std::vector<ParticleKind> kind;  // fluid / wall / dummy
    std::vector<label> id;           // stable identifier, kept through reordering
    std::vector<scalar> wallNormalX; // boundary particles: unit normal pointing into the fluid
    std::vector<scalar> wallNormalZ;
    std::vector<scalar> wallDistance; // boundary particles: distance behind the wall surface
    std::vector<std::int32_t> patch;  // boundary particles: index into patchNames, else noPatch

    /// The names of the walls, in the order of blockParticlesDict's `walls { }`; a wall's
    /// boundary particles (wall row and dummy rows) carry its index as `patch`.
    std::vector<std::string> patchNames;

    std::size_t size() const { return x.size(); }
    bool empty() const { return x.empty(); }

    void resize(std::size_t n);
    void reserve(std::size_t n);
    void clear() { resize(0); }

    /// Appends one particle; boundary geometry zero, patch noPatch.
    void push(scalar px, scalar pz, ParticleKind k, std::uint8_t ph, scalar m, scalar density);

    /// Reorders every array: new particle i is old particle order[i] (no allocation once the
    /// internal scratch arrays have grown).
    void reorder(const std::vector<std::size_t>& order);

    /// Number of particles of the kind.
    std::size_t count(ParticleKind k) const;

    /// Index of the patch called `name` in patchNames (to select a wall by name); throws
    /// FatalError listing the patch names when there is none of that name.
    std::int32_t patchIndex(const std::string& name) const;

    /// Number of particles whose patch is `index`.
    std::size_t countInPatch(std::int32_t index) const;

    /// The scalar arrays by name, for generic I/O: (name, array) pairs.
    struct ScalarField
    {
        const char* name;
        std::vector<scalar> ParticleSet::*field;
    };
    static const std::vector<ScalarField>& scalarFields();

private:
    std::vector<scalar> scratchScalar_;
    std::vector<label> scratchLabel_;
    std::vector<std::uint8_t> scratchByte_;
    std::vector<ParticleKind> scratchKind_;
    std::vector<std::int32_t> scratchPatch_;
};

} // namespace ISPH
