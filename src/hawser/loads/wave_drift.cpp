#include "hawser/loads/wave_drift.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <type_traits>
#include <utility>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <fmt/format.h>

#include "hawser/core/error.hpp"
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

/// `field` names the parameter or member ("SlowDriftOptions::mu_step").
[[noreturn]] void invalid(std::string_view field, const std::string& message) {
    throw invalid_value(field, message);
}

void check_frequencies(std::span<const double> frequencies,
                       std::string_view what,
                       std::string_view field) {
    if (frequencies.empty()) invalid(field, fmt::format("{}: no frequencies", what));
    for (std::size_t i = 1; i < frequencies.size(); ++i) {
        if (!(frequencies[i] > frequencies[i - 1])) {
            invalid(field,
                    fmt::format("{}: frequencies must increase strictly, found {} after {} rad/s",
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

void validate(const SlowDriftOptions& o) {
    if (o.frequency_points < 2)
        invalid(
            "SlowDriftOptions::frequency_points",
            fmt::format("slow drift: frequency_points must be >= 2, found {}", o.frequency_points));
    if (o.table_refinement < 2 || o.table_refinement % 2 != 0)
        invalid("SlowDriftOptions::table_refinement",
                fmt::format("slow drift: table_refinement must be even and >= 2, found {}",
                            o.table_refinement));
    if (o.scan_points < 2)
        invalid("SlowDriftOptions::scan_points",
                fmt::format("slow drift: scan_points must be >= 2, found {}", o.scan_points));
    if (o.mu.empty() && !(o.mu_step > 0.0))
        invalid("SlowDriftOptions::mu_step",
                fmt::format("slow drift: mu_step must be > 0, found {} rad/s", o.mu_step));
    if (o.mu.empty() && !(o.mu_max >= 0.0))
        invalid("SlowDriftOptions::mu_max",
                fmt::format("slow drift: mu_max must be >= 0, found {} rad/s", o.mu_max));
    if (!(o.low_density_cutoff > 0.0 && o.low_density_cutoff < 1.0))
        invalid("SlowDriftOptions::low_density_cutoff",
                fmt::format("slow drift: low_density_cutoff must be in (0, 1), found {}",
                            o.low_density_cutoff));
    if (!(o.density_cutoff > 0.0 && o.density_cutoff < 1.0))
        invalid("SlowDriftOptions::density_cutoff",
                fmt::format("slow drift: density_cutoff must be in (0, 1), found {}",
                            o.density_cutoff));
    for (const double mu : o.mu) {
        if (!(mu >= 0.0) || !std::isfinite(mu))
            invalid("SlowDriftOptions::mu",
                    fmt::format("slow drift: difference frequency {} rad/s is not >= 0", mu));
    }
}

/// The six rigid-body components [-].
constexpr Eigen::Index dof = vessel::dof;

/// Three-point derivative on an uneven grid at the middle node (second order; exact for
/// quadratics), h_minus and h_plus the distances to the neighbours.
template <typename T>
T three_point(const T& f_minus, const T& f_0, const T& f_plus, double h_minus, double h_plus) {
    return (h_minus * h_minus * f_plus - h_plus * h_plus * f_minus +
            (h_plus * h_plus - h_minus * h_minus) * f_0) /
           (h_minus * h_plus * (h_minus + h_plus));
}

/// The components by shape: S_k = weight_k s(w), s the sum of the parts that components of one
/// shape share (a spread spectrum is one shape; a swell or a numerical column another), so that
/// s and its moments are evaluated once per shape.
struct Shapes {
    std::vector<std::size_t> of;                       ///< shape of each component
    std::vector<const env::DirectionalComponent*> one; ///< a component of each shape
};

Shapes shapes_of(std::span<const env::DirectionalComponent> components) {
    Shapes shapes;
    for (const auto& c : components) {
        const auto same = std::find_if(shapes.one.begin(), shapes.one.end(), [&](const auto* o) {
            return o->parts == c.parts;
        });
        shapes.of.push_back(static_cast<std::size_t>(same - shapes.one.begin()));
        if (same == shapes.one.end()) shapes.one.push_back(&c);
    }
    return shapes;
}

/// s(w) of a shape: the sum of its parts, in their order (as env::density of a component,
/// without the weight).
double shape_density(const std::vector<env::SpectralPart>& parts, double omega) {
    double sum = 0.0;
    for (const auto& part : parts)
        sum += env::density(part, omega);
    return sum;
}

/// m0k of every component, int s dw once per shape times the weight (as env::spectral_moment).
std::vector<double> component_m0(std::span<const env::DirectionalComponent> components,
                                 const Shapes& shapes) {
    std::vector<double> shape_m0;
    for (const auto* c : shapes.one) {
        double sum = 0.0;
        for (const auto& part : c->parts)
            sum += env::spectral_moment(part, 0);
        shape_m0.push_back(sum);
    }
    std::vector<double> m0k;
    for (std::size_t k = 0; k < components.size(); ++k)
        m0k.push_back(components[k].weight * shape_m0[shapes.of[k]]);
    return m0k;
}

} // namespace

DriftSpectralWeights drift_spectral_weights(std::span<const env::DirectionalComponent> components,
                                            std::span<const double> frequencies,
                                            const DriftQuadratureOptions& options) {
    check_frequencies(frequencies, "drift spectral weights", "drift_spectral_weights(frequencies)");
    DriftSpectralWeights result;
    result.frequencies.assign(frequencies.begin(), frequencies.end());
    const std::size_t n = frequencies.size();
    // The hat-function integrals of each shape s; a component's are weight_k times them.
    const Shapes shapes = shapes_of(components);
    std::vector<std::vector<double>> shape_weights;
    std::vector<double> shape_head;
    for (const auto* c : shapes.one) {
        const auto s = [&](double w) { return shape_density(c->parts, w); };
        std::vector<double> W(n, 0.0);
        // Below the first frequency C is held: the first hat is 1 on [0, w_1].
        shape_head.push_back(frequencies[0] > 0.0 ? integrate(s, 0.0, frequencies[0], options)
                                                  : 0.0);
        W[0] += shape_head.back();
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const double a = frequencies[i];
            const double b = frequencies[i + 1];
            const double h = b - a;
            W[i] += integrate([&](double w) { return s(w) * (b - w) / h; }, a, b, options);
            W[i + 1] += integrate([&](double w) { return s(w) * (w - a) / h; }, a, b, options);
        }
        shape_weights.push_back(std::move(W));
    }
    const std::vector<double> m0k = component_m0(components, shapes);
    double outside = 0.0;
    double total = 0.0;
    for (std::size_t k = 0; k < components.size(); ++k) {
        const double weight = components[k].weight;
        std::vector<double> W = shape_weights[shapes.of[k]];
        double inside = 0.0;
        for (double& w : W) {
            w *= weight;
            inside += w;
        }
        // Above the last frequency C is held too: what is left of m0k (exact to the moment).
        const double tail = m0k[k] - inside;
        W[n - 1] += tail;
        outside += weight * shape_head[shapes.of[k]] + tail;
        total += m0k[k];
        result.directions.push_back(components[k].direction);
        result.weights.push_back(std::move(W));
        result.m0.push_back(m0k[k]);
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
    // The weights are computed for a table's frequencies (drift_spectral_weights); other ones
    // mean the caller paired the weights with another table.
    HAWSER_ASSERT(weights.frequencies == table.frequencies,
                  fmt::format("mean wave drift: weights on {} frequencies, drift table has {}",
                              weights.frequencies.size(),
                              table.frequencies.size()));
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
    const double low = low_cutoff * s[peak_at];
    const double high = high_cutoff * s[peak_at];
    std::size_t first = 0; // the peak itself qualifies: both searches stop at it
    while (first < peak_at && !(s[first] >= low))
        ++first;
    std::size_t last = s.size() - 1;
    while (last > peak_at && !(s[last] >= high))
        --last;
    return {first, last};
}

WaveRange scan_wave_range(std::span<const env::DirectionalComponent> components,
                          const Shapes& shapes,
                          const SlowDriftOptions& options) {
    double scan_max = 0.0;
    for (const auto& c : components) {
        for (const auto& part : c.parts)
            scan_max = std::max(scan_max, scan_limit(part, options));
    }
    const auto n = static_cast<std::size_t>(options.scan_points);
    const double step = scan_max / static_cast<double>(n - 1);
    WaveRange range{.lo = scan_max, .hi = 0.0};
    std::vector<std::vector<double>> shape(shapes.one.size(), std::vector<double>(n));
    for (std::size_t g = 0; g < shapes.one.size(); ++g) {
        for (std::size_t m = 0; m < n; ++m)
            shape[g][m] = shape_density(shapes.one[g]->parts, static_cast<double>(m) * step);
    }
    std::vector<double> total(n, 0.0);
    std::vector<double> s(n);
    for (std::size_t k = 0; k < components.size(); ++k) {
        double peak = 0.0;
        for (std::size_t m = 0; m < n; ++m) {
            s[m] = components[k].weight * shape[shapes.of[k]][m]; // env::density of the component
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

/// The uniform wave grid.
struct WaveGrid {
    double lo = 0.0;
    std::size_t points = 0;
    double step = 0.0;          ///< d_omega [rad/s]
    std::size_t refinement = 0; ///< spectrum table nodes per grid step
    [[nodiscard]] double table_step() const { return step / static_cast<double>(refinement); }
};

WaveGrid wave_grid(const WaveRange& range, const SlowDriftOptions& options) {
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
    return grid;
}

/// A shifted argument t (in table nodes) as a node and the fraction to the next one; within
/// node_snap of a node it is that node.
std::pair<std::size_t, double> split_node(double t) {
    const double nearest = std::round(t);
    const double node = std::abs(t - nearest) < node_snap ? nearest : std::floor(t);
    return {static_cast<std::size_t>(node), std::max(0.0, t - node)};
}

/// The force components whose drift coefficient is not zero anywhere in the table (with the B
/// correction, also the planar ones whose row of B is not): the spectra of the others are zero.
std::vector<Eigen::Index> active_components(const vessel::DriftCoefficients& table,
                                            bool use_damping) {
    std::array<bool, dof> active{};
    for (const auto& row : table.values) {
        for (const Vec6& c : row) {
            for (Eigen::Index i = 0; i < dof; ++i)
                active[static_cast<std::size_t>(i)] =
                    active[static_cast<std::size_t>(i)] || c(i) != 0.0;
        }
    }
    if (use_damping) {
        for (const auto& row : table.damping) {
            for (const Mat3& B : row) {
                for (std::size_t r = 0; r < planar_components.size(); ++r) {
                    auto& a = active[static_cast<std::size_t>(planar_components[r])];
                    a = a || !B.row(static_cast<Eigen::Index>(r)).isZero(0.0);
                }
            }
        }
    }
    std::vector<Eigen::Index> result;
    for (Eigen::Index i = 0; i < dof; ++i) {
        if (active[static_cast<std::size_t>(i)]) result.push_back(i);
    }
    return result;
}

/// One entry (i, j), i <= j, of the symmetric spectral matrix.
struct Entry {
    Eigen::Index i = 0;
    Eigen::Index j = 0;
};

std::vector<Entry> upper_entries(const std::vector<Eigen::Index>& components) {
    std::vector<Entry> entries;
    for (std::size_t a = 0; a < components.size(); ++a) {
        for (std::size_t b = a; b < components.size(); ++b)
            entries.push_back({components[a], components[b]});
    }
    return entries;
}

/// The components with energy (m0k > 0; (2.25): the others are skipped), by shape.
std::vector<std::vector<std::size_t>> energetic_groups(const Shapes& shapes,
                                                       const std::vector<double>& m0k) {
    std::vector<std::vector<std::size_t>> groups(shapes.one.size());
    for (std::size_t k = 0; k < m0k.size(); ++k) {
        if (m0k[k] > 0.0) groups[shapes.of[k]].push_back(k);
    }
    std::erase_if(groups, [](const auto& g) { return g.empty(); });
    return groups;
}

/// Weights of the cubic through nodes -1, 0, 1, 2 at 0 <= f < 1.
std::array<double, 4> lagrange_weights(double f) {
    return {-f * (1.0 - f) * (2.0 - f) / 6.0,
            (1.0 + f) * (1.0 - f) * (2.0 - f) / 2.0,
            (1.0 + f) * f * (2.0 - f) / 2.0,
            -(1.0 + f) * f * (1.0 - f) / 6.0};
}

template <typename T> T blend(const T& a, const T& b, double weight) {
    if (weight == 0.0) return a;
    return (1.0 - weight) * a + weight * b;
}

/// Newman's sum (2.22) of one shape group (S_k = weight_k s), written in the midpoint
/// u = w + mu/2 at which C is taken, on the grid u_j = lo + (j - 1) d_omega (the wave grid's
/// spacing, from one step below it to mu_top / 2 and a step above it):
///   S_ij(mu_l) = 8 d_omega sum_j (chi s)(u_j - mu_l/2) s(u_j + mu_l/2) Q_ij(u_j),
///   Q_ij(u) = sum_k a_k weight_k^2 C_i(u, b_k) C_j(u, b_k),
/// a matrix product D = P Q over j, P(l, j) = (chi s)(u_j - mu_l/2) s(u_j + mu_l/2). chi is the
/// wave range [lo, hi] with linear ramps from 0 to 1 over one grid step centred on lo and hi: at
/// the wave grid's points it is the trapezoid rule's weight (1/2 at lo and hi), and on a grid
/// shifted by any fraction of a step it integrates over [lo, hi] to the same order. So when
/// mu_l / 2 is a whole number of grid steps (the default mu grid) the sum is the trapezoid rule
/// on the wave grid, term by term. s at shifted arguments comes from a table `refinement` times
/// finer than the grid: its nodes where mu_l / 2 falls on one, else the cubic through the four
/// nodes around (error O(h^4) against O(h^2) of a linear one: with both factors interpolated,
/// linear interpolation would double the previous error of one).
class NewmanSum {
public:
    NewmanSum(const WaveGrid& wave, const std::vector<double>& mu, std::vector<Entry> entries)
        : entries_(std::move(entries)), wave_(wave), r_(wave.refinement) {
        const double mu_top = *std::max_element(mu.begin(), mu.end());
        const double h_t = wave.table_step();
        points_ = wave.points +
                  static_cast<std::size_t>(std::ceil(mu_top / (2.0 * wave.step) - count_slack)) + 2;
        for (const double m : mu) {
            shifts_.push_back(split_node(m / (2.0 * h_t)));
            bands_.push_back(
                band(static_cast<double>(shifts_.back().first) + shifts_.back().second));
        }
        const auto top_shift = static_cast<std::size_t>(std::ceil(mu_top / (2.0 * h_t))) + 1;
        pad_ = top_shift / r_ + 2;
        columns_ = pad_ + points_ + top_shift / r_ + 2;
        const auto rows = static_cast<Eigen::Index>(columns_);
        s_.resize(rows, static_cast<Eigen::Index>(r_));
        s_chi_.resize(rows, static_cast<Eigen::Index>(r_));
        Q_.resize(static_cast<Eigen::Index>(points_), static_cast<Eigen::Index>(entries_.size()));
        P_.resize(static_cast<Eigen::Index>(mu.size()), static_cast<Eigen::Index>(points_));
        D_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(mu.size()),
                                   static_cast<Eigen::Index>(entries_.size()));
    }

    [[nodiscard]] std::size_t points() const { return points_; }
    [[nodiscard]] double point(std::size_t j) const {
        return wave_.lo + (static_cast<double>(j) - 1.0) * wave_.step;
    }

    /// Starts a group: its shape s on the table nodes lo + n d_omega / refinement.
    void tabulate(const std::vector<env::SpectralPart>& parts) {
        const double h_t = wave_.table_step();
        const auto r = static_cast<std::ptrdiff_t>(r_);
        const std::ptrdiff_t half_step = r / 2; // r is even
        const std::ptrdiff_t last_wave_node = r * static_cast<std::ptrdiff_t>(wave_.points - 1);
        const auto first_node = -r * static_cast<std::ptrdiff_t>(pad_);
        for (std::size_t c = 0; c < columns_; ++c) {
            for (std::size_t rho = 0; rho < r_; ++rho) {
                const std::ptrdiff_t n = first_node + static_cast<std::ptrdiff_t>(c * r_ + rho);
                double value = 0.0;
                double chi = 0.0;
                if (n >= -half_step - stencil_reach) { // below: only ever multiplied by 0
                    value = shape_density(parts, wave_.lo + static_cast<double>(n) * h_t);
                    const auto ramp = [&](std::ptrdiff_t distance) {
                        return std::clamp(
                            static_cast<double>(distance) / static_cast<double>(r), 0.0, 1.0);
                    };
                    chi = ramp(n + half_step) * ramp(last_wave_node + half_step - n);
                }
                const auto row = static_cast<Eigen::Index>(c);
                const auto col = static_cast<Eigen::Index>(rho);
                s_(row, col) = value;
                s_chi_(row, col) = chi * value;
            }
        }
        Q_.setZero();
    }

    /// Adds one component of the group: a_k weight_k^2 and C(u_j, beta_k) (points x 6).
    void add_component(double factor, const Eigen::MatrixXd& C) {
        for (std::size_t e = 0; e < entries_.size(); ++e) {
            Q_.col(static_cast<Eigen::Index>(e)) +=
                factor * C.col(entries_[e].i).cwiseProduct(C.col(entries_[e].j));
        }
    }

    /// Ends a group: D += P Q, in blocks of LF frequencies over the grid points where their row
    /// of P is not zero.
    void accumulate() {
        const std::size_t count = shifts_.size();
        for (std::size_t l0 = 0; l0 < count; l0 += block_rows) {
            const std::size_t rows = std::min(block_rows, count - l0);
            std::size_t j0 = points_;
            std::size_t j1 = 0;
            for (std::size_t l = l0; l < l0 + rows; ++l) {
                j0 = std::min(j0, bands_[l].first);
                j1 = std::max(j1, bands_[l].second);
            }
            if (j0 > j1) continue;
            const auto width = static_cast<Eigen::Index>(j1 - j0 + 1);
            auto P = P_.block(static_cast<Eigen::Index>(l0),
                              static_cast<Eigen::Index>(j0),
                              static_cast<Eigen::Index>(rows),
                              width);
            for (std::size_t l = l0; l < l0 + rows; ++l)
                fill_row(l, P.row(static_cast<Eigen::Index>(l - l0)), j0);
            D_.middleRows(static_cast<Eigen::Index>(l0), static_cast<Eigen::Index>(rows))
                .noalias() += P * Q_.middleRows(static_cast<Eigen::Index>(j0), width);
        }
    }

    /// S_ij(mu_l), with the factor 8 d_omega of (2.22).
    void write(std::vector<Mat6>& density) const {
        const double factor = newman_factor * wave_.step;
        for (std::size_t l = 0; l < density.size(); ++l) {
            for (std::size_t e = 0; e < entries_.size(); ++e) {
                const double value =
                    factor * D_(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(e));
                density[l](entries_[e].i, entries_[e].j) = value;
                density[l](entries_[e].j, entries_[e].i) = value;
            }
        }
    }

private:
    /// LF frequencies per block of the product: a band of P and Q stay in cache [-].
    static constexpr std::size_t block_rows = 32;
    /// chi s vanishes below node -r/2 (lo minus half a step), its cubic up to two nodes lower,
    /// and the cubic at the upper argument (above the lower one) takes one more node below [-].
    static constexpr std::ptrdiff_t stencil_reach = 3;

    /// A table at the nodes r (j - 1) + offset, j = first..first+n-1 (the grid points shifted
    /// by `offset` nodes): a contiguous part of one column.
    [[nodiscard]] Eigen::Map<const Eigen::VectorXd> tap(const Eigen::MatrixXd& table,
                                                        std::ptrdiff_t offset,
                                                        std::size_t first,
                                                        Eigen::Index n) const {
        const auto shifted =
            static_cast<std::size_t>(offset + static_cast<std::ptrdiff_t>((pad_ - 1) * r_));
        return {table.data() + (shifted % r_) * columns_ + shifted / r_ + first, n};
    }

    /// Grid points j where row l of P can be non-zero: the cubic at u_j - mu_l/2 reaches a node
    /// of chi s > 0, i.e. node r (j - 1) - q within [-r/2 - 3, r (points - 1) + r/2 + 3].
    [[nodiscard]] std::pair<std::size_t, std::size_t> band(double q) const {
        const auto r = static_cast<double>(r_);
        const double reach = 0.5 * r + static_cast<double>(stencil_reach);
        const double last_wave_node = r * static_cast<double>(wave_.points - 1);
        const double first = std::max(0.0, std::floor((q - reach) / r) + 1.0);
        const double last = std::min(static_cast<double>(points_ - 1),
                                     std::ceil((q + last_wave_node + reach) / r) + 1.0);
        return {static_cast<std::size_t>(first), static_cast<std::size_t>(last)};
    }

    /// Row l of P into `row`, whose first element is grid point j0: zero outside its band.
    template <typename Row> void fill_row(std::size_t l, Row row, std::size_t j0) const {
        const auto [node, fraction] = shifts_[l];
        const auto [first, last] = bands_[l];
        if (first > last) {
            row.setZero();
            return;
        }
        const auto n = static_cast<Eigen::Index>(last - first + 1);
        row.head(static_cast<Eigen::Index>(first - j0)).setZero();
        row.tail(row.size() - static_cast<Eigen::Index>(last + 1 - j0)).setZero();
        const auto o = static_cast<std::ptrdiff_t>(node);
        auto out = row.segment(static_cast<Eigen::Index>(first - j0), n).transpose();
        if (fraction == 0.0) { // u -/+ mu/2 at the nodes r (j - 1) -/+ o
            out = tap(s_chi_, -o, first, n).cwiseProduct(tap(s_, o, first, n));
            return;
        }
        // The cubic through the four nodes around r (j - 1) - q and around r (j - 1) + q.
        const std::array<double, 4> up = lagrange_weights(fraction);
        const std::array<double, 4> down = lagrange_weights(1.0 - fraction);
        out =
            (down[0] * tap(s_chi_, -o - 2, first, n) + down[1] * tap(s_chi_, -o - 1, first, n) +
             down[2] * tap(s_chi_, -o, first, n) + down[3] * tap(s_chi_, -o + 1, first, n))
                .cwiseProduct(up[0] * tap(s_, o - 1, first, n) + up[1] * tap(s_, o, first, n) +
                              up[2] * tap(s_, o + 1, first, n) + up[3] * tap(s_, o + 2, first, n));
    }

    std::vector<Entry> entries_;
    WaveGrid wave_;
    std::size_t r_ = 0;
    std::size_t points_ = 0;                                 ///< of the midpoint grid
    std::size_t pad_ = 0;                                    ///< rows of the tables below lo
    std::size_t columns_ = 0;                                ///< rows of the tables
    std::vector<std::pair<std::size_t, double>> shifts_;     ///< mu_l / 2 in table nodes
    std::vector<std::pair<std::size_t, std::size_t>> bands_; ///< of each row of P
    Eigen::MatrixXd s_;     ///< s at node r (c - pad) + rho in row c, column rho
    Eigen::MatrixXd s_chi_; ///< chi s
    Eigen::MatrixXd Q_;     ///< points x entries
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> P_; ///< mu x points
    Eigen::MatrixXd D_;                                                        ///< mu x entries
};

/// C(u_j, beta) + B(u_j, beta) u_rel on the midpoint grid (points x 6), the interpolator's
/// interpolation (linear in omega, held outside the table; periodic-linear in beta).
struct MidpointCoefficients {
    std::vector<vessel::Bracket1D> frequency; ///< bracket of each grid point in the table
    Eigen::MatrixXd values;                   ///< points x 6
    std::vector<Vec6> row;                    ///< at the table's frequencies, one direction

    MidpointCoefficients(const NewmanSum& sum, const vessel::DriftCoefficients& table)
        : values(static_cast<Eigen::Index>(sum.points()), dof) {
        frequency.reserve(sum.points());
        for (std::size_t j = 0; j < sum.points(); ++j)
            frequency.push_back(vessel::frequency_bracket(table.frequencies, sum.point(j)));
    }

    void evaluate(const vessel::DriftCoefficients& table, double beta, const Vec3* u_rel) {
        const vessel::Bracket1D d = vessel::direction_bracket(table.directions, beta);
        row.resize(table.frequencies.size());
        for (std::size_t f = 0; f < row.size(); ++f) {
            row[f] = blend<Vec6>(table.values[d.lower][f], table.values[d.upper][f], d.weight);
            if (u_rel) {
                const Mat3 B =
                    blend<Mat3>(table.damping[d.lower][f], table.damping[d.upper][f], d.weight);
                add_interaction(row[f], B, *u_rel);
            }
        }
        for (std::size_t j = 0; j < frequency.size(); ++j) {
            const vessel::Bracket1D& b = frequency[j];
            values.row(static_cast<Eigen::Index>(j)) =
                blend<Vec6>(row[b.lower], row[b.upper], b.weight).transpose();
        }
    }
};

} // namespace

SlowDriftSpectra slow_drift_spectra(std::span<const env::DirectionalComponent> components,
                                    const vessel::DriftInterpolator& drift,
                                    const Vec2& current,
                                    const Vec6& pose,
                                    const SlowDriftOptions& options) {
    using namespace component;
    validate(options);
    SlowDriftSpectra result;
    const Shapes shapes = shapes_of(components);
    const WaveRange range = scan_wave_range(components, shapes, options);
    result.half_power_width = range.half_power_width;
    result.mu = options.mu.empty()
                    ? mu_grid(options.mu_step,
                              std::max(options.mu_max,
                                       options.half_power_width_factor * range.half_power_width))
                    : options.mu;
    result.density.assign(result.mu.size(), Mat6::Zero());
    if (components.empty() || !(range.hi > range.lo)) return result;
    const WaveGrid grid = wave_grid(range, options);
    result.omega_min = grid.lo;
    result.omega_max = grid.lo + static_cast<double>(grid.points - 1) * grid.step;
    result.d_omega = grid.step;

    const double heading = pose(yaw);
    const Vec2 u_c = to_vessel_axes(current, heading);
    const bool use_damping = options.interaction.drift_damping && drift.has_damping();
    // Vessel velocity zero (2.3.6.2); none without drift damping. A pointer, not an optional:
    // GCC 12 takes an optional Eigen vector's payload for uninitialised (its bug 80635).
    const Vec3 relative_current(u_c.x(), u_c.y(), 0.0);
    const Vec3* u_rel = use_damping ? &relative_current : nullptr;

    const std::vector<double> m0k = component_m0(components, shapes);
    double m0 = 0.0;
    for (const double m : m0k) {
        if (m > 0.0) m0 += m;
    }
    for (std::size_t k = 0; k < components.size(); ++k) // (2.24), 0 = skipped (2.25)
        result.direction_factors.push_back(m0k[k] > 0.0 ? m0 / m0k[k] : 0.0);

    const auto& table = drift.table();
    NewmanSum sum(grid, result.mu, upper_entries(active_components(table, use_damping)));
    MidpointCoefficients C(sum, table);
    for (const auto& group : energetic_groups(shapes, m0k)) {
        sum.tabulate(components[group.front()].parts);
        for (const std::size_t k : group) {
            // a_k S_k(w) S_k(w + mu) = a_k weight_k^2 s(w) s(w + mu).
            const double weight = components[k].weight;
            C.evaluate(table, relative_direction(components[k].direction, heading), u_rel);
            sum.add_component(result.direction_factors[k] * weight * weight, C.values);
        }
        sum.accumulate();
    }
    sum.write(result.density);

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
            "aranha_drift_damping(ship_length)",
            fmt::format("Aranha drift damping: ship length must be > 0, found {} m", ship_length));
    if (!(gravity > 0.0))
        invalid("aranha_drift_damping(gravity)",
                fmt::format("Aranha drift damping: gravity must be > 0, found {} m/s^2", gravity));
    vessel::DriftCoefficients table = vessel::expand(drift);
    check_frequencies(table.frequencies, "Aranha drift damping", "DriftCoefficients::frequencies");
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
