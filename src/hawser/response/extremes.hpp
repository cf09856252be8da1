#pragma once
// Short-term extremes of a narrow-band Gaussian response (theory.md 2.5.3.1, manual eqs.
// 2.51-2.54; docs/theory/response.md "Extremes"). With N = T / Tz zero up-crossings in the
// duration T and Rayleigh-distributed peaks,
//   most probable largest  x_MP = sigma sqrt(2 ln N)
//   expected largest       x_E  = sqrt(2) sigma (sqrt(ln N) + 0.2886 / sqrt(ln N)),
//                                 0.2886 = Euler–Mascheroni constant / 2
//   q-quantile of largest  x_q  = sigma sqrt(-2 ln(1 - q^(1/N)))
// The first two are asymptotic in N; the quantile is exact for P(max <= x) = (1 - e^{-x^2/2s^2})^N.
// The statistical parameters are those of the SET STATISTICAL PARAMETERS menu (manual 3.4.3.7,
// dialogue.md 5.5) with MIMOSA's defaults: 3 hours, expected maxima, q = 0.9.

#include <numbers>
#include <string>
#include <string_view>

namespace hawser::response {

/// Defaults and constants of the extreme-value formulas.
namespace extreme_defaults {
/// Duration of the short-term statistics: 3 hours (dialogue.md 5.5) [s].
inline constexpr double duration = 10800.0;
/// Value of the quantile (dialogue.md 5.5) [-].
inline constexpr double quantile = 0.9;
/// The constant 0.2886 of (2.53): half the Euler–Mascheroni constant (0.5772156649 / 2) [-].
inline constexpr double half_euler_gamma = std::numbers::egamma / 2.0;
/// The asymptotic formulas for x_MP and x_E are used for ln N >= this value (N >= e); below
/// it they are evaluated at ln N = this value and the result says so (docs/decisions.md D-40).
/// (x_E of (2.53) has its minimum at ln N = 0.2886 and grows without bound as N -> 1.) [-]
inline constexpr double least_log_cycles = 1.0;
} // namespace extreme_defaults

/// Which largest value the statistics report (manual 3.4.3.7, items 4-6).
enum class ExtremeStatistic {
    expected,      ///< expected largest value in the duration (MIMOSA's initial setting)
    most_probable, ///< most probable largest value (mode of the distribution of the largest)
    quantile,      ///< q-quantile of the largest value
};

/// "expected", "most probable", "quantile".
[[nodiscard]] std::string_view to_string(ExtremeStatistic statistic) noexcept;

/// The statistical parameters of short-term extremes.
struct StatisticalParameters {
    double duration = extreme_defaults::duration; ///< T, > 0 [s]
    ExtremeStatistic statistic = ExtremeStatistic::expected;
    double quantile = extreme_defaults::quantile; ///< q in (0, 1), used by the quantile [-]
};

/// Throws InputError at "StatisticalParameters::duration" for a duration <= 0 or not finite, or
/// at "StatisticalParameters::quantile" for q outside (0, 1).
void validate(const StatisticalParameters& parameters);

/// How an extreme was obtained.
enum class ExtremeStatus {
    ok,          ///< N >= e: the formulas of (2.53), (2.54) as they stand
    few_cycles,  ///< N < e (short duration, long period, or no velocity): x_MP and x_E taken at
                 ///< N = e, x_q exact at the actual N (if N > 0, else at N = e); see message
    no_response, ///< sigma = 0: the extreme is 0
};

/// "ok", "few_cycles", "no_response".
[[nodiscard]] std::string_view to_string(ExtremeStatus status) noexcept;

/// A largest value in the duration.
struct ExtremeValue {
    double value = 0.0;  ///< the largest value, >= 0 [unit of sigma]
    double cycles = 0.0; ///< N = T / Tz, mean number of zero up-crossings in T [-]
    ExtremeStatistic statistic = ExtremeStatistic::expected;
    ExtremeStatus status = ExtremeStatus::no_response;
    std::string message; ///< empty when ok; else says what was done, with the numbers

    [[nodiscard]] bool ok() const noexcept { return status == ExtremeStatus::ok; }
};

// The bare formulas. Each throws InputError at its parameter ("expected_largest(sigma)",
// "expected_largest(cycles)", "quantile_largest(q)") for sigma < 0 or not finite, a count of
// cycles outside its domain, or q outside (0, 1).

/// x_MP = sigma sqrt(2 ln N), N >= 1 [unit of sigma].
[[nodiscard]] double most_probable_largest(double sigma, double cycles);
/// x_E = sqrt(2) sigma (sqrt(ln N) + 0.2886 / sqrt(ln N)), N > 1 [unit of sigma].
[[nodiscard]] double expected_largest(double sigma, double cycles);
/// x_q = sigma sqrt(-2 ln(1 - q^(1/N))), N > 0, 0 < q < 1, written with expm1/log so that
/// q^(1/N) close to 1 keeps its digits [unit of sigma].
[[nodiscard]] double quantile_largest(double sigma, double cycles, double q);

/// The largest value for `cycles` zero up-crossings (N >= 0), with the statuses above. Throws
/// InputError at "rayleigh_extreme_for_cycles(sigma)" or "(cycles)" for sigma < 0, N < 0 or a
/// non-finite input (N = inf is accepted only with sigma = 0), and at
/// "StatisticalParameters::quantile" for q outside (0, 1) (only the statistic and q of
/// `parameters` are used here).
[[nodiscard]] ExtremeValue
rayleigh_extreme_for_cycles(double sigma, double cycles, const StatisticalParameters& parameters);

/// The largest value in parameters.duration for a response with standard deviation sigma and
/// mean zero up-crossing period Tz = `zero_crossing_period` > 0 (N = T / Tz). Throws InputError
/// at "rayleigh_extreme(sigma)", "rayleigh_extreme(zero_crossing_period)" or the member of
/// `parameters` (as validate) that is out of range.
[[nodiscard]] ExtremeValue rayleigh_extreme(double sigma,
                                            double zero_crossing_period,
                                            const StatisticalParameters& parameters = {});

/// The same from the standard deviations of the response and of its time derivative:
/// Tz = 2 pi sigma / sigma_dot (2.54). sigma_dot = 0 with sigma > 0 gives N = 0 (few_cycles).
/// Throws InputError at "rayleigh_extreme_from_deviations(sigma)" or "(sigma_dot)" for a value
/// < 0 or not finite, and as validate for `parameters`.
[[nodiscard]] ExtremeValue rayleigh_extreme_from_deviations(
    double sigma, double sigma_dot, const StatisticalParameters& parameters = {});

} // namespace hawser::response
