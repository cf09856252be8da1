#include "hawser/linedyn/sam.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::linedyn {

namespace {

double cube(double x) {
    return x * x * x;
}

using line::LineEnds;
using line::LineSolution;
using line::ProfilePoint;
using Profile = std::vector<ProfilePoint>;

/// E[u'^2 |u'|] / E[u'^2] = sqrt(8/pi) sigma_u' for a Gaussian u': the stochastic linearisation
/// of c_Q u'|u'| is c* u' with c* = sqrt(8/pi) c_Q sigma_u' (line-dynamics.md, "SAM").
const double linearisation_factor = std::sqrt(8.0 / std::numbers::pi);

void check_options(const SamOptions& o) {
    require_positive(o.water_density, "SamOptions::water_density");
    require_positive(o.gravity, "SamOptions::gravity");
    require_positive(o.secant_factor, "SamOptions::secant_factor");
    require_positive(o.min_offset, "SamOptions::min_offset");
    require_positive(o.max_element_length, "SamOptions::max_element_length");
    require_positive(o.max_stiffness_ratio, "SamOptions::max_stiffness_ratio");
    require_positive(o.velocity_tolerance, "SamOptions::velocity_tolerance");
    require_positive(o.initial_velocity_ratio, "SamOptions::initial_velocity_ratio");
    require_non_negative(o.added_mass_coefficient, "SamOptions::added_mass_coefficient");
    if (o.min_profile_elements < 1)
        throw invalid_value("SamOptions::min_profile_elements",
                            fmt::format("must be >= 1, found {}", o.min_profile_elements));
    if (o.max_iterations < 1)
        throw invalid_value("SamOptions::max_iterations",
                            fmt::format("must be >= 1, found {}", o.max_iterations));
}

/// Per unit unstretched length of one segment: what the mode-shape integrals weigh.
struct Section {
    double mass = 0.0;              ///< m = w / (g WATFAC) [kg/m]
    double added_mass = 0.0;        ///< normal added mass C_a rho A_disp [kg/m]
    double normal_drag = 0.0;       ///< 1/2 rho DIA CDN [N s^2/m^3]
    double longitudinal_drag = 0.0; ///< 1/2 rho DIA CDL [N s^2/m^3]
};

Section section_of(const line::Segment& s, const SamOptions& o) {
    Section sec;
    const double weight_in_air = s.w / s.weight_ratio; // [N/m]
    sec.mass = weight_in_air / o.gravity;
    // rho g A_disp = weight in air - weight in water (Archimedes), so C_a rho A_disp.
    sec.added_mass = o.added_mass_coefficient * (weight_in_air - s.w) / o.gravity;
    sec.normal_drag = 0.5 * o.water_density * s.diameter * s.drag_normal;
    sec.longitudinal_drag = 0.5 * o.water_density * s.diameter * s.drag_longitudinal;
    return sec;
}

void check_model(const line::LineCharacteristic& c, const line::LineModel& model) {
    if (model.segments.size() != c.segments.size())
        throw invalid_value("sam(model)",
                            fmt::format("the line model has {} segments, the characteristic {}",
                                        model.segments.size(),
                                        c.segments.size()));
    for (std::size_t i = 0; i < c.segments.size(); ++i) {
        const auto& s = c.segments[i];
        if (!(s.weight_ratio > 0.0) || !(s.diameter >= 0.0) || !(s.drag_normal >= 0.0) ||
            !(s.drag_longitudinal >= 0.0))
            throw invalid_value("sam(characteristic)",
                                fmt::format("segment {}: WATFAC must be > 0 and DIA, CDN, CDL "
                                            ">= 0 (found {}, {}, {}, {})",
                                            i + 1,
                                            s.weight_ratio,
                                            s.diameter,
                                            s.drag_normal,
                                            s.drag_longitudinal));
    }
}

/// The model with profiles fine enough for the mode shape (the solution does not depend on it).
line::LineModel refined(const line::LineModel& model, const SamOptions& o) {
    line::LineModel m = model;
    for (auto& s : m.segments) {
        const auto by_length = static_cast<int>(std::ceil(s.length / o.max_element_length));
        s.elements = std::max({s.elements, o.min_profile_elements, by_length});
    }
    return m;
}

/// Ends with the fairlead moved by `d` along t (x towards the fairlead, z up).
LineEnds moved(const LineEnds& base, const Vec2& t, double d) {
    LineEnds e = base;
    e.horizontal_distance += d * t.x();
    e.fairlead_depth -= d * t.y();
    return e;
}

Vec2 position(const ProfilePoint& p) {
    return {p.x, -p.depth};
}

/// Index of the profile element holding unstretched arc length `arc`, searched from `cursor`
/// (the arcs asked for increase, so the search moves forward only).
std::size_t element_at(const Profile& profile, double arc, std::size_t cursor) {
    while (cursor + 2 < profile.size() && profile[cursor + 1].arc_length < arc)
        ++cursor;
    return cursor;
}

double fraction_in(const ProfilePoint& a, const ProfilePoint& b, double arc) {
    const double span = b.arc_length - a.arc_length;
    return span > 0.0 ? std::clamp((arc - a.arc_length) / span, 0.0, 1.0) : 0.0;
}

/// The mode shape at the base profile's points: the displacement per unit top motion of the
/// material point at the same unstretched arc length, (P+(s) - P-(s)) / (2 delta).
std::vector<Vec2>
mode_shape(const Profile& base, const Profile& plus, const Profile& minus, double delta) {
    std::vector<Vec2> phi(base.size());
    std::size_t ip = 0;
    std::size_t im = 0;
    for (std::size_t i = 0; i < base.size(); ++i) {
        const double s = base[i].arc_length;
        ip = element_at(plus, s, ip);
        im = element_at(minus, s, im);
        const double fp = fraction_in(plus[ip], plus[ip + 1], s);
        const double fm = fraction_in(minus[im], minus[im + 1], s);
        const Vec2 p = position(plus[ip]) + fp * (position(plus[ip + 1]) - position(plus[ip]));
        const Vec2 m = position(minus[im]) + fm * (position(minus[im + 1]) - position(minus[im]));
        phi[i] = (p - m) / (2.0 * delta);
    }
    return phi;
}

/// Segment (0-based) holding unstretched arc length `arc`.
std::size_t segment_at(const line::LineModel& model, double arc) {
    double top = 0.0;
    for (std::size_t i = 0; i + 1 < model.segments.size(); ++i) {
        top += model.segments[i].length;
        if (arc <= top) return i;
    }
    return model.segments.size() - 1;
}

struct ModalIntegrals {
    double mass = 0.0; ///< m* [kg]
    double drag = 0.0; ///< c_Q [N s^2/m^2]
};

/// m* = int (m + m_a) phi_n^2 + m phi_t^2 ds, c_Q = int 1/2 rho DIA (CDN |phi_n|^3 + CDL
/// |phi_t|^3) ds over the unstretched length, by the midpoint rule on each profile element (its
/// chord gives the tangent).
ModalIntegrals modal_integrals(const line::LineModel& model,
                               const std::vector<Section>& sections,
                               const Profile& base,
                               const std::vector<Vec2>& phi) {
    ModalIntegrals out;
    for (std::size_t i = 0; i + 1 < base.size(); ++i) {
        const double ds = base[i + 1].arc_length - base[i].arc_length;
        const Vec2 chord = position(base[i + 1]) - position(base[i]);
        const double chord_length = chord.norm();
        if (!(ds > 0.0) || !(chord_length > 0.0)) continue;
        const Vec2 tau = chord / chord_length;
        const Vec2 p = 0.5 * (phi[i] + phi[i + 1]);
        const double pt = p.dot(tau);
        const double pn = tau.x() * p.y() - tau.y() * p.x();
        const double mid = 0.5 * (base[i].arc_length + base[i + 1].arc_length);
        const Section& sec = sections[segment_at(model, mid)];
        out.mass += ((sec.mass + sec.added_mass) * pn * pn + sec.mass * pt * pt) * ds;
        out.drag +=
            (sec.normal_drag * cube(std::abs(pn)) + sec.longitudinal_drag * cube(std::abs(pt))) *
            ds;
    }
    return out;
}

double tension_at(const Profile& profile, double arc) {
    const std::size_t i = element_at(profile, arc, 0);
    const double f = fraction_in(profile[i], profile[i + 1], arc);
    return profile[i].tension + f * (profile[i + 1].tension - profile[i].tension);
}

/// EA of a segment for WF strain (ISTRAIN): EMOD, or the slope of the curve at `tension`.
double wave_frequency_EA(const line::Segment& s, const line::CatenarySegment& m, double tension) {
    if (s.is_nonlinear() && s.wf_elasticity == line::WaveFrequencyElasticity::tangent)
        return m.elasticity.tangent_stiffness(tension);
    return s.axial_stiffness();
}

/// kE: the suspended unstretched lengths in series, 1/kE = sum l_i / EA_i. The grounded part is
/// held by friction over a WF cycle and left out. The suspended length is taken from the top
/// with the stretched length of the solution (its strain, some 1e-3, is the error made in the
/// touchdown segment).
double elastic_stiffness(const line::LineCharacteristic& c,
                         const line::LineModel& model,
                         const LineSolution& solution,
                         const Profile& profile) {
    const bool all = solution.regime == line::LineRegime::fully_suspended;
    double remaining = all ? std::numeric_limits<double>::infinity() : solution.suspended_length;
    double top = model.total_length();
    double compliance = 0.0; // [m/N]
    for (std::size_t k = model.segments.size(); k-- > 0 && remaining > 0.0;) {
        const double length = model.segments[k].length;
        const double suspended = std::min(length, remaining);
        remaining -= length;
        const double mid = top - 0.5 * suspended;
        top -= length;
        compliance += suspended /
                      wave_frequency_EA(c.segments[k], model.segments[k], tension_at(profile, mid));
    }
    return 1.0 / compliance;
}

/// dT/dx_t of the base solution: t^T K t with K = d(H, V)/d(x, z) and dT = t . d(H, V).
double tangent_stiffness(const LineSolution& s, const Vec2& t) {
    return t.dot(s.stiffness * t);
}

SamCoefficientsResult failed(SolveStatus status, std::string message) {
    SamCoefficientsResult r;
    r.status = status;
    r.message = std::move(message);
    return r;
}

} // namespace

std::optional<std::string> sam_not_applicable(const line::LineCharacteristic& characteristic) {
    if (characteristic.source == line::CharacteristicSource::direct_table)
        return fmt::format("the simplified dynamic model does not apply to a line given by a "
                           "characteristic table (line characteristic {}, LINPTY 1)",
                           characteristic.number);
    for (std::size_t i = 0; i < characteristic.segments.size(); ++i) {
        if (characteristic.segments[i].buoy > 0)
            return fmt::format("the simplified dynamic model does not apply to a line with a "
                               "buoy or clump weight (segment {})",
                               i + 1);
    }
    return std::nullopt;
}

SamCoefficientsResult sam_coefficients(const line::LineCharacteristic& characteristic,
                                       const line::LineModel& model,
                                       const line::LineEnds& base,
                                       double sigma_xt,
                                       const SamOptions& options,
                                       const line::CatenaryOptions& catenary_options) {
    check_options(options);
    if (!(sigma_xt >= 0.0) || !std::isfinite(sigma_xt))
        throw invalid_value("sam_coefficients(sigma_xt)",
                            fmt::format("must be finite and >= 0, found {} m", sigma_xt));
    if (auto why = sam_not_applicable(characteristic))
        return failed(SolveStatus::invalid_input, *why);
    check_model(characteristic, model);

    const line::LineModel fine = refined(model, options);
    const LineSolution at_base = line::solve_line_ends(fine, base, catenary_options);
    if (!at_base.ok())
        return failed(at_base.status, "line at the WF base position: " + at_base.message);
    const Vec2 start{at_base.fairlead_horizontal, at_base.fairlead_vertical};
    const Vec2 t = start / at_base.fairlead_tension;
    const double delta = std::max(options.secant_factor * sigma_xt, options.min_offset);
    const LineEnds ends_plus = moved(base, t, delta);
    const LineEnds ends_minus = moved(base, t, -delta);
    const LineSolution plus = line::solve_line_ends(fine, ends_plus, catenary_options, start);
    const LineSolution minus = line::solve_line_ends(fine, ends_minus, catenary_options, start);
    for (const auto* s : {&plus, &minus}) {
        if (!s->ok())
            return failed(s->status,
                          fmt::format("line at the WF base position {} {:.4g} m along the top "
                                      "tangent: {}",
                                      s == &plus ? "+" : "-",
                                      delta,
                                      s->message));
    }

    const Profile p0 = line::line_profile(fine, base, at_base);
    const Profile pp = line::line_profile(fine, ends_plus, plus);
    const Profile pm = line::line_profile(fine, ends_minus, minus);
    HAWSER_ASSERT(p0.size() >= 2 && pp.size() >= 2 && pm.size() >= 2,
                  "a converged line has a profile of two points or more");
    std::vector<Section> sections;
    for (const auto& s : characteristic.segments)
        sections.push_back(section_of(s, options));
    const ModalIntegrals modal = modal_integrals(fine, sections, p0, mode_shape(p0, pp, pm, delta));

    SamCoefficientsResult r;
    SamCoefficients& c = r.coefficients;
    c.mass = modal.mass;
    c.drag = modal.drag;
    c.tangent = t;
    c.top_tension = at_base.fairlead_tension;
    c.offset = delta;
    c.elastic_stiffness = elastic_stiffness(characteristic, fine, at_base, p0);
    c.quasi_static_stiffness = sigma_xt > 0.0
                                   ? (plus.fairlead_tension - minus.fairlead_tension) / (2 * delta)
                                   : tangent_stiffness(at_base, t);
    if (!(c.quasi_static_stiffness > 0.0) || !(c.elastic_stiffness > 0.0) ||
        !std::isfinite(c.mass + c.drag + c.elastic_stiffness + c.quasi_static_stiffness))
        return failed(SolveStatus::numerical_failure,
                      fmt::format("SAM coefficients not usable: k_qs {:.6g} N/m, kE {:.6g} N/m, "
                                  "m* {:.6g} kg, c_Q {:.6g} N s^2/m^2",
                                  c.quasi_static_stiffness,
                                  c.elastic_stiffness,
                                  c.mass,
                                  c.drag));
    // kG in series with kE gives k_qs exactly: 1/kG = 1/k_qs - 1/kE, limited when k_qs >= kE.
    const double geometric_compliance = 1.0 / c.quasi_static_stiffness - 1.0 / c.elastic_stiffness;
    const double largest = options.max_stiffness_ratio * c.elastic_stiffness;
    c.stiffness_limited = !(geometric_compliance * largest > 1.0);
    c.geometric_stiffness = c.stiffness_limited ? largest : 1.0 / geometric_compliance;
    r.status = SolveStatus::converged;
    r.message = fmt::format("m* {:.6g} kg, c_Q {:.6g} N s^2/m^2, kG {:.6g} N/m{}, kE {:.6g} N/m",
                            c.mass,
                            c.drag,
                            c.geometric_stiffness,
                            c.stiffness_limited ? " (limited)" : "",
                            c.elastic_stiffness);
    return r;
}

std::complex<double> sam_tension_transfer(const SamCoefficients& c, double omega) {
    const std::complex<double> d{
        c.geometric_stiffness + c.elastic_stiffness - omega * omega * c.mass, omega * c.damping};
    return c.elastic_stiffness * (d - c.elastic_stiffness) / d;
}

namespace {

struct Grid {
    std::span<const double> omega;
    std::span<const double> spectrum;

    /// int f(omega_i) S_i domega, trapezoidal.
    template <typename F> double integral(F&& f) const {
        double sum = 0.0;
        double previous = f(omega[0]) * spectrum[0];
        for (std::size_t i = 1; i < omega.size(); ++i) {
            const double current = f(omega[i]) * spectrum[i];
            sum += 0.5 * (previous + current) * (omega[i] - omega[i - 1]);
            previous = current;
        }
        return sum;
    }
};

void check_grid(const Grid& g) {
    if (g.omega.size() != g.spectrum.size())
        throw invalid_value("sam_dynamic_tension(tangential_motion_spectrum)",
                            fmt::format("{} spectrum values for {} frequencies",
                                        g.spectrum.size(),
                                        g.omega.size()));
    if (g.omega.size() < 2)
        throw invalid_value("sam_dynamic_tension(omega)",
                            fmt::format("needs 2 frequencies or more, found {}", g.omega.size()));
    for (std::size_t i = 0; i < g.omega.size(); ++i) {
        if (!(g.omega[i] >= 0.0) || !std::isfinite(g.omega[i]) ||
            (i > 0 && !(g.omega[i] > g.omega[i - 1])))
            throw invalid_value("sam_dynamic_tension(omega)",
                                fmt::format("frequencies must be finite, >= 0 and increase; "
                                            "omega[{}] = {} rad/s",
                                            i,
                                            g.omega[i]));
        if (!(g.spectrum[i] >= 0.0) || !std::isfinite(g.spectrum[i]))
            throw invalid_value("sam_dynamic_tension(tangential_motion_spectrum)",
                                fmt::format("values must be finite and >= 0; S[{}] = {} m^2 s/rad",
                                            i,
                                            g.spectrum[i]));
    }
}

/// |H_u(omega)|^2 = kE^2 / |kG + kE - omega^2 m* + j omega c*|^2.
double displacement_gain_squared(const SamCoefficients& c, double omega) {
    const double re = c.geometric_stiffness + c.elastic_stiffness - omega * omega * c.mass;
    const double im = omega * c.damping;
    return c.elastic_stiffness * c.elastic_stiffness / (re * re + im * im);
}

struct FixedPoint {
    double velocity = 0.0; ///< sigma_u' at which c* was taken [m/s]
    int iterations = 0;
    double residual = 0.0;
    SolveStatus status = SolveStatus::converged;
};

/// sigma = g(sigma), g(sigma) = sqrt(int omega^2 |H_u|^2 S) with c* = sqrt(8/pi) c_Q sigma.
/// In y = ln sigma, f(y) = ln g(e^y) - y decreases with slope in [-2, -1] (more damping, less
/// velocity; at most g ~ 1/sigma when drag alone limits the motion): a secant step kept inside
/// the bracket of the root (bisection otherwise) converges in a few evaluations. The first step
/// is the geometric mean sqrt(sigma g), exact for the slope -2.
FixedPoint solve_velocity(SamCoefficients c, const Grid& grid, double start, const SamOptions& o) {
    FixedPoint fp;
    const auto f = [&](double y) {
        c.damping = linearisation_factor * c.drag * std::exp(y);
        const double g2 =
            grid.integral([&](double w) { return w * w * displacement_gain_squared(c, w); });
        return 0.5 * std::log(g2) - y;
    };
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    double y = std::log(start);
    double y_old = 0.0;
    double f_old = 0.0;
    for (fp.iterations = 1; fp.iterations <= o.max_iterations; ++fp.iterations) {
        const double fy = f(y);
        fp.velocity = std::exp(y);
        fp.residual = std::abs(std::expm1(fy));
        if (!std::isfinite(fy)) {
            fp.status = SolveStatus::numerical_failure;
            return fp;
        }
        if (fp.residual <= o.velocity_tolerance || c.drag == 0.0) return fp;
        (fy > 0.0 ? lo : hi) = y;
        double next =
            fp.iterations == 1 || fy == f_old ? y + 0.5 * fy : y - fy * (y - y_old) / (fy - f_old);
        if (!(next > lo && next < hi))
            next = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : y + 0.5 * fy;
        y_old = y;
        f_old = fy;
        y = next;
    }
    fp.iterations = o.max_iterations;
    fp.status = SolveStatus::max_iterations;
    return fp;
}

} // namespace

SamResult sam_dynamic_tension(const line::LineCharacteristic& characteristic,
                              const line::LineModel& model,
                              const line::LineEnds& base,
                              std::span<const double> omega,
                              std::span<const double> tangential_motion_spectrum,
                              const SamOptions& options,
                              const line::CatenaryOptions& catenary_options) {
    const Grid grid{omega, tangential_motion_spectrum};
    check_grid(grid);
    SamResult r;
    r.sigma_xt = std::sqrt(grid.integral([](double) { return 1.0; }));
    r.sigma_xt_dot = std::sqrt(grid.integral([](double w) { return w * w; }));
    const SamCoefficientsResult coefficients =
        sam_coefficients(characteristic, model, base, r.sigma_xt, options, catenary_options);
    r.coefficients = coefficients.coefficients;
    if (!coefficients.ok()) {
        r.status = coefficients.status;
        r.message = coefficients.message;
        return r;
    }
    SamCoefficients& c = r.coefficients;
    if (r.sigma_xt_dot > 0.0) {
        const FixedPoint fp =
            solve_velocity(c, grid, options.initial_velocity_ratio * r.sigma_xt_dot, options);
        r.iterations = fp.iterations;
        r.residual = fp.residual;
        r.status = fp.status;
        c.damping = linearisation_factor * c.drag * fp.velocity;
        if (fp.status != SolveStatus::converged) {
            r.message = fmt::format("the linearised damping did not converge in {} iterations: "
                                    "sigma_u' {:.6g} m/s, relative residual {:.3g}",
                                    fp.iterations,
                                    fp.velocity,
                                    fp.residual);
            return r;
        }
    }
    r.status = SolveStatus::converged;
    const auto gain = [&](double w) { return displacement_gain_squared(c, w); };
    const auto tension = [&](double w) { return std::norm(sam_tension_transfer(c, w)); };
    r.sigma_u = std::sqrt(grid.integral(gain));
    r.sigma_u_dot = std::sqrt(grid.integral([&](double w) { return w * w * gain(w); }));
    r.sigma_td = std::sqrt(grid.integral(tension));
    r.sigma_td_dot = std::sqrt(grid.integral([&](double w) { return w * w * tension(w); }));
    r.tension_rao.reserve(omega.size());
    for (const double w : omega)
        r.tension_rao.push_back(std::abs(sam_tension_transfer(c, w)));
    r.message = fmt::format("{}; c* {:.6g} N s/m after {} iterations (residual {:.3g}); "
                            "sigma_TD {:.6g} N",
                            coefficients.message,
                            c.damping,
                            r.iterations,
                            r.residual,
                            r.sigma_td);
    return r;
}

} // namespace hawser::linedyn
