#include "hawser/response/wf_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/dof.hpp"
#include "hawser/core/error.hpp"

namespace hawser::response {

namespace {

void validate(const WfGridOptions& grid) {
    if (grid.frequencies < 2) {
        throw invalid_value(
            "WfGridOptions::frequencies",
            fmt::format("the WF grid needs at least 2 frequencies, found {}", grid.frequencies));
    }
    if (grid.frequencies > wf_defaults::frequencies_limit) {
        throw invalid_value("WfGridOptions::frequencies",
                            fmt::format("WF grid: {} frequencies, more than the limit of {} "
                                        "(wf_defaults::frequencies_limit)",
                                        grid.frequencies,
                                        wf_defaults::frequencies_limit));
    }
    if (grid.scan_points < 2) {
        throw invalid_value(
            "WfGridOptions::scan_points",
            fmt::format("the scan of the RAO range needs at least 2 points, found {}",
                        grid.scan_points));
    }
    if (!(grid.density_cutoff >= 0.0 && grid.density_cutoff < 1.0)) {
        throw invalid_value(
            "WfGridOptions::density_cutoff",
            fmt::format("the density cutoff must lie in [0, 1), found {}", grid.density_cutoff));
    }
    if (grid.omega_min.has_value() != grid.omega_max.has_value()) {
        throw invalid_value(
            grid.omega_min ? "WfGridOptions::omega_max" : "WfGridOptions::omega_min",
            fmt::format("an explicit WF range needs both ends, found only omega_{} = {} rad/s",
                        grid.omega_min ? "min" : "max",
                        grid.omega_min ? *grid.omega_min : *grid.omega_max));
    }
    if (grid.omega_min) {
        const bool lower_bad = !(*grid.omega_min >= 0.0) || !std::isfinite(*grid.omega_min);
        if (lower_bad || !(*grid.omega_max > *grid.omega_min) || !std::isfinite(*grid.omega_max)) {
            throw invalid_value(
                lower_bad ? "WfGridOptions::omega_min" : "WfGridOptions::omega_max",
                fmt::format("the WF range needs finite 0 <= omega_min < omega_max, found {} and "
                            "{} rad/s",
                            *grid.omega_min,
                            *grid.omega_max));
        }
    }
}

double total_density(std::span<const env::DirectionalComponent> components, double omega) {
    double sum = 0.0;
    for (const auto& component : components)
        sum += env::density(component, omega);
    return sum;
}

struct Range {
    double lower = 0.0;
    double upper = 0.0;
};

/// The RAO range [w_first, w_last] cut to where sum_k S_k >= cutoff * its largest value there
/// (with one scan step of margin). When the spectrum has no energy in the RAO range, the RAO
/// range itself.
Range energy_range(std::span<const env::DirectionalComponent> components,
                   Range rao,
                   const WfGridOptions& grid) {
    const int n = grid.scan_points;
    const double step = (rao.upper - rao.lower) / (n - 1);
    std::vector<double> S(static_cast<std::size_t>(n));
    double peak = 0.0;
    for (int i = 0; i < n; ++i) {
        S[static_cast<std::size_t>(i)] = total_density(components, rao.lower + i * step);
        peak = std::max(peak, S[static_cast<std::size_t>(i)]);
    }
    if (!(peak > 0.0)) return rao;
    const double threshold = grid.density_cutoff * peak;
    int first = 0;
    while (S[static_cast<std::size_t>(first)] < threshold)
        ++first;
    int last = n - 1;
    while (S[static_cast<std::size_t>(last)] < threshold)
        --last;
    return {std::max(rao.lower, rao.lower + (first - 1) * step),
            std::min(rao.upper, rao.lower + (last + 1) * step)};
}

/// A vessel axis of a point response: 0..2.
void check_axis(int axis, std::string_view field) {
    if (axis < 0 || axis > 2)
        throw invalid_value(field, fmt::format("a vessel axis is 0..2 (x1 to x3), found {}", axis));
}

/// Trapezoid weights of a uniform grid of n points and spacing h.
double trapezoid_weight(std::size_t i, std::size_t n, double h) {
    return (i == 0 || i + 1 == n) ? 0.5 * h : h;
}

} // namespace

WfSpectralData wf_spectral_data(const vessel::MotionInterpolator& motion,
                                std::span<const env::DirectionalComponent> components,
                                double heading,
                                const WfGridOptions& grid,
                                const env::QuadratureOptions& quadrature) {
    validate(grid);
    if (!std::isfinite(heading))
        throw invalid_value("wf_spectral_data(heading)",
                            fmt::format("the heading must be finite, found {} rad", heading));
    Range range;
    if (grid.omega_min) {
        range = {*grid.omega_min, *grid.omega_max};
    } else {
        const auto& table_frequencies = motion.table().frequencies;
        if (table_frequencies.size() < 2) {
            throw invalid_value(
                "MotionTransferFunctions::frequencies",
                fmt::format("the WF range is taken from the motion transfer functions, which hold "
                            "{} frequency (2 or more needed); give WfGridOptions::omega_min and "
                            "omega_max",
                            table_frequencies.size()));
        }
        range =
            energy_range(components, {table_frequencies.front(), table_frequencies.back()}, grid);
    }

    WfSpectralData data;
    const auto n = static_cast<std::size_t>(grid.frequencies);
    data.d_omega = (range.upper - range.lower) / static_cast<double>(n - 1);
    data.omega.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        data.omega[i] = range.lower + static_cast<double>(i) * data.d_omega;
    data.omega.back() = range.upper;

    data.relative_directions.reserve(components.size());
    data.density.reserve(components.size());
    data.rao.reserve(components.size());
    for (const auto& component : components) {
        const double beta = relative_direction(component.direction, heading);
        data.relative_directions.push_back(beta);
        std::vector<double> S(n);
        std::vector<std::array<std::complex<double>, vessel::dof>> H(n);
        for (std::size_t i = 0; i < n; ++i) {
            S[i] = env::density(component, data.omega[i]);
            H[i] = motion.values(data.omega[i], beta);
            data.grid_m0 += trapezoid_weight(i, n, data.d_omega) * S[i];
        }
        data.density.push_back(std::move(S));
        data.rao.push_back(std::move(H));
        data.wave_m0 += env::spectral_moment(component, 0, quadrature);
    }
    if (data.wave_m0 > 0.0) {
        data.energy_outside_grid = std::max(0.0, 1.0 - data.grid_m0 / data.wave_m0);
        if (data.energy_outside_grid > grid.outside_energy_warning) {
            data.warnings.push_back(fmt::format(
                "{:.1f} % of the wave energy (m0 = {:.4g} m^2) lies outside the WF grid "
                "{:.4g}-{:.4g} rad/s",
                100.0 * data.energy_outside_grid,
                data.wave_m0,
                range.lower,
                range.upper));
        }
    }
    return data;
}

WfSpectralData wf_spectral_data(const vessel::MotionInterpolator& motion,
                                const env::SeaState& sea_state,
                                double heading,
                                const WfGridOptions& grid,
                                const env::QuadratureOptions& quadrature) {
    const std::vector<env::DirectionalComponent> components =
        env::directional_components(sea_state, quadrature);
    return wf_spectral_data(motion, components, heading, grid, quadrature);
}

ResponseDefinition component_response(int component) {
    if (component < 0 || component >= vessel::dof) {
        throw invalid_value(
            "component_response(component)",
            fmt::format("a motion component is 0..5 (surge to yaw), found {}", component));
    }
    ResponseDefinition r;
    r.displacement(component) = 1.0;
    return r;
}

ResponseDefinition point_response(const Vec3& point, int axis) {
    check_axis(axis, "point_response(axis)");
    // Row `axis` of H_t + H_r x r; (H_r x r) = (H5 r3 - H6 r2, H6 r1 - H4 r3, H4 r2 - H5 r1).
    ResponseDefinition r;
    r.displacement(axis) = 1.0;
    switch (axis) {
    case 0:
        r.displacement(4) = point(2);
        r.displacement(5) = -point(1);
        break;
    case 1:
        r.displacement(5) = point(0);
        r.displacement(3) = -point(2);
        break;
    default:
        r.displacement(3) = point(1);
        r.displacement(4) = -point(0);
        break;
    }
    return r;
}

ResponseDefinition projected_response(const Vec3& point, double direction) {
    ResponseDefinition r;
    r.displacement = std::cos(direction) * point_response(point, 0).displacement +
                     std::sin(direction) * point_response(point, 1).displacement;
    return r;
}

ResponseDefinition specific_force_response(const Vec3& point, int axis, double gravity) {
    check_axis(axis, "specific_force_response(axis)");
    ResponseDefinition r;
    r.acceleration = point_response(point, axis).displacement;
    // s = a - g_vec with g_vec = (-g x5, g x4, g) in vessel axes for small angles (T.5).
    if (axis == 0) r.displacement(4) = gravity;
    if (axis == 1) r.displacement(3) = -gravity;
    return r;
}

std::vector<double> response_spectrum(const WfSpectralData& data,
                                      const ResponseDefinition& response) {
    const std::size_t n = data.omega.size();
    std::vector<double> S(n, 0.0);
    for (std::size_t k = 0; k < data.density.size(); ++k) {
        const auto& Sk = data.density[k];
        const auto& Hk = data.rao[k];
        for (std::size_t i = 0; i < n; ++i) {
            if (Sk[i] == 0.0) continue;
            const double w2 = data.omega[i] * data.omega[i];
            std::complex<double> H = 0.0;
            for (int j = 0; j < vessel::dof; ++j) {
                const double c = response.displacement(j) - w2 * response.acceleration(j);
                if (c != 0.0) H += c * Hk[i][static_cast<std::size_t>(j)];
            }
            S[i] += std::norm(H) * Sk[i];
        }
    }
    return S;
}

WfResponseStatistics response_statistics(const SpectralMoments& moments,
                                         const StatisticalParameters& parameters) {
    validate(parameters);
    const auto& m = moments.m;
    WfResponseStatistics s;
    s.moments = moments;
    s.position = signal_statistics(m[0], m[1], m[2], parameters);
    s.velocity = signal_statistics(m[1], m[2], m[3], parameters);
    s.acceleration = signal_statistics(m[2], m[3], m[4], parameters);
    return s;
}

WfResponseStatistics wf_response_statistics(const WfSpectralData& data,
                                            const ResponseDefinition& response,
                                            const StatisticalParameters& parameters) {
    const std::vector<double> S = response_spectrum(data, response);
    return response_statistics(trapezoid_moments(data.omega, S), parameters);
}

WfGridSummary grid_summary(const WfSpectralData& data) {
    WfGridSummary g;
    if (!data.omega.empty()) {
        g.omega_min = data.omega.front();
        g.omega_max = data.omega.back();
    }
    g.d_omega = data.d_omega;
    g.frequencies = static_cast<int>(data.omega.size());
    g.components = static_cast<int>(data.density.size());
    g.energy_outside_grid = data.energy_outside_grid;
    g.warnings = data.warnings;
    return g;
}

WfMotion wf_statistics(const WfSpectralData& data, const StatisticalParameters& parameters) {
    WfMotion result;
    for (int j = 0; j < vessel::dof; ++j) {
        result.components[static_cast<std::size_t>(j)] =
            wf_response_statistics(data, component_response(j), parameters);
    }
    result.grid = grid_summary(data);
    return result;
}

WfMotion wf_statistics(const vessel::MotionInterpolator& motion,
                       const env::SeaState& sea_state,
                       double heading,
                       const WfOptions& options) {
    validate(options.statistics);
    const WfSpectralData data =
        wf_spectral_data(motion, sea_state, heading, options.grid, options.quadrature);
    return wf_statistics(data, options.statistics);
}

std::vector<WfPointMotion> wf_point_statistics(const WfSpectralData& data,
                                               std::span<const Vec3> points,
                                               const StatisticalParameters& parameters) {
    std::vector<WfPointMotion> result;
    result.reserve(points.size());
    for (const Vec3& p : points) {
        WfPointMotion motion;
        motion.point = p;
        for (int axis = 0; axis < 3; ++axis) {
            motion.translations[static_cast<std::size_t>(axis)] =
                wf_response_statistics(data, point_response(p, axis), parameters);
        }
        result.push_back(std::move(motion));
    }
    return result;
}

WfResponseStatistics wf_projected_statistics(const WfSpectralData& data,
                                             const Vec3& point,
                                             double direction,
                                             const StatisticalParameters& parameters) {
    return wf_response_statistics(data, projected_response(point, direction), parameters);
}

} // namespace hawser::response
