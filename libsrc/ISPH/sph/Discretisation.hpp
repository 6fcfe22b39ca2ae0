#pragma once
// What the SPH operators of a case share, built from system/isphSchemes' `kernel` and the
// spacing dp: the kernel and its lookup table, the lattice number density sigma0 (the
// reference sum_j W_ij,std of eqs. 15 and 18), and the normalisation of the kernel gradient
// by its lattice moment M2, so that eqs. 4-5 are exact for linear fields on the lattice (the
// raw M2 is 0.92 for the hybrid kernel at h = 1.3 dp). The particle masses consistent with
// it are m = rho0 / sigma0 (Hu & Adams), so that rho = m sigma is the phase density on the
// lattice.

#include "ISPH/kernels/Kernel.hpp"
#include "ISPH/kernels/KernelTable.hpp"
#include "ISPH/particles/ParticleSet.hpp"
#include "ISPH/particles/Phases.hpp"

#include <memory>

namespace ISPH
{

class Discretisation
{
public:
    /// `kernelDict` is the kernel sub-dictionary of system/isphSchemes.
    Discretisation(const Dictionary& kernelDict, scalar dp);

    const Kernel& kernel() const { return *kernel_; }
    const KernelTable& table() const { return *table_; }
    scalar dp() const { return dp_; }
    scalar sigma0() const { return sigma0_; }
    /// 1 / M2: the factor the neighbour list applies to dW/dr.
    scalar gradientScale() const { return gradientScale_; }

    /// Sets m = rho0 / sigma0 for every particle, rho0 the density of its phase.
    void setMasses(ParticleSet& particles, const Phases& phases) const;

private:
    scalar dp_;
    std::unique_ptr<Kernel> kernel_;
    std::unique_ptr<KernelTable> table_;
    scalar sigma0_;
    scalar gradientScale_;
};

} // namespace ISPH
