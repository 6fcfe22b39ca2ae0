#include "ISPH/particles/ParticleSet.hpp"

#include "ISPH/core/Error.hpp"

#include <algorithm>

namespace ISPH
{

const char* kindName(ParticleKind kind)
{
    switch (kind)
    {
    case ParticleKind::fluid:
        return "fluid";
    case ParticleKind::wall:
        return "wall";
    case ParticleKind::dummy:
        return "dummy";
    }
    return "unknown";
}

const std::vector<ParticleSet::ScalarField>& ParticleSet::scalarFields()
{
    static const std::vector<ScalarField> fields = {
        {"x", &ParticleSet::x},
        {"z", &ParticleSet::z},
        {"u", &ParticleSet::u},
        {"w", &ParticleSet::w},
        {"p", &ParticleSet::p},
        {"rho", &ParticleSet::rho},
        {"mass", &ParticleSet::mass},
        {"wallNormalX", &ParticleSet::wallNormalX},
        {"wallNormalZ", &ParticleSet::wallNormalZ},
        {"wallDistance", &ParticleSet::wallDistance},
    };
    return fields;
}

void ParticleSet::resize(std::size_t n)
{
    for (const auto& field : scalarFields())
    {
        (this->*field.field).resize(n, 0.0);
    }
    phase.resize(n, 0);
    kind.resize(n, ParticleKind::fluid);
    id.resize(n, 0);
    patch.resize(n, noPatch);
}

void ParticleSet::reserve(std::size_t n)
{
    for (const auto& field : scalarFields())
    {
        (this->*field.field).reserve(n);
    }
    phase.reserve(n);
    kind.reserve(n);
    id.reserve(n);
    patch.reserve(n);
}

void ParticleSet::push(scalar px, scalar pz, ParticleKind k, std::uint8_t ph, scalar m,
                       scalar density)
{
    const std::size_t i = size();
    resize(i + 1);
    x[i] = px;
    z[i] = pz;
    kind[i] = k;
    phase[i] = ph;
    mass[i] = m;
    rho[i] = density;
    id[i] = static_cast<label>(i);
}

namespace
{
template <class T>
void permute(std::vector<T>& array, const std::vector<std::size_t>& order, std::vector<T>& scratch)
{
    scratch.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        scratch[i] = array[order[i]];
    }
    array.swap(scratch);
}
} // namespace

void ParticleSet::reorder(const std::vector<std::size_t>& order)
{
    for (const auto& field : scalarFields())
    {
        permute(this->*field.field, order, scratchScalar_);
    }
    permute(id, order, scratchLabel_);
    permute(phase, order, scratchByte_);
    permute(kind, order, scratchKind_);
    permute(patch, order, scratchPatch_);
}

std::size_t ParticleSet::count(ParticleKind k) const
{
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

std::int32_t ParticleSet::patchIndex(const std::string& name) const
{
    const auto found = std::find(patchNames.begin(), patchNames.end(), name);
    if (found != patchNames.end())
    {
        return static_cast<std::int32_t>(found - patchNames.begin());
    }
    std::string list;
    for (const auto& patchName : patchNames)
    {
        list += " " + patchName;
    }
    throw FatalError("unknown patch '" + name + "'; the particles' patches are:" +
                     (list.empty() ? std::string(" none (no walls)") : list));
}

std::size_t ParticleSet::countInPatch(std::int32_t index) const
{
    return static_cast<std::size_t>(std::count(patch.begin(), patch.end(), index));
}

} // namespace ISPH
