#include "hawser/mooring/distances.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "hawser/line/catenary.hpp"

namespace hawser::mooring {

namespace {

/// The parameter pair (s, t) of a point of the unit square.
struct DistanceParameters {
    double s = 0.0;
    double t = 0.0;
};

double distance_clamp01(double x) {
    return std::clamp(x, 0.0, 1.0);
}

/// The closest parameters of two segments P(s) = p0 + s d1 and Q(t) = q0 + t d2 in the
/// Euclidean norm of the vectors given (3-D, or the plan with the vertical components zero):
/// the minimum of |P(s) - Q(t)|^2 over the unit square. Where the unconstrained minimum lies
/// outside, the minimum is on an edge: s clamped, t the best for it, and when t is clamped s
/// the best for that t (Ericson, Real-Time Collision Detection, 5.1.9), which is exact for the
/// convex quadratic. Parallel segments (a e - b^2 ~ 0) start from s = 0.
DistanceParameters
distance_segment_parameters(const Vec3& p0, const Vec3& d1, const Vec3& q0, const Vec3& d2) {
    const Vec3 r = p0 - q0;
    const double a = d1.squaredNorm();
    const double e = d2.squaredNorm();
    const double f = d2.dot(r);
    const double tiny = degenerate_segment_length * degenerate_segment_length;
    DistanceParameters x;
    if (a <= tiny && e <= tiny) return x;
    if (a <= tiny) {
        x.t = distance_clamp01(f / e);
        return x;
    }
    const double c = d1.dot(r);
    if (e <= tiny) {
        x.s = distance_clamp01(-c / a);
        return x;
    }
    const double b = d1.dot(d2);
    const double denominator = a * e - b * b; // a e sin^2 of the angle, >= 0
    const bool parallel = denominator <= parallel_sine_tolerance * parallel_sine_tolerance * a * e;
    x.s = parallel ? 0.0 : distance_clamp01((b * f - c * e) / denominator);
    x.t = (b * x.s + f) / e;
    if (x.t < 0.0) {
        x.t = 0.0;
        x.s = distance_clamp01(-c / a);
    } else if (x.t > 1.0) {
        x.t = 1.0;
        x.s = distance_clamp01((b - c) / a);
    }
    return x;
}

Vec3 distance_plan(const Vec3& v) {
    return {v.x(), v.y(), 0.0};
}

/// The vertices of the part of the unit square of (s, t) on the line alpha s + beta t = gamma
/// (not both alpha and beta zero), within `slack` of the square [-].
std::vector<DistanceParameters>
distance_clip_to_square(double alpha, double beta, double gamma, double slack) {
    std::vector<DistanceParameters> vertices;
    const auto inside = [slack](double v) { return v >= -slack && v <= 1.0 + slack; };
    if (std::abs(beta) > 0.0)
        for (const double s : {0.0, 1.0}) {
            const double t = (gamma - alpha * s) / beta;
            if (inside(t)) vertices.push_back({s, distance_clamp01(t)});
        }
    if (std::abs(alpha) > 0.0)
        for (const double t : {0.0, 1.0}) {
            const double s = (gamma - beta * t) / alpha;
            if (inside(s)) vertices.push_back({distance_clamp01(s), t});
        }
    return vertices;
}

/// The vertical distance of two segments: the least |z_P(s) - z_Q(t)| over the (s, t) where
/// P(s) and Q(t) are on one vertical. That set is convex (the unit square cut by the plan
/// equations: a point, a segment or the whole square) and the height difference affine on it,
/// so its least absolute value is at a vertex, or zero between two vertices of opposite sign.
SegmentClosest distance_vertical(const Vec3& p0, const Vec3& d1, const Vec3& q0, const Vec3& d2) {
    SegmentClosest result;
    result.found = false;
    const Vec2 u = d1.head<2>();
    const Vec2 v = d2.head<2>();
    const Vec2 w = q0.head<2>() - p0.head<2>(); // s u - t v = w
    const double lu = u.norm();
    const double lv = v.norm();
    const double scale = std::max({lu, lv, w.norm(), degenerate_segment_length});
    // Plan positions closer than this are the same vertical: round-off of the coordinates [m].
    const double plan_tolerance = parallel_sine_tolerance * scale;
    std::vector<DistanceParameters> vertices;
    const double cross = u.x() * v.y() - u.y() * v.x();
    if (lu <= degenerate_segment_length && lv <= degenerate_segment_length) {
        // Two verticals (or points): on one vertical when their plan points coincide.
        if (w.norm() <= plan_tolerance) vertices = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    } else if (lu > degenerate_segment_length && lv > degenerate_segment_length &&
               std::abs(cross) > parallel_sine_tolerance * lu * lv) {
        // Crossing directions in plan: one point (Cramer's rule on s u - t v = w).
        const double s = (w.x() * v.y() - w.y() * v.x()) / cross;
        const double t = (w.x() * u.y() - w.y() * u.x()) / cross;
        const double slack = plan_tolerance / std::max(lu, lv);
        if (s >= -slack && s <= 1.0 + slack && t >= -slack && t <= 1.0 + slack)
            vertices.push_back({distance_clamp01(s), distance_clamp01(t)});
    } else {
        // Parallel in plan (or one of them a vertical): on the common line when the other's
        // plan line passes through, along n . (s u - t v - w) = 0 with n along the longer one.
        const Vec2 along = lu >= lv ? Vec2(u / lu) : Vec2(v / lv);
        const Vec2 normal(-along.y(), along.x());
        if (std::abs(normal.dot(w)) <= plan_tolerance)
            vertices = distance_clip_to_square(
                along.dot(u), -along.dot(v), along.dot(w), plan_tolerance / std::max(lu, lv));
    }
    if (vertices.empty()) return result;
    const auto height = [&](const DistanceParameters& x) {
        return (p0.z() + x.s * d1.z()) - (q0.z() + x.t * d2.z());
    };
    DistanceParameters best = vertices.front();
    for (const auto& x : vertices)
        if (std::abs(height(x)) < std::abs(height(best))) best = x;
    for (const auto& x : vertices)
        for (const auto& y : vertices) {
            const double hx = height(x);
            const double hy = height(y);
            if (hx < 0.0 && hy > 0.0) {
                const double lambda = hx / (hx - hy);
                best = {x.s + lambda * (y.s - x.s), x.t + lambda * (y.t - x.t)};
            }
        }
    result.found = true;
    result.s = best.s;
    result.t = best.t;
    result.first = p0 + best.s * d1;
    result.second = q0 + best.t * d2;
    result.distance = std::abs(result.first.z() - result.second.z());
    return result;
}

/// Per segment of a polyline: the corners of its bounding box, to skip the pairs that cannot
/// come closer than the best found.
struct DistanceBox {
    Vec3 low = Vec3::Zero();
    Vec3 high = Vec3::Zero();
};

DistanceBox distance_box(const Vec3& a, const Vec3& b) {
    return {a.cwiseMin(b), a.cwiseMax(b)};
}

/// A lower bound of the distance of `kind` between points of two boxes (0 for vertical, which
/// the boxes do not bound).
double distance_box_gap(const DistanceBox& x, const DistanceBox& y, DistanceKind kind) {
    if (kind == DistanceKind::vertical) return 0.0;
    const Vec3 gap = (x.low - y.high).cwiseMax(y.low - x.high).cwiseMax(Vec3::Zero());
    return kind == DistanceKind::absolute ? gap.norm() : gap.head<2>().norm();
}

PolylinePoint
distance_polyline_point(const Polyline& p, std::size_t segment, double fraction, const Vec3& at) {
    PolylinePoint q;
    q.segment = segment;
    q.fraction = fraction;
    q.point = at;
    if (p.along.size() == p.nodes.size() && !p.along.empty()) {
        const std::size_t next = std::min(segment + 1, p.along.size() - 1);
        q.along = p.along[segment] + fraction * (p.along[next] - p.along[segment]);
    }
    return q;
}

} // namespace

SegmentClosest
closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, DistanceKind kind) {
    const Vec3 d1 = p1 - p0;
    const Vec3 d2 = q1 - q0;
    if (kind == DistanceKind::vertical) return distance_vertical(p0, d1, q0, d2);
    const bool plan = kind == DistanceKind::horizontal;
    const DistanceParameters x =
        plan ? distance_segment_parameters(
                   distance_plan(p0), distance_plan(d1), distance_plan(q0), distance_plan(d2))
             : distance_segment_parameters(p0, d1, q0, d2);
    SegmentClosest result;
    result.s = x.s;
    result.t = x.t;
    result.first = p0 + x.s * d1;
    result.second = q0 + x.t * d2;
    const Vec3 gap = result.first - result.second;
    result.distance = plan ? gap.head<2>().norm() : gap.norm();
    return result;
}

PolylineClosest least_distance(const Polyline& a, const Polyline& b, DistanceKind kind) {
    PolylineClosest best;
    if (a.nodes.empty() || b.nodes.empty()) return best;
    // A one-node polyline is one segment of zero length.
    const std::size_t na = std::max<std::size_t>(a.nodes.size() - 1, 1);
    const std::size_t nb = std::max<std::size_t>(b.nodes.size() - 1, 1);
    const auto end_of = [](const Polyline& p, std::size_t i) {
        return p.nodes[std::min(i + 1, p.nodes.size() - 1)];
    };
    std::vector<DistanceBox> boxes;
    boxes.reserve(nb);
    for (std::size_t j = 0; j < nb; ++j)
        boxes.push_back(distance_box(b.nodes[j], end_of(b, j)));
    for (std::size_t i = 0; i < na; ++i) {
        const Vec3& p0 = a.nodes[i];
        const Vec3 p1 = end_of(a, i);
        const DistanceBox box = distance_box(p0, p1);
        for (std::size_t j = 0; j < nb; ++j) {
            if (best.found && distance_box_gap(box, boxes[j], kind) >= best.distance) continue;
            const SegmentClosest c = closest_points(p0, p1, b.nodes[j], end_of(b, j), kind);
            if (!c.found || (best.found && !(c.distance < best.distance))) continue;
            best.found = true;
            best.distance = c.distance;
            best.first = distance_polyline_point(a, i, c.s, c.first);
            best.second = distance_polyline_point(b, j, c.t, c.second);
        }
    }
    return best;
}

Polyline line_geometry(const LineState& state, const LineForce& force) {
    Polyline p;
    if (!state.intact || !force.intact || state.is_table() || !force.solution.ok()) return p;
    const double anchor_depth = state.anchor_depth_or_fairlead();
    const Vec3 anchor(state.anchor.x(), state.anchor.y(), anchor_depth);
    if (force.fem) {
        // The finite-element nodes in the line's axes: x along LineState::plane from the
        // anchor, y to its left, z up.
        const Mat3 R = state.line_to_global();
        for (const auto& node : force.fem->nodes) {
            p.nodes.push_back(anchor + R * node.position);
            p.along.push_back(node.arc_length);
        }
        return p;
    }
    const Vec2 d = force.fairlead.head<2>() - state.anchor; // anchor -> fairlead
    const double span = d.norm();
    // A vertical line lies in the vertical plane of its azimuth (fairlead -> anchor).
    const Vec2 u =
        span > 0.0 ? Vec2(d / span) : Vec2(-std::cos(force.azimuth), -std::sin(force.azimuth));
    const line::LineEnds ends{span, force.fairlead.z(), anchor_depth};
    for (const auto& q : line::line_profile(state.model, ends, force.solution)) {
        p.nodes.emplace_back(
            state.anchor.x() + q.x * u.x(), state.anchor.y() + q.x * u.y(), q.depth);
        p.along.push_back(q.arc_length);
    }
    return p;
}

Polyline curve_geometry(const Curve& curve, const Vec6& pose, const DofModel& dof) {
    Polyline p;
    double along = 0.0;
    for (const auto& n : curve.nodes) {
        const Vec3 node = curve.global ? n : dof.to_global(pose, n);
        if (!p.nodes.empty()) along += (node - p.nodes.back()).norm();
        p.nodes.push_back(node);
        p.along.push_back(along);
    }
    return p;
}

Curve polyline_curve(const Polyline& polyline, std::string description) {
    Curve c;
    c.description = std::move(description);
    c.global = true;
    c.nodes = polyline.nodes;
    return c;
}

std::string_view to_string(DistanceKind kind) noexcept {
    switch (kind) {
    case DistanceKind::absolute:
        return "absolute";
    case DistanceKind::horizontal:
        return "horizontal";
    case DistanceKind::vertical:
        return "vertical";
    }
    return "absolute";
}

std::optional<DistanceKind> distance_kind(std::string_view name) noexcept {
    for (const DistanceKind kind :
         {DistanceKind::absolute, DistanceKind::horizontal, DistanceKind::vertical})
        if (name == to_string(kind)) return kind;
    return std::nullopt;
}

} // namespace hawser::mooring
