#pragma once
// The free-surface particles' velocity filter (beyond the paper; README.md, "Standing wave").
//
// A free-surface particle carries the Dirichlet condition P = 0, so the Poisson equation puts
// no constraint on its own volume: the surface row can bunch and spread along the surface
// with no pressure to resist it, held only by the tilt of its normal (-grad sigma), which
// turns gravity into a tangential force. That spring is not conservative. In a tank at rest
// (dp = 0.01 m) it grows oscillations of the surface row with wavelengths of 4 to 6 dp, mostly
// along the surface, at about 0.35 1/s in velocity, from 8 s on. Its growth rises as the
// time step falls (0.43 1/s at dt = 5e-4 s), so it is the spatial operator's, and more
// incompressibility sweeps do not remove it (0.41 1/s with 6). (The surface noise that grows
// on the h/50 standing wave after 10 s is another: the filter does not remove it.)
//
// The filter relaxes each free-surface particle towards the value at r_i of the
// kernel-weighted least-squares fit of its fluid neighbours' velocities (itself included):
//   u_i += (dt / tau) (u_fit(r_i) - u_i),
// where the fit is a + b.r (`velocityFilter linear`) or a + b.r + r.C.r/2 (`quadratic`, the
// default). The quadratic fit is exact for any velocity field that is quadratic over the
// support, so a wave keeps its velocity to O((k dp)^3), while oscillations at the particle
// scale, which no quadratic follows, decay at a rate of order 1/tau (on the lattice the fit
// keeps about half of a particle's own deviation: 0.46/tau for alternating noise).
// Measured (README.md): the tank at rest decays instead of growing; the periodicWave tutorial
// (k dp = 0.126) loses 0.36% more of its amplitude per period with tau = 0.02 s (a linear
// fit: 1.65% at tau = 0.05 s, 2.7% at 0.01 s).
// A particle whose fluid neighbours do not determine the fit (a splash) is left as it is.

#include "ISPH/dictionary/Dictionary.hpp"
#include "ISPH/fields/ParticleFields.hpp"
#include "ISPH/neighbours/NeighbourList.hpp"
#include "ISPH/particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace ISPH
{

class FreeSurfaceVelocityFilter
{
public:
    enum class Fit
    {
        none,
        linear,
        quadratic
    };

    /// Reads `velocityFilter` (none | linear | quadratic, default quadratic) and
    /// `velocityFilterTime` (tau > 0 in s, default 0.6 sqrt(dp / |g|): 0.019 s at dp = 0.01 m)
    /// from the freeSurface sub-dictionary of system/isphSolution (`velocityFilterTime` is not
    /// read with `velocityFilter none`).
    FreeSurfaceVelocityFilter(const Dictionary& dict, scalar dp, scalar gravity);

    Fit fit() const { return fit_; }
    scalar relaxationTime() const { return relaxationTime_; }
    /// One line for the log: the fit and tau.
    std::string summary() const;

    /// Relaxes the velocity of every free-surface particle (fields.freeSurface) over dt.
    void apply(const NeighbourList& list, ParticleSet& particles, const ParticleFields& fields,
               scalar dt);

private:
    Fit fit_;
    scalar relaxationTime_;
    std::vector<scalar> fitU_, fitW_; // u_fit(r_i) of the free-surface particles
};

} // namespace ISPH
