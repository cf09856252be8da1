#pragma once
// Extremes of the LF response and of the total motion (theory.md 2.5.4.4, 2.5.5; manual eqs.
// 2.61-2.64; docs/theory/response.md "LF extremes"):
//   - the Stansberg-type non-Rayleigh extreme of the wave-induced LF response, as theory.md
//     reconstructs it (T.4): a Gamma(M) process with M = min(max(B_F / B_x, 1), 80) and
//     N = T B_x / pi independent excursions; the level b of one expected up-crossing in T by
//     Newton on L(b) = ln N + ln(b - M) + (M - 1) ln b - b - lnGamma(M), then a Gumbel form
//       x_MP = sigma (b - M) / sqrt(M),   lambda = beta(b) / sqrt(M),
//       x_E = x_MP + 0.5772 sigma lambda,   x_q = x_MP - sigma lambda ln(-ln q),
//       beta(b) = 1 / (1 - (M - 1)/b - 1/(b - M));
//     Rayleigh (2.53) when N is too small for a root (N < 15);
//   - the wave + wind combination (2.63) and the WF + LF total (2.64).
// Labelled "Stansberg-type (reconstructed)" in outputs, as theory.md asks.

#include <string>

#include "hawser/response/extremes.hpp"

namespace hawser::response {

namespace stansberg_defaults {
inline constexpr double least_bandwidth_ratio = 1.0;    ///< M >= 1 (project guard of T.4) [-]
inline constexpr double largest_bandwidth_ratio = 80.0; ///< M <= 80 (2.62) [-]
/// Below this N = T B_x / pi the Rayleigh extreme is used instead (theory.md: "for N < 15 fall
/// back to Rayleigh") [-].
inline constexpr double least_excursions = 15.0;
/// b0 = M + start_deviations sqrt(M) (T.4) [-].
inline constexpr double start_deviations = 4.0;
/// Newton stops when the step is below this times b [-] ...
inline constexpr double level_tolerance = 1e-13;
/// ... or after this many iterations (3-6 are needed).
inline constexpr int max_iterations = 50;
} // namespace stansberg_defaults

/// Which method gave an LF extreme.
enum class LfExtremeMethod {
    stansberg, ///< "Stansberg-type (reconstructed)", theory.md T.4
    rayleigh,  ///< (2.53), (2.54)
};

/// "Stansberg-type (reconstructed)" or "Rayleigh".
[[nodiscard]] std::string_view to_string(LfExtremeMethod method) noexcept;

/// A Stansberg-type extreme and how it was obtained.
struct LfExtreme {
    ExtremeValue extreme; ///< value [unit of sigma], status, message (also the fallback's reason)
    LfExtremeMethod method = LfExtremeMethod::stansberg;
    double bandwidth_ratio = 0.0; ///< M after the limits [-]
    double excursions = 0.0;      ///< N = T B_x / pi [-]
    double level = 0.0;           ///< b, in Gamma(M) units [-]
    double gumbel_scale = 0.0;    ///< lambda, in sigma units [-]
    int iterations = 0;           ///< Newton iterations for b
};

/// The extreme of the wave-induced LF response with standard deviation `sigma`, LF wave force
/// bandwidth B_F and response bandwidth B_x (2.61) [rad/s], in parameters.duration. When
/// N = T B_x / pi < least_excursions (or the Newton iteration leaves the branch of the root),
/// the Rayleigh extreme with `zero_crossing_period` [s] is returned with method rayleigh and the
/// reason in the message. Throws InputError at the parameter ("stansberg_extreme(sigma)",
/// "stansberg_extreme(force_bandwidth)", "stansberg_extreme(response_bandwidth)",
/// "stansberg_extreme(zero_crossing_period)") for sigma < 0, a bandwidth <= 0 (with sigma > 0),
/// a period <= 0 or a value that is not finite, and as validate for `parameters`.
[[nodiscard]] LfExtreme stansberg_extreme(double sigma,
                                          double force_bandwidth,
                                          double response_bandwidth,
                                          double zero_crossing_period,
                                          const StatisticalParameters& parameters = {});

/// LF extreme of waves and wind together (2.63): sqrt(x_wave^2 + x_wind^2) (same statistic).
[[nodiscard]] double combined_lf_extreme(double wave_extreme, double wind_extreme);

/// Total WF + LF extreme (2.64): max(x_sign_LF + x_ext_WF, x_sign_WF + x_ext_LF), x_sign = 2 sigma
/// (the static offset is added separately).
[[nodiscard]] double
combined_wf_lf_extreme(double wf_sigma, double wf_extreme, double lf_sigma, double lf_extreme);

} // namespace hawser::response
