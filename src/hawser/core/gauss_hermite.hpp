#pragma once
// Gauss–Hermite quadrature with the number of points chosen at run time (architecture.md: core
// holds the quadratures, "incl. Gauss–Hermite"). The stochastic linearisation of the LF model
// (theory.md 2.5.4.2) takes expectations over a Gaussian state with n points per dimension, n = 2
// as MIMOSA by default and higher n on request, so n cannot be a template argument (Boost.Math's
// gauss_hermite<double, N> fixes it at compile time).
//
// Nodes by Golub–Welsch (1969): the nodes of the physicists' rule
//   int_{-inf}^{inf} exp(-t^2) f(t) dt ~= sum_i w_i f(t_i)
// are the eigenvalues of the symmetric tridiagonal Jacobi matrix of the Hermite recurrence (zero
// diagonal, off-diagonal sqrt(k/2), k = 1..n-1). Weights are the Christoffel numbers
// w_i = sqrt(pi) / sum_{k<n} q_k(t_i)^2 (q_k orthonormal Hermite polynomials), which equal
// Golub–Welsch's sqrt(pi) v_{0,i}^2 but keep full relative accuracy for the tiny outer weights.
// The rule is exact for polynomials of degree <= 2n - 1.

#include <vector>

namespace hawser {

/// Bounds of the number of points.
namespace gauss_hermite_limits {
inline constexpr int min_points = 1;
/// Beyond about 40 points the smallest weights underflow towards 1e-300; the linearisation
/// asks for at most 20.
inline constexpr int max_points = 40;
} // namespace gauss_hermite_limits

/// A Gauss–Hermite rule: nodes increasing, symmetric about 0.
struct GaussHermiteRule {
    std::vector<double> nodes;   ///< t_i [-]
    std::vector<double> weights; ///< w_i; sum = sqrt(pi) (physicists') or 1 (normal) [-]
};

/// The physicists' rule for weight exp(-t^2) with `points` nodes. Throws InputError at
/// "gauss_hermite(points)" when points is outside [min_points, max_points].
[[nodiscard]] GaussHermiteRule gauss_hermite(int points);

/// The same rule for the expectation over a standard normal variable Z:
///   E[f(Z)] ~= sum_i w_i f(z_i),  z_i = sqrt(2) t_i,  w_i = (physicists' w_i) / sqrt(pi).
/// The weights sum to 1; exact for polynomials of degree <= 2n - 1.
[[nodiscard]] GaussHermiteRule normal_gauss_hermite(int points);

} // namespace hawser
