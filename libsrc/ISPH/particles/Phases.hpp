#pragma once
// The fluid phases of constant/transportProperties:
//   phases (water mud);
//   water { rho 1000; nu 1e-6; }
//   mud   { rho 1300; nu 1e-3; viscosityModel BinghamPapanastasiou; ... }

#include "ISPH/dictionary/Dictionary.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ISPH
{

struct Phase
{
    word name;
    scalar rho = 0; // reference density (kg/m3)
    scalar nu = 0;  // kinematic viscosity (m2/s); for non-Newtonian models the reference value
    const Dictionary* dict = nullptr; // the phase's sub-dictionary, for its models
};

class Phases
{
public:
    /// Reads the list `phases` and each phase's `rho` (> 0) and `nu` (>= 0). At most 255.
    explicit Phases(const Dictionary& transportProperties);

    std::size_t size() const { return phases_.size(); }
    const Phase& operator[](std::size_t i) const { return phases_[i]; }

    /// Index of the phase called name; error naming `context` (file:line: keyword) if absent.
    std::size_t index(const word& name, const Dictionary& dict, const std::string& keyword) const;

    const Dictionary& dict() const { return *dict_; }

private:
    std::shared_ptr<Dictionary> dict_;
    std::vector<Phase> phases_;
};

} // namespace ISPH
