#include "hawser/response/lf_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/error.hpp"
#include "hawser/core/vec.hpp"

namespace hawser::response {

namespace {

using Complex = std::complex<double>;

/// Sizes of the model, or a message when they do not match.
std::string check_model(const LfModel& model) {
    const Eigen::Index n = model.M.rows();
    if (n < 1) return "the LF model has no degrees of freedom";
    for (const auto* matrix : {&model.M, &model.C, &model.K}) {
        if (matrix->rows() != n || matrix->cols() != n) {
            return fmt::format("the LF matrices must all be {0} x {0} (M is), found {1} x {2}",
                               n,
                               matrix->rows(),
                               matrix->cols());
        }
        if (!matrix->allFinite()) return "an LF model matrix holds a value that is not finite";
    }
    return {};
}

std::string check_grid(const LfGridOptions& options) {
    if (!(options.omega_max > 0.0) || !std::isfinite(options.omega_max)) {
        return fmt::format("LF grid: omega_max must be > 0, found {}", options.omega_max);
    }
    if (options.base_points < 1) {
        return fmt::format("LF grid: base_points must be >= 1, found {}", options.base_points);
    }
    if (!(options.relative_spacing > 0.0 && options.relative_spacing <= 1.0)) {
        return fmt::format("LF grid: relative_spacing must lie in (0, 1], found {}",
                           options.relative_spacing);
    }
    if (!(options.least_relative_half_width > 0.0)) {
        return fmt::format("LF grid: least_relative_half_width must be > 0, found {}",
                           options.least_relative_half_width);
    }
    return {};
}

/// Trapezoid weight of node i of an increasing grid.
double trapezoid_weight(const std::vector<double>& omega, std::size_t i) {
    const std::size_t n = omega.size();
    if (n < 2) return 0.0;
    if (i == 0) return 0.5 * (omega[1] - omega[0]);
    if (i + 1 == n) return 0.5 * (omega[n - 1] - omega[n - 2]);
    return 0.5 * (omega[i + 1] - omega[i - 1]);
}

/// Whether an LU factorisation is singular (Eigen's rcond estimate alone misses an exact zero
/// pivot).
template <typename LU> bool singular(const LU& lu) {
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    const double largest = pivots.maxCoeff();
    return !(largest > 0.0) || !(pivots.minCoeff() > lf_defaults::singular_rcond * largest) ||
           !(lu.rcond() > lf_defaults::singular_rcond);
}

/// Smallest over largest pivot of an LU factorisation, for messages.
template <typename LU> double pivot_ratio(const LU& lu) {
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    const double largest = pivots.maxCoeff();
    return largest > 0.0 ? pivots.minCoeff() / largest : 0.0;
}

LfMode make_mode(Complex lambda, Eigen::VectorXcd vector) {
    LfMode mode;
    mode.eigenvalue = lambda;
    const double norm = vector.norm();
    if (norm > 0.0) vector /= norm;
    mode.eigenvector = std::move(vector);
    if (lambda.imag() != 0.0)
        mode.natural_period = 2.0 * std::numbers::pi / std::abs(lambda.imag());
    const double magnitude = std::abs(lambda);
    mode.damping_ratio = magnitude > 0.0 ? -lambda.real() / magnitude : 0.0;
    return mode;
}

} // namespace

LfEigensystem lf_eigensystem(const LfModel& model) {
    LfEigensystem result;
    result.message = check_model(model);
    if (!result.message.empty()) return result;
    const Eigen::Index n = model.M.rows();
    const Eigen::PartialPivLU<Eigen::MatrixXd> mass(model.M);
    if (singular(mass)) {
        result.message =
            fmt::format("the LF mass matrix is singular (pivot ratio {:.3g})", pivot_ratio(mass));
        return result;
    }
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -mass.solve(model.K);
    A.bottomRightCorner(n, n) = -mass.solve(model.C);
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, true);
    if (solver.info() != Eigen::Success) {
        result.status = SolveStatus::numerical_failure;
        result.message = "the eigenvalue solver of the LF state matrix did not converge";
        return result;
    }
    const Eigen::VectorXcd lambda = solver.eigenvalues();
    const Eigen::MatrixXcd vectors = solver.eigenvectors();

    // Real eigenvalues by |lambda|; complex pairs built from the member with beta > 0 (Eigen's
    // real Schur form returns exact conjugate pairs), by beta, each followed by its conjugate.
    std::vector<Eigen::Index> real_index;
    std::vector<Eigen::Index> upper_index;
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
        if (lambda(i).imag() == 0.0) real_index.push_back(i);
        if (lambda(i).imag() > 0.0) upper_index.push_back(i);
    }
    std::sort(real_index.begin(), real_index.end(), [&](Eigen::Index a, Eigen::Index b) {
        return std::abs(lambda(a)) < std::abs(lambda(b));
    });
    std::sort(upper_index.begin(), upper_index.end(), [&](Eigen::Index a, Eigen::Index b) {
        return lambda(a).imag() < lambda(b).imag();
    });
    for (const Eigen::Index i : real_index)
        result.modes.push_back(make_mode(lambda(i), vectors.col(i)));
    for (const Eigen::Index i : upper_index) {
        result.modes.push_back(make_mode(lambda(i), vectors.col(i)));
        result.modes.push_back(make_mode(std::conj(lambda(i)), vectors.col(i).conjugate()));
    }
    if (static_cast<Eigen::Index>(result.modes.size()) != 2 * n) {
        result.status = SolveStatus::numerical_failure;
        result.message = fmt::format(
            "the LF state matrix gave {} eigenvalues in conjugate pairs and real, expected {}",
            result.modes.size(),
            2 * n);
        return result;
    }
    result.stable = std::all_of(result.modes.begin(), result.modes.end(), [](const LfMode& m) {
        return m.eigenvalue.real() < 0.0;
    });
    const Eigen::MatrixXcd Ac = A.cast<Complex>();
    for (const LfMode& m : result.modes) {
        result.residual =
            std::max(result.residual, (Ac * m.eigenvector - m.eigenvalue * m.eigenvector).norm());
    }
    result.status = SolveStatus::converged;
    result.message = fmt::format("{} eigenvalues, {}; largest residual {:.3g}",
                                 result.modes.size(),
                                 result.stable ? "stable" : "not stable",
                                 result.residual);
    return result;
}

Eigen::MatrixXcd lf_transfer_matrix(const LfModel& model, double omega) {
    const Eigen::MatrixXcd Z = (model.K - omega * omega * model.M).cast<Complex>() +
                               Complex(0.0, omega) * model.C.cast<Complex>();
    return Z.partialPivLu().inverse();
}

std::vector<double> lf_frequency_grid(const LfEigensystem& eigensystem,
                                      const LfGridOptions& options) {
    const double w_max = options.omega_max;
    std::vector<double> grid;
    const double base_step = w_max / options.base_points;
    for (int l = 0; l <= options.base_points; ++l)
        grid.push_back(w_max * l / options.base_points);
    if (eigensystem.ok() && options.refine) {
        const double kappa = options.relative_spacing;
        for (const LfMode& mode : eigensystem.modes) {
            if (!(mode.eigenvalue.imag() > 0.0)) continue; // one member of each pair
            const double wn = mode.undamped_frequency();
            if (!(wn < w_max)) continue;
            const double b = std::max(mode.damping_ratio, options.least_relative_half_width) * wn;
            grid.push_back(wn);
            for (const double side : {-1.0, 1.0}) {
                double s = 0.0;
                while (true) {
                    const double step = kappa * (s + b);
                    if (step > base_step) break;
                    s += step;
                    const double w = wn + side * s;
                    if (w < 0.0 || w > w_max) break;
                    grid.push_back(w);
                }
            }
        }
    }
    std::sort(grid.begin(), grid.end());
    const double merge = 1e-12 * w_max;
    std::vector<double> merged;
    merged.reserve(grid.size());
    for (const double w : grid) {
        if (merged.empty() || w - merged.back() > merge) merged.push_back(w);
    }
    return merged;
}

namespace {

/// The frequency loop of lf_response with matrices of N x N (3 and 6 fixed-size, so that the
/// ~1000 LU factorisations and products of 6 x 6 complex matrices need no allocation; Eigen's
/// rcond estimate, 3 us per call, is not used there: the pivot ratio and a finite inverse are
/// checked instead). Returns false with result's status and message set on a failure.
template <int N>
bool integrate_spectra(const LfModel& model,
                       std::span<const ForceSpectrum> force_spectra,
                       const LfGridOptions& options,
                       LfResponse& result) {
    using Matrix = Eigen::Matrix<Complex, N, N>;
    const Eigen::Index n = model.M.rows();
    const Matrix M = model.M.cast<Complex>();
    const Matrix C = model.C.cast<Complex>();
    const Matrix K = model.K.cast<Complex>();
    using RealMatrix = Eigen::Matrix<double, N, N>;
    Matrix Z(n, n), H(n, n), HS(n, n), Sx(n, n), SF(n, n);
    RealMatrix Hr(n, n), Hi(n, n), Sr(n, n), HSr(n, n), SxRe(n, n);
    Eigen::PartialPivLU<Matrix> lu(n);
    for (std::size_t i = 0; i < result.omega.size(); ++i) {
        const double w = result.omega[i];
        Z = K - (w * w) * M + Complex(0.0, w) * C;
        lu.compute(Z);
        H = lu.inverse();
        if (pivot_ratio(lu) <= lf_defaults::singular_rcond || !H.allFinite()) {
            result.status = SolveStatus::numerical_failure;
            result.message = fmt::format(
                "K - w^2 M + j w C is singular at w = {:.6g} rad/s (pivot ratio {:.3g}); "
                "a degree of freedom without stiffness at w = 0 has no finite LF variance",
                w,
                pivot_ratio(lu));
            return false;
        }
        Hr = H.real();
        Hi = H.imag();
        const double weight = trapezoid_weight(result.omega, i);
        for (std::size_t s = 0; s < force_spectra.size(); ++s) {
            const Eigen::MatrixXcd spectrum = force_spectra[s](w);
            if (spectrum.rows() != n || spectrum.cols() != n || !spectrum.allFinite()) {
                result.status = SolveStatus::numerical_failure;
                result.message = fmt::format("force spectrum {} at w = {:.6g} rad/s is {} x {} or "
                                             "not finite (expected {} x {})",
                                             s,
                                             w,
                                             spectrum.rows(),
                                             spectrum.cols(),
                                             n,
                                             n);
                return false;
            }
            auto& r = result.responses[s];
            if (!options.keep_spectra && spectrum.imag().isZero(0.0)) {
                // A real force spectrum (drift, wind) and only the covariances wanted:
                // Re(H S H*) = Hr S Hr^T + Hi S Hi^T, half the work of the complex products.
                Sr = spectrum.real();
                HSr.noalias() = Hr * Sr;
                SxRe.noalias() = HSr * Hr.transpose();
                HSr.noalias() = Hi * Sr;
                SxRe.noalias() += HSr * Hi.transpose();
                r.covariance_x += weight * SxRe;
                r.covariance_v += (weight * w * w) * SxRe;
                continue;
            }
            SF = spectrum;
            HS.noalias() = H * SF;
            Sx.noalias() = HS * H.adjoint();
            r.covariance_x += weight * Sx.real();
            r.covariance_v += (weight * w * w) * Sx.real();
            if (options.keep_spectra) r.spectra.emplace_back(Sx);
        }
    }
    return true;
}

} // namespace

LfResponse lf_response(const LfModel& model,
                       std::span<const ForceSpectrum> force_spectra,
                       const LfGridOptions& options) {
    LfResponse result;
    result.message = check_model(model);
    if (result.message.empty()) result.message = check_grid(options);
    if (!result.message.empty()) return result;
    result.eigensystem = lf_eigensystem(model);
    if (result.eigensystem.status == SolveStatus::invalid_input) {
        result.message = result.eigensystem.message;
        return result;
    }
    if (!result.eigensystem.ok()) {
        result.warnings.push_back("eigensystem not available (" + result.eigensystem.message +
                                  "): the grid is not refined around the natural frequencies");
    } else if (!result.eigensystem.stable) {
        result.warnings.emplace_back(
            "the LF model is not stable (an eigenvalue has real part >= 0)");
    }
    result.omega = lf_frequency_grid(result.eigensystem, options);

    const Eigen::Index n = model.M.rows();
    result.responses.resize(force_spectra.size());
    for (auto& r : result.responses) {
        r.covariance_x = Eigen::MatrixXd::Zero(n, n);
        r.covariance_v = Eigen::MatrixXd::Zero(n, n);
        if (options.keep_spectra) r.spectra.reserve(result.omega.size());
    }
    const bool integrated =
        n == 3   ? integrate_spectra<3>(model, force_spectra, options, result)
        : n == 6 ? integrate_spectra<6>(model, force_spectra, options, result)
                 : integrate_spectra<Eigen::Dynamic>(model, force_spectra, options, result);
    if (!integrated) return result;
    for (auto& r : result.responses) {
        // Hermitian S_x has a symmetric real part; remove the rounding asymmetry.
        r.covariance_x = 0.5 * (r.covariance_x + r.covariance_x.transpose()).eval();
        r.covariance_v = 0.5 * (r.covariance_v + r.covariance_v.transpose()).eval();
        r.sigma_x = r.covariance_x.diagonal().cwiseMax(0.0).cwiseSqrt();
        r.sigma_v = r.covariance_v.diagonal().cwiseMax(0.0).cwiseSqrt();
    }
    result.status = SolveStatus::converged;
    result.message = fmt::format("{} frequencies up to {:.4g} rad/s, {} force spectra",
                                 result.omega.size(),
                                 options.omega_max,
                                 force_spectra.size());
    return result;
}

LfResponse lf_response(const LfModel& model,
                       const ForceSpectrum& force_spectrum,
                       const LfGridOptions& options) {
    return lf_response(model, std::span<const ForceSpectrum>(&force_spectrum, 1), options);
}

namespace {

/// `function` names the caller's function, for the parameter in the error.
const LfSpectrumResponse& checked(const LfResponse& response,
                                  std::size_t spectrum,
                                  const Eigen::VectorXd& c,
                                  std::string_view function) {
    if (spectrum >= response.responses.size()) {
        throw invalid_value(fmt::format("{}(spectrum)", function),
                            fmt::format("there is no force spectrum {}: the response has {}, "
                                        "numbered from 0",
                                        spectrum,
                                        response.responses.size()));
    }
    const LfSpectrumResponse& r = response.responses[spectrum];
    if (c.size() != r.covariance_x.rows()) {
        throw invalid_value(fmt::format("{}(c)", function),
                            fmt::format("a combination of {} weights for a model of {} DOF",
                                        c.size(),
                                        r.covariance_x.rows()));
    }
    return r;
}

} // namespace

std::vector<double> lf_combination_spectrum(const LfResponse& response,
                                            std::size_t spectrum,
                                            const Eigen::VectorXd& c) {
    const LfSpectrumResponse& r = checked(response, spectrum, c, "lf_combination_spectrum");
    if (r.spectra.size() != response.omega.size()) {
        throw invalid_value("lf_combination_spectrum(response)",
                            "the response spectra were not kept: compute the response with "
                            "LfGridOptions::keep_spectra = true");
    }
    // c real and S_x Hermitian: c^T S_x c = c^T Re(S_x) c, summed in place (no temporaries:
    // this runs for every response of every point of the grid).
    const Eigen::Index n = c.size();
    std::vector<double> S;
    S.reserve(r.spectra.size());
    for (const Eigen::MatrixXcd& Sx : r.spectra) {
        double value = 0.0;
        for (Eigen::Index j = 0; j < n; ++j) {
            double column = 0.0;
            for (Eigen::Index i = 0; i < n; ++i)
                column += c(i) * Sx(i, j).real();
            value += c(j) * column;
        }
        S.push_back(value);
    }
    return S;
}

SignalStatistics lf_statistics(const LfResponse& response,
                               std::size_t spectrum,
                               const Eigen::VectorXd& c,
                               const StatisticalParameters& parameters) {
    const LfSpectrumResponse& r = checked(response, spectrum, c, "lf_statistics");
    const double m0 = quadratic_form(r.covariance_x, c);
    const double m2 = quadratic_form(r.covariance_v, c);
    std::optional<double> m4;
    if (r.spectra.size() == response.omega.size() && response.omega.size() >= 2) {
        m4 = trapezoid_moments(response.omega, lf_combination_spectrum(response, spectrum, c))
                 .order(4);
    }
    return signal_statistics(m0, m2, m4, parameters);
}

} // namespace hawser::response
