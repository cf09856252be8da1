#include "hawser/tension/sam_extreme.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::tension {

namespace {

namespace defaults = sam_extreme_defaults;
using response::ExtremeStatistic;
using response::ExtremeStatus;

void check_non_negative(double value, std::string_view field) {
    if (!(value >= 0.0) || !std::isfinite(value))
        throw invalid_value(field, fmt::format("must be finite and >= 0, found {}", value));
}

void check_cycles(double cycles, std::string_view field) {
    if (!(cycles > 0.0) || !std::isfinite(cycles))
        throw invalid_value(
            field, fmt::format("the number of peaks must be finite and > 0, found {}", cycles));
}

/// Slope a = sqrt(3k^2 + 1) / (2k) of the exponential branch; sqrt(3)/2 in the pure-drag limit.
double tail_slope(const DragPeakDistribution& d) {
    if (d.pure_drag) return std::numbers::sqrt3 / 2.0;
    return std::sqrt(3.0 * d.k * d.k + 1.0) / (2.0 * d.k);
}

/// 1 - F(q)^N, written so that neither F close to 1 nor a large N loses digits.
double largest_exceedance(const DragPeakDistribution& d, double cycles, double q) {
    return -std::expm1(cycles * std::log1p(-std::exp(-d.exceedance_exponent(q))));
}

} // namespace

std::string_view to_string(WfTensionExtremes method) noexcept {
    switch (method) {
    case WfTensionExtremes::non_rayleigh:
        return "non-Rayleigh";
    case WfTensionExtremes::rayleigh:
        return "Rayleigh";
    }
    return "unknown";
}

double DragPeakDistribution::exceedance_exponent(double q) const {
    if (pure_drag) return tail_slope(*this) * q;
    if (q <= q0) return (3.0 * k * k + 1.0) * q * q / 2.0; // (q0 = inf when k = 0)
    return tail_slope(*this) * (q - q0 / 2.0);
}

double DragPeakDistribution::cdf(double q) const {
    return -std::expm1(-exceedance_exponent(q));
}

double DragPeakDistribution::from_exceedance_exponent(double g) const {
    HAWSER_ASSERT(g >= 0.0, "an exceedance exponent is >= 0");
    // Branch point: G(q0) = (3k^2 + 1) q0^2 / 2 = 1 / (8 k^2); both branches give q0 there.
    const double g0 = pure_drag ? 0.0 : (k > 0.0 ? 1.0 / (8.0 * k * k) : g + 1.0);
    if (g <= g0) return std::sqrt(2.0 * g / (3.0 * k * k + 1.0));
    return q0 / 2.0 + g / tail_slope(*this);
}

double DragPeakDistribution::quantile(double p) const {
    HAWSER_ASSERT(p >= 0.0 && p < 1.0, "a probability in [0, 1)");
    return from_exceedance_exponent(-std::log1p(-p));
}

DragPeakDistribution drag_peak_distribution(double sigma_td, double drag, double sigma_u_dot) {
    check_non_negative(sigma_td, "drag_peak_distribution(sigma_td)");
    check_non_negative(drag, "drag_peak_distribution(drag)");
    check_non_negative(sigma_u_dot, "drag_peak_distribution(sigma_u_dot)");
    DragPeakDistribution d;
    const double drag_std = drag * sigma_u_dot * sigma_u_dot;                  // c_Q sigma_u'^2 [N]
    const double variance_v = sigma_td * sigma_td - 3.0 * drag_std * drag_std; // (2.87)
    if (drag_std == 0.0 || sigma_td == 0.0) {
        d.sigma_v = sigma_td; // no drag: v is the whole tension, k = 0, Rayleigh peaks
        return d;
    }
    if (variance_v < defaults::pure_drag_variance_fraction * sigma_td * sigma_td) {
        d.pure_drag = true;
        d.k = std::numeric_limits<double>::infinity();
        d.q0 = 0.0;
        d.sigma_v = std::sqrt(std::max(variance_v, 0.0));
        return d;
    }
    d.sigma_v = std::sqrt(variance_v);
    d.k = drag_std / d.sigma_v;                                  // (2.89)
    d.q0 = 1.0 / (2.0 * d.k * std::sqrt(3.0 * d.k * d.k + 1.0)); // (2.89)
    return d;
}

double most_probable_largest(const DragPeakDistribution& d, double cycles) {
    check_cycles(cycles, "most_probable_largest(cycles)");
    return d.from_exceedance_exponent(std::log1p(cycles)); // 1 - F = 1 / (N + 1)
}

double quantile_largest(const DragPeakDistribution& d, double cycles, double q) {
    check_cycles(cycles, "quantile_largest(cycles)");
    if (!(q > 0.0 && q < 1.0))
        throw invalid_value("quantile_largest(q)",
                            fmt::format("the quantile q must lie in (0, 1), found {}", q));
    // F = q^(1/N): 1 - F = -expm1(ln(q) / N) keeps its digits for large N.
    return d.from_exceedance_exponent(-std::log(-std::expm1(std::log(q) / cycles)));
}

double expected_largest(const DragPeakDistribution& d, double cycles) {
    check_cycles(cycles, "expected_largest(cycles)");
    // Pieces: the branch point (a kink of F) and the region about the typical largest, where
    // 1 - F^N falls from 1 to 0, so that each piece is smooth for the quadrature.
    const double log_n = std::log(cycles);
    std::array<double, 6> points = {0.0,
                                    d.q0,
                                    d.from_exceedance_exponent(std::max(log_n - 3.0, 0.0)),
                                    d.from_exceedance_exponent(std::max(log_n, 0.0)),
                                    d.from_exceedance_exponent(std::max(log_n + 3.0, 0.0)),
                                    d.from_exceedance_exponent(log_n + defaults::tail_exponent)};
    const double end = points.back();
    for (double& p : points)
        p = std::clamp(p, 0.0, end);
    std::sort(points.begin(), points.end());
    const auto integrand = [&](double q) { return largest_exceedance(d, cycles, q); };
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        if (!(points[i + 1] > points[i])) continue;
        sum += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
            integrand,
            points[i],
            points[i + 1],
            defaults::quadrature_max_depth,
            defaults::quadrature_tolerance);
    }
    return sum;
}

SamExtreme sam_extreme_tension(double sigma_td,
                               double sigma_td_dot,
                               double drag,
                               double sigma_u_dot,
                               WfTensionExtremes method,
                               const response::StatisticalParameters& parameters) {
    response::validate(parameters);
    check_non_negative(sigma_td_dot, "sam_extreme_tension(sigma_td_dot)");
    const DragPeakDistribution d = drag_peak_distribution(sigma_td, drag, sigma_u_dot);
    SamExtreme r;
    r.statistic = parameters.statistic;
    r.method = method;
    r.k = d.k;
    r.q0 = d.q0;
    r.pure_drag = d.pure_drag;
    if (method == WfTensionExtremes::rayleigh) {
        const auto e =
            response::rayleigh_extreme_from_deviations(sigma_td, sigma_td_dot, parameters);
        r.value = e.value;
        r.cycles = e.cycles;
        r.status = e.status;
        r.message = e.message;
        return r;
    }
    if (sigma_td == 0.0) {
        r.status = ExtremeStatus::no_response;
        r.message = "no dynamic tension (standard deviation 0)";
        return r;
    }
    r.cycles = parameters.duration * sigma_td_dot / (2.0 * std::numbers::pi * sigma_td); // (2.91)
    const double used = std::max(r.cycles, defaults::min_cycles);
    r.status = r.cycles >= defaults::min_cycles ? ExtremeStatus::ok : ExtremeStatus::few_cycles;
    if (!r.ok())
        r.message = fmt::format("only {:.3g} tension peaks in the duration: the {} largest is "
                                "taken at N = {:.3g}",
                                r.cycles,
                                response::to_string(parameters.statistic),
                                used);
    double q = 0.0;
    switch (parameters.statistic) {
    case ExtremeStatistic::most_probable:
        q = most_probable_largest(d, used);
        break;
    case ExtremeStatistic::expected:
        q = expected_largest(d, used);
        break;
    case ExtremeStatistic::quantile:
        q = quantile_largest(d, used, parameters.quantile);
        break;
    }
    r.value = sigma_td * q;
    return r;
}

SamExtreme sam_extreme_tension(const linedyn::SamResult& sam,
                               WfTensionExtremes method,
                               const response::StatisticalParameters& parameters) {
    return sam_extreme_tension(
        sam.sigma_td, sam.sigma_td_dot, sam.coefficients.drag, sam.sigma_u_dot, method, parameters);
}

} // namespace hawser::tension
