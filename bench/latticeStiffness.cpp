// The lattice stiffness of the pressure gradient (sph/LatticeStiffness.hpp) for each kernel
// over a range of h / dp: the least stiff shear mode (negative: the particle arrangement is
// unstable under positive pressure) and the long-wave shear moduli (the elastic stiffness that
// shortens a standing wave's period). The table of the README's "Lattice stiffness".
//   latticeStiffness [hOverDp ...]   (default 1.2 1.3 1.4 1.5 1.6 1.8 2.0)

#include "ISPH/sph/LatticeStiffness.hpp"
#include "ISPH/dictionary/Dictionary.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace ISPH;

int main(int argc, char** argv)
{
    std::vector<scalar> ratios{1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0};
    if (argc > 1)
    {
        ratios.clear();
        for (int a = 1; a < argc; ++a)
        {
            ratios.push_back(std::atof(argv[a]));
        }
    }
    std::printf("%-12s %7s %10s %16s %10s %10s\n", "kernel", "h/dp", "min K", "at k dp", "S",
                "S_diag");
    for (const char* const type : {"hybrid", "cubicSpline", "WendlandC2"})
    {
        for (const scalar ratio : ratios)
        {
            const Dictionary dict = Dictionary::readString(
                std::string("type ") + type + "; hOverDp " + std::to_string(ratio) + ";", "kernel");
            const Discretisation discretisation(dict, 1.0);
            const LatticeStiffness s = latticeStiffnessSummary(discretisation);
            std::printf("%-12s %7.2f %+10.5f %7.3f %7.3f  %+10.4f %+10.4f%s\n", type, ratio,
                        s.minimum, s.minimumWaveNumber.x, s.minimumWaveNumber.z, s.shear,
                        s.diagonalShear, s.minimum < 0 ? "  unstable" : "");
        }
    }
}
