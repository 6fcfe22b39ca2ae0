#pragma once
// Per-particle work arrays of the solver, sized once per particle count (no allocation in
// the time loop).

#include "ISPH/core/Types.hpp"

#include <cstdint>
#include <vector>

namespace ISPH
{

struct FlowFields
{
    std::vector<scalar> sigma;             // particle number density sum_j W_ij (section 2)
    std::vector<std::uint8_t> freeSurface; // 1 where eq. 15 flags the particle
    bool mirrorParticles = false;          // complete the support at the free surface (eqs. 16-19)
    std::vector<scalar> surfaceNormalX;    // outward unit normal of free-surface particles
    std::vector<scalar> surfaceNormalZ;
    std::vector<scalar> curvature;      // eq. 18's curvature factor of free-surface particles
    std::vector<scalar> mu;             // dynamic viscosity (Pa s)
    std::vector<scalar> ax, az;         // an acceleration (work array)
    std::vector<scalar> xOld, zOld;     // positions at the start of the step
    std::vector<scalar> uOld, wOld;     // velocities at the start of the step
    std::vector<scalar> dp;             // pressure increment of a correction sweep
    std::vector<scalar> shiftX, shiftZ; // particle shifting displacement

    void resize(std::size_t n)
    {
        for (auto* array : {&sigma, &surfaceNormalX, &surfaceNormalZ, &curvature, &mu, &ax, &az,
                            &xOld, &zOld, &uOld, &wOld, &dp, &shiftX, &shiftZ})
        {
            array->resize(n, 0.0);
        }
        freeSurface.resize(n, 0);
    }
};

} // namespace ISPH
