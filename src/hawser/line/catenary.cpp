// Multi-segment elastic catenary. The line is integrated from the fairlead down, segment by
// segment, for a trial pair (H, V) of fairlead tension components; the result is the position of
// the anchor relative to the fairlead. Newton on (ln H, V) then lands the anchor where it is.
// Every formula is written once, templated on the number type, and evaluated with Dual<2> where
// the Jacobian is needed. Equations: docs/theory/catenary.md.

#include "hawser/line/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <boost/container/small_vector.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

#include "hawser/core/dual.hpp"
#include "hawser/core/roots.hpp"

namespace hawser::line {

// ------------------------------------------------------------------------------------------------
// Elasticity

Elasticity Elasticity::linear(double EA) {
    Elasticity e;
    e.pieces_.push_back({0.0, 1.0 / EA, 0.0});
    return e;
}

Elasticity Elasticity::from_stress_strain(const std::vector<StressStrainPoint>& points,
                                          double area) {
    if (points.size() < 2)
        throw invalid_value("Elasticity::from_stress_strain(points)",
                            "a stress-strain curve needs two points");
    std::vector<std::pair<double, double>> curve; // (tension, strain)
    if (points.front().stress > 0.0) curve.emplace_back(0.0, 0.0);
    for (const auto& p : points)
        curve.emplace_back(p.stress * area, p.strain);
    Elasticity e;
    for (std::size_t j = 0; j + 1 < curve.size(); ++j) {
        const auto [t0, e0] = curve[j];
        const auto [t1, e1] = curve[j + 1];
        if (!(t1 > t0) || !(e1 > e0))
            throw invalid_value(
                "Elasticity::from_stress_strain(points)",
                fmt::format("stress and strain must increase along the curve (point {})", j + 1));
        const double slope = (e1 - e0) / (t1 - t0);
        e.pieces_.push_back({t0, slope, e0 - slope * t0});
    }
    return e;
}

std::size_t Elasticity::piece_index(double tension) const {
    // The last piece starting at or below the tension (the first for a NaN); a binary search,
    // since a measured curve may have many points.
    if (pieces_.size() == 1 || !(tension >= pieces_[1].tension_start)) return 0;
    const auto after = std::upper_bound(
        pieces_.begin() + 2, pieces_.end(), tension, [](double t, const ElasticPiece& p) {
            return t < p.tension_start;
        });
    return static_cast<std::size_t>(after - pieces_.begin()) - 1;
}

double Elasticity::strain(double tension) const {
    const auto& p = pieces_[piece_index(tension)];
    return p.slope * tension + p.offset;
}

double Elasticity::tension(double strain) const {
    // The last piece whose start is at or below the strain (strain increases with tension).
    std::size_t j = 0;
    while (j + 1 < pieces_.size()) {
        const auto& next = pieces_[j + 1];
        if (strain < next.slope * next.tension_start + next.offset) break;
        ++j;
    }
    const auto& p = pieces_[j];
    return (strain - p.offset) / p.slope;
}

double Elasticity::tangent_stiffness(double tension) const {
    return 1.0 / pieces_[piece_index(tension)].slope;
}

double Elasticity::strain_integral(double tension) const {
    double sum = 0.0;
    for (std::size_t j = 0; j < pieces_.size(); ++j) {
        const auto& p = pieces_[j];
        const double lo = p.tension_start;
        const double hi = j + 1 < pieces_.size() ? pieces_[j + 1].tension_start : tension;
        const double top = std::min(hi, tension);
        if (top <= lo) break;
        sum += 0.5 * p.slope * (top * top - lo * lo) + p.offset * (top - lo);
    }
    return sum;
}

// ------------------------------------------------------------------------------------------------
// Model

double LineModel::total_length() const {
    double sum = 0.0;
    for (const auto& s : segments)
        sum += s.length;
    return sum;
}

LineModel make_line_model(const LineCharacteristic& characteristic, std::span<const Buoy> buoys) {
    LineModel model;
    model.seabed_contact = characteristic.seabed_contact;
    model.seabed_slope = characteristic.seabed_slope;
    model.friction = characteristic.friction;
    for (const auto& s : characteristic.segments) {
        CatenarySegment seg;
        seg.length = s.length;
        seg.w = s.w;
        seg.breaking_strength = s.breaking_strength;
        seg.elements = std::max(1, s.elements);
        try {
            seg.elasticity = s.is_nonlinear() ? Elasticity::from_stress_strain(s.stress_strain,
                                                                               s.effective_area())
                                              : Elasticity::linear(s.axial_stiffness());
        } catch (const InputError& e) {
            throw located(e, s.at, fmt::format("line characteristic {}", characteristic.number));
        }
        if (s.buoy > 0) {
            const auto it = std::find_if(
                buoys.begin(), buoys.end(), [&](const Buoy& b) { return b.number == s.buoy; });
            if (it == buoys.end())
                throw InputError(s.at,
                                 fmt::format("line characteristic {}: buoy {} is not defined",
                                             characteristic.number,
                                             s.buoy));
            seg.load = *it;
        }
        model.segments.push_back(std::move(seg));
    }
    return model;
}

namespace {

using D2 = Dual<2>;

// Relative separation below which divided differences switch to their Taylor series about the
// midpoint; the first neglected term is of order (separation)^4 / 1920 ~ 1e-15.
constexpr double taylor_threshold = 1e-3;
// Weight change along a segment, relative to the tension, below which the segment is treated as
// weightless (constant tension along it).
constexpr double weightless_threshold = 1e-9;

template <class T> T square(const T& x) {
    return x * x;
}

// The divided differences over [b, a] of asinh and of S(x) = sqrt(1 + x^2): the two integrals of
// a catenary piece. They share the square roots, and the asinh difference is one logarithm,
// asinh a - asinh b = log((a + S(a)) / (b + S(b))) for a, b >= 0 (by symmetry otherwise), its
// argument's excess over 1 written without cancellation; close to a = b (a weightless segment)
// the Taylor series.
template <class T> struct Divided {
    T asinh{0.0};
    T hypot{0.0};
};

template <class T> Divided<T> divided_differences(const T& a, const T& b) {
    using std::log;
    using std::log1p;
    using std::sqrt;
    const T sa = sqrt(1.0 + a * a);
    const T sb = sqrt(1.0 + b * b);
    Divided<T> r;
    r.hypot = (a + b) / (sa + sb); // (S(a) - S(b)) / (a - b)
    const T d = a - b;
    const double av = value_of(a);
    const double bv = value_of(b);
    if (std::abs(value_of(d)) < taylor_threshold * (1.0 + std::abs(0.5 * (av + bv)))) {
        const T m = 0.5 * (a + b);
        const T s2 = 1.0 + m * m;
        const T s = sqrt(s2);
        // f(1) = 1/S, f(3) = (2m^2 - 1)/S^5
        r.asinh = 1.0 / s + (2.0 * m * m - 1.0) / (s2 * s2 * s) * (d * d) / 24.0;
    } else if (av >= 0.0 && bv >= 0.0) {
        r.asinh = log1p(d * (1.0 + r.hypot) / (b + sb)) / d;
    } else if (av <= 0.0 && bv <= 0.0) {
        r.asinh = log1p(d * (1.0 - r.hypot) / (sa - a)) / d;
    } else { // opposite signs: the two terms add
        r.asinh = (av > 0.0 ? log((a + sa) * (sb - b)) : -log((sa - a) * (b + sb))) / d;
    }
    return r;
}

// (a S(a) - b S(b)) / (a - b), S(x) = sqrt(1 + x^2), without cancellation: by the difference of
// squares, (a S(a))^2 - (b S(b))^2 = (a^2 - b^2)(1 + a^2 + b^2), when a and b have the same sign;
// directly when they do not, the two terms then adding.
double divided_x_hypot(double a, double b) {
    const double sa = std::sqrt(1.0 + a * a);
    const double sb = std::sqrt(1.0 + b * b);
    if (a == b) return (1.0 + 2.0 * a * a) / sa; // the derivative of x S(x)
    if (a * b > 0.0) return (a + b) * (1.0 + a * a + b * b) / (a * sa + b * sb);
    return (a * sa - b * sb) / (a - b);
}

// The magnitude of the tension (H, V): no over- or underflow at line tensions, and much cheaper
// than std::hypot.
double tension_of(double H, double V) {
    return std::sqrt(H * H + V * V);
}

template <class T> T strain_of(const ElasticPiece& p, const T& tension) {
    return p.slope * tension + p.offset;
}

// Vertical force of a buoy/clump at depth z, with its derivative carried along.
template <class T> T point_force(const Buoy& buoy, const T& z) {
    const double zv = value_of(z);
    return buoy.force_at(zv) + buoy.force_slope_at(zv) * (z - zv);
}

// Horizontal and vertical (upwards) projection of a suspended piece of unstretched length `ell`
// whose upper end carries (H, V_up); weight w per unit length.
template <class T> struct Projection {
    T x{0.0};
    T z{0.0};
    // For the reported arc length, values only: the inextensible part of x (a linear material's
    // arc follows from it, linear_arc()) and, for a non-linear material, the stretched arc.
    double rigid_x = 0.0;
    double arc = 0.0;
};

// `ell` is a plain number for a whole segment: no derivative to carry.
template <class T, class Length>
Projection<T> suspended_projection(
    const Elasticity& elasticity, double w, const T& H, const T& V_up, const Length& ell) {
    using std::sqrt;
    const T V_low = V_up - w * ell;
    const T a_up = V_up / H;
    const T a_low = V_low / H;
    const Divided<T> divided = divided_differences(a_up, a_low);
    Projection<T> p{ell * divided.asinh, ell * divided.hypot};
    p.rigid_x = value_of(p.x);
    const auto pieces = elasticity.pieces();
    if (pieces.size() == 1) {
        const double k = pieces[0].slope;
        p.x += ell * k * H;
        p.z += ell * k * 0.5 * (V_up + V_low);
        return p;
    }
    // Non-linear elasticity: strain = k T + c on each piece, integrated exactly between the values
    // of V at which the tension crosses a breakpoint.
    const double tension_scale = value_of(H) + std::abs(value_of(V_up));
    if (std::abs(w * value_of(ell)) <= weightless_threshold * tension_scale) {
        const T tension = sqrt(H * H + V_up * V_up);
        const auto& piece = pieces[elasticity.piece_index(value_of(tension))];
        p.x += ell * (piece.slope * H + piece.offset * H / tension);
        p.z += ell * (piece.slope * V_up + piece.offset * V_up / tension);
        p.arc = value_of(ell) * (1.0 + piece.slope * value_of(tension) + piece.offset);
        return p;
    }
    const bool rising = value_of(V_up) > value_of(V_low);
    const T v_min = rising ? V_low : V_up;
    const T v_max = rising ? V_up : V_low;
    const double abs_w = std::abs(w);
    const double h = value_of(H);
    // The piece of V from `from` to `to`, on which the tension stays on one piece of the law.
    T from = v_min;
    const auto integrate_to = [&](const T& to) {
        const T length = (to - from) / abs_w;
        const double v_mid = 0.5 * (value_of(from) + value_of(to));
        const auto& piece = pieces[elasticity.piece_index(std::sqrt(h * h + v_mid * v_mid))];
        const T b1 = from / H;
        const T b2 = to / H;
        const Divided<T> cut_divided = divided_differences(b2, b1);
        p.x += length * (piece.slope * H + piece.offset * cut_divided.asinh);
        p.z += length * (piece.slope * 0.5 * (from + to) + piece.offset * cut_divided.hypot);
        // Stretched arc: the strain k T + c integrated exactly, the tension integral as in
        // linear_arc().
        const double mean_tension =
            0.5 * h * (divided_x_hypot(value_of(b2), value_of(b1)) + value_of(cut_divided.asinh));
        p.arc += value_of(length) * (1.0 + piece.slope * mean_tension + piece.offset);
        from = to;
    };
    // The tension crosses breakpoint T_j > H where |V| = sqrt(T_j^2 - H^2). In increasing V
    // these cuts are first the negative ones (T_j falling), then the positive ones (T_j rising):
    // generated in that order, so any number of breakpoints is integrated with no storage.
    const auto cut = [&](std::size_t j) {
        const double tj = pieces[j].tension_start;
        return sqrt(tj * tj - H * H);
    };
    if (value_of(v_min) < 0.0) {
        for (std::size_t j = pieces.size(); j-- > 1 && pieces[j].tension_start > h;) {
            const T vj = -cut(j);
            if (value_of(vj) >= value_of(v_max)) break;
            if (value_of(vj) > value_of(v_min)) integrate_to(vj);
        }
    }
    if (value_of(v_max) > 0.0) {
        for (std::size_t j = 1; j < pieces.size(); ++j) {
            if (pieces[j].tension_start <= h) continue;
            const T vj = cut(j);
            if (value_of(vj) >= value_of(v_max)) break;
            if (value_of(vj) > value_of(v_min)) integrate_to(vj);
        }
    }
    integrate_to(v_max);
    return p;
}

// Elastic stretch of a piece of unstretched length `ell` whose tension varies linearly from t1 to
// t2 (both >= 0): the mean strain is exact on each linear piece of the strain law.
template <class T>
T linear_tension_stretch(const Elasticity& elasticity, const T& ell, const T& t1, const T& t2) {
    const bool increasing = value_of(t2) >= value_of(t1);
    const T lo = increasing ? t1 : t2;
    const T hi = increasing ? t2 : t1;
    const auto pieces = elasticity.pieces();
    const std::size_t j_lo = elasticity.piece_index(value_of(lo));
    const std::size_t j_hi = elasticity.piece_index(value_of(hi));
    if (j_lo == j_hi) return ell * strain_of(pieces[j_lo], 0.5 * (lo + hi));
    T stretch{0.0};
    const T range = hi - lo;
    T from = lo;
    for (std::size_t j = j_lo; j <= j_hi; ++j) {
        const T to = j == j_hi ? hi : T(pieces[j + 1].tension_start);
        stretch += ell * ((to - from) / range) * strain_of(pieces[j], 0.5 * (from + to));
        from = to;
    }
    return stretch;
}

// Stretched arc length of a suspended piece of a linear material (for reporting); `rigid_x` is
// its inextensible horizontal projection (Projection::rigid_x). It stretches by k times the
// tension integral (H^2/w)(G(a) - G(b)), G(x) = (x S(x) + asinh x)/2, a = V/H at the ends, whose
// asinh part is H rigid_x: no transcendental function is left to evaluate
// (docs/theory/catenary.md).
double linear_arc(
    const Elasticity& elasticity, double w, double H, double V_up, double ell, double rigid_x) {
    const double V_low = V_up - w * ell;
    const double tension_integral =
        0.5 * H * (ell * divided_x_hypot(V_up / H, V_low / H) + rigid_x);
    return ell + elasticity.pieces()[0].slope * tension_integral;
}

// Most lines have a handful of segments: keep the per-segment work arrays off the heap.
constexpr std::size_t inline_segments = 8;
template <class T> using SegmentArray = boost::container::small_vector<T, inline_segments>;

// The state of a trial integration, in plain numbers for reporting. A shot records what it
// computes anyway; finish_trace() adds what only a report needs (arc lengths, the tensions of the
// suspended part), once, for the solution.
struct LineTrace {
    SegmentArray<double> V_top;       // virtual V at the top of each segment
    SegmentArray<double> V_bottom;    // virtual V at the lower end of each segment
    SegmentArray<double> node_force;  // point force at each segment's lower end
    SegmentArray<double> joint_above; // tension just above joint i (lower end of segment i)
    SegmentArray<double> joint_below; // tension just below joint i
    SegmentArray<double> segment_max; // largest tension in each segment
    SegmentArray<double> rigid_x;     // Projection::rigid_x of each segment's suspended part
    SegmentArray<double> arc;         // Projection::arc of the same (non-linear materials)
    int touchdown = -1;               // 0-based segment holding the touchdown, -1 = none
    std::size_t first_suspended = 0;  // the lowest segment suspended over its whole length
    double touchdown_suspended = 0.0; // unstretched suspended length of that segment
    double suspended_x = 0.0;
    double suspended_z = 0.0;
    double suspended_arc = 0.0;
    double grounded_length = 0.0;      // stretched
    double grounded_top_tension = 0.0; // at the top of the grounded part, below a resting load
    double anchor_tension = 0.0;
    double anchor_horizontal = 0.0;
    double anchor_vertical = 0.0;

    // Sized for n segments. Every entry a report reads is written by the shot or finish_trace()
    // (the joint arrays from index 1), so a trace used before is not cleared.
    void reset(std::size_t n) {
        if (V_top.size() != n) {
            for (auto* v : {&V_top,
                            &V_bottom,
                            &node_force,
                            &joint_above,
                            &joint_below,
                            &segment_max,
                            &rigid_x,
                            &arc})
                v->assign(n, 0.0);
        }
        touchdown = -1;
        first_suspended = 0;
        touchdown_suspended = suspended_x = suspended_z = suspended_arc = grounded_length = 0.0;
        grounded_top_tension = 0.0;
        anchor_tension = anchor_horizontal = anchor_vertical = 0.0;
    }

    // The stretched arc of segment k's suspended part of unstretched length `ell`.
    double arc_of(const CatenarySegment& seg, std::size_t k, double H, double ell) const {
        return seg.elasticity.is_linear()
                   ? linear_arc(seg.elasticity, seg.w, H, V_top[k], ell, rigid_x[k])
                   : arc[k];
    }
};

// Anchor relative to the fairlead for a trial (H, V) at the fairlead.
template <class T> struct Landing {
    T x{0.0}; // horizontal distance anchor -> fairlead
    T z{0.0}; // vertical span (fairlead above anchor)
};

struct Problem {
    const LineModel* line = nullptr;
    double fairlead_depth = 0.0;
    double anchor_depth = 0.0;
    // Seabed slope functions, computed once per solve.
    double tan_slope = 0.0;
    double sin_slope = 0.0;
    double cos_slope = 1.0;
    // A buoy or clump whose force depends on its depth: joint depths are then needed while
    // integrating down, so every segment's projection is computed in the first pass.
    bool depth_dependent = false;

    Problem(const LineModel* l, double fairlead, double anchor)
        : line(l), fairlead_depth(fairlead), anchor_depth(anchor),
          tan_slope(std::tan(l->seabed_slope)), sin_slope(std::sin(l->seabed_slope)),
          cos_slope(std::cos(l->seabed_slope)), depth_dependent(has_depth_dependent_load(*l)) {}

    static bool has_depth_dependent_load(const LineModel& line) {
        return std::any_of(
            line.segments.begin(), line.segments.end(), [](const CatenarySegment& s) {
                return s.load && s.load->force.size() > 1;
            });
    }
};

template <class T>
Landing<T> shoot(const Problem& problem,
                 const T& H,
                 const T& V_fairlead,
                 const T& fairlead_depth,
                 LineTrace* trace) {
    using std::sqrt;
    const LineModel& line = *problem.line;
    const std::size_t n = line.segments.size();
    if (n == 0) return {}; // refused before any solve (valid_line); keeps the indexing below safe
    const double tan_slope = problem.tan_slope;
    if (trace) trace->reset(n);

    // Pass 1, downwards: virtual V along the whole line (as if nothing touched the seabed) and,
    // when a point force depends on depth, every segment's projection and joint depth.
    SegmentArray<T> V_top(n, T(0.0)), V_bottom(n, T(0.0));
    SegmentArray<Projection<T>> projection(n);
    SegmentArray<T> node_force(n, T(0.0));
    T V = V_fairlead;
    T depth = fairlead_depth;
    for (std::size_t k = n; k-- > 0;) {
        const auto& seg = line.segments[k];
        V_top[k] = V;
        V_bottom[k] = V - seg.w * seg.length;
        if (problem.depth_dependent) {
            projection[k] = suspended_projection(seg.elasticity, seg.w, H, V, seg.length);
            depth = depth + projection[k].z;
            if (line.seabed_contact && value_of(depth) > problem.anchor_depth)
                depth = T(problem.anchor_depth);
        }
        if (k > 0 && seg.load) node_force[k] = point_force(*seg.load, depth);
        if (trace) trace->node_force[k] = value_of(node_force[k]);
        V = V_bottom[k] - node_force[k];
    }

    // Touchdown: the lowest point above which V exceeds the seabed tangent H tan(slope) and below
    // which it never does again (the grounded part always ends at the anchor).
    const T threshold = H * tan_slope;
    int touchdown = -1;
    T suspended_in_touchdown{0.0};
    if (line.seabed_contact && value_of(V_bottom[0]) <= value_of(threshold)) {
        touchdown = static_cast<int>(n); // whole line grounded unless found below
        for (std::size_t k = 0; k < n; ++k) {
            const auto& seg = line.segments[k];
            if (value_of(V_top[k]) > value_of(threshold)) {
                touchdown = static_cast<int>(k);
                suspended_in_touchdown = (V_top[k] - threshold) / seg.w;
                break;
            }
            if (k + 1 < n && value_of(V_bottom[k + 1]) > value_of(threshold)) {
                touchdown = static_cast<int>(k); // at the joint: segment k lies on the seabed
                suspended_in_touchdown = T(0.0);
                break;
            }
        }
    }

    Landing<T> landing;
    const std::size_t first_suspended =
        touchdown < 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(touchdown) + 1, n);
    for (std::size_t k = first_suspended; k < n; ++k) {
        if (!problem.depth_dependent) {
            const auto& seg = line.segments[k];
            projection[k] = suspended_projection(seg.elasticity, seg.w, H, V_top[k], seg.length);
        }
        landing.x += projection[k].x;
        landing.z += projection[k].z;
        if (trace) {
            trace->rigid_x[k] = projection[k].rigid_x;
            trace->arc[k] = projection[k].arc;
        }
    }
    if (touchdown >= 0 && touchdown < static_cast<int>(n) &&
        value_of(suspended_in_touchdown) > 0.0) {
        const auto& seg = line.segments[static_cast<std::size_t>(touchdown)];
        const auto part = suspended_projection(seg.elasticity,
                                               seg.w,
                                               H,
                                               V_top[static_cast<std::size_t>(touchdown)],
                                               suspended_in_touchdown);
        landing.x += part.x;
        landing.z += part.z;
        if (trace) {
            trace->rigid_x[static_cast<std::size_t>(touchdown)] = part.rigid_x;
            trace->arc[static_cast<std::size_t>(touchdown)] = part.arc;
        }
    }
    if (trace) {
        trace->suspended_x = value_of(landing.x);
        trace->suspended_z = value_of(landing.z);
        trace->touchdown = touchdown < static_cast<int>(n) ? touchdown : static_cast<int>(n) - 1;
        trace->first_suspended = first_suspended;
        trace->touchdown_suspended = value_of(suspended_in_touchdown);
        for (std::size_t k = 0; k < n; ++k) {
            trace->V_top[k] = value_of(V_top[k]);
            trace->V_bottom[k] = value_of(V_bottom[k]);
        }
    }

    if (touchdown < 0) { // fully suspended: the last segment ends at the anchor
        if (trace) {
            const double h = value_of(H);
            trace->anchor_horizontal = h;
            trace->anchor_vertical = trace->V_bottom[0];
            trace->anchor_tension = tension_of(h, trace->V_bottom[0]);
        }
        return landing;
    }

    // Grounded part, from the touchdown to the anchor: tension falls by the slope component of the
    // weight plus friction on the normal load, and never below zero.
    const double cos_slope = problem.cos_slope;
    const double drop_factor = problem.sin_slope + line.friction * cos_slope;
    T tension = H / cos_slope;
    T grounded{0.0};
    if (touchdown + 1 < static_cast<int>(n) && value_of(suspended_in_touchdown) == 0.0) {
        // Touchdown at a joint: the point load there rests on the seabed with the part of it
        // that the suspended line does not lift, H tan(slope) - V_top of the grounded segment
        // (>= 0, zero when the load just lifts off, its whole force when the line above just
        // touches down), and friction acts on that part only, so the tension is continuous as
        // the touchdown passes through the joint.
        const auto k = static_cast<std::size_t>(touchdown);
        tension = tension - (threshold - V_top[k]) * drop_factor;
        if (value_of(tension) < 0.0) tension = T(0.0);
        if (trace) trace->joint_below[k + 1] = value_of(tension);
    }
    if (trace) trace->grounded_top_tension = value_of(tension);
    const std::size_t top_grounded =
        std::min<std::size_t>(static_cast<std::size_t>(touchdown), n - 1);
    for (std::size_t k = top_grounded + 1; k-- > 0;) {
        const auto& seg = line.segments[k];
        const T ell = k == static_cast<std::size_t>(touchdown)
                          ? T(seg.length) - suspended_in_touchdown
                          : T(seg.length);
        if (trace) trace->segment_max[k] = value_of(tension); // the top of its grounded part
        const double rate = seg.w * drop_factor;              // tension drop per unit length
        T end = tension - rate * ell;
        T stretch{0.0};
        if (value_of(end) >= 0.0) {
            stretch = linear_tension_stretch(seg.elasticity, ell, tension, end);
        } else if (value_of(tension) > 0.0) { // slack from the point where tension reaches zero
            const T taut_length = tension / rate;
            stretch = linear_tension_stretch(seg.elasticity, taut_length, tension, T(0.0));
            end = T(0.0);
        } else {
            end = T(0.0);
        }
        grounded += ell + stretch;
        tension = end;
        if (k > 0) {
            if (trace) trace->joint_above[k] = value_of(tension);
            tension = tension - node_force[k] * drop_factor;
            if (value_of(tension) < 0.0) tension = T(0.0);
            if (trace) trace->joint_below[k] = value_of(tension);
        }
    }
    landing.x += grounded * cos_slope;
    landing.z += grounded * problem.sin_slope;
    if (trace) {
        trace->grounded_length = value_of(grounded);
        trace->anchor_tension = value_of(tension);
        trace->anchor_horizontal = value_of(tension) * cos_slope;
        trace->anchor_vertical = value_of(tension) * problem.sin_slope;
    }
    return landing;
}

// Adds to a shot's trace what only the report needs: the stretched arc of the suspended part, the
// largest tension of each suspended segment and the tensions at the suspended joints.
void finish_trace(const Problem& problem, double H, LineTrace& trace) {
    const LineModel& line = *problem.line;
    const std::size_t n = line.segments.size();
    // Touchdown exactly at a joint: the tension below it is the grounded line's, set by the shot.
    const bool grounded_joint = trace.touchdown >= 0 && trace.touchdown_suspended == 0.0;
    for (std::size_t k = trace.first_suspended; k < n; ++k) {
        const auto& seg = line.segments[k];
        trace.suspended_arc += trace.arc_of(seg, k, H, seg.length);
        trace.segment_max[k] =
            std::max(tension_of(H, trace.V_top[k]), tension_of(H, trace.V_bottom[k]));
        if (k > 0) {
            trace.joint_above[k] = tension_of(H, trace.V_bottom[k]);
            if (!(grounded_joint && k == trace.first_suspended))
                trace.joint_below[k] = tension_of(H, trace.V_bottom[k] - trace.node_force[k]);
        }
    }
    if (trace.touchdown >= 0 && trace.touchdown_suspended > 0.0) {
        const auto k = static_cast<std::size_t>(trace.touchdown);
        const auto& seg = line.segments[k];
        trace.suspended_arc += trace.arc_of(seg, k, H, trace.touchdown_suspended);
        trace.segment_max[k] = std::max(trace.segment_max[k], tension_of(H, trace.V_top[k]));
    }
}

// A shot with its derivatives: the landing, its Jacobian with respect to (H, V) and, for a line
// with depth-dependent point loads, to the fairlead's depth; the trace of the shot.
struct Linearised {
    double x = 0.0, z = 0.0;
    Mat2 jacobian = Mat2::Zero();          // rows (x, z), columns (H, V)
    Vec2 depth_sensitivity = Vec2::Zero(); // d(x, z)/d(fairlead depth) at fixed (H, V)
    LineTrace trace;
};

template <std::size_t N> void take_derivatives(const Landing<Dual<N>>& landing, Linearised& r) {
    r.x = landing.x.v;
    r.z = landing.z.v;
    r.jacobian << landing.x.d[0], landing.x.d[1], landing.z.d[0], landing.z.d[1];
}

void linearise(const Problem& problem, double H, double V, Linearised& r) {
    if (problem.depth_dependent) {
        // Depth-dependent buoys move with the fairlead: a third direction for the line stiffness.
        using D3 = Dual<3>;
        const auto landing =
            shoot(problem, D3(H, 0), D3(V, 1), D3(problem.fairlead_depth, 2), &r.trace);
        take_derivatives(landing, r);
        r.depth_sensitivity = Vec2(landing.x.d[2], landing.z.d[2]);
    } else {
        take_derivatives(shoot(problem, D2(H, 0), D2(V, 1), D2(problem.fairlead_depth), &r.trace),
                         r);
    }
}

// The distance between where a shot lands and where the anchor is [m].
double closure_error(const Linearised& shot, double X, double Z) {
    const double dx = shot.x - X;
    const double dz = shot.z - Z;
    return std::sqrt(dx * dx + dz * dz);
}

double line_weight_scale(const LineModel& line) {
    double scale = 0.0;
    for (const auto& s : line.segments) {
        scale += std::abs(s.w) * s.length;
        if (s.load)
            for (const auto& p : s.load->force)
                scale = std::max(scale, std::abs(p.force));
    }
    return std::max(scale, 1.0);
}

double min_horizontal(const LineModel& line, const CatenaryOptions& options) {
    return options.min_horizontal_fraction * line_weight_scale(line);
}

// The largest anchor closure error a solution may have [m].
double closure_allowance(const LineModel& line, const CatenaryOptions& options) {
    return options.closure_tolerance * line.total_length();
}

// Why the options cannot be used, or nothing.
std::optional<std::string> invalid_options(const CatenaryOptions& options) {
    if (!(options.closure_tolerance > 0.0) || !std::isfinite(options.closure_tolerance))
        return fmt::format("closure_tolerance {} must be finite and > 0",
                           options.closure_tolerance);
    if (!(options.bracket_tolerance >= std::numeric_limits<double>::epsilon()) ||
        !std::isfinite(options.bracket_tolerance))
        return fmt::format("bracket_tolerance {} must be finite and at least machine epsilon",
                           options.bracket_tolerance);
    if (options.max_newton_iterations < 0 || options.max_bracket_iterations < 1)
        return fmt::format("max_newton_iterations {} must be >= 0 and max_bracket_iterations {} "
                           ">= 1",
                           options.max_newton_iterations,
                           options.max_bracket_iterations);
    if (options.max_continuation_steps < 0 || !(options.min_continuation_step > 0.0))
        return fmt::format("max_continuation_steps {} must be >= 0 and min_continuation_step {} "
                           "> 0",
                           options.max_continuation_steps,
                           options.min_continuation_step);
    if (!(options.max_tension_over_weight > 1.0) || !std::isfinite(options.max_tension_over_weight))
        return fmt::format("max_tension_over_weight {} must be finite and > 1",
                           options.max_tension_over_weight);
    if (!(options.min_horizontal_fraction > 0.0) || !(options.min_horizontal_fraction < 1.0))
        return fmt::format("min_horizontal_fraction {} must lie in (0, 1)",
                           options.min_horizontal_fraction);
    return std::nullopt;
}

std::string describe(const Problem& problem, double X, double Z) {
    return fmt::format("line of {} segments, {:.6g} m long, horizontal distance {:.6g} m, vertical "
                       "span {:.6g} m",
                       problem.line->segments.size(),
                       problem.line->total_length(),
                       X,
                       Z);
}

// Fills the reported quantities of a solution from a converged (H, V). `at`, when given, is the
// shot at (H, V) of the solve that found them (its trace is completed here).
void fill_solution(
    const Problem& problem, double H, double V, LineSolution& s, Linearised* at = nullptr) {
    Linearised shot;
    if (at == nullptr) {
        linearise(problem, H, V, shot);
        at = &shot;
    }
    LineTrace& trace = at->trace;
    finish_trace(problem, H, trace);
    // The line stiffness by implicit differentiation with the anchor fixed: J dHV + (dL/dzf +
    // e_z) dzf = 0 and dZ = -dzf, dL/dzf from the depth-dependent buoys.
    const Mat2& J = at->jacobian;
    const Vec2 depth_sensitivity = Vec2(0.0, 1.0) + at->depth_sensitivity;
    s.fairlead_horizontal = H;
    s.fairlead_vertical = V;
    s.fairlead_tension = tension_of(H, V);
    s.anchor_tension = trace.anchor_tension;
    s.anchor_horizontal = trace.anchor_horizontal;
    s.anchor_vertical = trace.anchor_vertical;
    s.horizontal_distance = at->x;
    s.vertical_span = at->z;
    s.length_on_seabed = trace.grounded_length;
    s.suspended_length = trace.suspended_arc;
    s.suspended_horizontal = trace.suspended_x;
    s.suspended_vertical = trace.suspended_z;
    s.top_angle_from_vertical = std::atan2(H, V);
    s.regime = trace.touchdown < 0 ? LineRegime::fully_suspended : LineRegime::touchdown;
    s.touchdown_segment = trace.touchdown < 0 ? 0 : trace.touchdown + 1;
    s.joint_tensions.assign(trace.joint_above.begin() + 1, trace.joint_above.end());
    s.joint_tensions_below.assign(trace.joint_below.begin() + 1, trace.joint_below.end());
    s.segment_max_tensions.assign(trace.segment_max.begin(), trace.segment_max.end());
    const double det = J.determinant();
    if (std::abs(det) > 0.0) {
        const Mat2 inverse = J.inverse();
        s.stiffness.col(0) = inverse.col(0);
        s.stiffness.col(1) = inverse * depth_sensitivity;
    } else {
        s.stiffness = Mat2::Zero();
    }
}

// Newton on (ln H, V) with a backtracking line search on the closure error. `last`, when given,
// receives the converged shot.
bool newton_ends(const Problem& problem,
                 double X,
                 double Z,
                 double& H,
                 double& V,
                 const CatenaryOptions& options,
                 int& iterations,
                 double& residual,
                 Linearised* last = nullptr) {
    const double tolerance = closure_allowance(*problem.line, options);
    const double tan_slope = problem.tan_slope;
    const bool seabed = problem.line->seabed_contact;
    constexpr double max_log_step = 2.0; // at most a factor e^2 on H per step
    constexpr int max_backtracks = 40;
    constexpr double sufficient_decrease = 1e-4;
    // Two shots, the current one and a trial, swapped on acceptance rather than copied.
    Linearised first;
    Linearised second;
    Linearised* lin = last != nullptr ? last : &first;
    Linearised* trial = &second;
    linearise(problem, H, V, *lin);
    residual = closure_error(*lin, X, Z);
    for (iterations = 0; iterations < options.max_newton_iterations; ++iterations) {
        if (residual <= tolerance) {
            if (last != nullptr && lin != last) *last = std::move(*lin);
            return true;
        }
        Mat2 J = lin->jacobian;
        J.col(0) *= H; // d/d(ln H)
        const Vec2 r(lin->x - X, lin->z - Z);
        const double det = J.determinant();
        if (!std::isfinite(det) || det == 0.0) return false;
        Vec2 step = -J.inverse() * r;
        if (!step.allFinite()) return false;
        if (std::abs(step[0]) > max_log_step) step *= max_log_step / std::abs(step[0]);
        double alpha = 1.0;
        bool accepted = false;
        for (int b = 0; b < max_backtracks; ++b, alpha *= 0.5) {
            const double H_try = H * std::exp(alpha * step[0]);
            double V_try = V + alpha * step[1];
            // Keep some line suspended: V at the fairlead above the seabed tangent.
            if (seabed && V_try <= H_try * tan_slope) continue;
            linearise(problem, H_try, V_try, *trial);
            const double res = closure_error(*trial, X, Z);
            if (std::isfinite(res) && res <= (1.0 - sufficient_decrease * alpha) * residual) {
                H = H_try;
                V = V_try;
                std::swap(lin, trial);
                residual = res;
                accepted = true;
                break;
            }
        }
        if (!accepted) return false;
    }
    if (residual > tolerance) return false;
    if (last != nullptr && lin != last) *last = std::move(*lin);
    return true;
}

// The stopping rules of the solver's bracketed 1-D solves.
RootOptions bracket_options(const CatenaryOptions& options) {
    return {.x_tolerance = options.bracket_tolerance,
            .f_tolerance = 0.0,
            .max_iterations = options.max_bracket_iterations};
}

// For a given H, the fairlead values of V at which the line spans Z vertically, in increasing
// V (so the first is the least tension): `on_root` is called with each, as a converged
// RootResult, until it returns true; the result is the root it accepted, or why none was found.
// Z rises with V while the touchdown stays in one segment or at one joint, and may jump where it
// moves to another: a buoy that lifts the line below it off the seabed, a clump that settles.
// With such loads several V may give Z, one per shape of the line. The touchdown moves where V
// at the top or the lower end of a segment passes the seabed tangent H tan(slope); V there is
// the fairlead's less the loads above it, so these values of V are known before any shot. The
// regimes between them are searched in increasing V, and each over which Z crosses the target
// holds a root.
template <class OnRoot>
RootResult vertical_roots(
    const Problem& problem, double H, double Z, const CatenaryOptions& options, OnRoot on_root) {
    const LineModel& line = *problem.line;
    const double scale = line_weight_scale(line);
    // Shots this close to a regime boundary are in the regime on their side of it, whatever
    // the round-off of the loads summed from the fairlead (about 1e-16 of them).
    const double margin = 1e-12 * scale;
    int iterations = 0;
    const auto span = [&](double V) {
        ++iterations;
        return value_of(shoot(problem, H, V, problem.fairlead_depth, nullptr).z) - Z;
    };
    RootResult none;
    none.status = SolveStatus::no_bracket;
    none.message = fmt::format("no fairlead V spans {:.6g} m at H = {:.6g} N", Z, H);
    // A converged root is offered; true when it was taken.
    const auto offer = [&](RootResult r) {
        if (!r.ok()) {
            none = std::move(r);
            return false;
        }
        return on_root(r);
    };
    const auto finish = [&](RootResult r) {
        r.iterations = iterations;
        return r;
    };
    // The last regime reaches to any V: expand a bracket upwards (and downwards without a
    // seabed), then solve on it.
    const auto open_ended = [&](Bracket start, const BracketOptions& expansion) {
        const auto found = expand_bracket(span, start, expansion);
        if (!found.ok()) {
            none.status = found.status;
            none.message = fmt::format("{}: {}", none.message, found.message);
            return finish(none);
        }
        RootResult r =
            toms748(span, found.bracket, found.f_lower, found.f_upper, bracket_options(options));
        return finish(offer(r) ? r : none);
    };
    if (!line.seabed_contact) // no regimes: one continuous function of V
        return open_ended({-scale, scale}, {});
    const double threshold = H * problem.tan_slope;
    // The boundaries: V at the fairlead with V_top or V_bottom of a segment at the threshold.
    // A depth-dependent load enters with its force at the joint's depth in a mid-range shot
    // (the boundary is then approximate, which the check of each root below allows for).
    LineTrace trace;
    if (problem.depth_dependent)
        (void)shoot(problem, H, threshold + scale, problem.fairlead_depth, &trace);
    boost::container::small_vector<double, 2 * inline_segments> boundaries;
    double above = 0.0; // the loads from the fairlead down to the current point
    for (std::size_t k = line.segments.size(); k-- > 0;) {
        const auto& seg = line.segments[k];
        boundaries.push_back(threshold + above);
        above += seg.w * seg.length;
        boundaries.push_back(threshold + above);
        if (k > 0 && seg.load)
            above += problem.depth_dependent ? trace.node_force[k]
                                             : seg.load->force_at(problem.fairlead_depth);
    }
    std::sort(boundaries.begin(), boundaries.end());
    // A bracket that closes on a jump of Z (an approximate boundary) is not a root.
    const double allowance = closure_allowance(line, options);
    double from = threshold + margin;
    double f_from = span(from);
    for (const double boundary : boundaries) {
        if (boundary + margin <= from) continue; // below the lowest V, or met already
        const double to = boundary - margin;
        if (to > from) {
            const double f_to = span(to);
            if (f_from <= 0.0 && f_to >= 0.0) {
                RootResult r = toms748(span, {from, to}, f_from, f_to, bracket_options(options));
                if (!r.ok() || std::abs(r.f) <= allowance) {
                    if (offer(r)) return finish(r);
                }
            }
        }
        from = boundary + margin;
        f_from = span(from);
    }
    // The last regime: the line clear of the seabed, or V beyond every boundary.
    return open_ended({from, from + scale + H}, {.lower_limit = from});
}

// The least fairlead V at which the line with horizontal tension H spans Z vertically.
RootResult
vertical_for_span(const Problem& problem, double H, double Z, const CatenaryOptions& options) {
    return vertical_roots(problem, H, Z, options, [](const RootResult&) { return true; });
}

// The first fallback for both ends given: nested bracketing, outer on ln H (distance increases
// with H at a fixed vertical span), inner on the least V. It needs the line hanging straight
// down (H = h_min) to fall short of X; the continuation below does not.
bool bracket_ends(const Problem& problem,
                  double X,
                  double Z,
                  double& H,
                  double& V,
                  const CatenaryOptions& options,
                  int& iterations) {
    iterations = 0;
    const auto distance = [&](double log_h) {
        const double h = std::exp(log_h);
        const auto inner = vertical_for_span(problem, h, Z, options);
        iterations += inner.iterations;
        if (!inner.ok()) return std::numeric_limits<double>::quiet_NaN();
        return value_of(shoot(problem, h, inner.x, problem.fairlead_depth, nullptr).x) - X;
    };
    // From the hanging line upwards, a factor of about e on H per expansion (growing by 5 %
    // each from the usual start), so that the first H beyond the root is not so large that no V
    // spans Z any more (a line stretched along a sloping seabed rises with its stretch), up to
    // max_tension_over_weight: some 20 expansions at most, far fewer than allowed.
    const double log_min = std::log(min_horizontal(*problem.line, options));
    const double log_scale = std::log(line_weight_scale(*problem.line));
    const double f_min = distance(log_min);
    if (!(f_min < 0.0)) return false;
    const Bracket start{log_min, std::max(log_scale, log_min + 1.0)};
    constexpr int max_expansions = 80;
    const BracketOptions expansion{
        .growth_factor = 1.0 / start.width(),
        .max_expansions = max_expansions,
        .lower_limit = log_min,
        .upper_limit =
            std::max(log_scale + std::log(options.max_tension_over_weight), start.upper)};
    const auto found = expand_bracket(distance, start, expansion);
    if (!found.ok()) return false;
    const auto root =
        toms748(distance, found.bracket, found.f_lower, found.f_upper, bracket_options(options));
    if (!root.ok()) return false;
    H = std::exp(root.x);
    const auto inner = vertical_for_span(problem, H, Z, options);
    iterations += inner.iterations;
    if (!inner.ok()) return false;
    V = inner.x;
    return true;
}

// The second fallback, homotopy in the horizontal distance: from a line hanging straight down
// (H = h_min) that spans X0 < X, the fairlead is moved out to X in steps, each solved by Newton
// from the solution of the step before, so that the solution followed stays on one shape of
// the line. A step that fails is halved, one that converges lets the next double; a step below
// the smallest means that shape ends there (the landing point jumps). `last` receives the
// converged shot.
bool continue_in_distance(const Problem& problem,
                          double X,
                          double Z,
                          double X0,
                          double& H,
                          double& V,
                          const CatenaryOptions& options,
                          int& iterations,
                          double& residual,
                          Linearised* last) {
    const double smallest = options.min_continuation_step * problem.line->total_length();
    double done = X0;
    double step = X - X0;
    for (int n = 0; n < options.max_continuation_steps; ++n) {
        const bool final_step = X - done <= step;
        const double next = final_step ? X : done + step;
        double h = H;
        double v = V;
        int newton = 0;
        double res = 0.0;
        const bool ok =
            newton_ends(problem, next, Z, h, v, options, newton, res, final_step ? last : nullptr);
        iterations += newton;
        if (ok) {
            H = h;
            V = v;
            done = next;
            if (final_step) {
                residual = res;
                return true;
            }
            step *= 2.0;
        } else {
            step *= 0.5;
            if (step < smallest) return false;
        }
    }
    return false;
}

// The continuation from each way the line can hang straight down at these depths that falls
// short of X, in increasing tension, until one reaches X.
bool continue_from_hanging(const Problem& problem,
                           double X,
                           double Z,
                           double& H,
                           double& V,
                           const CatenaryOptions& options,
                           int& iterations,
                           double& residual,
                           Linearised* last) {
    const double h_min = min_horizontal(*problem.line, options);
    const double allowance = closure_allowance(*problem.line, options);
    bool reached = false;
    const auto hanging = vertical_roots(problem, h_min, Z, options, [&](const RootResult& root) {
        const double X0 =
            value_of(shoot(problem, h_min, root.x, problem.fairlead_depth, nullptr).x);
        if (!(X0 < X - allowance)) return false; // slack on this shape: nothing to pull out
        double h = h_min;
        double v = root.x;
        reached =
            continue_in_distance(problem, X, Z, X0, h, v, options, iterations, residual, last);
        if (reached) {
            H = h;
            V = v;
        }
        return reached;
    });
    iterations += hanging.iterations;
    return reached;
}

// The equivalent homogeneous line (weight w per metre, axial stiffness EA, length L) resting on a
// flat seabed with its touchdown between the ends: the horizontal tension H at which it spans X,
//     X(H) = L - Ls + (H/w) asinh(w Ls / H) + H L / EA,   Ls = sqrt(Z^2 + 2 Z H / w)
// (Ls the suspended length of the inextensible catenary), and V = w Ls. None when the line is too
// short to touch down (it lifts its anchor) or so long that it hangs slack.
std::optional<Vec2> touchdown_estimate(double L, double w, double EA, double X, double Z) {
    if (!(Z > 0.0) || !(L > Z) || !(w > 0.0)) return std::nullopt;
    const auto suspended = [&](double H) { return std::sqrt(Z * Z + 2.0 * Z * H / w); };
    const auto span = [&](double log_h) {
        const double H = std::exp(log_h);
        const double Ls = suspended(H);
        return L - Ls + H / w * std::asinh(w * Ls / H) + H * L / EA - X;
    };
    // From a line hanging straight down (H -> 0) to the whole line suspended (Ls = L).
    const double lo = std::log(1e-6 * w * L);
    const double hi = std::log(w * (L * L - Z * Z) / (2.0 * Z));
    if (!(hi > lo)) return std::nullopt;
    const double f_lo = span(lo);
    const double f_hi = span(hi);
    if (!(f_lo < 0.0 && f_hi > 0.0)) return std::nullopt;
    // A start for Newton needs no more than a few digits. Every cold solve makes this estimate:
    // Boost's TOMS 748 with the function inlined costs some 400 instructions (4 % of a
    // single-segment solve) less than core/roots' through its function reference.
    constexpr int estimate_bits = 20;
    constexpr int estimate_iterations = 30;
    auto iterations = static_cast<std::uintmax_t>(estimate_iterations);
    try {
        const auto [a, b] = boost::math::tools::toms748_solve(
            span,
            lo,
            hi,
            f_lo,
            f_hi,
            boost::math::tools::eps_tolerance<double>(estimate_bits),
            iterations);
        const double H = std::exp(0.5 * (a + b));
        return Vec2(H, w * suspended(H));
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// Starting point for Newton: an equivalent homogeneous line (resting on the seabed when it can,
// else Peyrot & Goulois' estimate for a slack line, the straight stretched chord for a taut one).
void initial_guess(const LineModel& line, double X, double Z, double& H, double& V) {
    const double length = line.total_length();
    double weight = 0.0;
    double compliance = 0.0;
    for (const auto& s : line.segments) {
        weight += s.w * s.length;
        if (s.load && !s.load->force.empty()) weight += s.load->force.front().force;
        compliance += s.length * s.elasticity.strain(1.0); // ~ L/EA at small tension
    }
    const double w = std::max(std::abs(weight) / length, 1e-6);
    const double EA = length / std::max(compliance, 1e-300);
    const double chord = std::hypot(X, Z);
    if (line.seabed_contact && weight > 0.0) {
        if (const auto resting = touchdown_estimate(length, w, EA, X, Z)) {
            H = resting->x();
            V = std::max(resting->y(), H * std::tan(line.seabed_slope) + 1e-6 * w * length);
            return;
        }
    }
    if (length <= chord) {
        const double tension = std::max(EA * (chord / length - 1.0), w * length);
        H = tension * X / chord;
        V = tension * Z / chord + 0.5 * weight;
    } else {
        const double ratio = (length * length - Z * Z) / (X * X);
        const double lambda = X > 0.0 && ratio > 1.0 ? std::sqrt(3.0 * (ratio - 1.0)) : 0.2;
        H = std::max(std::abs(0.5 * w * X / lambda), 1e-3 * w * length);
        V = 0.5 * w * (Z / std::tanh(lambda) + length);
    }
    if (line.seabed_contact) V = std::max(V, H * std::tan(line.seabed_slope) + 1e-6 * w * length);
}

bool valid_line(const LineModel& line, std::string& why) {
    if (line.segments.empty()) {
        why = "the line has no segments";
        return false;
    }
    for (std::size_t k = 0; k < line.segments.size(); ++k) {
        const auto& s = line.segments[k];
        if (!(s.length > 0.0) || !std::isfinite(s.w) || !std::isfinite(s.length)) {
            why = fmt::format("segment {} needs a positive length and a finite weight", k + 1);
            return false;
        }
        if (!(s.elasticity.pieces()[0].slope > 0.0)) {
            why = fmt::format("segment {} needs a positive axial stiffness", k + 1);
            return false;
        }
    }
    return true;
}

std::optional<LineSolution>
slack_solution(const Problem& problem, double X, double Z, const CatenaryOptions& options);

// The regime of a trial (H, V), for failure messages.
std::string regime_at(const Problem& problem, double H, double V) {
    if (!(H > 0.0) || !std::isfinite(H) || !std::isfinite(V)) return "no valid trial";
    LineTrace trace;
    (void)shoot(problem, H, V, problem.fairlead_depth, &trace);
    if (trace.touchdown < 0) return "fully suspended";
    return fmt::format("touchdown in segment {}, {:.6g} m of it suspended",
                       trace.touchdown + 1,
                       trace.touchdown_suspended);
}

} // namespace

// ------------------------------------------------------------------------------------------------
// Boundary-value problems

LineSolution solve_line_ends(const LineModel& line,
                             const LineEnds& ends,
                             const CatenaryOptions& options,
                             const std::optional<Vec2>& start) {
    LineSolution s;
    const double X = ends.horizontal_distance;
    const double Z = ends.vertical_span();
    const Problem problem{&line, ends.fairlead_depth, ends.anchor_depth};
    std::string why;
    if (auto bad = invalid_options(options)) {
        s.status = SolveStatus::invalid_input;
        s.message = *bad;
        return s;
    }
    if (!valid_line(line, why) || !(X >= 0.0) || !std::isfinite(Z)) {
        s.status = SolveStatus::invalid_input;
        s.message = why.empty()
                        ? fmt::format("invalid line ends: horizontal distance {} m, vertical "
                                      "span {} m",
                                      X,
                                      Z)
                        : why;
        return s;
    }
    if (line.seabed_contact && Z <= X * problem.tan_slope) {
        s.status = SolveStatus::invalid_input;
        s.message = fmt::format("the fairlead lies in or below the seabed: {:.6g} m above the "
                                "anchor where the seabed, sloping {:.3g} deg, is {:.6g} m above it",
                                Z,
                                line.seabed_slope / std::numbers::pi * 180.0,
                                X * problem.tan_slope);
        return s;
    }
    // A line at least as long as the path along the seabed to below the fairlead and straight up
    // is slack (hanging, it needs less than its height): Newton could only drive H to zero.
    const double seabed_path = X / problem.cos_slope;
    if (line.seabed_contact && line.total_length() >= seabed_path + (Z - X * problem.tan_slope)) {
        if (auto slack = slack_solution(problem, X, Z, options)) return *slack;
    }
    double H = 0.0;
    double V = 0.0;
    const bool usable_start = start && start->x() > 0.0 && std::isfinite(start->x()) &&
                              std::isfinite(start->y()) &&
                              (!line.seabed_contact || start->y() > start->x() * problem.tan_slope);
    if (usable_start) {
        H = start->x();
        V = start->y();
    } else {
        initial_guess(line, X, Z, H, V);
    }
    int iterations = 0;
    double residual = 0.0;
    Linearised last; // the converged shot
    bool converged = newton_ends(problem, X, Z, H, V, options, iterations, residual, &last);
    if (!converged && usable_start) {
        // The given start was not close enough: begin again from the estimate.
        initial_guess(line, X, Z, H, V);
        int again = 0;
        converged = newton_ends(problem, X, Z, H, V, options, again, residual, &last);
        iterations += again;
    }
    s.method = LineMethod::newton;
    if (!converged) {
        // More line than the path "along the seabed to below the fairlead, then straight up"
        // needs? Then it is slack: the top hangs vertically (H -> 0) over the seabed below the
        // fairlead and the surplus lies folded on the seabed.
        if (auto slack = slack_solution(problem, X, Z, options)) {
            slack->iterations += iterations;
            return *slack;
        }
        // Newton's last iterate, for the message should the fallbacks fail as well.
        const double H_newton = H;
        const double V_newton = V;
        const char* fallback = nullptr;
        int fallback_iterations = 0;
        if (bracket_ends(problem, X, Z, H, V, options, fallback_iterations)) {
            int polish = 0;
            converged = newton_ends(problem, X, Z, H, V, options, polish, residual, &last);
            fallback_iterations += polish;
            fallback = "bracketing on the horizontal tension";
        }
        if (!converged && continue_from_hanging(
                              problem, X, Z, H, V, options, fallback_iterations, residual, &last)) {
            converged = true;
            fallback = "continuation in the horizontal distance from the line hanging straight "
                       "down";
        }
        iterations += fallback_iterations;
        if (converged) {
            s.method = LineMethod::bracketing;
            s.message = fmt::format("Newton stalled; found by {}", fallback);
        } else {
            H = H_newton;
            V = V_newton;
            const auto landing = shoot(problem, H, V, problem.fairlead_depth, nullptr);
            residual = std::hypot(landing.x - X, landing.z - Z);
        }
    }
    s.iterations = iterations;
    s.residual = residual;
    // One rule for every method: the closure tolerance the options state.
    if (!(residual <= closure_allowance(line, options))) {
        s.status = SolveStatus::numerical_failure;
        s.message = fmt::format("catenary (both ends given) did not converge: {}; anchor closure "
                                "error {:.3g} m after {} iterations (H {:.6g} N, V {:.6g} N; last "
                                "regime tried: {})",
                                describe(problem, X, Z),
                                residual,
                                iterations,
                                H,
                                V,
                                regime_at(problem, H, V));
        return s;
    }
    fill_solution(problem, H, V, s, converged ? &last : nullptr);
    // No message on success: iterations, residual and method carry the numbers, and formatting
    // one per solve was a tenth of the mooring force's time.
    s.status = SolveStatus::converged;
    return s;
}

LineSolution solve_hanging_line(const LineModel& line,
                                double fairlead_depth,
                                double anchor_depth,
                                const CatenaryOptions& options) {
    LineSolution s;
    std::string why;
    const Problem problem{&line, fairlead_depth, anchor_depth};
    const double Z = anchor_depth - fairlead_depth;
    if (auto bad = invalid_options(options)) {
        s.status = SolveStatus::invalid_input;
        s.message = *bad;
        return s;
    }
    if (!valid_line(line, why) || !std::isfinite(Z)) {
        s.status = SolveStatus::invalid_input;
        s.message = why.empty() ? "invalid depths" : why;
        return s;
    }
    const double H = min_horizontal(line, options);
    const auto root = vertical_for_span(problem, H, Z, options);
    s.method = LineMethod::tension_given;
    s.iterations = root.iterations;
    if (!root.ok()) {
        s.status =
            root.status == SolveStatus::max_iterations ? root.status : SolveStatus::no_bracket;
        s.message = fmt::format("no hanging configuration reaches the anchor: {} ({})",
                                describe(problem, 0.0, Z),
                                root.message);
        return s;
    }
    fill_solution(problem, H, root.x, s);
    s.residual = std::abs(s.vertical_span - Z);
    s.status = SolveStatus::converged;
    s.message = fmt::format("least tension {:.6g} N", s.fairlead_tension);
    return s;
}

namespace {
std::optional<LineSolution>
slack_solution(const Problem& problem, double X, double Z, const CatenaryOptions& options) {
    const LineModel& line = *problem.line;
    if (!line.seabed_contact) {
        // No seabed: only the vertical hanging line itself (X ~ 0) is "slack".
        auto hanging =
            solve_hanging_line(line, problem.fairlead_depth, problem.anchor_depth, options);
        if (!hanging.ok() || X > hanging.horizontal_distance + closure_allowance(line, options))
            return std::nullopt;
        hanging.horizontal_distance = X;
        return hanging;
    }
    const double slope = line.seabed_slope;
    const double height_below_fairlead = Z - X * std::tan(slope); // fairlead above the seabed
    if (!(height_below_fairlead > 0.0)) return std::nullopt;
    LineModel flat = line;
    flat.seabed_slope = 0.0;
    auto hanging = solve_hanging_line(
        flat, problem.fairlead_depth, problem.fairlead_depth + height_below_fairlead, options);
    if (!hanging.ok()) return std::nullopt;
    // What lies on the seabed, stretched as on the real one: a seabed that rises towards the
    // anchor more steeply than friction holds makes the grounded line carry tension, and
    // stretch, even with H -> 0. The flat seabed of the hanging line misses that; the shot
    // counts it, and so the test agrees with the touchdown solutions as H -> 0.
    LineTrace trace;
    (void)shoot(problem,
                hanging.fairlead_horizontal,
                hanging.fairlead_vertical,
                problem.fairlead_depth,
                &trace);
    hanging.length_on_seabed = trace.grounded_length;
    const double needed = X / std::cos(slope); // seabed path from the anchor to below the fairlead
    const double tolerance = closure_allowance(line, options);
    if (hanging.length_on_seabed < needed - tolerance) return std::nullopt;
    const double surplus = hanging.length_on_seabed - needed;
    hanging.method = LineMethod::bracketing;
    hanging.horizontal_distance = X;
    hanging.vertical_span = Z;
    hanging.anchor_tension = hanging.anchor_horizontal = hanging.anchor_vertical = 0.0;
    if (surplus > tolerance) {
        hanging.regime = LineRegime::slack;
        hanging.stiffness = Mat2::Zero(); // moving an end changes nothing while slack
        hanging.message = fmt::format("slack line: it hangs straight down and {:.6g} m of surplus "
                                      "lies folded on the seabed",
                                      surplus);
    }
    return hanging;
}

} // namespace

LineSolution solve_line_tension(const LineModel& line,
                                double fairlead_tension,
                                double fairlead_depth,
                                double anchor_depth,
                                const CatenaryOptions& options) {
    LineSolution s;
    s.method = LineMethod::tension_given;
    std::string why;
    const Problem problem{&line, fairlead_depth, anchor_depth};
    const double Z = anchor_depth - fairlead_depth;
    const double T = fairlead_tension;
    if (auto bad = invalid_options(options)) {
        s.status = SolveStatus::invalid_input;
        s.message = *bad;
        return s;
    }
    if (!valid_line(line, why) || !(T > 0.0) || !std::isfinite(T) || !std::isfinite(Z)) {
        s.status = SolveStatus::invalid_input;
        s.message = why.empty() ? fmt::format("invalid fairlead tension {} N", T) : why;
        return s;
    }
    const double h_min = min_horizontal(line, options);
    if (T <= h_min) {
        s.status = SolveStatus::invalid_input;
        s.message = fmt::format("fairlead tension {} N is too small for this line", T);
        return s;
    }
    // Parametrise by V on the circle H^2 + V^2 = T^2; the span grows with V.
    const auto span = [&](double V) {
        const double H = std::sqrt(std::max(T * T - V * V, h_min * h_min));
        return value_of(shoot(problem, H, V, problem.fairlead_depth, nullptr).z) - Z;
    };
    const double V_hi = std::sqrt(T * T - h_min * h_min);
    double V_lo = line.seabed_contact ? T * std::sin(line.seabed_slope) : -V_hi;
    V_lo += 1e-12 * T;
    const double f_hi = span(V_hi);
    const double f_lo = span(V_lo);
    if (f_hi < 0.0) {
        const auto hanging = solve_hanging_line(line, fairlead_depth, anchor_depth, options);
        s.status = SolveStatus::no_bracket;
        s.message = fmt::format(
            "fairlead tension {:.6g} N is below the least possible tension {} (line hanging "
            "straight down)",
            T,
            hanging.ok() ? fmt::format("{:.6g} N", hanging.fairlead_tension) : "(unknown)");
        return s;
    }
    if (f_lo > 0.0) {
        s.status = SolveStatus::no_bracket;
        s.message = fmt::format("fairlead tension {:.6g} N: even a line lying flat from the "
                                "fairlead spans more than {:.6g} m vertically",
                                T,
                                Z);
        return s;
    }
    const RootResult root = toms748(span, {V_lo, V_hi}, f_lo, f_hi, bracket_options(options));
    s.iterations = root.iterations;
    if (!root.ok()) {
        s.status = root.status;
        s.message = fmt::format("catenary (tension given) did not converge in {} iterations: {} "
                                "({})",
                                root.iterations,
                                describe(problem, 0.0, Z),
                                root.message);
        return s;
    }
    const double V = root.x;
    const double H = std::sqrt(std::max(T * T - V * V, h_min * h_min));
    fill_solution(problem, H, V, s);
    s.residual = std::abs(s.vertical_span - Z);
    s.status = SolveStatus::converged;
    s.message = fmt::format(
        "converged in {} iterations, vertical closure {:.3g} m", root.iterations, s.residual);
    return s;
}

const LineSolution& require_converged(const LineSolution& solution, int line_number) {
    if (!solution.ok())
        throw ConvergenceError(fmt::format("catenary, line {}", line_number),
                               solution.iterations,
                               solution.residual,
                               fmt::format("line {}: {}", line_number, solution.message));
    return solution;
}

// ------------------------------------------------------------------------------------------------
// Profile

std::vector<ProfilePoint>
line_profile(const LineModel& line, const LineEnds& ends, const LineSolution& solution) {
    std::vector<ProfilePoint> points;
    if (!solution.ok()) return points;
    const Problem problem{&line, ends.fairlead_depth, ends.anchor_depth};
    const std::size_t n = line.segments.size();
    LineTrace trace;
    (void)shoot(problem,
                solution.fairlead_horizontal,
                solution.fairlead_vertical,
                ends.fairlead_depth,
                &trace);
    const double H = solution.fairlead_horizontal;
    const double slope = line.seabed_slope;
    const double drop_factor = std::sin(slope) + line.friction * std::cos(slope);

    // Suspended part: from the fairlead down, in the fairlead's frame; mapped to the anchor's.
    std::vector<ProfilePoint> suspended;
    double x = solution.horizontal_distance;
    double depth = ends.fairlead_depth;
    double arc = line.total_length();
    suspended.push_back({arc, x, depth, solution.fairlead_tension, static_cast<int>(n)});
    const int touchdown = trace.touchdown;
    for (std::size_t k = n; k-- > 0;) {
        const auto& seg = line.segments[k];
        const bool in_touchdown = touchdown >= 0 && static_cast<int>(k) == touchdown;
        if (touchdown >= 0 && static_cast<int>(k) < touchdown) break;
        const double suspended_length = in_touchdown ? trace.touchdown_suspended : seg.length;
        if (suspended_length <= 0.0) break;
        const int steps = std::max(1, seg.elements);
        double V = trace.V_top[k];
        for (int i = 0; i < steps; ++i) {
            const double ell = suspended_length / steps;
            const auto p = suspended_projection(seg.elasticity, seg.w, H, V, ell);
            V -= seg.w * ell;
            x -= p.x;
            depth += p.z;
            arc -= ell;
            suspended.push_back({arc, x, depth, std::hypot(H, V), static_cast<int>(k) + 1});
        }
        if (in_touchdown) break;
    }
    // Grounded part: straight along the seabed from the anchor to the touchdown point.
    if (touchdown >= 0) {
        double tension = trace.grounded_top_tension;
        std::vector<ProfilePoint> grounded;
        double ground_arc = arc;
        double along = solution.length_on_seabed;
        const double depth_td = depth;
        for (std::size_t k =
                 static_cast<std::size_t>(std::min<int>(touchdown, static_cast<int>(n) - 1)) + 1;
             k-- > 0;) {
            const auto& seg = line.segments[k];
            const double start = static_cast<int>(k) == touchdown
                                     ? seg.length - trace.touchdown_suspended
                                     : seg.length;
            const int steps = std::max(1, seg.elements);
            for (int i = 0; i < steps; ++i) {
                const double ell = start / steps;
                const double end = std::max(0.0, tension - seg.w * drop_factor * ell);
                const double stretch = linear_tension_stretch(seg.elasticity, ell, tension, end);
                along -= ell + stretch;
                tension = end;
                ground_arc -= ell;
                grounded.push_back({ground_arc,
                                    std::max(along, 0.0) * std::cos(slope),
                                    depth_td + (solution.length_on_seabed - std::max(along, 0.0)) *
                                                   std::sin(slope),
                                    tension,
                                    static_cast<int>(k) + 1});
            }
            if (k > 0) tension = std::max(0.0, tension - trace.node_force[k] * drop_factor);
        }
        suspended.insert(suspended.end(), grounded.begin(), grounded.end());
    }
    points.assign(suspended.rbegin(), suspended.rend());
    return points;
}

} // namespace hawser::line
