#include "hawser/core/gauss_hermite.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser {

GaussHermiteRule gauss_hermite(int points) {
    if (points < gauss_hermite_limits::min_points || points > gauss_hermite_limits::max_points) {
        throw invalid_value("gauss_hermite(points)",
                            fmt::format("Gauss-Hermite rule: {} points, expected {} to {}",
                                        points,
                                        gauss_hermite_limits::min_points,
                                        gauss_hermite_limits::max_points));
    }
    const auto n = static_cast<Eigen::Index>(points);
    // Jacobi matrix of the monic Hermite recurrence p_{k+1} = t p_k - (k/2) p_{k-1}.
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd off_diagonal(n > 1 ? n - 1 : 0);
    for (Eigen::Index k = 1; k < n; ++k)
        off_diagonal(k - 1) = std::sqrt(static_cast<double>(k) / 2.0);

    GaussHermiteRule rule;
    rule.nodes.resize(static_cast<std::size_t>(n));
    rule.weights.resize(static_cast<std::size_t>(n));
    if (n == 1) {
        rule.nodes[0] = 0.0;
        rule.weights[0] = std::sqrt(std::numbers::pi);
        return rule;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
    solver.computeFromTridiagonal(diagonal, off_diagonal, Eigen::EigenvaluesOnly);
    // Nodes: the eigenvalues (increasing). Weights: the Christoffel numbers
    // w_i = sqrt(pi) / sum_k q_k(t_i)^2 with q_k the Hermite polynomials orthonormal under
    // exp(-t^2)/sqrt(pi); equal to Golub–Welsch's sqrt(pi) v_{0,i}^2 but accurate to rounding in
    // relative terms also for the tiny outer weights, where v_{0,i}^2 loses digits.
    for (Eigen::Index i = 0; i < n; ++i) {
        const double t = solver.eigenvalues()(i);
        double q_previous = 1.0;
        double q = std::numbers::sqrt2 * t;
        double sum = 1.0 + q * q;
        for (Eigen::Index k = 1; k + 1 < n; ++k) {
            const double next = (t * q - std::sqrt(static_cast<double>(k) / 2.0) * q_previous) /
                                std::sqrt(static_cast<double>(k + 1) / 2.0);
            q_previous = q;
            q = next;
            sum += q * q;
        }
        rule.nodes[static_cast<std::size_t>(i)] = t;
        rule.weights[static_cast<std::size_t>(i)] = std::sqrt(std::numbers::pi) / sum;
    }
    // Make the rule exactly symmetric (the eigensolver leaves rounding differences of ~1e-16
    // between t and -t): expectations of odd functions then vanish to rounding, and the
    // regression form of the linearisation sees no spurious mean offset.
    for (std::size_t i = 0, j = rule.nodes.size() - 1; i < j; ++i, --j) {
        const double t = 0.5 * (rule.nodes[j] - rule.nodes[i]);
        const double w = 0.5 * (rule.weights[i] + rule.weights[j]);
        rule.nodes[i] = -t;
        rule.nodes[j] = t;
        rule.weights[i] = w;
        rule.weights[j] = w;
    }
    if (points % 2 == 1) rule.nodes[rule.nodes.size() / 2] = 0.0;
    return rule;
}

GaussHermiteRule normal_gauss_hermite(int points) {
    GaussHermiteRule rule = gauss_hermite(points);
    const double scale = 1.0 / std::sqrt(std::numbers::pi);
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        rule.nodes[i] *= std::numbers::sqrt2;
        rule.weights[i] *= scale;
    }
    return rule;
}

} // namespace hawser
