#include "hawser/response/extremes.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::response {

namespace {

/// `field` names the parameter as the caller sees it, e.g. "expected_largest(sigma)".
void check_sigma(double sigma, std::string_view field) {
    if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
        throw invalid_value(
            field, fmt::format("a standard deviation must be finite and >= 0, found {}", sigma));
    }
}

void check_quantile(double q, std::string_view field) {
    if (!(q > 0.0 && q < 1.0)) {
        throw invalid_value(field, fmt::format("the quantile q must lie in (0, 1), found {}", q));
    }
}

constexpr std::string_view quantile_field = "StatisticalParameters::quantile";

double value_of(double sigma, double cycles, ExtremeStatistic statistic, double q) {
    switch (statistic) {
    case ExtremeStatistic::expected:
        return expected_largest(sigma, cycles);
    case ExtremeStatistic::most_probable:
        return most_probable_largest(sigma, cycles);
    case ExtremeStatistic::quantile:
        return quantile_largest(sigma, cycles, q);
    }
    return 0.0;
}

} // namespace

std::string_view to_string(ExtremeStatistic statistic) noexcept {
    switch (statistic) {
    case ExtremeStatistic::expected:
        return "expected";
    case ExtremeStatistic::most_probable:
        return "most probable";
    case ExtremeStatistic::quantile:
        return "quantile";
    }
    return "unknown";
}

std::string_view to_string(ExtremeStatus status) noexcept {
    switch (status) {
    case ExtremeStatus::ok:
        return "ok";
    case ExtremeStatus::few_cycles:
        return "few_cycles";
    case ExtremeStatus::no_response:
        return "no_response";
    }
    return "unknown";
}

void validate(const StatisticalParameters& parameters) {
    if (!(parameters.duration > 0.0) || !std::isfinite(parameters.duration)) {
        throw invalid_value(
            "StatisticalParameters::duration",
            fmt::format("the duration of the short-term statistics must be finite and > 0 s, "
                        "found {}",
                        parameters.duration));
    }
    check_quantile(parameters.quantile, quantile_field);
}

double most_probable_largest(double sigma, double cycles) {
    check_sigma(sigma, "most_probable_largest(sigma)");
    if (!(cycles >= 1.0) || !std::isfinite(cycles)) {
        throw invalid_value(
            "most_probable_largest(cycles)",
            fmt::format("the most probable largest value needs a finite N >= 1 zero up-crossings, "
                        "found {}",
                        cycles));
    }
    return sigma * std::sqrt(2.0 * std::log(cycles));
}

double expected_largest(double sigma, double cycles) {
    check_sigma(sigma, "expected_largest(sigma)");
    if (!(cycles > 1.0) || !std::isfinite(cycles)) {
        throw invalid_value(
            "expected_largest(cycles)",
            fmt::format(
                "the expected largest value needs a finite N > 1 zero up-crossings, found {}",
                cycles));
    }
    const double root = std::sqrt(std::log(cycles));
    return std::numbers::sqrt2 * sigma * (root + extreme_defaults::half_euler_gamma / root);
}

double quantile_largest(double sigma, double cycles, double q) {
    check_sigma(sigma, "quantile_largest(sigma)");
    check_quantile(q, "quantile_largest(q)");
    if (!(cycles > 0.0) || !std::isfinite(cycles)) {
        throw invalid_value("quantile_largest(cycles)",
                            fmt::format("the quantile of the largest value needs a finite N > 0 "
                                        "zero up-crossings, found {}",
                                        cycles));
    }
    // 1 - q^(1/N) = -expm1(ln(q) / N): no cancellation when q^(1/N) is close to 1 (large N).
    const double one_minus = -std::expm1(std::log(q) / cycles);
    return sigma * std::sqrt(-2.0 * std::log(one_minus));
}

ExtremeValue
rayleigh_extreme_for_cycles(double sigma, double cycles, const StatisticalParameters& parameters) {
    constexpr std::string_view cycles_field = "rayleigh_extreme_for_cycles(cycles)";
    check_sigma(sigma, "rayleigh_extreme_for_cycles(sigma)");
    check_quantile(parameters.quantile, quantile_field);
    if (!(cycles >= 0.0) || std::isnan(cycles)) {
        throw invalid_value(
            cycles_field,
            fmt::format("the number of zero up-crossings must be >= 0, found {}", cycles));
    }
    ExtremeValue result;
    result.cycles = cycles;
    result.statistic = parameters.statistic;
    if (sigma == 0.0) {
        result.status = ExtremeStatus::no_response;
        result.message = "no response (standard deviation 0)";
        return result;
    }
    const double least_cycles = std::exp(extreme_defaults::least_log_cycles);
    if (std::isfinite(cycles) && cycles >= least_cycles) {
        result.value = value_of(sigma, cycles, parameters.statistic, parameters.quantile);
        result.status = ExtremeStatus::ok;
        return result;
    }
    if (!std::isfinite(cycles)) {
        throw invalid_value(
            cycles_field,
            fmt::format("the number of zero up-crossings must be finite, found {}", cycles));
    }
    result.status = ExtremeStatus::few_cycles;
    const bool exact_quantile = parameters.statistic == ExtremeStatistic::quantile && cycles > 0.0;
    const double used = exact_quantile ? cycles : least_cycles;
    result.value = value_of(sigma, used, parameters.statistic, parameters.quantile);
    result.message = fmt::format(
        "only {:.3g} zero up-crossings in the duration (fewer than e = 2.718): the {} largest "
        "value is taken at N = {:.4g}",
        cycles,
        to_string(parameters.statistic),
        used);
    return result;
}

ExtremeValue rayleigh_extreme(double sigma,
                              double zero_crossing_period,
                              const StatisticalParameters& parameters) {
    validate(parameters);
    check_sigma(sigma, "rayleigh_extreme(sigma)");
    if (!(zero_crossing_period > 0.0) || !std::isfinite(zero_crossing_period)) {
        throw invalid_value(
            "rayleigh_extreme(zero_crossing_period)",
            fmt::format("the zero up-crossing period must be finite and > 0 s, found {}",
                        zero_crossing_period));
    }
    return rayleigh_extreme_for_cycles(
        sigma, parameters.duration / zero_crossing_period, parameters);
}

ExtremeValue rayleigh_extreme_from_deviations(double sigma,
                                              double sigma_dot,
                                              const StatisticalParameters& parameters) {
    validate(parameters);
    check_sigma(sigma, "rayleigh_extreme_from_deviations(sigma)");
    check_sigma(sigma_dot, "rayleigh_extreme_from_deviations(sigma_dot)");
    // N = T / Tz = T sigma_dot / (2 pi sigma); sigma = 0 is no response whatever sigma_dot is.
    const double cycles =
        sigma > 0.0 ? parameters.duration * sigma_dot / (2.0 * std::numbers::pi * sigma) : 0.0;
    return rayleigh_extreme_for_cycles(sigma, cycles, parameters);
}

} // namespace hawser::response
