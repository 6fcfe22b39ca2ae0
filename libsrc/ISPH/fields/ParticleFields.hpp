#pragma once
// The per-particle state that the step derives from the particles and that the operators
// read: number density, the free-surface flags with their normals and curvature, and the
// viscosity. Sized once per particle count (no allocation in the time loop). What only one
// stage needs for itself (old positions, an acceleration, a shift) is that stage's own
// scratch, not a field here.

#include "ISPH/core/Types.hpp"

#include <cstdint>
#include <vector>

namespace ISPH
{

struct ParticleFields
{
    std::vector<scalar> sigma;             // particle number density sum_j W_ij (section 2)
    std::vector<std::uint8_t> freeSurface; // 1 where eq. 15 flags the particle
    std::vector<scalar> surfaceNormalX;    // outward unit normal of free-surface particles
    std::vector<scalar> surfaceNormalZ;
    // the Dirichlet pressure of free-surface particles (Pa): the column of fluid between the
    // particle's centre and the free surface (boundaries/FreeSurface.hpp); 0 elsewhere
    std::vector<scalar> surfacePressure;
    std::vector<scalar> curvature; // eq. 18's curvature factor of free-surface particles
    std::vector<scalar> mu;        // dynamic viscosity (Pa s)
    // eq. 21's colour, only in a case with two phases and `interfaceTreatment modified`
    // (empty otherwise: every pair then has k = 1; sph/InterfaceColour.hpp)
    std::vector<scalar> colour;

    void resize(std::size_t n)
    {
        for (auto* array :
             {&sigma, &surfaceNormalX, &surfaceNormalZ, &surfacePressure, &curvature, &mu})
        {
            array->resize(n, 0.0);
        }
        freeSurface.resize(n, 0);
    }
};

} // namespace ISPH
