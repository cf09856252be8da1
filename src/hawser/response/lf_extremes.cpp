#include "hawser/response/lf_extremes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::response {

namespace {

/// log of the expected number of up-crossings of G = b in T for the Gamma(M) model (T.4).
double log_crossings(double b, double M, double log_N) {
    return log_N + std::log(b - M) + (M - 1.0) * std::log(b) - b - std::lgamma(M);
}

/// beta(b) = -1 / L'(b), the local Gumbel scale in Gamma units (T.4).
double local_scale(double b, double M) {
    return 1.0 / (1.0 - (M - 1.0) / b - 1.0 / (b - M));
}

LfExtreme rayleigh_fallback(LfExtreme result,
                            double sigma,
                            double zero_crossing_period,
                            const StatisticalParameters& parameters,
                            const std::string& reason) {
    result.method = LfExtremeMethod::rayleigh;
    result.extreme = rayleigh_extreme(sigma, zero_crossing_period, parameters);
    const std::string rayleigh_note = result.extreme.message;
    result.extreme.message = reason + ": Rayleigh extreme used";
    if (!rayleigh_note.empty()) result.extreme.message += " (" + rayleigh_note + ")";
    return result;
}

} // namespace

std::string_view to_string(LfExtremeMethod method) noexcept {
    switch (method) {
    case LfExtremeMethod::stansberg:
        return "Stansberg-type (reconstructed)";
    case LfExtremeMethod::rayleigh:
        return "Rayleigh";
    }
    return "unknown";
}

LfExtreme stansberg_extreme(double sigma,
                            double force_bandwidth,
                            double response_bandwidth,
                            double zero_crossing_period,
                            const StatisticalParameters& parameters) {
    validate(parameters);
    if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
        throw invalid_value(
            "stansberg_extreme(sigma)",
            fmt::format("a standard deviation must be finite and >= 0, found {}", sigma));
    }
    if (!(zero_crossing_period > 0.0) || !std::isfinite(zero_crossing_period)) {
        throw invalid_value(
            "stansberg_extreme(zero_crossing_period)",
            fmt::format("the zero up-crossing period must be finite and > 0 s, found {}",
                        zero_crossing_period));
    }
    LfExtreme result;
    result.extreme.statistic = parameters.statistic;
    if (sigma == 0.0) {
        result.extreme.status = ExtremeStatus::no_response;
        result.extreme.message = "no response (standard deviation 0)";
        return result;
    }
    const auto check_bandwidth = [sigma](double bandwidth, std::string_view field) {
        if (!(bandwidth > 0.0) || !std::isfinite(bandwidth)) {
            throw invalid_value(field,
                                fmt::format("a bandwidth must be finite and > 0 rad/s for a "
                                            "response (sigma = {}), found {}",
                                            sigma,
                                            bandwidth));
        }
    };
    check_bandwidth(force_bandwidth, "stansberg_extreme(force_bandwidth)");
    check_bandwidth(response_bandwidth, "stansberg_extreme(response_bandwidth)");
    const double M = std::clamp(force_bandwidth / response_bandwidth,
                                stansberg_defaults::least_bandwidth_ratio,
                                stansberg_defaults::largest_bandwidth_ratio);
    const double N = parameters.duration * response_bandwidth / std::numbers::pi;
    result.bandwidth_ratio = M;
    result.excursions = N;
    result.extreme.cycles = N;
    if (N < stansberg_defaults::least_excursions) {
        return rayleigh_fallback(
            result,
            sigma,
            zero_crossing_period,
            parameters,
            fmt::format("only {:.3g} LF excursions (T B_x / pi) in the duration, fewer than {}",
                        N,
                        stansberg_defaults::least_excursions));
    }
    const double s = std::sqrt(M);
    const double log_N = std::log(N);
    double b = M + stansberg_defaults::start_deviations * s;
    bool converged = false;
    for (int i = 0; i < stansberg_defaults::max_iterations; ++i) {
        const double scale = local_scale(b, M);
        if (!(b > M) || !(scale > 0.0) || !std::isfinite(scale)) break;
        const double step = scale * log_crossings(b, M, log_N);
        b += step;
        result.iterations = i + 1;
        if (std::abs(step) <= stansberg_defaults::level_tolerance * b) {
            converged = b > M && local_scale(b, M) > 0.0;
            break;
        }
    }
    if (!converged) {
        return rayleigh_fallback(
            result,
            sigma,
            zero_crossing_period,
            parameters,
            fmt::format("the up-crossing level did not converge for M = {:.4g}, N = {:.4g}", M, N));
    }
    result.level = b;
    result.gumbel_scale = local_scale(b, M) / s;
    const double x_mp = sigma * (b - M) / s;
    double value = x_mp;
    switch (parameters.statistic) {
    case ExtremeStatistic::most_probable:
        break;
    case ExtremeStatistic::expected:
        value = x_mp + std::numbers::egamma * sigma * result.gumbel_scale;
        break;
    case ExtremeStatistic::quantile:
        value = x_mp - sigma * result.gumbel_scale * std::log(-std::log(parameters.quantile));
        break;
    }
    result.extreme.value = value;
    result.extreme.status = ExtremeStatus::ok;
    return result;
}

double combined_lf_extreme(double wave_extreme, double wind_extreme) {
    return std::hypot(wave_extreme, wind_extreme);
}

double
combined_wf_lf_extreme(double wf_sigma, double wf_extreme, double lf_sigma, double lf_extreme) {
    return std::max(2.0 * lf_sigma + wf_extreme, 2.0 * wf_sigma + lf_extreme);
}

} // namespace hawser::response
