#include "ISPH/analysis/DampedOscillation.hpp"

#include "ISPH/core/Error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace ISPH
{

scalar DampedOscillationFit::period() const
{
    return 2 * M_PI / omega;
}

scalar DampedOscillationFit::keptPerPeriod() const
{
    return std::exp(-decayRate * period());
}

scalar DampedOscillationFit::operator()(scalar t) const
{
    return amplitude * std::exp(-decayRate * t) * std::cos(omega * t + phase) + offset;
}

namespace
{

/// The linear part for given (omega, delta) on times tau = t - t0: y = e^{-delta tau}
/// (p cos omega tau + q sin omega tau) + c; returns the sum of squared residuals.
scalar projectLinear(const std::vector<scalar>& tau, const std::vector<scalar>& y, scalar omega,
                     scalar delta, Eigen::Vector3d& coefficients)
{
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < tau.size(); ++i)
    {
        const scalar e = std::exp(-delta * tau[i]);
        const Eigen::Vector3d basis(e * std::cos(omega * tau[i]), e * std::sin(omega * tau[i]), 1);
        normal += basis * basis.transpose();
        rhs += basis * y[i];
    }
    coefficients = normal.ldlt().solve(rhs);
    scalar sum = 0;
    for (std::size_t i = 0; i < tau.size(); ++i)
    {
        const scalar e = std::exp(-delta * tau[i]);
        const scalar model = e * (coefficients[0] * std::cos(omega * tau[i]) +
                                  coefficients[1] * std::sin(omega * tau[i])) +
                             coefficients[2];
        sum += (y[i] - model) * (y[i] - model);
    }
    return sum;
}

} // namespace

DampedOscillationFit fitDampedOscillation(const std::vector<scalar>& t,
                                          const std::vector<scalar>& y, scalar omegaGuess)
{
    const std::size_t n = t.size();
    if (n != y.size())
    {
        throw FatalError("fitDampedOscillation: " + std::to_string(n) + " times but " +
                         std::to_string(y.size()) + " values");
    }
    if (n < 6)
    {
        throw FatalError("fitDampedOscillation: at least 6 samples are needed, got " +
                         std::to_string(n));
    }
    const scalar t0 = t.front();
    std::vector<scalar> tau(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        tau[i] = t[i] - t0;
    }
    const scalar span = tau.back() - tau.front();
    if (!(span > 0))
    {
        throw FatalError("fitDampedOscillation: the samples span no time");
    }

    // Start: the frequency scan of the undamped projection (from half a cycle over the span up
    // to the Nyquist frequency of the mean step), refined by golden sections.
    Eigen::Vector3d coefficients;
    scalar omega = omegaGuess;
    if (!(omega > 0))
    {
        const scalar meanStep = span / static_cast<scalar>(n - 1);
        const scalar lowest = M_PI / span;
        const scalar highest = M_PI / meanStep;
        const scalar step = 0.05 * M_PI / span; // 1/40 of a cycle over the span
        scalar best = -1;
        for (scalar w = lowest; w <= highest; w += step)
        {
            const scalar s = projectLinear(tau, y, w, 0, coefficients);
            if (best < 0 || s < best)
            {
                best = s;
                omega = w;
            }
        }
        scalar a = std::max(lowest, omega - step), b = omega + step;
        const scalar ratio = 0.5 * (std::sqrt(5.0) - 1);
        for (int k = 0; k < 60; ++k)
        {
            const scalar c = b - ratio * (b - a), d = a + ratio * (b - a);
            if (projectLinear(tau, y, c, 0, coefficients) <
                projectLinear(tau, y, d, 0, coefficients))
            {
                b = d;
            }
            else
            {
                a = c;
            }
        }
        omega = 0.5 * (a + b);
    }
    projectLinear(tau, y, omega, 0, coefficients);

    // Levenberg-Marquardt on (p, q, c, omega, delta): y = e^{-delta tau}(p cos + q sin) + c.
    Eigen::Matrix<scalar, 5, 1> x;
    x << coefficients[0], coefficients[1], coefficients[2], omega, 0.0;
    auto residuals = [&](const Eigen::Matrix<scalar, 5, 1>& v, Eigen::VectorXd& r,
                         Eigen::Matrix<scalar, Eigen::Dynamic, 5>* J)
    {
        r.resize(static_cast<long>(n));
        if (J)
        {
            J->resize(static_cast<long>(n), 5);
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const scalar e = std::exp(-v[4] * tau[i]);
            const scalar c = std::cos(v[3] * tau[i]), s = std::sin(v[3] * tau[i]);
            const scalar osc = v[0] * c + v[1] * s;
            r[static_cast<long>(i)] = e * osc + v[2] - y[i];
            if (J)
            {
                const long row = static_cast<long>(i);
                (*J)(row, 0) = e * c;
                (*J)(row, 1) = e * s;
                (*J)(row, 2) = 1;
                (*J)(row, 3) = e * tau[i] * (-v[0] * s + v[1] * c);
                (*J)(row, 4) = -tau[i] * e * osc;
            }
        }
    };
    Eigen::VectorXd r;
    Eigen::Matrix<scalar, Eigen::Dynamic, 5> J;
    residuals(x, r, &J);
    scalar cost = r.squaredNorm();
    scalar lambda = 1e-3;
    int iteration = 0;
    for (; iteration < 200; ++iteration)
    {
        const Eigen::Matrix<scalar, 5, 5> JtJ = J.transpose() * J;
        const Eigen::Matrix<scalar, 5, 1> g = J.transpose() * r;
        bool improved = false;
        for (int attempt = 0; attempt < 30 && !improved; ++attempt)
        {
            Eigen::Matrix<scalar, 5, 5> A = JtJ;
            for (int k = 0; k < 5; ++k)
            {
                A(k, k) += lambda * std::max(JtJ(k, k), 1e-300);
            }
            const Eigen::Matrix<scalar, 5, 1> dx = A.ldlt().solve(-g);
            Eigen::Matrix<scalar, 5, 1> trial = x + dx;
            // Keep omega positive and resolvable, and exp(-delta tau) finite.
            trial[3] = std::clamp(trial[3], 0.1 * x[3], 10 * x[3]);
            trial[4] = std::clamp(trial[4], -50 / span, 50 / span);
            Eigen::VectorXd rt;
            residuals(trial, rt, nullptr);
            const scalar trialCost = rt.squaredNorm();
            if (std::isfinite(trialCost) && trialCost <= cost)
            {
                const scalar change = cost - trialCost;
                x = trial;
                residuals(x, r, &J);
                cost = trialCost;
                lambda = std::max(lambda / 10, 1e-12);
                improved = true;
                if (change <= 1e-15 * std::max(cost, 1e-300) || dx.norm() < 1e-14)
                {
                    iteration = 1000; // converged
                }
            }
            else
            {
                lambda *= 10;
            }
        }
        if (!improved)
        {
            break;
        }
    }

    DampedOscillationFit fit;
    fit.omega = x[3];
    fit.decayRate = x[4];
    fit.offset = x[2];
    // p cos + q sin = A cos(omega tau + phi) with A cos phi = p, -A sin phi = q.
    const scalar A0 = std::hypot(x[0], x[1]);
    const scalar phi0 = std::atan2(-x[1], x[0]);
    // Back to absolute time: tau = t - t0.
    fit.amplitude = A0 * std::exp(fit.decayRate * t0);
    fit.phase = std::remainder(phi0 - fit.omega * t0, 2 * M_PI);
    fit.rms = std::sqrt(cost / static_cast<scalar>(n));
    fit.iterations = std::min(iteration, 200);
    return fit;
}

} // namespace ISPH
