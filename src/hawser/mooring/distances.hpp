#pragma once
// Distances between mooring lines and curves (manual 3.4.1.3, 3.4.4 items 8 and 9;
// docs/theory/distances.md): the 3-D polyline of a line as it hangs at a pose and of a curve of
// CURVE DATA, the closest points of two straight segments and the least distance between two
// polylines, absolute (3-D), horizontal (in plan) or vertical (where they cross in plan).
// Global axes throughout: X1 north, X2 east, X3 down [m].

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

/// A polyline in global axes: its nodes joined by straight segments, and a running coordinate
/// of each node (a line's unstretched arc length from the anchor, a curve's length along it from
/// its first node) [m].
struct Polyline {
    std::vector<Vec3> nodes;
    std::vector<double> along; ///< one per node, non-decreasing [m]
};

/// Which distance: the length of the 3-D vector between the points, of its horizontal part (the
/// polylines' projections on the horizontal plane), or of its vertical part between points on
/// one vertical (where the projections cross).
enum class DistanceKind { absolute, horizontal, vertical };
/// "absolute", "horizontal", "vertical".
[[nodiscard]] std::string_view to_string(DistanceKind kind) noexcept;
/// The kind of a name as to_string writes it; nullopt for another name.
[[nodiscard]] std::optional<DistanceKind> distance_kind(std::string_view name) noexcept;

/// Segments shorter than this are points, and two segments whose directions make a sine below
/// this relative tolerance are parallel [m, -].
inline constexpr double degenerate_segment_length = 1e-9;
inline constexpr double parallel_sine_tolerance = 1e-12;

/// The closest points of two segments p0-p1 and q0-q1.
struct SegmentClosest {
    /// false for a vertical distance between segments that do not meet in plan
    bool found = true;
    double distance = std::numeric_limits<double>::infinity(); ///< of its kind [m]
    double s = 0.0;             ///< where on p0-p1: p0 + s (p1 - p0), 0 <= s <= 1 [-]
    double t = 0.0;             ///< where on q0-q1 [-]
    Vec3 first = Vec3::Zero();  ///< the point on p0-p1 [m]
    Vec3 second = Vec3::Zero(); ///< the point on q0-q1 [m]
};

/// The closest points of the segments p0-p1 and q0-q1 in the sense of `kind`: exact (the
/// minimum of the quadratic distance over the unit square of (s, t)), also for parallel,
/// intersecting and zero-length segments, where one of the closest pairs is returned.
[[nodiscard]] SegmentClosest closest_points(const Vec3& p0,
                                            const Vec3& p1,
                                            const Vec3& q0,
                                            const Vec3& q1,
                                            DistanceKind kind = DistanceKind::absolute);

/// Where on a polyline a closest point is.
struct PolylinePoint {
    std::size_t segment = 0;   ///< between nodes `segment` and `segment` + 1 (0-based)
    double fraction = 0.0;     ///< from node `segment` towards the next [-]
    double along = 0.0;        ///< the running coordinate there (Polyline::along interpolated) [m]
    Vec3 point = Vec3::Zero(); ///< global [m]
};

/// The least distance between two polylines.
struct PolylineClosest {
    /// false when a polyline has no node, or (vertical) the two never cross in plan
    bool found = false;
    double distance = std::numeric_limits<double>::infinity(); ///< [m]
    PolylinePoint first, second;
};

/// The least distance of `kind` between the polylines `a` and `b` (every pair of segments; a
/// one-node polyline is a point). The first pair found of equal least distance is kept.
[[nodiscard]] PolylineClosest
least_distance(const Polyline& a, const Polyline& b, DistanceKind kind = DistanceKind::absolute);

/// The intact line `state` as it hangs with its fairlead where `force` (the line at some pose,
/// MooringForce::lines) puts it, anchor to fairlead: a finite-element line's nodes (its 3-D
/// shape in the current), else the catenary profile in the vertical plane through anchor and
/// fairlead (line::line_profile: NEL elements per segment and the touchdown point). Empty for a
/// broken line, a line whose solve failed and a direct-table line (no make-up, no shape).
[[nodiscard]] Polyline line_geometry(const LineState& state, const LineForce& force);

/// The curve `curve` in global axes with the vessel at `pose`: a LOCAL (vessel-axes) curve's
/// nodes at p + T r (dof.to_global), a GLOBAL one's as given; `along` is the length along it.
[[nodiscard]] Polyline curve_geometry(const Curve& curve, const Vec6& pose, const DofModel& dof);

/// A polyline as a GLOBAL curve of CURVE DATA described by `description` (STORE LINE GEOMETRY
/// ON FILE).
[[nodiscard]] Curve polyline_curve(const Polyline& polyline, std::string description);

} // namespace hawser::mooring
