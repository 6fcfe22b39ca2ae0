#pragma once
// constant/domain: written by blockParticles, read by the solver (as blockMesh writes
// constant/polyMesh): particle spacing, the box particles must stay in, periodic directions.

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

struct Domain
{
    scalar dp = 0;   // initial particle spacing L0 (m)
    vector min, max; // particles leaving this box stop the run
    bool periodicX = false;
    bool periodicZ = false;

    vector size() const { return max - min; }
    bool contains(scalar x, scalar z) const
    {
        return x >= min.x && x <= max.x && z >= min.z && z <= max.z;
    }

    /// Reads dp, min, max, periodic (a list of the words x and z).
    static Domain read(const Dictionary& dict);
    /// Reads min, max, periodic only (dp given by the caller).
    static Domain readBounds(const Dictionary& dict, scalar dp);
    /// The dictionary text of constant/domain (with a FoamFile header).
    std::string toDictionaryText() const;
};

} // namespace ISPH
