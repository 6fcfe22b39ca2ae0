#include "ISPH/boundaries/FreeSurfaceVelocityFilter.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ISPH
{

FreeSurfaceVelocityFilter::FreeSurfaceVelocityFilter(const Dictionary& dict, scalar dp,
                                                     scalar gravity)
{
    const word fit =
        dict.getWordOrDefault("velocityFilter", {"none", "linear", "quadratic"}, "quadratic");
    fit_ = fit == "none" ? Fit::none : fit == "linear" ? Fit::linear : Fit::quadratic;
    if (fit_ == Fit::none)
    {
        relaxationTime_ = 0; // unused
        return;
    }
    if (!dict.found("velocityFilterTime") && !(gravity > 0))
    {
        dict.error("velocityFilter", "the default velocityFilterTime is 0.6 sqrt(dp/|g|), and "
                                     "constant/g is zero: give velocityFilterTime (s)");
    }
    relaxationTime_ = dict.getOrDefault<scalar>("velocityFilterTime",
                                                gravity > 0 ? 0.6 * std::sqrt(dp / gravity) : 0.0);
    if (!(relaxationTime_ > 0))
    {
        dict.error("velocityFilterTime", "the relaxation time must be positive (s)");
    }
}

std::string FreeSurfaceVelocityFilter::summary() const
{
    if (fit_ == Fit::none)
    {
        return "free-surface velocity filter: none";
    }
    std::ostringstream line;
    line << "free-surface velocity filter: " << (fit_ == Fit::linear ? "linear" : "quadratic")
         << " fit, relaxation time " << std::setprecision(3) << relaxationTime_ << " s";
    return line.str();
}

namespace
{
/// u_fit(r_i) of every free-surface particle (fitU, fitW), its own velocity elsewhere and where
/// the fit is undetermined: the kernel-weighted least squares for u(r_i + r) in the basis
/// (1, x, z) (Size 3) or (1, x, z, x^2/2, x z, z^2/2) (Size 6), r in units of the support
/// radius (conditioning). Fixed-size matrices: nothing is allocated per particle.
template <int Size>
void fitVelocities(const NeighbourList& list, const ParticleSet& particles,
                   const ParticleFields& fields, std::vector<scalar>& fitU,
                   std::vector<scalar>& fitW)
{
    using Basis = Eigen::Matrix<double, Size, 1>;
    using Normal = Eigen::Matrix<double, Size, Size>;
    using Values = Eigen::Matrix<double, Size, 2>; // (u, w)
    scalar W0, dW0;
    list.kernel().evaluate(0.0, W0, dW0);
    const scalar scale = 1 / list.kernel().supportRadius();
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i)
    {
        fitU[i] = particles.u[i];
        fitW[i] = particles.w[i];
        if (particles.kind[i] != ParticleKind::fluid || !fields.freeSurface[i])
        {
            continue;
        }
        Normal normal = Normal::Zero();
        Values rhs = Values::Zero();
        auto add = [&](scalar weight, scalar rx, scalar rz, scalar u, scalar w)
        {
            Basis basis;
            basis(0) = 1;
            basis(1) = rx;
            basis(2) = rz;
            if constexpr (Size == 6)
            {
                basis(3) = 0.5 * rx * rx;
                basis(4) = rx * rz;
                basis(5) = 0.5 * rz * rz;
            }
            normal.noalias() += weight * basis * basis.transpose();
            rhs.col(0) += weight * u * basis;
            rhs.col(1) += weight * w * basis;
        };
        add(W0, 0, 0, particles.u[i], particles.w[i]);
        for (int k = list.start[i]; k < list.start[i + 1]; ++k)
        {
            const int j = list.neighbour[k];
            if (particles.kind[j] == ParticleKind::fluid)
            {
                add(list.W[k], -list.dx[k] * scale, -list.dz[k] * scale, particles.u[j],
                    particles.w[j]);
            }
        }
        const Eigen::FullPivLU<Normal> lu(normal);
        if (lu.rank() < Size)
        {
            continue; // too few neighbours to fit: left as it is
        }
        const Values fit = lu.solve(rhs);
        fitU[i] = fit(0, 0);
        fitW[i] = fit(0, 1);
    }
}
} // namespace

void FreeSurfaceVelocityFilter::apply(const NeighbourList& list, ParticleSet& particles,
                                      const ParticleFields& fields, scalar dt)
{
    if (fit_ == Fit::none)
    {
        return;
    }
    fitU_.resize(particles.size());
    fitW_.resize(particles.size());
    if (fit_ == Fit::quadratic)
    {
        fitVelocities<6>(list, particles, fields, fitU_, fitW_);
    }
    else
    {
        fitVelocities<3>(list, particles, fields, fitU_, fitW_);
    }
    const scalar fraction = std::min(scalar(1), dt / relaxationTime_);
    const auto n = static_cast<long>(particles.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles.u[i] += fraction * (fitU_[i] - particles.u[i]);
        particles.w[i] += fraction * (fitW_[i] - particles.w[i]);
    }
}

} // namespace ISPH
