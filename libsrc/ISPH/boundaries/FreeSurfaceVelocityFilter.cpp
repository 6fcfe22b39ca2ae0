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

void FreeSurfaceVelocityFilter::apply(const NeighbourList& list, ParticleSet& particles,
                                      const ParticleFields& fields, scalar dt)
{
    if (fit_ == Fit::none)
    {
        return;
    }
    const auto n = static_cast<long>(particles.size());
    fitU_.resize(particles.size());
    fitW_.resize(particles.size());
    const int size = fit_ == Fit::quadratic ? 6 : 3;
    scalar W0, dW0;
    list.kernel().evaluate(0.0, W0, dW0);
    using Vector6 = Eigen::Matrix<double, 6, 1>;
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
#pragma omp parallel for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i)
    {
        fitU_[i] = particles.u[i];
        fitW_[i] = particles.w[i];
        if (particles.kind[i] != ParticleKind::fluid || !fields.freeSurface[i])
        {
            continue;
        }
        // The normal equations of the weighted least squares for u(r_i + r) in the basis
        // (1, x, z[, x^2/2, x z, z^2/2]), r in units of the support radius (conditioning).
        const scalar scale = 1 / list.kernel().supportRadius();
        Matrix6 normal = Matrix6::Zero();
        Vector6 rhsU = Vector6::Zero();
        Vector6 rhsW = Vector6::Zero();
        auto add = [&](scalar weight, scalar rx, scalar rz, scalar u, scalar w)
        {
            Vector6 basis;
            basis << 1.0, rx, rz, 0.5 * rx * rx, rx * rz, 0.5 * rz * rz;
            normal.topLeftCorner(size, size).noalias() +=
                weight * basis.head(size) * basis.head(size).transpose();
            rhsU.head(size) += weight * u * basis.head(size);
            rhsW.head(size) += weight * w * basis.head(size);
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
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(normal.topLeftCorner(size, size));
        if (lu.rank() < size)
        {
            continue; // too few neighbours to fit: left as it is
        }
        fitU_[i] = lu.solve(rhsU.head(size))(0);
        fitW_[i] = lu.solve(rhsW.head(size))(0);
    }
    const scalar fraction = std::min(scalar(1), dt / relaxationTime_);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        particles.u[i] += fraction * (fitU_[i] - particles.u[i]);
        particles.w[i] += fraction * (fitW_[i] - particles.w[i]);
    }
}

} // namespace ISPH
