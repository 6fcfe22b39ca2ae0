#include "ISPH/case/Domain.hpp"

#include <sstream>

namespace ISPH
{

Domain Domain::read(const Dictionary& dict)
{
    const scalar dp = dict.get<scalar>("dp");
    if (!(dp > 0))
    {
        dict.error("dp", "particle spacing must be positive");
    }
    return readBounds(dict, dp);
}

Domain Domain::readBounds(const Dictionary& dict, scalar dp)
{
    Domain domain;
    domain.dp = dp;
    domain.min = dict.get<vector>("min");
    domain.max = dict.get<vector>("max");
    if (!(domain.max.x > domain.min.x && domain.max.z > domain.min.z))
    {
        dict.error("max", "must be above and right of min");
    }
    for (const auto& direction : dict.getOrDefault<std::vector<word>>("periodic", {}))
    {
        if (direction == "x")
        {
            domain.periodicX = true;
        }
        else if (direction == "z")
        {
            domain.periodicZ = true;
        }
        else
        {
            dict.error("periodic", "'" + direction + "' is not a direction (x or z)");
        }
    }
    return domain;
}

std::string Domain::toDictionaryText() const
{
    std::ostringstream out;
    out << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
        << "    object domain;\n}\n"
        << "// Written by blockParticles from system/blockParticlesDict; do not edit.\n\n"
        << "dp       " << formatScalar(dp) << ";\n"
        << "min      (" << formatScalar(min.x) << " " << formatScalar(min.z) << ");\n"
        << "max      (" << formatScalar(max.x) << " " << formatScalar(max.z) << ");\n"
        << "periodic (" << (periodicX ? "x" : "") << (periodicX && periodicZ ? " " : "")
        << (periodicZ ? "z" : "") << ");\n";
    return out.str();
}

} // namespace ISPH
