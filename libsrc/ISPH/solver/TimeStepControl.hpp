#pragma once
// The time step of eq. 11, read from system/controlDict:
//   adjustTimeStep yes; maxCo 0.1; viscousNumber 0.1; maxDeltaT 1e-3;
// dt <= min(maxCo L0 / U_max, viscousNumber L0^2 / nu_max, maxDeltaT). The movement limit is
// taken with the body force included, U dt + |g| dt^2 / 2 <= maxCo L0, so that a fluid
// starting at rest (U_max = 0) still gets a bounded first step. With an implicit viscous step
// (isphSchemes `viscosity implicit`, viscous/ImplicitViscosity.hpp) the viscous limit is
// dropped. The pressure gradient's lattice term is a stiffness (sph/LatticeStiffness.hpp): its
// stiffest shear mode oscillates at omega = sqrt(K_max P_max / rho) / dp, and the step keeps
// omega dt <= maxLatticeNumber (the predictor-corrector of the step is unstable above sqrt(2)
// for such a mode: the dam break at a/200 with dt = 1e-3 s blew up at step 4). The default,
// 0.35, is from the hydrostatic tank at rest for 30 s (dp = 0.01 m, omega = 110 1/s): at omega
// dt = 0.11, 0.22 and 0.33 its velocity noise decays or stays bounded, at 0.55 it grows from
// 15 s and at 1.0 (the earlier default) the run blows up at 12 s; so with maxDeltaT lifted the
// tank is stable whatever maxCo.
// Without adjustTimeStep the step is controlDict's deltaT.

#include "ISPH/dictionary/Dictionary.hpp"

namespace ISPH
{

class TimeStepControl
{
public:
    /// `viscousLimit` false drops the viscous limit (implicit viscosity).
    TimeStepControl(const Dictionary& controlDict, scalar deltaT, bool viscousLimit = true);

    /// The step for the largest particle speed uMax, largest kinematic viscosity nuMax,
    /// body force magnitude gMag, particle spacing dp and the lattice frequency omega (1/s,
    /// latticeFrequency of sph/LatticeStiffness.hpp; 0: no limit).
    scalar deltaT(scalar uMax, scalar nuMax, scalar gMag, scalar dp,
                  scalar latticeFrequency = 0) const;

    bool adjustable() const { return adjust_; }

private:
    bool adjust_;
    bool viscousLimit_;
    scalar fixed_;
    scalar maxCo_;
    scalar viscousNumber_;
    scalar maxDeltaT_;
    scalar maxLatticeNumber_;
};

} // namespace ISPH
