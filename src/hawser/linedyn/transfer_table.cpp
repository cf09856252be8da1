#include "hawser/linedyn/transfer_table.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::linedyn {

namespace {

/// What validate checks of one axis, and the words its messages use.
struct AxisRule {
    std::string_view member; ///< "tension"
    std::string_view level;  ///< "tension level"
    std::string_view levels; ///< "tension levels"
    std::string_view unit;   ///< "N"
    std::size_t max_levels;
    bool positive; ///< > 0 rather than >= 0 (a water depth)
};

constexpr AxisRule tension_rule{
    "tension", "tension level", "tension levels", "N", transfer_limits::max_tension_levels, false};
constexpr AxisRule deviation_rule{"deviation",
                                  "standard deviation",
                                  "standard deviations",
                                  "m",
                                  transfer_limits::max_deviation_levels,
                                  false};
constexpr AxisRule depth_rule{
    "depth", "water depth", "water depths", "m", transfer_limits::max_depths, true};
constexpr AxisRule omega_rule{
    "omega", "frequency", "frequencies", "rad/s", transfer_limits::max_frequencies, false};

void validate_axis(const std::vector<double>& axis, const AxisRule& rule) {
    const std::string field = fmt::format("LineTransferTable::{}", rule.member);
    if (axis.empty() || axis.size() > rule.max_levels) {
        throw invalid_value(field,
                            fmt::format("line transfer table: {} {}, 1 to {} are allowed",
                                        axis.size(),
                                        rule.levels,
                                        rule.max_levels));
    }
    for (std::size_t i = 0; i < axis.size(); ++i) {
        const double x = axis[i];
        const bool in_domain = std::isfinite(x) && (rule.positive ? x > 0.0 : x >= 0.0);
        if (!in_domain) {
            throw invalid_value(field,
                                fmt::format("line transfer table: {} {} must be finite and {} 0, "
                                            "found {} {}",
                                            rule.level,
                                            i + 1,
                                            rule.positive ? ">" : ">=",
                                            x,
                                            rule.unit));
        }
        if (i > 0 && !(x > axis[i - 1])) {
            throw invalid_value(field,
                                fmt::format("line transfer table: {} {} ({} {}) must be larger "
                                            "than {} {} ({} {})",
                                            rule.level,
                                            i + 1,
                                            x,
                                            rule.unit,
                                            rule.level,
                                            i,
                                            axis[i - 1],
                                            rule.unit));
        }
    }
}

/// Where x falls on an axis: the two levels around it and the weight of the upper one, with
/// the end level (weight 0) outside the axis. `side` is -1 below and +1 above an axis of more
/// than one level, else 0: a single level is no clamp, the table says the axis does not matter.
struct AxisPoint {
    std::size_t lower = 0;
    std::size_t upper = 0;
    double weight = 0.0; ///< of `upper`, in [0, 1)
    int side = 0;
};

AxisPoint locate(std::span<const double> axis, double x) {
    const std::size_t n = axis.size();
    if (x <= axis.front()) return {0, 0, 0.0, n > 1 && x < axis.front() ? -1 : 0};
    if (x >= axis.back()) return {n - 1, n - 1, 0.0, n > 1 && x > axis.back() ? 1 : 0};
    // axis.front() < x < axis.back(): the first level above x is neither the first nor past
    // the end, and at a level the weight is 0, so the nodes are reproduced exactly.
    const auto above = std::upper_bound(axis.begin(), axis.end(), x);
    const auto upper = static_cast<std::size_t>(above - axis.begin());
    const std::size_t lower = upper - 1;
    return {lower, upper, (x - axis[lower]) / (axis[upper] - axis[lower]), 0};
}

/// The multilinear interpolant: the weighted sum over the (up to) eight (T, S, D) corners of
/// each curve's linear interpolation in frequency.
double interpolate(const LineTransferTable& table,
                   const AxisPoint& f,
                   const AxisPoint& t,
                   const AxisPoint& s,
                   const AxisPoint& d) {
    const std::size_t it[2] = {t.lower, t.upper};
    const std::size_t is[2] = {s.lower, s.upper};
    const std::size_t id[2] = {d.lower, d.upper};
    const double wt[2] = {1.0 - t.weight, t.weight};
    const double ws[2] = {1.0 - s.weight, s.weight};
    const double wd[2] = {1.0 - d.weight, d.weight};
    double sum = 0.0;
    for (std::size_t a = 0; a < 2; ++a) {
        for (std::size_t b = 0; b < 2; ++b) {
            for (std::size_t c = 0; c < 2; ++c) {
                const double w = wt[a] * ws[b] * wd[c];
                if (w == 0.0) continue; // clamped or at a level: the other corner is not used
                const auto curve = table.curve(it[a], is[b], id[c]);
                sum += w * ((1.0 - f.weight) * curve[f.lower] + f.weight * curve[f.upper]);
            }
        }
    }
    return sum;
}

void require_finite(double value, std::string_view parameter) {
    if (!std::isfinite(value)) {
        throw invalid_value(
            fmt::format("LineTransferTable::modulus({})", parameter),
            fmt::format("line transfer table: {} must be finite, found {}", parameter, value));
    }
}

/// Trapezoid rule of f(i) on the grid omega.
template <typename Integrand> double trapezoid(std::span<const double> omega, Integrand f) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < omega.size(); ++i)
        sum += 0.5 * (omega[i + 1] - omega[i]) * (f(i) + f(i + 1));
    return sum;
}

void validate_statistics_input(std::span<const double> omega,
                               std::span<const double> motion_spectrum,
                               double mean_tension,
                               double water_depth) {
    constexpr std::size_t min_points = 2; // one interval for the trapezoid rule
    if (omega.size() < min_points) {
        throw invalid_value(
            "wf_tension_statistics(omega)",
            fmt::format("needs at least {} frequencies, found {}", min_points, omega.size()));
    }
    if (motion_spectrum.size() != omega.size()) {
        throw invalid_value(
            "wf_tension_statistics(motion_spectrum)",
            fmt::format("{} densities for {} frequencies", motion_spectrum.size(), omega.size()));
    }
    for (std::size_t i = 0; i < omega.size(); ++i) {
        if (!std::isfinite(omega[i]) || omega[i] < 0.0 || (i > 0 && !(omega[i] > omega[i - 1]))) {
            throw invalid_value("wf_tension_statistics(omega)",
                                fmt::format("frequencies must be finite, >= 0 and strictly "
                                            "increasing; frequency {} is {} rad/s",
                                            i + 1,
                                            omega[i]));
        }
        if (!std::isfinite(motion_spectrum[i]) || motion_spectrum[i] < 0.0) {
            throw invalid_value("wf_tension_statistics(motion_spectrum)",
                                fmt::format("densities must be finite and >= 0; density {} is "
                                            "{} m^2 s/rad",
                                            i + 1,
                                            motion_spectrum[i]));
        }
    }
    if (!std::isfinite(mean_tension) || mean_tension < 0.0) {
        throw invalid_value(
            "wf_tension_statistics(mean_tension)",
            fmt::format("mean tension must be finite and >= 0, found {} N", mean_tension));
    }
    if (!std::isfinite(water_depth) || !(water_depth > 0.0)) {
        throw invalid_value(
            "wf_tension_statistics(water_depth)",
            fmt::format("water depth must be finite and > 0, found {} m", water_depth));
    }
}

/// "tension 5.2e+06 N above the table's largest level 3e+06 N: held at it".
std::optional<std::string> clamp_warning(const AxisPoint& point,
                                         std::span<const double> axis,
                                         std::string_view quantity,
                                         std::string_view unit,
                                         double value) {
    if (point.side == 0) return std::nullopt;
    const bool above = point.side > 0;
    return fmt::format("{} {:.6g} {} {} the table's {} level {:.6g} {}: held at it",
                       quantity,
                       value,
                       unit,
                       above ? "above" : "below",
                       above ? "largest" : "smallest",
                       above ? axis.back() : axis.front(),
                       unit);
}

/// The grid frequencies with motion energy on one side of the table's frequencies.
struct FrequencyClamp {
    std::optional<double> lowest;
    std::optional<double> highest;

    void add(double omega) {
        if (!lowest) lowest = omega;
        highest = omega;
    }
};

std::optional<std::string>
frequency_warning(const FrequencyClamp& clamp, std::span<const double> axis, bool above) {
    if (!clamp.lowest) return std::nullopt;
    const std::string range =
        *clamp.lowest == *clamp.highest
            ? fmt::format("frequency {:.6g} rad/s", *clamp.lowest)
            : fmt::format("frequencies {:.6g} to {:.6g} rad/s", *clamp.lowest, *clamp.highest);
    return fmt::format("top motion at {} {} the table's {} frequency {:.6g} rad/s: the modulus "
                       "is held at its value there",
                       range,
                       above ? "above" : "below",
                       above ? "largest" : "smallest",
                       above ? axis.back() : axis.front());
}

} // namespace

std::size_t
LineTransferTable::index(std::size_t it, std::size_t is, std::size_t id, std::size_t k) const {
    HAWSER_ASSERT(it < tension.size() && is < deviation.size() && id < depth.size() &&
                      k < omega.size(),
                  "LineTransferTable::index: an index beyond its axis");
    return ((it * deviation.size() + is) * depth.size() + id) * omega.size() + k;
}

std::span<const double>
LineTransferTable::curve(std::size_t it, std::size_t is, std::size_t id) const {
    const std::size_t first = index(it, is, id, 0);
    HAWSER_ASSERT(first + omega.size() <= moduli.size(),
                  "LineTransferTable::curve: fewer moduli than the axes need (not validated)");
    return std::span<const double>(moduli).subspan(first, omega.size());
}

double LineTransferTable::modulus(double at_omega,
                                  double at_tension,
                                  double at_deviation,
                                  double at_depth) const {
    require_finite(at_omega, "omega");
    require_finite(at_tension, "tension");
    require_finite(at_deviation, "deviation");
    require_finite(at_depth, "depth");
    HAWSER_ASSERT(!tension.empty() && !deviation.empty() && !depth.empty() && !omega.empty(),
                  "LineTransferTable::modulus: an empty axis (the table was not validated)");
    return interpolate(*this,
                       locate(omega, at_omega),
                       locate(tension, at_tension),
                       locate(deviation, at_deviation),
                       locate(depth, at_depth));
}

void validate(const LineTransferTable& table) {
    validate_axis(table.tension, tension_rule);
    validate_axis(table.deviation, deviation_rule);
    validate_axis(table.depth, depth_rule);
    validate_axis(table.omega, omega_rule);
    const std::size_t expected =
        table.tension.size() * table.deviation.size() * table.depth.size() * table.omega.size();
    if (table.moduli.size() != expected) {
        throw invalid_value("LineTransferTable::moduli",
                            fmt::format("line transfer table: {} moduli, the axes need {} "
                                        "({} x {} x {} x {})",
                                        table.moduli.size(),
                                        expected,
                                        table.tension.size(),
                                        table.deviation.size(),
                                        table.depth.size(),
                                        table.omega.size()));
    }
    for (std::size_t i = 0; i < table.moduli.size(); ++i) {
        if (!std::isfinite(table.moduli[i]) || table.moduli[i] < 0.0) {
            throw invalid_value("LineTransferTable::moduli",
                                fmt::format("line transfer table: modulus {} must be finite and "
                                            ">= 0, found {} N/m",
                                            i + 1,
                                            table.moduli[i]));
        }
    }
}

WfTensionStatistics wf_tension_statistics(const LineTransferTable& table,
                                          std::span<const double> omega,
                                          std::span<const double> motion_spectrum,
                                          double mean_tension,
                                          double water_depth) {
    validate(table);
    validate_statistics_input(omega, motion_spectrum, mean_tension, water_depth);

    WfTensionStatistics result;
    result.sigma_motion =
        std::sqrt(trapezoid(omega, [&](std::size_t i) { return motion_spectrum[i]; }));

    // The table is entered at the line's own mean tension, motion level and depth once; only
    // the frequency changes along the grid.
    const AxisPoint t = locate(table.tension, mean_tension);
    const AxisPoint s = locate(table.deviation, result.sigma_motion);
    const AxisPoint d = locate(table.depth, water_depth);
    std::vector<double> tension_density(omega.size()); // |H|^2 S_xt [N^2 s/rad]
    FrequencyClamp below;
    FrequencyClamp above;
    for (std::size_t i = 0; i < omega.size(); ++i) {
        const AxisPoint f = locate(table.omega, omega[i]);
        const double H = interpolate(table, f, t, s, d);
        tension_density[i] = H * H * motion_spectrum[i];
        if (motion_spectrum[i] > 0.0 && f.side < 0) below.add(omega[i]);
        if (motion_spectrum[i] > 0.0 && f.side > 0) above.add(omega[i]);
    }
    const double variance = trapezoid(omega, [&](std::size_t i) { return tension_density[i]; });
    const double rate_variance =
        trapezoid(omega, [&](std::size_t i) { return omega[i] * omega[i] * tension_density[i]; });
    if (!std::isfinite(variance) || !std::isfinite(rate_variance)) {
        throw invalid_value("wf_tension_statistics(motion_spectrum)",
                            "the dynamic tension variance is not finite (moduli and densities "
                            "too large for a double)");
    }
    result.sigma_tension = std::sqrt(variance);
    result.sigma_tension_rate = std::sqrt(rate_variance);

    for (auto warning :
         {clamp_warning(t, table.tension, "tension", "N", mean_tension),
          clamp_warning(
              s, table.deviation, "standard deviation of the top motion", "m", result.sigma_motion),
          clamp_warning(d, table.depth, "water depth", "m", water_depth),
          frequency_warning(below, table.omega, false),
          frequency_warning(above, table.omega, true)}) {
        if (warning) result.warnings.push_back(std::move(*warning));
    }
    return result;
}

} // namespace hawser::linedyn
