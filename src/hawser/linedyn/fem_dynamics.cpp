#include "hawser/linedyn/fem_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string_view>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "hawser/core/error.hpp"
#include "hawser/vessel/wave_number.hpp"

namespace hawser::linedyn {

namespace {

constexpr Complex imaginary_unit{0.0, 1.0};

/// Above this k h the hyperbolic depth factors are written as exponentials (cosh and sinh
/// overflow near 710; at 20 they equal e^(k z) to 4e-18) [-].
constexpr double fem_deep_water_kh = 20.0;

void fem_check_options(const FemDynamicsOptions& o) {
    require_positive(o.water_density, "FemDynamicsOptions::water_density");
    require_positive(o.gravity, "FemDynamicsOptions::gravity");
    require_positive(o.tolerance, "FemDynamicsOptions::tolerance");
    require_positive(o.singular_pivot, "FemDynamicsOptions::singular_pivot");
    require_non_negative(o.added_mass_coefficient, "FemDynamicsOptions::added_mass_coefficient");
    if (o.max_iterations < 1)
        throw invalid_value("FemDynamicsOptions::max_iterations",
                            fmt::format("must be >= 1, found {}", o.max_iterations));
}

/// A bar whose direction's sine against the vertical is below this is vertical: its vertical
/// plane is taken through x (1e-6 rad, far above the rounding of the normalisation, far below
/// any slope the frame's orientation matters for) [-].
constexpr double fem_vertical_bar_sine = 1.0e-6;

/// The element frame: t along the bar, n1 normal to it in the vertical plane through it (or in
/// the plane of x for a vertical bar), n2 = t x n1.
Mat3 fem_element_frame(const Vec3& t) {
    Vec3 n1 = Vec3::UnitZ() - t.z() * t;
    if (n1.norm() < fem_vertical_bar_sine) n1 = Vec3::UnitX() - t.x() * t;
    n1.normalize();
    Mat3 f;
    f.col(0) = t;
    f.col(1) = n1;
    f.col(2) = t.cross(n1);
    return f;
}

/// The linearised drag: coefficients of each element's drag at its lower and upper node in the
/// element's frame, and of each node's buoy in the line's axes [N s/m].
struct FemLinearDrag {
    std::vector<Vec3> lower, upper, point;

    explicit FemLinearDrag(std::size_t elements)
        : lower(elements, Vec3::Zero()), upper(elements, Vec3::Zero()),
          point(elements + 1, Vec3::Zero()) {}

    [[nodiscard]] double largest() const {
        double c = 0.0;
        for (std::size_t e = 0; e < lower.size(); ++e)
            c = std::max({c, lower[e].maxCoeff(), upper[e].maxCoeff()});
        for (const auto& p : point)
            c = std::max(c, p.maxCoeff());
        return c;
    }
};

/// The damping matrix of free node i [N s/m].
Mat3 fem_node_damping(const FemDynamicModel& m, const FemLinearDrag& d, std::size_t i) {
    Mat3 c = d.point[i].asDiagonal();
    const Mat3& below = m.frame[i - 1];
    const Mat3& above = m.frame[i];
    c += below * d.upper[i - 1].asDiagonal() * below.transpose();
    c += above * d.lower[i].asDiagonal() * above.transpose();
    return c;
}

/// Accumulated relative-velocity measures at each element end and buoy: variances (stochastic)
/// or squared amplitudes (harmonic), per component [m^2/s^2].
struct FemVelocityMeasure {
    std::vector<Vec3> lower, upper, point;
    explicit FemVelocityMeasure(std::size_t elements)
        : lower(elements, Vec3::Zero()), upper(elements, Vec3::Zero()),
          point(elements + 1, Vec3::Zero()) {}
};

/// The unit-amplitude wave particle velocity at each node (zero at the ends and where waves
/// are off) [m/s per m].
void fem_wave_velocity(const FemDynamicModel& m,
                       const WaveKinematics& waves,
                       double omega,
                       double gravity,
                       std::vector<Vec3c>& u) {
    u.assign(m.nodes(), Vec3c::Zero());
    if (!waves.enabled) return;
    const double h = waves.water_depth > 0.0 ? waves.water_depth : m.anchor_depth;
    const double k = vessel::wave_number(omega, h, gravity);
    const Vec2 dir(std::cos(waves.heading), std::sin(waves.heading));
    for (std::size_t i = 1; i + 1 < m.nodes(); ++i) {
        const Vec3& r = m.positions[i];
        const double z = std::min(0.0, r.z() - m.anchor_depth); // below still water, <= 0
        double horizontal = 0.0;
        double vertical = 0.0;
        if (k * h > fem_deep_water_kh) {
            horizontal = vertical = std::exp(k * z);
        } else {
            horizontal = std::cosh(k * (z + h)) / std::sinh(k * h);
            vertical = std::sinh(k * (z + h)) / std::sinh(k * h);
        }
        const double phase = k * dir.dot(Vec2(r.x(), r.y()) - waves.reference);
        const Complex e = std::exp(-imaginary_unit * phase);
        u[i] = Vec3c(omega * horizontal * dir.x() * e,
                     omega * horizontal * dir.y() * e,
                     -imaginary_unit * omega * vertical * e);
    }
}

/// The inverse of a 3 x 3 complex matrix by its cofactors, and its determinant (the block
/// solve's pivot: one pass instead of Eigen's determinant and inverse).
Mat3c fem_inverse(const Mat3c& a, Complex& det) {
    Mat3c adj;
    adj(0, 0) = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
    adj(1, 0) = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
    adj(2, 0) = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
    adj(0, 1) = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
    adj(1, 1) = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
    adj(2, 1) = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
    adj(0, 2) = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
    adj(1, 2) = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
    adj(2, 2) = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    det = a(0, 0) * adj(0, 0) + a(0, 1) * adj(1, 0) + a(0, 2) * adj(2, 0);
    // 1/det as conj(det)/|det|^2: one real division (a complex one calls __divdc3, whose
    // overflow guards cost more than the whole cofactor product here; |det| is checked
    // against the singular bound by the caller).
    return adj * (std::conj(det) / std::norm(det));
}

/// The block-tridiagonal complex solve of one frequency, with its work space.
class FemFrequencySolver {
public:
    explicit FemFrequencySolver(const FemDynamicModel& m)
        : model_(m), static_(m.nodes(), Mat3::Zero()), pivot_real_(m.nodes(), Mat3::Zero()),
          pivot_imag_(m.nodes(), Mat3::Zero()), forward_(m.nodes()), x_(m.nodes()) {
        for (std::size_t i = 1; i + 1 < m.nodes(); ++i)
            static_[i] = m.stiffness[i - 1] + m.stiffness[i] + m.support[i];
    }

    /// Solves for the free nodes with the fairlead at x_f and wave velocities u (node damping
    /// `damping`, one per node). False (with `failure`) at a singular pivot.
    bool solve(double omega,
               const std::vector<Mat3>& damping,
               const Vec3c& x_f,
               const std::vector<Vec3c>& u,
               double singular,
               std::string& failure) {
        const std::size_t n = model_.nodes();
        const double w2 = omega * omega;
        x_.assign(n, Vec3c::Zero());
        x_.back() = x_f;
        for (std::size_t i = 1; i + 1 < n; ++i) {
            Mat3c a;
            a.real() = static_[i] - w2 * model_.mass[i];
            a.imag() = omega * damping[i];
            Vec3c b;
            b.real() = damping[i] * u[i].real();
            b.imag() = damping[i] * u[i].imag();
            if (i + 2 == n) {
                b.real() += model_.stiffness[i] * x_f.real();
                b.imag() += model_.stiffness[i] * x_f.imag();
            }
            if (i > 1) {
                // The coupling to node i - 1 is -K_(i-1); eliminate it with
                // x_(i-1) = forward_(i-1) + P_(i-1) x_i. K is real: its products with the
                // pivot's real and imaginary parts are real products (Eigen would promote K to
                // complex, twice the multiplications).
                const Mat3& k = model_.stiffness[i - 1];
                a.real() -= k * pivot_real_[i - 1];
                a.imag() -= k * pivot_imag_[i - 1];
                const Vec3c& f = forward_[i - 1];
                b.real() += k * f.real();
                b.imag() += k * f.imag();
            }
            const double scale2 = a.cwiseAbs2().maxCoeff();
            Complex det;
            const Mat3c inverse = fem_inverse(a, det);
            const double bound2 = singular * singular * scale2 * scale2 * scale2;
            if (!(std::norm(det) > bound2) || !std::isfinite(scale2)) {
                failure = fmt::format("the block solve met a singular pivot at node {} (|det| "
                                      "{:.3g} against {:.3g})",
                                      i,
                                      std::abs(det),
                                      std::sqrt(scale2 * scale2 * scale2));
                return false;
            }
            // The coupling to node i + 1 is -K_i: x_i = forward_i + P_i x_(i+1), P_i = A^-1 K_i.
            if (i + 2 < n) {
                const Mat3 inverse_real = inverse.real();
                const Mat3 inverse_imag = inverse.imag();
                pivot_real_[i].noalias() = inverse_real * model_.stiffness[i];
                pivot_imag_[i].noalias() = inverse_imag * model_.stiffness[i];
            } else {
                pivot_real_[i].setZero();
                pivot_imag_[i].setZero();
            }
            forward_[i] = inverse * b;
        }
        for (std::size_t i = n - 2; i >= 1; --i) {
            x_[i] = forward_[i];
            if (i + 2 < n) {
                const Vec3c& next = x_[i + 1];
                const Vec3 next_real = next.real();
                const Vec3 next_imag = next.imag();
                x_[i].real() += pivot_real_[i] * next_real - pivot_imag_[i] * next_imag;
                x_[i].imag() += pivot_real_[i] * next_imag + pivot_imag_[i] * next_real;
            }
            if (i == 1) break;
        }
        return true;
    }

    [[nodiscard]] const std::vector<Vec3c>& displacement() const { return x_; }

private:
    const FemDynamicModel& model_;
    std::vector<Mat3> static_;                  ///< K_(i-1) + K_i + support_i of each free node
    std::vector<Mat3> pivot_real_, pivot_imag_; ///< P_i = A_i^-1 K_i, split (K is real)
    std::vector<Vec3c> forward_;
    std::vector<Vec3c> x_;
};

/// Element and node tensions of a displacement field.
void fem_tensions(const FemDynamicModel& m,
                  const std::vector<Vec3c>& x,
                  std::vector<Complex>& element,
                  std::vector<Complex>& node) {
    const std::size_t ne = m.elements();
    element.resize(ne);
    node.resize(ne + 1);
    for (std::size_t e = 0; e < ne; ++e)
        element[e] = m.axial_stiffness[e] * m.frame[e].col(0).cast<Complex>().dot(x[e + 1] - x[e]);
    node.front() = element.front();
    for (std::size_t i = 1; i < ne; ++i)
        node[i] = 0.5 * (element[i - 1] + element[i]);
    // |F| at the fairlead: F = -T t - weight, dF = -K_top (x_f - x_(n-1)).
    const Vec3 unit = m.fairlead_force / m.fairlead_tension;
    const Vec3c df = -(m.stiffness.back().cast<Complex>() * (x[ne] - x[ne - 1]));
    node.back() = unit.cast<Complex>().dot(df);
}

/// Adds weight * |relative velocity|^2 per component at each element end and buoy.
void fem_accumulate(const FemDynamicModel& m,
                    double omega,
                    const std::vector<Vec3c>& x,
                    const std::vector<Vec3c>& u,
                    double weight,
                    FemVelocityMeasure& v) {
    for (std::size_t i = 1; i + 1 < m.nodes(); ++i) {
        const Vec3c rel = u[i] - (imaginary_unit * omega) * x[i];
        const Vec3c below = m.frame[i - 1].transpose() * rel;
        const Vec3c above = m.frame[i].transpose() * rel;
        v.upper[i - 1] += weight * below.cwiseAbs2();
        v.lower[i] += weight * above.cwiseAbs2();
        v.point[i] += weight * rel.cwiseAbs2();
    }
}

using DragFactor = double (*)(double, double);

/// New coefficients from the velocity measures (their square roots are sigma or amplitude).
FemLinearDrag
fem_coefficients(const FemDynamicModel& m, const FemVelocityMeasure& v, DragFactor factor) {
    FemLinearDrag d(m.elements());
    for (std::size_t e = 0; e < m.elements(); ++e) {
        const Vec3 lower_mean = m.frame[e].transpose() * m.node_mean_velocity[e];
        const Vec3 upper_mean = m.frame[e].transpose() * m.node_mean_velocity[e + 1];
        for (int c = 0; c < 3; ++c) {
            const double half = 0.5 * m.drag[e][c];
            d.lower[e][c] = half * factor(lower_mean[c], std::sqrt(v.lower[e][c]));
            d.upper[e][c] = half * factor(upper_mean[c], std::sqrt(v.upper[e][c]));
        }
    }
    for (std::size_t i = 0; i < m.nodes(); ++i)
        for (int c = 0; c < 3; ++c)
            d.point[i][c] =
                m.point_drag[i][c] * factor(m.node_mean_velocity[i][c], std::sqrt(v.point[i][c]));
    return d;
}

/// A uniform starting measure: every component of every node moving at `speed` [m/s].
FemVelocityMeasure fem_uniform_measure(const FemDynamicModel& m, double speed) {
    FemVelocityMeasure v(m.elements());
    const Vec3 s = Vec3::Constant(speed * speed);
    std::fill(v.lower.begin(), v.lower.end(), s);
    std::fill(v.upper.begin(), v.upper.end(), s);
    std::fill(v.point.begin(), v.point.end(), s);
    return v;
}

/// The coarse grid of a spectral response takes every this many frequencies of each wave
/// component (and its last): the fixed point there is within the trapezoid rule's difference
/// between the grids of the fine one, which a few fine iterations close [-].
constexpr std::size_t fem_coarse_step = 4;
/// Below this many frequencies in all the fixed point is sought on the fine grid at once [-].
constexpr std::size_t fem_coarse_min_frequencies = 48;

/// The smallest change of ln c between two steps from which the secant slope is taken: below
/// it the difference is rounding and the first step's slope is used [-].
constexpr double fem_secant_min_step = 1.0e-12;
/// The steepest secant slope the relaxation takes: the step is then a fifth of g - y, which
/// keeps a steep (or noisy) secant from stalling the iteration [-].
constexpr double fem_steepest_slope = -4.0;
/// The slope of the first step: the geometric mean of the old and new coefficient [-].
constexpr double fem_first_slope = -1.0;

/// The fixed point's step on each coefficient c, in y = ln c towards the root of
/// g(y) - y, g = ln of the coefficient the response gives: y + (g - y) / (1 - s), s the slope
/// of g from the previous step (secant), kept in [fem_steepest_slope, 0] = [-4, 0] (more
/// damping, less velocity: s <= 0; s = -1 when drag alone restrains the motion, |u| as 1/c);
/// s = -1 (the geometric mean of the old and new coefficient) at the first step. A coefficient that
/// is or becomes zero (a component the motion does not reach) takes the new value at once. Returns
/// the largest change over the largest coefficient.
class FemRelaxation {
public:
    double step(FemLinearDrag& current, const FemLinearDrag& next) {
        const auto flat = [](FemLinearDrag& d) {
            std::vector<double*> p;
            for (std::size_t e = 0; e < d.lower.size(); ++e)
                for (int c = 0; c < 3; ++c) {
                    p.push_back(&d.lower[e][c]);
                    p.push_back(&d.upper[e][c]);
                }
            for (auto& q : d.point)
                for (int c = 0; c < 3; ++c)
                    p.push_back(&q[c]);
            return p;
        };
        FemLinearDrag target = next;
        const auto c = flat(current);
        const auto t = flat(target);
        const bool first = previous_y_.empty();
        previous_y_.resize(c.size(), 0.0);
        previous_g_.resize(c.size(), 0.0);
        double change = 0.0;
        for (std::size_t k = 0; k < c.size(); ++k) {
            double& x = *c[k];
            const double g = *t[k];
            change = std::max(change, std::abs(g - x));
            if (!(x > 0.0) || !(g > 0.0)) {
                x = g; // a component that does not move, or starts to
                previous_y_[k] = previous_g_[k] = 0.0;
                continue;
            }
            const double y = std::log(x);
            const double gy = std::log(g);
            double slope = fem_first_slope;
            if (!first && previous_y_[k] != 0.0 &&
                std::abs(y - previous_y_[k]) > fem_secant_min_step)
                slope = std::clamp(
                    (gy - previous_g_[k]) / (y - previous_y_[k]), fem_steepest_slope, 0.0);
            previous_y_[k] = y;
            previous_g_[k] = gy;
            x = std::exp(y + (gy - y) / (1.0 - slope));
        }
        const double scale = std::max(current.largest(), next.largest());
        return scale > 0.0 ? change / scale : 0.0;
    }

private:
    std::vector<double> previous_y_, previous_g_;
};

std::vector<Mat3> fem_damping_matrices(const FemDynamicModel& m, const FemLinearDrag& d) {
    std::vector<Mat3> c(m.nodes(), Mat3::Zero());
    for (std::size_t i = 1; i + 1 < m.nodes(); ++i)
        c[i] = fem_node_damping(m, d, i);
    return c;
}

std::vector<double> fem_trapezoid_weights(std::span<const double> w) {
    std::vector<double> q(w.size(), 0.0);
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
        const double h = 0.5 * (w[i + 1] - w[i]);
        q[i] += h;
        q[i + 1] += h;
    }
    return q;
}

void fem_check_model(const FemDynamicModel& m, std::string_view where) {
    if (m.nodes() < 3 || m.elements() + 1 != m.nodes() || m.mass.size() != m.nodes())
        throw invalid_value(where, "the model needs at least two elements and matching sizes");
}

} // namespace

const char* to_string(MotionComponent component) noexcept {
    switch (component) {
    case MotionComponent::inline_motion:
        return "inline";
    case MotionComponent::transverse:
        return "transverse";
    case MotionComponent::vertical:
        return "vertical";
    }
    return "?";
}

double harmonic_drag_factor(double mean, double amplitude) {
    const double a = std::abs(amplitude);
    const double u = std::abs(mean);
    if (u >= a) return 2.0 * u;
    // (1/(pi a)) int_0^2pi |U + a cos|(U + a cos) cos dtheta = (2/(pi a)) (2 F(phi0) - U a pi),
    // F = U^2 sin + U a (theta + sin cos) + a^2 (sin - sin^3/3), cos(phi0) = -U/a (U >= 0 by
    // symmetry: the factor is even in U).
    const double phi = std::acos(-u / a);
    const double s = std::sin(phi);
    const double c = std::cos(phi);
    const double f = u * u * s + u * a * (phi + s * c) + a * a * (s - s * s * s / 3.0);
    return (2.0 / (std::numbers::pi * a)) * (2.0 * f - u * a * std::numbers::pi);
}

double stochastic_drag_factor(double mean, double sigma) {
    const double u = std::abs(mean);
    if (!(sigma > 0.0)) return 2.0 * u;
    const double r = u / (sigma * std::numbers::sqrt2);
    // 2 E|U + v| = 2 (sigma sqrt(2/pi) exp(-U^2 / (2 sigma^2)) + U erf(U / (sigma sqrt 2))).
    return 2.0 * (sigma * std::sqrt(2.0 / std::numbers::pi) * std::exp(-r * r) + u * std::erf(r));
}

std::vector<FemSegmentProperties>
fem_segment_properties(const line::LineCharacteristic& characteristic,
                       const FemDynamicsOptions& options) {
    fem_check_options(options);
    std::vector<FemSegmentProperties> out;
    for (std::size_t i = 0; i < characteristic.segments.size(); ++i) {
        const auto& s = characteristic.segments[i];
        if (!(s.weight_ratio > 0.0) || !(s.diameter >= 0.0) || !(s.drag_normal >= 0.0) ||
            !(s.drag_longitudinal >= 0.0))
            throw invalid_value("fem_segment_properties(characteristic)",
                                fmt::format("segment {}: WATFAC must be > 0 and DIA, CDN, CDL "
                                            ">= 0 (found {}, {}, {}, {})",
                                            i + 1,
                                            s.weight_ratio,
                                            s.diameter,
                                            s.drag_normal,
                                            s.drag_longitudinal));
        const double air = s.w / s.weight_ratio; // weight in air [N/m]
        FemSegmentProperties p;
        p.mass = air / options.gravity;
        // rho g A_disp = weight in air - weight in water (Archimedes).
        p.added_mass = options.added_mass_coefficient * (air - s.w) / options.gravity;
        p.diameter = s.diameter;
        p.drag_normal = s.drag_normal;
        p.drag_longitudinal = s.drag_longitudinal;
        out.push_back(p);
    }
    return out;
}

std::vector<double> FemDynamicModel::node_mean_tension() const {
    std::vector<double> t(nodes(), 0.0);
    if (tension.empty()) return t;
    t.front() = tension.front();
    for (std::size_t i = 1; i + 1 < nodes(); ++i)
        t[i] = 0.5 * (tension[i - 1] + tension[i]);
    t.back() = fairlead_tension;
    return t;
}

FemDynamicModel build_fem_dynamic_model(const line::FemLineInput& input,
                                        const line::FemStaticSolution& statics,
                                        std::span<const FemSegmentProperties> segments,
                                        const FemDynamicsOptions& options) {
    fem_check_options(options);
    if (!statics.ok())
        throw invalid_value("build_fem_dynamic_model(statics)",
                            "the static solution did not converge: " + statics.message);
    if (!input.model || segments.size() != input.model->segments.size())
        throw invalid_value("build_fem_dynamic_model(segments)",
                            fmt::format("properties for {} segments, the line has {}",
                                        segments.size(),
                                        input.model ? input.model->segments.size() : 0));
    const line::LineModel& model = *input.model;
    // The mesh of the statics: NEL equal bars per segment, a buoy at a segment's lower node.
    std::vector<std::size_t> bar_segment;
    std::vector<double> bar_length;
    std::vector<const line::Buoy*> node_load(1, nullptr);
    for (std::size_t k = 0; k < model.segments.size(); ++k) {
        const auto& s = model.segments[k];
        const int n = std::max(1, s.elements);
        if (s.load) node_load.back() = &*s.load;
        for (int e = 0; e < n; ++e) {
            bar_segment.push_back(k);
            bar_length.push_back(s.length / n);
            node_load.push_back(nullptr);
        }
    }
    const std::size_t ne = bar_segment.size();
    if (statics.nodes.size() != ne + 1 || statics.element_tensions.size() != ne || ne < 2)
        throw invalid_value("build_fem_dynamic_model(statics)",
                            fmt::format("the solution has {} nodes, the model's mesh {} (at "
                                        "least 3 needed)",
                                        statics.nodes.size(),
                                        ne + 1));

    FemDynamicModel m;
    m.anchor_depth = input.ends.anchor_depth;
    for (const auto& node : statics.nodes) {
        m.positions.push_back(node.position);
        m.arc.push_back(node.arc_length);
        m.node_segment.push_back(node.segment);
    }
    const std::size_t nn = ne + 1;
    m.mass.assign(nn, Mat3::Zero());
    m.support.assign(nn, Mat3::Zero());
    m.point_drag.assign(nn, Vec3::Zero());
    m.node_mean_velocity.assign(nn, Vec3::Zero());
    for (std::size_t e = 0; e < ne; ++e) {
        const auto& seg = model.segments[bar_segment[e]];
        const FemSegmentProperties& p = segments[bar_segment[e]];
        const Vec3 d = m.positions[e + 1] - m.positions[e];
        const double l = d.norm();
        const Vec3 t = d / l;
        const double T = statics.element_tensions[e];
        const double ka = seg.elasticity.tangent_stiffness(T) / bar_length[e];
        const Mat3 tt = t * t.transpose();
        m.tension.push_back(T);
        m.axial_stiffness.push_back(ka);
        m.frame.push_back(fem_element_frame(t));
        m.stiffness.push_back(ka * tt + (T / l) * (Mat3::Identity() - tt));
        const double q = 0.5 * options.water_density * p.diameter * l;
        m.drag.emplace_back(q * p.drag_longitudinal, q * p.drag_normal, q * p.drag_normal);
        const Mat3 half = 0.5 * bar_length[e] *
                          (p.mass * Mat3::Identity() + p.added_mass * (Mat3::Identity() - tt));
        m.mass[e] += half;
        m.mass[e + 1] += half;
    }
    for (std::size_t i = 1; i + 1 < nn; ++i) {
        const Vec3& r = m.positions[i];
        if (const line::Buoy* b = node_load[i]) {
            const double depth = input.ends.anchor_depth - r.z();
            m.support[i](2, 2) -= b->force_slope_at(depth);
            m.mass[i] += b->mass * Vec3(1.0 + b->added_mass_horizontal,
                                        1.0 + b->added_mass_horizontal,
                                        1.0 + b->added_mass_vertical)
                                       .asDiagonal();
            m.point_drag[i] = Vec3(b->drag_horizontal, b->drag_horizontal, b->drag_vertical);
        }
        if (const double k = statics.nodes[i].seabed_support; k > 0.0) {
            // The support the statics' tangent held the node with.
            m.support[i](2, 2) += k;
            m.support[i](2, 0) -= k * std::tan(model.seabed_slope);
        }
    }
    if (input.current)
        for (std::size_t i = 0; i < nn; ++i)
            m.node_mean_velocity[i] = input.current(input.ends.anchor_depth - m.positions[i].z());
    m.fairlead_force = statics.fairlead_force;
    m.fairlead_tension = statics.fairlead_tension;
    if (!(m.fairlead_tension > 0.0))
        throw invalid_value("build_fem_dynamic_model(statics)",
                            "the line carries no tension at its fairlead");
    m.top_tangent = -m.fairlead_force / m.fairlead_tension;
    Vec3 inline_axis(m.positions.back().x(), m.positions.back().y(), 0.0);
    if (inline_axis.norm() > 0.0)
        inline_axis.normalize();
    else
        inline_axis = Vec3::UnitX();
    m.motion_axes.col(0) = inline_axis;
    m.motion_axes.col(1) = Vec3::UnitZ().cross(inline_axis);
    m.motion_axes.col(2) = Vec3::UnitZ();
    return m;
}

std::vector<double> fem_natural_frequencies(const FemDynamicModel& model) {
    fem_check_model(model, "fem_natural_frequencies(model)");
    const auto free = static_cast<Eigen::Index>(model.nodes() - 2);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3 * free, 3 * free);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * free, 3 * free);
    for (Eigen::Index j = 0; j < free; ++j) {
        const auto i = static_cast<std::size_t>(j + 1);
        M.block<3, 3>(3 * j, 3 * j) = model.mass[i];
        K.block<3, 3>(3 * j, 3 * j) =
            model.stiffness[i - 1] + model.stiffness[i] + model.support[i];
        if (j + 1 < free) {
            K.block<3, 3>(3 * j, 3 * j + 3) = -model.stiffness[i];
            K.block<3, 3>(3 * j + 3, 3 * j) = -model.stiffness[i];
        }
    }
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(Ks, M);
    std::vector<double> w;
    for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k)
        w.push_back(std::sqrt(std::max(0.0, solver.eigenvalues()[k])));
    std::sort(w.begin(), w.end());
    return w;
}

FemHarmonicResponse fem_harmonic_response(const FemDynamicModel& model,
                                          double omega,
                                          const Vec3c& amplitude,
                                          const FemDynamicsOptions& options,
                                          const WaveKinematics& waves) {
    fem_check_options(options);
    fem_check_model(model, "fem_harmonic_response(model)");
    require_positive(omega, "fem_harmonic_response(omega)");
    FemHarmonicResponse out;
    out.omega = omega;
    std::vector<Vec3c> u;
    fem_wave_velocity(model, waves, omega, options.gravity, u);
    // Start as if every node moved with the fairlead (or the waves' surface velocity).
    const double start = omega * std::max(amplitude.norm(), waves.enabled ? 1.0 : 0.0);
    FemLinearDrag drag =
        fem_coefficients(model, fem_uniform_measure(model, start), harmonic_drag_factor);
    FemFrequencySolver solver(model);
    FemRelaxation relaxation;
    std::string failure;
    for (int it = 1; it <= options.max_iterations; ++it) {
        out.iterations = it;
        const auto damping = fem_damping_matrices(model, drag);
        if (!solver.solve(omega, damping, amplitude, u, options.singular_pivot, failure)) {
            out.status = SolveStatus::numerical_failure;
            out.message = fmt::format(
                "finite-element line dynamics (harmonic, omega {:.4g} rad/s): {}", omega, failure);
            return out;
        }
        FemVelocityMeasure v(model.elements());
        fem_accumulate(model, omega, solver.displacement(), u, 1.0, v);
        const FemLinearDrag next = fem_coefficients(model, v, harmonic_drag_factor);
        out.residual = relaxation.step(drag, next);
        if (out.residual <= options.tolerance) {
            out.displacement = solver.displacement();
            fem_tensions(model, out.displacement, out.element_tension, out.node_tension);
            out.status = SolveStatus::converged;
            out.message = fmt::format("finite-element line dynamics (harmonic, omega {:.4g} "
                                      "rad/s): {} iterations, largest coefficient change {:.3g}",
                                      omega,
                                      it,
                                      out.residual);
            return out;
        }
    }
    out.status = SolveStatus::max_iterations;
    out.message = fmt::format("finite-element line dynamics (harmonic drag linearisation, omega "
                              "{:.4g} rad/s): no fixed point in {} iterations (largest "
                              "coefficient change {:.3g} of the largest, tolerance {:.3g})",
                              omega,
                              options.max_iterations,
                              out.residual,
                              options.tolerance);
    return out;
}

FemTransferFunctions fem_transfer_functions(const FemDynamicModel& model,
                                            std::span<const double> omega,
                                            double amplitude,
                                            const FemDynamicsOptions& options) {
    require_positive(amplitude, "fem_transfer_functions(amplitude)");
    for (const double w : omega)
        require_positive(w, "fem_transfer_functions(omega)");
    FemTransferFunctions out;
    out.omega.assign(omega.begin(), omega.end());
    out.amplitude = amplitude;
    out.status = SolveStatus::converged;
    const auto along = [&](const Vec3& direction, double w, Complex& fairlead, Complex& anchor) {
        const auto r =
            fem_harmonic_response(model, w, (amplitude * direction).cast<Complex>(), options);
        out.iterations = std::max(out.iterations, r.iterations);
        out.residual = std::max(out.residual, r.residual);
        if (!r.ok()) {
            out.status = r.status;
            out.message = r.message;
            return false;
        }
        fairlead = r.fairlead() / amplitude;
        anchor = r.anchor() / amplitude;
        return true;
    };
    for (int c = 0; c < 3; ++c) {
        out.fairlead[c].resize(omega.size());
        out.anchor[c].resize(omega.size());
    }
    out.top_tangent.resize(omega.size());
    for (std::size_t k = 0; k < omega.size(); ++k) {
        for (int c = 0; c < 3; ++c)
            if (!along(model.motion_axes.col(c), omega[k], out.fairlead[c][k], out.anchor[c][k]))
                return out;
        Complex unused;
        if (!along(model.top_tangent, omega[k], out.top_tangent[k], unused)) return out;
    }
    out.message = fmt::format("finite-element line dynamics: transfer functions at {} "
                              "frequencies, at most {} linearisation iterations",
                              omega.size(),
                              out.iterations);
    return out;
}

LineTransferTable fem_transfer_table(const FemDynamicModel& model,
                                     const FemTransferFunctions& transfer,
                                     const std::string& title) {
    if (!transfer.ok() || transfer.omega.empty() ||
        transfer.omega.size() > transfer_limits::max_frequencies)
        throw invalid_value("fem_transfer_table(transfer)",
                            fmt::format("needs a converged result at 1 to {} frequencies "
                                        "(found {}, {})",
                                        transfer_limits::max_frequencies,
                                        transfer.omega.size(),
                                        transfer.message));
    LineTransferTable t;
    t.title = title;
    t.tension = {model.fairlead_tension};
    t.deviation = {transfer.amplitude / std::numbers::sqrt2};
    t.depth = {model.anchor_depth};
    t.omega = transfer.omega;
    for (const Complex h : transfer.top_tangent)
        t.moduli.push_back(std::abs(h));
    validate(t);
    return t;
}

FemSpectralResponse fem_spectral_response(const FemDynamicModel& model,
                                          const FemSpectralExcitation& excitation,
                                          const FemDynamicsOptions& options,
                                          double spectrum_scale) {
    return fem_spectral_response(
        model, std::span<const FemSpectralExcitation>(&excitation, 1), options, spectrum_scale);
}

FemSpectralResponse fem_spectral_response(const FemDynamicModel& model,
                                          std::span<const FemSpectralExcitation> components,
                                          const FemDynamicsOptions& options,
                                          double spectrum_scale) {
    fem_check_options(options);
    fem_check_model(model, "fem_spectral_response(model)");
    constexpr std::string_view where = "fem_spectral_response(excitation)";
    if (components.empty()) throw invalid_value(where, "needs at least one wave component");
    if (!(spectrum_scale >= 0.0) || !std::isfinite(spectrum_scale))
        throw invalid_value("fem_spectral_response(spectrum_scale)", "must be finite and >= 0");
    // Every component's frequencies one after the other: frequency, trapezoid weight times
    // spectrum, fairlead RAO, wave velocities.
    std::vector<double> w;
    std::vector<double> s;
    std::vector<double> spectrum; // the scaled spectrum's value [m^2 s/rad]
    std::vector<const Vec3c*> rao;
    std::vector<std::vector<Vec3c>> u;
    for (const FemSpectralExcitation& excitation : components) {
        const auto& wc = excitation.omega;
        if (wc.size() < 2 || excitation.wave_spectrum.size() != wc.size() ||
            excitation.fairlead_rao.size() != wc.size())
            throw invalid_value(where,
                                fmt::format("needs at least 2 frequencies and a spectrum and RAO "
                                            "of the same size (found {}, {}, {})",
                                            wc.size(),
                                            excitation.wave_spectrum.size(),
                                            excitation.fairlead_rao.size()));
        for (std::size_t k = 0; k < wc.size(); ++k) {
            if (!(wc[k] > 0.0) || !std::isfinite(wc[k]) || (k > 0 && !(wc[k] > wc[k - 1])))
                throw invalid_value(where, "the frequencies must be positive and increasing");
            if (!(excitation.wave_spectrum[k] >= 0.0) ||
                !std::isfinite(excitation.wave_spectrum[k]))
                throw invalid_value(where, "the spectrum must be finite and >= 0");
        }
        const std::vector<double> q = fem_trapezoid_weights(wc);
        for (std::size_t k = 0; k < wc.size(); ++k) {
            w.push_back(wc[k]);
            spectrum.push_back(spectrum_scale * excitation.wave_spectrum[k]);
            s.push_back(spectrum.back() * q[k]);
            rao.push_back(&excitation.fairlead_rao[k]);
            fem_wave_velocity(model, excitation.waves, wc[k], options.gravity, u.emplace_back());
        }
    }
    // Start as if every node moved with the fairlead's (or the surface particle's) velocity.
    double fairlead_velocity = 0.0;
    {
        std::size_t k = 0;
        for (const FemSpectralExcitation& excitation : components)
            for (std::size_t m = 0; m < excitation.omega.size(); ++m, ++k) {
                const double surface = excitation.waves.enabled ? w[k] : 0.0;
                fairlead_velocity +=
                    s[k] * w[k] * w[k] * rao[k]->squaredNorm() + s[k] * surface * surface;
            }
    }
    FemLinearDrag drag = fem_coefficients(
        model, fem_uniform_measure(model, std::sqrt(fairlead_velocity)), stochastic_drag_factor);
    FemFrequencySolver solver(model);
    FemSpectralResponse out;
    const std::size_t nn = model.nodes();
    std::vector<std::vector<Vec3c>> displacement(w.size());
    std::string failure;
    // The fixed point of the coefficients over the frequencies `lines` with the weights
    // `weight` (spectrum times trapezoid weight): false at a singular solve or without
    // convergence (out's status and message set).
    const auto iterate = [&](const std::vector<std::size_t>& lines,
                             const std::vector<double>& weight,
                             std::string_view stage) {
        FemRelaxation relaxation;
        for (int it = 1; it <= options.max_iterations; ++it) {
            out.iterations = it;
            const auto damping = fem_damping_matrices(model, drag);
            FemVelocityMeasure v(model.elements());
            for (std::size_t n = 0; n < lines.size(); ++n) {
                const std::size_t k = lines[n];
                if (!solver.solve(w[k], damping, *rao[k], u[k], options.singular_pivot, failure)) {
                    out.status = SolveStatus::numerical_failure;
                    out.message = fmt::format("finite-element line dynamics (spectral{}, omega "
                                              "{:.4g} rad/s, iteration {}): {}",
                                              stage,
                                              w[k],
                                              it,
                                              failure);
                    return false;
                }
                fem_accumulate(model, w[k], solver.displacement(), u[k], weight[n], v);
                displacement[k] = solver.displacement();
            }
            const FemLinearDrag next = fem_coefficients(model, v, stochastic_drag_factor);
            out.residual = relaxation.step(drag, next);
            if (out.residual <= options.tolerance) {
                // The last pass solved with coefficients the fixed point accepted.
                return true;
            }
        }
        out.status = SolveStatus::max_iterations;
        out.message = fmt::format("finite-element line dynamics (stochastic drag "
                                  "linearisation{}): no fixed point in {} iterations (largest "
                                  "coefficient change {:.3g} of the largest, tolerance {:.3g})",
                                  stage,
                                  options.max_iterations,
                                  out.residual,
                                  options.tolerance);
        return false;
    };
    // A fine grid first finds the fixed point on every fem_coarse_step-th frequency of each
    // component (its own trapezoid weights): the fine grid's iterations then start close to
    // theirs and take a few steps only. The answer is the fine grid's fixed point either way.
    int coarse_iterations = 0;
    {
        std::vector<std::size_t> coarse;
        std::vector<double> coarse_weight;
        std::size_t first = 0;
        for (const FemSpectralExcitation& excitation : components) {
            const std::size_t n = excitation.omega.size();
            std::vector<std::size_t> picked;
            for (std::size_t k = 0; k < n; k += fem_coarse_step)
                picked.push_back(k);
            if (picked.back() != n - 1) picked.push_back(n - 1);
            std::vector<double> wc;
            for (const std::size_t k : picked)
                wc.push_back(excitation.omega[k]);
            const std::vector<double> q = fem_trapezoid_weights(wc);
            for (std::size_t m = 0; m < picked.size(); ++m) {
                coarse.push_back(first + picked[m]);
                coarse_weight.push_back(spectrum[first + picked[m]] * q[m]);
            }
            first += n;
        }
        if (w.size() >= fem_coarse_min_frequencies) {
            if (!iterate(coarse, coarse_weight, ", coarse grid")) return out;
            coarse_iterations = out.iterations;
        }
    }
    std::vector<std::size_t> all(w.size());
    for (std::size_t k = 0; k < w.size(); ++k)
        all[k] = k;
    if (!iterate(all, s, "")) return out;
    std::vector<Complex> element, node;
    out.tension_std.assign(nn, 0.0);
    out.tension_rate_std.assign(nn, 0.0);
    out.fairlead_rao.assign(w.size(), 0.0);
    if (options.tension_density) out.tension_density.assign(nn, std::vector<double>(w.size(), 0.0));
    for (std::size_t k = 0; k < w.size(); ++k) {
        fem_tensions(model, displacement[k], element, node);
        for (std::size_t i = 0; i < nn; ++i) {
            const double a2 = std::norm(node[i]) * s[k];
            out.tension_std[i] += a2;
            out.tension_rate_std[i] += w[k] * w[k] * a2;
            if (options.tension_density)
                out.tension_density[i][k] = std::norm(node[i]) * spectrum[k];
        }
        out.fairlead_rao[k] = std::abs(node.back());
    }
    for (std::size_t i = 0; i < nn; ++i) {
        out.tension_std[i] = std::sqrt(out.tension_std[i]);
        out.tension_rate_std[i] = std::sqrt(out.tension_rate_std[i]);
    }
    out.status = SolveStatus::converged;
    out.message = fmt::format("finite-element line dynamics (spectral): {} frequencies, "
                              "{} iterations ({} before on a coarse grid), largest coefficient "
                              "change {:.3g}",
                              w.size(),
                              out.iterations,
                              coarse_iterations,
                              out.residual);
    return out;
}

} // namespace hawser::linedyn
