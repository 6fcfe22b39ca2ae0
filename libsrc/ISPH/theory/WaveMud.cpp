#include "ISPH/theory/WaveMud.hpp"

#include "ISPH/core/Error.hpp"
#include "ISPH/theory/LinearWaves.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <string>

namespace ISPH
{

namespace
{

using Matrix = Eigen::Matrix<complex, Eigen::Dynamic, Eigen::Dynamic>;
const complex I(0, 1);

void checkFluid(const TwoLayerFluid& f, scalar T, bool viscous)
{
    const auto positive = [](scalar value, const char* name)
    {
        if (!(value > 0))
        {
            throw FatalError(std::string("wave-mud theory: ") + name + " must be > 0, got " +
                             std::to_string(value));
        }
    };
    positive(f.h1, "h1");
    positive(f.h2, "h2");
    positive(f.rho1, "rho1");
    positive(f.rho2, "rho2");
    positive(f.g, "g");
    positive(T, "T");
    if (viscous)
    {
        positive(f.nu1, "nu1");
        positive(f.nu2, "nu2");
    }
}

// Values at height z of the basis functions of one layer (top z_top, bottom z_bot) and their
// velocities and stresses per unit coefficient, in the order (A, B, C, D) of WaveMud.hpp.
struct Layer
{
    scalar top;
    scalar bottom;
    scalar rho;
    scalar mu;
    complex k;
    complex m; // Re m > 0; unused when inviscid

    // phi and phi_z of the two potential modes; psi and psi_z of the two rotational ones.
    void modes(scalar z, complex phi[2], complex phiZ[2], complex psi[2], complex psiZ[2]) const
    {
        const complex c = std::cosh(k * (z - top));
        const complex s = std::sinh(k * (z - top));
        phi[0] = c;
        phi[1] = s;
        phiZ[0] = k * s;
        phiZ[1] = k * c;
        const complex up = std::exp(m * (z - top));
        const complex down = std::exp(-m * (z - bottom));
        psi[0] = up;
        psi[1] = down;
        psiZ[0] = m * up;
        psiZ[1] = -m * down;
    }

    // Rows of u, w, tau and sigma's velocity part (sigma without the hydrostatic term) at z:
    // the coefficients of (A, B, C, D).
    void rows(scalar z, scalar omega, complex u[4], complex w[4], complex tau[4],
              complex sigma[4]) const
    {
        complex phi[2], phiZ[2], psi[2], psiZ[2];
        modes(z, phi, phiZ, psi, psiZ);
        for (int j = 0; j < 2; ++j)
        {
            u[j] = I * k * phi[j];
            w[j] = phiZ[j];
            tau[j] = mu * 2.0 * I * k * phiZ[j];
            sigma[j] = -I * omega * rho * phi[j] + 2.0 * mu * k * k * phi[j];
            u[2 + j] = -psiZ[j];
            w[2 + j] = I * k * psi[j];
            tau[2 + j] = -mu * (m * m + k * k) * psi[j];
            sigma[2 + j] = 2.0 * mu * I * k * psiZ[j];
        }
    }
};

// The 10 x 10 matrix of WaveMud.hpp: unknowns (A1 B1 C1 D1 A2 B2 C2 D2 eta zeta).
Matrix viscousMatrix(const TwoLayerFluid& f, scalar omega, complex k)
{
    const scalar h = f.h1 + f.h2;
    const Layer water{0, -f.h1, f.rho1, f.rho1 * f.nu1, k, std::sqrt(k * k - I * omega / f.nu1)};
    const Layer mud{-f.h1, -h, f.rho2, f.rho2 * f.nu2, k, std::sqrt(k * k - I * omega / f.nu2)};
    Matrix M = Matrix::Zero(10, 10);
    complex u[4], w[4], tau[4], sigma[4];
    complex u2[4], w2[4], tau2[4], sigma2[4];

    water.rows(0, omega, u, w, tau, sigma);
    for (int j = 0; j < 4; ++j)
    {
        M(0, j) = w[j];
        M(1, j) = tau[j];
        M(2, j) = sigma[j];
    }
    M(0, 8) = I * omega;    // w1 = -i omega eta
    M(2, 8) = f.rho1 * f.g; // sigma includes rho1 g eta

    water.rows(-f.h1, omega, u, w, tau, sigma);
    mud.rows(-f.h1, omega, u2, w2, tau2, sigma2);
    for (int j = 0; j < 4; ++j)
    {
        M(3, j) = w[j];
        M(4, j) = w[j];
        M(4, 4 + j) = -w2[j];
        M(5, j) = u[j];
        M(5, 4 + j) = -u2[j];
        M(6, j) = tau[j];
        M(6, 4 + j) = -tau2[j];
        M(7, j) = sigma[j];
        M(7, 4 + j) = -sigma2[j];
    }
    M(3, 9) = I * omega;
    M(7, 9) = (f.rho1 - f.rho2) * f.g;

    mud.rows(-h, omega, u2, w2, tau2, sigma2);
    for (int j = 0; j < 4; ++j)
    {
        M(8, 4 + j) = u2[j];
        M(9, 4 + j) = w2[j];
    }
    return M;
}

// The inviscid problem: unknowns (A1 B1 A2 B2 eta zeta); surface kinematic and dynamic,
// interface kinematic, w continuity and pressure continuity, no flux through the bed.
Matrix inviscidMatrix(const TwoLayerFluid& f, scalar omega, complex k)
{
    const scalar h = f.h1 + f.h2;
    const Layer water{0, -f.h1, f.rho1, 0, k, 1};
    const Layer mud{-f.h1, -h, f.rho2, 0, k, 1};
    Matrix M = Matrix::Zero(6, 6);
    complex u[4], w[4], tau[4], sigma[4];
    complex u2[4], w2[4], tau2[4], sigma2[4];
    water.rows(0, omega, u, w, tau, sigma);
    for (int j = 0; j < 2; ++j)
    {
        M(0, j) = w[j];
        M(1, j) = sigma[j];
    }
    M(0, 4) = I * omega;
    M(1, 4) = f.rho1 * f.g;
    water.rows(-f.h1, omega, u, w, tau, sigma);
    mud.rows(-f.h1, omega, u2, w2, tau2, sigma2);
    for (int j = 0; j < 2; ++j)
    {
        M(2, j) = w[j];
        M(3, j) = w[j];
        M(3, 2 + j) = -w2[j];
        M(4, j) = sigma[j];
        M(4, 2 + j) = -sigma2[j];
    }
    M(2, 5) = I * omega;
    M(4, 5) = (f.rho1 - f.rho2) * f.g;
    mud.rows(-h, omega, u2, w2, tau2, sigma2);
    for (int j = 0; j < 2; ++j)
    {
        M(5, 2 + j) = w2[j];
    }
    return M;
}

// Newton's method on det M(k) = 0 from k0. Each iteration scales the rows of M by their
// largest entry at the current k (the step -det/det' does not depend on a fixed scaling, which
// only keeps the determinant in range) and differentiates by central differences.
WaveNumberRoot newtonOnDeterminant(const std::function<Matrix(complex)>& matrix, complex k0,
                                   const char* what)
{
    WaveNumberRoot root{k0, 0, 0};
    const int maxIterations = 100;
    for (root.iterations = 1; root.iterations <= maxIterations; ++root.iterations)
    {
        const complex k = root.k;
        Matrix M = matrix(k);
        Eigen::VectorXd scale(M.rows());
        for (Eigen::Index r = 0; r < M.rows(); ++r)
        {
            scale(r) = 1 / std::max(M.row(r).cwiseAbs().maxCoeff(), 1e-300);
        }
        const auto det = [&](complex kk)
        { return (scale.asDiagonal() * matrix(kk)).fullPivLu().determinant(); };
        const scalar dk = 1e-6 * std::abs(k);
        const complex f0 = (scale.asDiagonal() * M).fullPivLu().determinant();
        const complex derivative = (det(k + dk) - det(k - dk)) / (2 * dk);
        if (derivative == complex(0))
        {
            break;
        }
        complex step = -f0 / derivative;
        // Damp steps that would jump across the plane (the surface root is near k0).
        const scalar largest = 0.5 * std::abs(k);
        if (std::abs(step) > largest)
        {
            step *= largest / std::abs(step);
        }
        root.k = k + step;
        root.lastStep = std::abs(step) / std::abs(root.k);
        if (root.lastStep < 1e-12)
        {
            return root;
        }
    }
    throw FatalError(std::string("wave-mud theory: Newton's method on the ") + what +
                     " dispersion relation did not converge from k = " + std::to_string(k0.real()) +
                     " 1/m (last relative step " + std::to_string(root.lastStep) + ")");
}

} // namespace

scalar inviscidTwoLayerWaveNumber(const TwoLayerFluid& fluid, scalar T)
{
    checkFluid(fluid, T, false);
    const scalar omega = 2 * pi / T;
    // The surface mode lies between the one-layer roots of depth h1 + h2 (rho2 = rho1) and h1
    // (rho2 -> infinity); start from the first.
    const scalar k0 = waveNumber(omega, fluid.h1 + fluid.h2, fluid.g);
    const WaveNumberRoot root = newtonOnDeterminant(
        [&](complex k) { return inviscidMatrix(fluid, omega, k); }, k0, "inviscid two-layer");
    return root.k.real();
}

WaveNumberRoot dalrympleLiuWaveNumber(const TwoLayerFluid& fluid, scalar T)
{
    checkFluid(fluid, T, true);
    const scalar omega = 2 * pi / T;
    const scalar k0 = inviscidTwoLayerWaveNumber(fluid, T);
    return newtonOnDeterminant([&](complex k) { return viscousMatrix(fluid, omega, k); },
                               complex(k0, 0), "viscous two-layer");
}

complex gadeWaveNumber(const TwoLayerFluid& fluid, scalar T)
{
    checkFluid(fluid, T, false);
    if (!(fluid.nu2 > 0))
    {
        throw FatalError("wave-mud theory: nu2 must be > 0 for Gade's relation");
    }
    const scalar omega = 2 * pi / T;
    const complex M = complex(1, -1) * std::sqrt(omega / (2 * fluid.nu2));
    const complex Mh = M * fluid.h2;
    const complex F = 1.0 - std::tanh(Mh) / Mh;
    const scalar a = fluid.g * fluid.h1;
    const complex b = fluid.g * fluid.h2 * F;
    const scalar r = fluid.rho1 / fluid.rho2;
    const scalar w2 = omega * omega;
    // a b (1 - r) K^2 - w2 (a + b) K + w2^2 = 0; the smaller root, written so that it stays
    // accurate as (1 - r) -> 0: K = 2 w2 / ((a + b) + sqrt((a + b)^2 - 4 a b (1 - r))).
    const complex sum = a + b;
    complex root = std::sqrt(sum * sum - 4.0 * a * b * (1 - r));
    if (std::real(std::conj(sum) * root) < 0)
    {
        root = -root;
    }
    const complex K = 2.0 * w2 / (sum + root);
    complex k = std::sqrt(K);
    if (k.real() < 0)
    {
        k = -k;
    }
    return k;
}

scalar rigidBedLaminarDamping(scalar k, scalar h, scalar nu, scalar omega)
{
    const scalar kh2 = 2 * k * h;
    const scalar groupVelocity = 0.5 * omega / k * (1 + kh2 / std::sinh(kh2));
    return 2 * k * k * std::sqrt(nu / (2 * omega)) / (kh2 + std::sinh(kh2)) +
           2 * nu * k * k / groupVelocity;
}

} // namespace ISPH
