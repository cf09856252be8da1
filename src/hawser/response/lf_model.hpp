#pragma once
// The linear LF model M x'' + C x' + K x = F (theory.md 2.5.4.1 and 2.5.4.3, manual eqs.
// 2.55-2.60; docs/theory/response.md "LF linear model"):
//   H(w) = (K - w^2 M + j w C)^-1,   S_x(w) = H S_F H*,   S_v(w) = w^2 S_x(w)
//   Cov(x) = Re int_0^wmax S_x dw,   Cov(v) = Re int_0^wmax S_v dw
// by the trapezoid rule on a uniform base grid refined around every oscillatory mode: from w_n
// outwards the spacing grows geometrically, h = kappa (|w - w_n| + b) with b = zeta w_n the
// half-power half-width, until it reaches the base spacing, so that the rule has the same
// relative resolution kappa all over the resonance peak (error ~ kappa^2 / 4 of its variance);
// and the eigensystem of the first-order form
//   A = [[0, I], [-M^-1 K, -M^-1 C]],   lambda = alpha +- j beta,
//   T = 2 pi / |beta|,  zeta = -alpha / |lambda|  (2.58-2.60).
// M = mass + zero-frequency added mass, C and K linearised (linearisation.hpp); 3x3 or 6x6 in
// vessel axes at the mean position, any size n >= 1 accepted. S_F is the one-sided LF force
// spectral matrix (complex Hermitian): LF wave drift + wind gust (loads/wave_drift.hpp,
// loads/wind_load.hpp), given as a function of w.

#include <complex>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hawser/core/solve_status.hpp"
#include "hawser/response/extremes.hpp"
#include "hawser/response/spectral_statistics.hpp"

namespace hawser::response {

/// Defaults of the LF frequency grid (theory.md 2.5.4.1: 400 frequencies up to 0.6 rad/s,
/// refined to resolve every eigenfrequency).
namespace lf_defaults {
inline constexpr double omega_max = 0.6; ///< upper end of the LF grid [rad/s]
inline constexpr int base_points = 400;  ///< intervals of the uniform base grid on [0, w_max]
/// kappa: near a mode the spacing is kappa (|w - w_n| + zeta w_n), so the half-power band
/// w_n +- zeta w_n holds 2 ln 2 / ln(1 + kappa) = 47 points (theory.md asks for at least 10)
/// and the trapezoid error on an SDOF peak is about 2e-4 [-].
inline constexpr double relative_spacing = 0.03;
/// The half-width b used for the refinement is at least this share of w_n, so that an
/// (almost) undamped mode still gets a finite band [-].
inline constexpr double least_relative_half_width = 1e-4;
/// K - w^2 M + j w C (or M) counts as singular when the smallest pivot of its LU factors is
/// below this share of the largest, or its reciprocal condition estimate is [-].
inline constexpr double singular_rcond = 1e-13;
} // namespace lf_defaults

/// The matrices of the linear LF model, all n x n.
struct LfModel {
    Eigen::MatrixXd M; ///< mass + zero-frequency added mass [kg, kg m, kg m^2]
    Eigen::MatrixXd C; ///< linearised damping [N s/m, ...]
    Eigen::MatrixXd K; ///< linearised stiffness [N/m, ...]
};

/// The one-sided LF force spectral matrix S_F(w), n x n complex Hermitian [N^2 s/rad, ...].
using ForceSpectrum = std::function<Eigen::MatrixXcd(double omega)>;

struct LfGridOptions {
    double omega_max = lf_defaults::omega_max;               ///< [rad/s]
    int base_points = lf_defaults::base_points;              ///< >= 1
    double relative_spacing = lf_defaults::relative_spacing; ///< kappa, in (0, 1]
    bool refine = true;                                      ///< false: the base grid only
    double least_relative_half_width = lf_defaults::least_relative_half_width; ///< [-]
    bool keep_spectra = true; ///< keep S_x(w) on the grid in the result
};

/// One eigenvalue of A with its eigenvector.
struct LfMode {
    std::complex<double> eigenvalue;      ///< lambda = alpha + j beta [1/s]
    Eigen::VectorXcd eigenvector;         ///< 2n: displacement then velocity parts, unit length
    std::optional<double> natural_period; ///< 2 pi / |beta| [s]; absent for a real eigenvalue
    /// -alpha / |lambda| (2.59); 1 for a real negative eigenvalue (an overdamped mode), 0 for
    /// lambda = 0 [-]
    double damping_ratio = 0.0;
    [[nodiscard]] double undamped_frequency() const { return std::abs(eigenvalue); } ///< [rad/s]
};

/// The eigensystem of the model, ordered by |beta| increasing (real eigenvalues first, by
/// |lambda|), each complex pair with +beta before -beta.
struct LfEigensystem {
    std::vector<LfMode> modes;                       ///< 2n
    bool stable = false;                             ///< all alpha < 0
    SolveStatus status = SolveStatus::invalid_input; ///< converged, invalid_input (M singular,
                                                     ///< sizes) or numerical_failure
    std::string message;
    int iterations = 0;    ///< 0: not iterative
    double residual = 0.0; ///< largest |A v - lambda v| of the unit eigenvectors
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The eigensystem of A = [[0, I], [-M^-1 K, -M^-1 C]].
[[nodiscard]] LfEigensystem lf_eigensystem(const LfModel& model);

/// H(w) = (K - w^2 M + j w C)^-1 [m/N, ...].
[[nodiscard]] Eigen::MatrixXcd lf_transfer_matrix(const LfModel& model, double omega);

/// The grid: 0, dw, ..., w_max (dw = w_max / base_points) merged with, for each oscillatory
/// mode of `eigensystem` with w_n < w_max, the points w_n and w_n +- s_j with
/// s_(j+1) = s_j + kappa (s_j + b), s_0 = 0, b = max(zeta, least_relative_half_width) w_n, while
/// the step is at most dw and the point inside [0, w_max] (points closer than 1e-12 w_max
/// merged), increasing [rad/s].
[[nodiscard]] std::vector<double> lf_frequency_grid(const LfEigensystem& eigensystem,
                                                    const LfGridOptions& options = {});

/// The response to one force spectrum.
struct LfSpectrumResponse {
    Eigen::MatrixXd covariance_x;          ///< Re int S_x dw [m^2, m rad, rad^2]
    Eigen::MatrixXd covariance_v;          ///< Re int w^2 S_x dw [m^2/s^2, ...]
    Eigen::VectorXd sigma_x;               ///< sqrt of the diagonal [m, rad]
    Eigen::VectorXd sigma_v;               ///< [m/s, rad/s]
    std::vector<Eigen::MatrixXcd> spectra; ///< S_x(w_i) when keep_spectra [m^2 s/rad, ...]
};

/// LF response of the model to one or more force spectra (e.g. waves and wind apart, as the
/// extremes of theory.md 2.5.4.4 need), on one grid.
struct LfResponse {
    std::vector<double> omega;                 ///< the grid [rad/s]
    std::vector<LfSpectrumResponse> responses; ///< one per force spectrum, in order
    LfEigensystem eigensystem;
    SolveStatus status = SolveStatus::invalid_input; ///< converged, invalid_input,
                                                     ///< numerical_failure (singular H^-1)
    std::string message;
    std::vector<std::string> warnings; ///< e.g. an unstable model
    int iterations = 0;                ///< 0: not iterative
    double residual = 0.0;             ///< 0: not iterative
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Covariances by the trapezoid rule on lf_frequency_grid(). Status invalid_input for matrices
/// of different sizes, a singular M or invalid options; numerical_failure when
/// K - w^2 M + j w C is singular at a grid point (e.g. K singular at w = 0: a degree of freedom
/// without stiffness has no finite LF variance) or a spectrum is not finite or of the wrong size.
[[nodiscard]] LfResponse lf_response(const LfModel& model,
                                     std::span<const ForceSpectrum> force_spectra,
                                     const LfGridOptions& options = {});
/// The same for one force spectrum.
[[nodiscard]] LfResponse lf_response(const LfModel& model,
                                     const ForceSpectrum& force_spectrum,
                                     const LfGridOptions& options = {});

/// The spectrum of the combination c^T x of the LF response (a DOF: a unit vector; a point of
/// the vessel in 3 DOF: (1, 0, -r2) for its surge, ...): Re(c^T S_x(w_i) c) on the grid of
/// `response` for force spectrum `spectrum` [m^2 s/rad]. Throws InputError at
/// "lf_combination_spectrum(spectrum)" for an index out of range, "lf_combination_spectrum(c)"
/// when c has the wrong size, and "lf_combination_spectrum(response)" when the spectra were not
/// kept (LfGridOptions::keep_spectra).
[[nodiscard]] std::vector<double>
lf_combination_spectrum(const LfResponse& response, std::size_t spectrum, const Eigen::VectorXd& c);

/// Statistics of the combination c^T x: sigma^2 = c^T Cov(x) c, Tz from c^T Cov(v) c, the
/// width from the fourth moment when the spectra were kept, and the Rayleigh extreme (for the
/// LF motion driven by wind, or by waves when the Rayleigh option is chosen). Throws InputError
/// at "lf_statistics(spectrum)" or "lf_statistics(c)" as lf_combination_spectrum (the spectra are
/// optional here), and as signal_statistics for `parameters`.
[[nodiscard]] SignalStatistics lf_statistics(const LfResponse& response,
                                             std::size_t spectrum,
                                             const Eigen::VectorXd& c,
                                             const StatisticalParameters& parameters = {});

} // namespace hawser::response
