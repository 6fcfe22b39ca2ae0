#pragma once
// The viscosity model of a phase, chosen by name in constant/transportProperties as
// OpenFOAM's viscosityModel, with its coefficients as flat entries of the phase:
//   water { rho 1000; nu 1e-6; }                       // Newtonian (the default model)
//   mud   { rho 1240; viscosityModel BinghamPapanastasiou; muB 0.1; tauY 2; m 100; }
// A model gives the apparent dynamic viscosity mu(gammaDot) (Pa s) for the shear-rate
// magnitude gammaDot of eq. 29 (rheology/StrainRate.hpp). Every model takes the optional cap
// `nuMax` (m2/s, > 0; OpenFOAM's nu0): mu <= rho nuMax. Each model registers itself in its
// .cpp file (ViscosityModelRegistry), so adding a model is adding a file.

#include "ISPH/core/Registry.hpp"
#include "ISPH/core/Types.hpp"

#include <algorithm>
#include <limits>
#include <memory>

namespace ISPH
{

class Dictionary;

class ViscosityModel
{
public:
    /// Reads the cap `nuMax` of `phaseDict` (optional; > 0) for a phase of density rho.
    ViscosityModel(const Dictionary& phaseDict, scalar rho);
    virtual ~ViscosityModel() = default;
    ViscosityModel(const ViscosityModel&) = delete;
    ViscosityModel& operator=(const ViscosityModel&) = delete;

    /// The model `viscosityModel` of a phase's sub-dictionary (default Newtonian). An unknown
    /// name is an error at its file, line and keyword listing the registered models.
    static std::unique_ptr<ViscosityModel> New(const Dictionary& phaseDict, scalar rho);

    /// The name it is selected by.
    virtual word type() const = 0;
    /// A constant viscosity: a case whose phases are all Newtonian needs no strain rate.
    virtual bool newtonian() const { return false; }

    /// The apparent viscosity mu(gammaDot) (Pa s) for gammaDot >= 0, capped at rho nuMax.
    scalar mu(scalar gammaDot) const { return std::min(uncapped(gammaDot), muCap_); }

    /// The largest viscosity mu() returns, over all shear rates: the bound of the explicit
    /// viscous time step (eq. 11). Finite for every model that constructs.
    scalar muMax() const { return std::min(uncappedMax(), muCap_); }

protected:
    /// The model's viscosity without the cap.
    virtual scalar uncapped(scalar gammaDot) const = 0;
    /// sup of uncapped() over gammaDot >= 0 (infinity when it is unbounded).
    virtual scalar uncappedMax() const = 0;
    /// Throws the error "needs nuMax" at the phase's `viscosityModel` entry when the model is
    /// unbounded and the phase gives no cap; call at the end of a model's constructor.
    void requireBounded(const Dictionary& phaseDict, const std::string& why) const;

    static constexpr scalar unbounded = std::numeric_limits<scalar>::infinity();

private:
    scalar muCap_ = unbounded;
};

using ViscosityModelRegistry = Registry<ViscosityModel, const Dictionary&, scalar>;

/// Reads the coefficient `keyword` of a viscosity model (required, >= 0; `positive`: > 0); the
/// error names the file, line and keyword.
scalar readCoefficient(const Dictionary& dict, const std::string& keyword, bool positive = false);

} // namespace ISPH
