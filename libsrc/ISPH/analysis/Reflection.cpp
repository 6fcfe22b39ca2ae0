#include "ISPH/analysis/Reflection.hpp"

#include "ISPH/core/Error.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace ISPH
{

std::complex<scalar> firstHarmonicAmplitude(const std::vector<scalar>& t,
                                            const std::vector<scalar>& eta, scalar omega)
{
    const Eigen::Index n = static_cast<Eigen::Index>(t.size());
    if (n < 3 || eta.size() != t.size())
    {
        throw FatalError("first-harmonic amplitude: fewer than 3 samples in the window");
    }
    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
        A(i, 0) = 1;
        A(i, 1) = std::cos(omega * t[i]);
        A(i, 2) = std::sin(omega * t[i]);
        b(i) = eta[i];
    }
    const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
    // a cos + b sin = Re((a - i b) e^{i omega t})
    return {c(1), -c(2)};
}

WaveSeparation separateIncidentReflected(const std::vector<scalar>& x,
                                         const std::vector<std::complex<scalar>>& Z, scalar k,
                                         scalar ki)
{
    using complex = std::complex<scalar>;
    if (x.size() < 2 || x.size() != Z.size())
    {
        throw FatalError("reflection: give two gauges or more (Goda & Suzuki: two, Mansard & "
                         "Funke: three), found " +
                         std::to_string(x.size()));
    }
    if (!(k > 0) || !(ki >= 0))
    {
        throw FatalError("reflection: the wave number must be > 0 and the damping >= 0");
    }
    const scalar n = static_cast<scalar>(x.size());
    complex S = 0;
    for (const scalar xj : x)
    {
        S += std::polar(scalar(1), 2 * k * xj);
    }
    WaveSeparation r;
    r.k = k;
    r.ki = ki;
    for (const scalar xj : x)
    {
        r.reference += xj / n;
    }
    r.conditioning = 1 - std::abs(S) / n;
    if (r.conditioning < 1 - std::cos(0.1 * pi))
    {
        throw FatalError("reflection: the gauges lie too close to a multiple of half a "
                         "wavelength (L = " +
                         std::to_string(2 * pi / k) +
                         " m) apart to separate the waves: choose a spacing of about L/4 "
                         "(Goda & Suzuki: 0.05 < dx/L < 0.45)");
    }
    // Least squares for (A_I, A_R): columns e^{-(ik + ki)(x - x_m)}, e^{(ik + ki)(x - x_m)}.
    const complex K(ki, k);
    const Eigen::Index m = static_cast<Eigen::Index>(x.size());
    Eigen::MatrixXcd M(m, 2);
    Eigen::VectorXcd z(m);
    for (Eigen::Index j = 0; j < m; ++j)
    {
        M(j, 0) = std::exp(-K * (x[j] - r.reference));
        M(j, 1) = std::exp(K * (x[j] - r.reference));
        z(j) = Z[j];
    }
    const Eigen::Vector2cd A = M.colPivHouseholderQr().solve(z);
    r.incidentHeight = 2 * std::abs(A(0));
    r.reflectedHeight = 2 * std::abs(A(1));
    r.Kr = r.incidentHeight > 0 ? r.reflectedHeight / r.incidentHeight : 0;
    r.residual = std::sqrt((M * A - z).squaredNorm() / n);
    return r;
}

} // namespace ISPH
