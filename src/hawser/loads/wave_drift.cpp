#include "hawser/loads/wave_drift.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <type_traits>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <fmt/format.h>

#include "hawser/loads/frames.hpp"

namespace hawser::loads {

namespace {

using Rule = boost::math::quadrature::gauss_kronrod<double, 31>;

/// Factor of the one-sided slow-drift spectrum of Newman's approximation (2.22) [-].
constexpr double newman_factor = 8.0;
/// Factor of the mean drift (2.20): F = 2 int C S [-].
constexpr double mean_drift_factor = 2.0;
/// A shifted argument closer than this to a table node (in node spacings) is taken at the node,
/// so that rounding of mu / h does not interpolate on the aligned grid [-].
constexpr double node_snap = 1e-9;
/// Slack of a whole-number count of steps, so that rounding of a quotient that is a whole
/// number does not add a step [-].
constexpr double count_slack = 1e-9;
/// The half-power width is where S exceeds this share of its peak [-].
constexpr double half_power = 0.5;

[[noreturn]] void invalid(const std::string& message) {
    throw std::invalid_argument(message);
}

void check_frequencies(std::span<const double> frequencies, std::string_view what) {
    if (frequencies.empty()) invalid(fmt::format("{}: no frequencies", what));
    for (std::size_t i = 1; i < frequencies.size(); ++i) {
        if (!(frequencies[i] > frequencies[i - 1])) {
            invalid(fmt::format("{}: frequencies must increase strictly, found {} after {} rad/s",
                                what,
                                frequencies[i],
                                frequencies[i - 1]));
        }
    }
}

template <typename F>
double integrate(const F& f, double a, double b, const DriftQuadratureOptions& o) {
    if (!(b > a)) return 0.0;
    return Rule::integrate(f, a, b, o.max_depth, o.relative_tolerance);
}

/// The drift damping B (rows and columns surge, sway, yaw) added to C as B u (2.33).
void add_interaction(Vec6& C, const Mat3& B, const Vec3& u_rel) {
    const Vec3 dC = B * u_rel;
    for (std::size_t r = 0; r < 3; ++r)
        C(planar_components[r]) += dC(static_cast<Eigen::Index>(r));
}

/// Scatter a 3x3 matrix over surge, sway, yaw into a 6x6 one.
void add_planar(Mat6& target, const Mat3& source) {
    for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) {
            target(planar_components[r], planar_components[c]) +=
                source(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
        }
    }
}

double sign_of(double x) {
    return static_cast<double>((x > 0.0) - (x < 0.0));
}

/// Upper end of the frequency scan for one spectral part [rad/s].
double scan_limit(const env::SpectralPart& part, const SlowDriftOptions& o) {
    return std::visit(
        [&](const auto& p) -> double {
            using T = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<T, env::PeakedPart>) {
                return o.scan_peak_multiple * p.omega_p;
            } else if constexpr (std::is_same_v<T, env::GaussianPart>) {
                return p.omega_p + o.scan_gaussian_widths * p.d_omega;
            } else {
                return p.omega.empty() ? 0.0 : p.omega.back();
            }
        },
        part);
}

/// Linear interpolation in a table on nodes lo + m h (m = 0..size-1) at node index t + frac;
/// zero beyond the last node.
template <typename T> T lerp_at(const std::vector<T>& table, std::size_t index, double frac) {
    if (index + 1 >= table.size()) {
        if (index < table.size() && frac == 0.0) return table[index];
        if constexpr (std::is_same_v<T, double>) {
            return 0.0;
        } else {
            return T::Zero();
        }
    }
    return (1.0 - frac) * table[index] + frac * table[index + 1];
}

void validate(const SlowDriftOptions& o) {
    if (o.frequency_points < 2)
        invalid(
            fmt::format("slow drift: frequency_points must be >= 2, found {}", o.frequency_points));
    if (o.table_refinement < 2 || o.table_refinement % 2 != 0)
        invalid(fmt::format("slow drift: table_refinement must be even and >= 2, found {}",
                            o.table_refinement));
    if (o.scan_points < 2)
        invalid(fmt::format("slow drift: scan_points must be >= 2, found {}", o.scan_points));
    if (o.mu.empty() && !(o.mu_step > 0.0))
        invalid(fmt::format("slow drift: mu_step must be > 0, found {} rad/s", o.mu_step));
    if (o.mu.empty() && !(o.mu_max >= 0.0))
        invalid(fmt::format("slow drift: mu_max must be >= 0, found {} rad/s", o.mu_max));
    if (!(o.low_density_cutoff > 0.0 && o.low_density_cutoff < 1.0))
        invalid(fmt::format("slow drift: low_density_cutoff must be in (0, 1), found {}",
                            o.low_density_cutoff));
    if (!(o.density_cutoff > 0.0 && o.density_cutoff < 1.0))
        invalid(fmt::format("slow drift: density_cutoff must be in (0, 1), found {}",
                            o.density_cutoff));
    for (const double mu : o.mu) {
        if (!(mu >= 0.0) || !std::isfinite(mu))
            invalid(fmt::format("slow drift: difference frequency {} rad/s is not >= 0", mu));
    }
}

/// Three-point derivative on an uneven grid at the middle node (second order; exact for
/// quadratics), h_minus and h_plus the distances to the neighbours.
template <typename T>
T three_point(const T& f_minus, const T& f_0, const T& f_plus, double h_minus, double h_plus) {
    return (h_minus * h_minus * f_plus - h_plus * h_plus * f_minus +
            (h_plus * h_plus - h_minus * h_minus) * f_0) /
           (h_minus * h_plus * (h_minus + h_plus));
}

} // namespace

DriftSpectralWeights drift_spectral_weights(std::span<const env::DirectionalComponent> components,
                                            std::span<const double> frequencies,
                                            const DriftQuadratureOptions& options) {
    check_frequencies(frequencies, "drift spectral weights");
    DriftSpectralWeights result;
    result.frequencies.assign(frequencies.begin(), frequencies.end());
    const std::size_t n = frequencies.size();
    double outside = 0.0;
    double total = 0.0;
    for (const auto& component : components) {
        const double m0 = env::spectral_moment(component, 0);
        const auto S = [&](double w) { return env::density(component, w); };
        std::vector<double> W(n, 0.0);
        // Below the first frequency C is held: the first hat is 1 on [0, w_1].
        const double head = frequencies[0] > 0.0 ? integrate(S, 0.0, frequencies[0], options) : 0.0;
        W[0] += head;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const double a = frequencies[i];
            const double b = frequencies[i + 1];
            const double h = b - a;
            W[i] += integrate([&](double w) { return S(w) * (b - w) / h; }, a, b, options);
            W[i + 1] += integrate([&](double w) { return S(w) * (w - a) / h; }, a, b, options);
        }
        // Above the last frequency C is held too: what is left of m0k (exact to the moment).
        double inside = 0.0;
        for (const double w : W)
            inside += w;
        const double tail = m0 - inside;
        W[n - 1] += tail;
        outside += head + tail;
        total += m0;
        result.directions.push_back(component.direction);
        result.weights.push_back(std::move(W));
        result.m0.push_back(m0);
    }
    result.energy_outside_table = total > 0.0 ? std::max(0.0, outside / total) : 0.0;
    return result;
}

double constant_interaction_factor(double zero_current_force, double coefficient, double current) {
    return 1.0 + coefficient * current * sign_of(zero_current_force);
}

double constant_interaction_damping(double zero_current_force, double coefficient) {
    return std::abs(zero_current_force) * coefficient;
}

MeanWaveDrift mean_wave_drift(const DriftSpectralWeights& weights,
                              const vessel::DriftInterpolator& drift,
                              const Vec2& current,
                              const Vec6& pose,
                              const Vec6& velocity,
                              const MeanDriftOptions& options) {
    using namespace component;
    const auto& table = drift.table();
    if (weights.frequencies != table.frequencies) {
        invalid(fmt::format("mean wave drift: weights on {} frequencies, drift table has {}",
                            weights.frequencies.size(),
                            table.frequencies.size()));
    }
    const bool use_damping = options.interaction.drift_damping && drift.has_damping();
    const double heading = pose(yaw);
    const Vec2 u_c = to_vessel_axes(current, heading);
    const Vec2 du_c = to_vessel_axes_rate(u_c);
    const Vec3 u_rel(u_c.x() - velocity(surge), u_c.y() - velocity(sway), -velocity(yaw));
    const std::size_t n = table.frequencies.size();

    Vec6 F0 = Vec6::Zero();
    Vec6 dF0_dbeta = Vec6::Zero();
    Mat3 b = Mat3::Zero();
    Mat3 db_dbeta = Mat3::Zero();
    for (std::size_t k = 0; k < weights.weights.size(); ++k) {
        const auto& W = weights.weights[k];
        const double beta = relative_direction(weights.directions[k], heading);
        const DirectionBracket d = bracket_on_circle(table.directions, beta);
        const double w = d.bracket.weight;
        Vec6 I_lower = Vec6::Zero();
        Vec6 I_upper = Vec6::Zero();
        for (std::size_t j = 0; j < n; ++j) {
            I_lower += W[j] * table.values[d.bracket.lower][j];
            I_upper += W[j] * table.values[d.bracket.upper][j];
        }
        I_lower *= mean_drift_factor;
        I_upper *= mean_drift_factor;
        F0 += (1.0 - w) * I_lower + w * I_upper;
        if (d.span > 0.0) dF0_dbeta += (I_upper - I_lower) / d.span;
        if (use_damping) {
            Mat3 B_lower = Mat3::Zero();
            Mat3 B_upper = Mat3::Zero();
            for (std::size_t j = 0; j < n; ++j) {
                B_lower += W[j] * table.damping[d.bracket.lower][j];
                B_upper += W[j] * table.damping[d.bracket.upper][j];
            }
            B_lower *= mean_drift_factor; // (2.34)
            B_upper *= mean_drift_factor;
            b += (1.0 - w) * B_lower + w * B_upper;
            if (d.span > 0.0) db_dbeta += (B_upper - B_lower) / d.span;
        }
    }

    MeanWaveDrift result;
    result.zero_current_force = F0;
    result.force = F0;
    result.energy_outside_table = weights.energy_outside_table;
    // beta_k = direction_k - x6: d/dx6 = -d/dbeta.
    const Vec6 dF0_dheading = -dF0_dbeta;
    result.d_pose.col(yaw) = dF0_dheading;
    if (use_damping) {
        Vec6 dF = Vec6::Zero();
        add_interaction(dF, b, u_rel);
        result.force += dF;
        const Vec3 du_rel_dheading(du_c.x(), du_c.y(), 0.0);
        const Vec3 dheading = -db_dbeta * u_rel + b * du_rel_dheading;
        for (std::size_t r = 0; r < 3; ++r)
            result.d_pose(planar_components[r], yaw) += dheading(static_cast<Eigen::Index>(r));
        add_planar(result.damping, b); // u_rel = u_c - (v1, v2, v6): the damping matrix is b
    }
    if (options.interaction.constant) {
        const ConstantInteraction& c = *options.interaction.constant;
        const std::array<Eigen::Index, 2> axes = {surge, sway};
        const std::array<double, 2> C = {c.C_x, c.C_y};
        for (std::size_t a = 0; a < 2; ++a) {
            const Eigen::Index i = axes[a];
            const double u = u_c(i) - velocity(i); // (2.38): u_c replaced by u_c - v
            const double F = F0(i);
            // (T.2): F(0) (1 + C u sgn F(0)) = F(0) + |F(0)| C u.
            result.force(i) += constant_interaction_damping(F, C[a]) * u;
            result.d_pose(i, yaw) += sign_of(F) * dF0_dheading(i) * C[a] * u +
                                     constant_interaction_damping(F, C[a]) * du_c(i);
            result.damping(i, i) += constant_interaction_damping(F, C[a]);
        }
    }
    result.d_velocity = -result.damping;
    if (weights.energy_outside_table > options.outside_energy_warning) {
        result.warnings.push_back(fmt::format(
            "wave drift: {:.1f} % of the wave energy lies outside the drift coefficients' "
            "frequency range {}..{} rad/s, where they are held at their end values",
            100.0 * weights.energy_outside_table,
            table.frequencies.front(),
            table.frequencies.back()));
    }
    return result;
}

MeanWaveDrift mean_wave_drift(std::span<const env::DirectionalComponent> components,
                              const vessel::DriftInterpolator& drift,
                              const Vec2& current,
                              const Vec6& pose,
                              const Vec6& velocity,
                              const MeanDriftOptions& options,
                              const DriftQuadratureOptions& quadrature) {
    const DriftSpectralWeights weights =
        drift_spectral_weights(components, drift.table().frequencies, quadrature);
    return mean_wave_drift(weights, drift, current, pose, velocity, options);
}

namespace {

/// Where the components matter (the wave grid's range) and the half-power width of their sum.
struct WaveRange {
    double lo = 0.0;               ///< [rad/s]
    double hi = 0.0;               ///< [rad/s]; hi <= lo: no energy
    double half_power_width = 0.0; ///< [rad/s]
};

/// First and last scan index where s >= cutoff * peak, with the low cutoff below the peak.
std::pair<std::size_t, std::size_t>
significant_range(const std::vector<double>& s, double low_cutoff, double high_cutoff) {
    const auto peak_at = static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin());
    const double peak = s[peak_at];
    std::size_t first = peak_at;
    std::size_t last = peak_at;
    for (std::size_t m = 0; m < s.size(); ++m) {
        const double cutoff = m < peak_at ? low_cutoff : high_cutoff;
        if (s[m] >= cutoff * peak) {
            first = std::min(first, m);
            last = std::max(last, m);
        }
    }
    return {first, last};
}

WaveRange scan_wave_range(std::span<const env::DirectionalComponent> components,
                          const SlowDriftOptions& options) {
    double scan_max = 0.0;
    for (const auto& c : components) {
        for (const auto& part : c.parts)
            scan_max = std::max(scan_max, scan_limit(part, options));
    }
    const auto n = static_cast<std::size_t>(options.scan_points);
    const double step = scan_max / static_cast<double>(n - 1);
    WaveRange range{.lo = scan_max, .hi = 0.0};
    std::vector<double> total(n, 0.0);
    std::vector<double> s(n);
    for (const auto& c : components) {
        double peak = 0.0;
        for (std::size_t m = 0; m < n; ++m) {
            s[m] = env::density(c, static_cast<double>(m) * step);
            total[m] += s[m];
            peak = std::max(peak, s[m]);
        }
        if (!(peak > 0.0)) continue;
        const auto [first, last] =
            significant_range(s, options.low_density_cutoff, options.density_cutoff);
        // One scan step of margin on each side.
        range.lo = std::min(range.lo, static_cast<double>(first > 0 ? first - 1 : 0) * step);
        range.hi = std::max(range.hi, static_cast<double>(std::min(last + 1, n - 1)) * step);
    }
    if (*std::max_element(total.begin(), total.end()) > 0.0) {
        const auto [first, last] = significant_range(total, half_power, half_power);
        range.half_power_width = static_cast<double>(last - first) * step;
    }
    return range;
}

/// The default difference-frequency grid l * mu_step up to at least `top`.
std::vector<double> mu_grid(double mu_step, double top) {
    const auto L = static_cast<std::size_t>(std::ceil(top / mu_step - count_slack));
    std::vector<double> mu;
    for (std::size_t l = 0; l <= L; ++l)
        mu.push_back(static_cast<double>(l) * mu_step);
    return mu;
}

/// The uniform wave grid and the finer tables at shifted arguments.
struct WaveGrid {
    double lo = 0.0;
    std::size_t points = 0;
    double step = 0.0;          ///< d_omega [rad/s]
    std::size_t refinement = 0; ///< table nodes per grid step
    std::size_t table_size = 0; ///< nodes lo + m step / refinement, m < table_size
    [[nodiscard]] double table_step() const { return step / static_cast<double>(refinement); }
};

WaveGrid wave_grid(const WaveRange& range, double mu_top, const SlowDriftOptions& options) {
    WaveGrid grid;
    grid.lo = range.lo;
    grid.points = static_cast<std::size_t>(options.frequency_points);
    grid.step = (range.hi - range.lo) / static_cast<double>(grid.points - 1);
    if (options.mu.empty()) {
        // Align the grid with the mu grid: mu_step = m d_omega.
        const double m = std::ceil(options.mu_step / grid.step - count_slack);
        grid.step = options.mu_step / m;
        grid.points =
            static_cast<std::size_t>(std::ceil((range.hi - range.lo) / grid.step - count_slack)) +
            1;
    }
    grid.refinement = static_cast<std::size_t>(options.table_refinement);
    grid.table_size = grid.refinement * (grid.points - 1) +
                      static_cast<std::size_t>(std::ceil(mu_top / grid.table_step())) + 2;
    return grid;
}

/// A shifted argument t (in table nodes) as a node and the fraction to the next one; within
/// node_snap of a node it is that node.
std::pair<std::size_t, double> split_node(double t) {
    const double nearest = std::round(t);
    const double node = std::abs(t - nearest) < node_snap ? nearest : std::floor(t);
    return {static_cast<std::size_t>(node), std::max(0.0, t - node)};
}

/// 8 int C C^T S(w) S(w + mu) dw of one component by the trapezoid rule on the grid, S and C
/// tabulated on the grid's finer nodes (2.22).
Mat6 newman_integral(const std::vector<double>& S,
                     const std::vector<Vec6>& C,
                     const WaveGrid& grid,
                     double mu) {
    // w_i + mu is node r i + mu/h, w_i + mu/2 is node r i + mu/(2h): the same offset for every
    // i (a whole number on the aligned default grid, up to rounding).
    const double h = grid.table_step();
    const auto [iS, fS] = split_node(mu / h);
    const auto [iC, fC] = split_node(mu / (2.0 * h));
    const std::size_t r = grid.refinement;
    Mat6 sum = Mat6::Zero();
    for (std::size_t i = 0; i < grid.points; ++i) {
        const double trapezoid = (i == 0 || i + 1 == grid.points) ? 0.5 : 1.0;
        const double product = trapezoid * S[r * i] * lerp_at(S, r * i + iS, fS);
        if (product == 0.0) continue;
        const Vec6 c = lerp_at(C, r * i + iC, fC);
        sum.noalias() += product * (c * c.transpose());
    }
    return (newman_factor * grid.step) * sum;
}

} // namespace

SlowDriftSpectra slow_drift_spectra(std::span<const env::DirectionalComponent> components,
                                    const vessel::DriftInterpolator& drift,
                                    const Vec2& current,
                                    const Vec6& pose,
                                    const SlowDriftOptions& options) {
    using namespace component;
    validate(options);
    SlowDriftSpectra result;
    const WaveRange range = scan_wave_range(components, options);
    result.half_power_width = range.half_power_width;
    result.mu = options.mu.empty()
                    ? mu_grid(options.mu_step,
                              std::max(options.mu_max,
                                       options.half_power_width_factor * range.half_power_width))
                    : options.mu;
    result.density.assign(result.mu.size(), Mat6::Zero());
    if (components.empty() || !(range.hi > range.lo)) return result;
    const double mu_top = *std::max_element(result.mu.begin(), result.mu.end());
    const WaveGrid grid = wave_grid(range, mu_top, options);
    result.omega_min = grid.lo;
    result.omega_max = grid.lo + static_cast<double>(grid.points - 1) * grid.step;
    result.d_omega = grid.step;

    const double heading = pose(yaw);
    const Vec2 u_c = to_vessel_axes(current, heading);
    const Vec3 u_rel(u_c.x(), u_c.y(), 0.0); // vessel velocity zero (2.3.6.2)
    const bool use_damping = options.interaction.drift_damping && drift.has_damping();

    std::vector<double> m0k;
    double m0 = 0.0;
    for (const auto& c : components) {
        m0k.push_back(env::spectral_moment(c, 0));
        if (m0k.back() > 0.0) m0 += m0k.back();
    }
    std::vector<double> S(grid.table_size);
    std::vector<Vec6> C(grid.table_size);
    for (std::size_t k = 0; k < components.size(); ++k) {
        if (!(m0k[k] > 0.0)) { // (2.25): components without energy are skipped
            result.direction_factors.push_back(0.0);
            continue;
        }
        const double a_k = m0 / m0k[k]; // (2.24)
        result.direction_factors.push_back(a_k);
        const double beta = relative_direction(components[k].direction, heading);
        for (std::size_t m = 0; m < grid.table_size; ++m) {
            const double w = grid.lo + static_cast<double>(m) * grid.table_step();
            S[m] = env::density(components[k], w);
            C[m] = drift.coefficients(w, beta);
            if (use_damping) add_interaction(C[m], drift.damping(w, beta), u_rel);
        }
        for (std::size_t l = 0; l < result.mu.size(); ++l)
            result.density[l] += a_k * newman_integral(S, C, grid, result.mu[l]);
    }

    if (options.interaction.constant) {
        const ConstantInteraction& c = *options.interaction.constant;
        const MeanWaveDrift F0 = mean_wave_drift(
            components, drift, current, pose, Vec6::Zero(), MeanDriftOptions{}, options.quadrature);
        result.interaction_factors(surge) =
            constant_interaction_factor(F0.zero_current_force(surge), c.C_x, u_c.x());
        result.interaction_factors(sway) =
            constant_interaction_factor(F0.zero_current_force(sway), c.C_y, u_c.y());
        const Mat6 scale = result.interaction_factors * result.interaction_factors.transpose();
        for (auto& d : result.density)
            d = d.cwiseProduct(scale);
    }
    return result;
}

Mat3 aranha_damping(const Vec6& C,
                    const Vec6& dC_domega,
                    const Vec6& dC_dbeta,
                    double omega,
                    double beta,
                    double ship_length,
                    double gravity) {
    const double cb = std::cos(beta);
    const double sb = std::sin(beta);
    const double scale = omega / gravity;
    Mat3 B = Mat3::Zero();
    for (std::size_t r = 0; r < 3; ++r) {
        const Eigen::Index i = planar_components[r];
        const auto row = static_cast<Eigen::Index>(r);
        B(row, 0) = scale * (omega * cb * dC_domega(i) - 2.0 * sb * dC_dbeta(i) + 4.0 * cb * C(i));
        B(row, 1) = scale * (omega * sb * dC_domega(i) + 2.0 * cb * dC_dbeta(i) + 4.0 * sb * C(i));
    }
    // (2.41): strip theory with constant drift along the length and a linear yaw velocity.
    constexpr double slender_ship_factor = 1.0 / 12.0;
    B(2, 2) = slender_ship_factor * ship_length * ship_length * B(1, 1);
    return B;
}

vessel::DriftCoefficients
aranha_drift_damping(const vessel::DriftCoefficients& drift, double ship_length, double gravity) {
    if (!(ship_length > 0.0))
        invalid(
            fmt::format("Aranha drift damping: ship length must be > 0, found {} m", ship_length));
    if (!(gravity > 0.0))
        invalid(fmt::format("Aranha drift damping: gravity must be > 0, found {} m/s^2", gravity));
    vessel::DriftCoefficients table = vessel::expand(drift);
    check_frequencies(table.frequencies, "Aranha drift damping");
    const std::size_t nd = table.directions.size();
    const std::size_t nf = table.frequencies.size();
    const auto& f = table.frequencies;
    const auto& b = table.directions;
    constexpr double two_pi = 2.0 * std::numbers::pi;
    table.damping.assign(nd, std::vector<Mat3>(nf, Mat3::Zero()));
    for (std::size_t d = 0; d < nd; ++d) {
        const auto& v = table.values[d];
        for (std::size_t j = 0; j < nf; ++j) {
            Vec6 dC_domega = Vec6::Zero();
            if (nf >= 2) {
                if (j == 0) {
                    dC_domega = (v[1] - v[0]) / (f[1] - f[0]);
                } else if (j == nf - 1) {
                    dC_domega = (v[j] - v[j - 1]) / (f[j] - f[j - 1]);
                } else {
                    dC_domega = three_point<Vec6>(
                        v[j - 1], v[j], v[j + 1], f[j] - f[j - 1], f[j + 1] - f[j]);
                }
            }
            Vec6 dC_dbeta = Vec6::Zero();
            if (nd >= 2) {
                const std::size_t prev = d == 0 ? nd - 1 : d - 1;
                const std::size_t next = d + 1 == nd ? 0 : d + 1;
                double h_minus = b[d] - b[prev];
                double h_plus = b[next] - b[d];
                if (h_minus <= 0.0) h_minus += two_pi;
                if (h_plus <= 0.0) h_plus += two_pi;
                dC_dbeta = three_point<Vec6>(
                    table.values[prev][j], v[j], table.values[next][j], h_minus, h_plus);
            }
            table.damping[d][j] =
                aranha_damping(v[j], dC_domega, dC_dbeta, f[j], b[d], ship_length, gravity);
        }
    }
    return table;
}

} // namespace hawser::loads
