// The closest points of two segments against closed forms and a dense sampling, the least
// distance of polylines, and the geometry of lines and curves (mooring/distances.hpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/dof.hpp"
#include "hawser/mooring/distances.hpp"

namespace hawser::mooring {
namespace {

/// Exact inputs of a few metres: the closed forms agree to round-off [m].
constexpr double round_off = 1e-12;

TEST(SegmentDistance, SkewLinesMeetTheirCommonPerpendicular) {
    // Along x at z = 0 and along y at z = 3: the common perpendicular is the z axis at (0, 0).
    const auto c = closest_points({-1, 0, 0}, {1, 0, 0}, {0, -2, 3}, {0, 2, 3});
    EXPECT_NEAR(c.distance, 3.0, round_off);
    EXPECT_NEAR(c.s, 0.5, round_off);
    EXPECT_NEAR(c.t, 0.5, round_off);
    EXPECT_NEAR((c.first - Vec3(0, 0, 0)).norm(), 0.0, round_off);
    EXPECT_NEAR((c.second - Vec3(0, 0, 3)).norm(), 0.0, round_off);
}

TEST(SegmentDistance, SkewSegmentsWhosePerpendicularFallsOutsideEndAtAnEnd) {
    // The second segment only from y = 1 to 2: the closest point of it is its end at y = 1.
    const auto c = closest_points({-1, 0, 0}, {1, 0, 0}, {0, 1, 3}, {0, 2, 3});
    EXPECT_NEAR(c.distance, std::sqrt(10.0), round_off);
    EXPECT_NEAR(c.t, 0.0, round_off);
    EXPECT_NEAR(c.s, 0.5, round_off);
}

TEST(SegmentDistance, ParallelSegmentsGiveTheirSpacing) {
    // Parallel along x, 2 apart in y, overlapping over x in [0, 1]: distance 2 anywhere there.
    const auto c = closest_points({0, 0, 0}, {4, 0, 0}, {-3, 2, 0}, {1, 2, 0});
    EXPECT_NEAR(c.distance, 2.0, round_off);
    EXPECT_NEAR(c.first.y(), 0.0, round_off);
    EXPECT_GE(c.first.x(), -round_off);
    EXPECT_LE(c.first.x(), 1.0 + round_off);
    // Parallel and apart along their direction: end to end.
    const auto d = closest_points({0, 0, 0}, {1, 0, 0}, {3, 2, 0}, {5, 2, 0});
    EXPECT_NEAR(d.distance, std::hypot(2.0, 2.0), round_off);
    EXPECT_NEAR(d.s, 1.0, round_off);
    EXPECT_NEAR(d.t, 0.0, round_off);
    // Collinear and overlapping: zero.
    EXPECT_NEAR(closest_points({0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {3, 0, 0}).distance, 0, round_off);
}

TEST(SegmentDistance, IntersectingSegmentsAreZeroApartAtTheCrossing) {
    const auto c = closest_points({0, 0, 0}, {2, 2, 2}, {2, 0, 0}, {0, 2, 2});
    EXPECT_NEAR(c.distance, 0.0, round_off);
    EXPECT_NEAR((c.first - Vec3(1, 1, 1)).norm(), 0.0, round_off);
}

TEST(SegmentDistance, PointsAndEndpoints) {
    // A point against a segment: the perpendicular foot; point to point: their distance.
    const auto c = closest_points({1, 5, 0}, {1, 5, 0}, {0, 0, 0}, {4, 0, 0});
    EXPECT_NEAR(c.distance, 5.0, round_off);
    EXPECT_NEAR(c.t, 0.25, round_off);
    EXPECT_NEAR(closest_points({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}).distance, 5, round_off);
    // Sharing an end.
    EXPECT_NEAR(closest_points({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 7, 3}).distance, 0, round_off);
    // The end of one against the interior of the other.
    const auto e = closest_points({0, 0, 0}, {10, 0, 0}, {5, 1, 0}, {5, 9, 0});
    EXPECT_NEAR(e.distance, 1.0, round_off);
    EXPECT_NEAR(e.t, 0.0, round_off);
    EXPECT_NEAR(e.s, 0.5, round_off);
}

TEST(SegmentDistance, HorizontalIsThePlanAndVerticalTheCrossing) {
    // Crossing in plan at (1, 1), 5 apart vertically there.
    const Vec3 p0(0, 0, 10), p1(2, 2, 10), q0(2, 0, 5), q1(0, 2, 5);
    EXPECT_NEAR(closest_points(p0, p1, q0, q1, DistanceKind::horizontal).distance, 0, round_off);
    const auto v = closest_points(p0, p1, q0, q1, DistanceKind::vertical);
    ASSERT_TRUE(v.found);
    EXPECT_NEAR(v.distance, 5.0, round_off);
    EXPECT_NEAR((v.first - Vec3(1, 1, 10)).norm(), 0.0, round_off);
    // Apart in plan: no vertical distance; the horizontal one is the plan's.
    EXPECT_FALSE(
        closest_points({0, 0, 0}, {1, 0, 0}, {0, 1, 9}, {1, 1, 9}, DistanceKind::vertical).found);
    EXPECT_NEAR(closest_points({0, 0, 0}, {1, 0, 0}, {0, 1, 9}, {1, 1, 9}, DistanceKind::horizontal)
                    .distance,
                1.0,
                round_off);
    // Collinear in plan, one sloping through the other's height: zero where they meet.
    const auto w =
        closest_points({0, 0, 0}, {4, 0, 0}, {1, 0, -1}, {3, 0, 1}, DistanceKind::vertical);
    ASSERT_TRUE(w.found);
    EXPECT_NEAR(w.distance, 0.0, round_off);
    EXPECT_NEAR(w.first.x(), 2.0, round_off);
    // A vertical segment over a horizontal one: the gap to its lower end.
    const auto x =
        closest_points({1, 0, -7}, {1, 0, -2}, {0, 0, 0}, {4, 0, 0}, DistanceKind::vertical);
    ASSERT_TRUE(x.found);
    EXPECT_NEAR(x.distance, 2.0, round_off);
}

/// The least distance over a (n + 1)^2 grid of (s, t).
double sampled_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, int n) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            best = std::min(best, ((p0 + (p1 - p0) * i / n) - (q0 + (q1 - q0) * j / n)).norm());
    return best;
}

TEST(SegmentDistance, AgreesWithADenseSamplingAndIsNeverAbove) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
    const auto point = [&] {
        return Vec3(coordinate(random), coordinate(random), coordinate(random));
    };
    constexpr int samples = 400;
    for (int k = 0; k < 300; ++k) {
        const Vec3 p0 = point(), p1 = point(), q0 = point();
        // Every fifth pair parallel, every seventh with a point for a segment.
        Vec3 q1 = k % 5 == 0 ? Vec3(q0 + 0.7 * (p1 - p0)) : point();
        if (k % 7 == 0) q1 = q0;
        const auto c = closest_points(p0, p1, q0, q1);
        const double sampled = sampled_distance(p0, p1, q0, q1, samples);
        // The exact minimum is at most the sampled one, and the sampled one within one grid
        // step (|d1| + |d2|) / n of it: at most 2 * 17.3 / 400 ~ 0.09 m for these segments.
        EXPECT_LE(c.distance, sampled + round_off) << k;
        EXPECT_GE(c.distance, sampled - ((p1 - p0).norm() + (q1 - q0).norm()) / samples) << k;
        // The points are on the segments and as far apart as said.
        EXPECT_NEAR((c.first - c.second).norm(), c.distance, round_off);
        EXPECT_NEAR((c.first - (p0 + c.s * (p1 - p0))).norm(), 0.0, round_off);
    }
}

Polyline straight(std::vector<Vec3> nodes) {
    Polyline p;
    double along = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (i > 0) along += (nodes[i] - nodes[i - 1]).norm();
        p.along.push_back(along);
    }
    p.nodes = std::move(nodes);
    return p;
}

TEST(PolylineDistance, FindsTheClosestSegmentsAndWhereAlong) {
    const auto a = straight({{0, 0, 0}, {10, 0, 0}, {20, 0, 0}});
    const auto b = straight({{15, 5, 0}, {15, 2, 0}, {30, 2, 0}});
    const auto c = least_distance(a, b);
    ASSERT_TRUE(c.found);
    EXPECT_NEAR(c.distance, 2.0, round_off);
    EXPECT_EQ(c.first.segment, 1u);
    EXPECT_NEAR(c.first.along, 15.0, round_off);
    EXPECT_EQ(c.second.segment, 0u);
    EXPECT_NEAR(c.second.fraction, 1.0, round_off);
    // Symmetric.
    EXPECT_NEAR(least_distance(b, a).distance, c.distance, round_off);
    // A one-node polyline is a point; an empty one finds nothing.
    EXPECT_NEAR(least_distance(a, straight({{5, 0, 4}})).distance, 4.0, round_off);
    EXPECT_FALSE(least_distance(a, Polyline{}).found);
}

TEST(CurveGeometry, ALocalCurveMovesWithTheVessel) {
    Curve local;
    local.global = false;
    local.nodes = {{40, 0, -35}, {0, 40, -35}};
    Curve global = local;
    global.global = true;
    Vec6 pose = Vec6::Zero();
    pose << 100.0, -50.0, 0.0, 0.0, 0.0, std::numbers::pi / 2;
    const auto moved = curve_geometry(local, pose, DofModel::planar());
    // Heading 90 deg: vessel x (bow) points east, y (starboard) south.
    EXPECT_NEAR((moved.nodes[0] - Vec3(100, -10, -35)).norm(), 0.0, round_off);
    EXPECT_NEAR((moved.nodes[1] - Vec3(60, -50, -35)).norm(), 0.0, round_off);
    EXPECT_NEAR(moved.along[1], std::hypot(40.0, 40.0), round_off);
    // A global curve stays.
    EXPECT_EQ(curve_geometry(global, pose, DofModel::planar()).nodes, global.nodes);
    // The distance of a point fixed in the vessel to the moved curve does not change.
    const Vec3 bow = DofModel::planar().to_global(pose, {40, 0, -35});
    EXPECT_NEAR(least_distance(moved, straight({bow})).distance, 0.0, round_off);
}

} // namespace
} // namespace hawser::mooring
