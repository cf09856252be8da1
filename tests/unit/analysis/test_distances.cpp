// The distances of the example's lines and curves (analysis/distances.hpp): symmetric and
// positive between lines, zero for a curve through a line, a vessel-axes curve that moves with
// the vessel, and the line geometry file read back as the lines' curves.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/distances.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/mooring_file.hpp"

namespace hawser::analysis {
namespace {

const Case& semi_distances_case() {
    static const Case c = Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                     "semi-400m" / "case.toml");
    return c;
}

const LineGeometry& line_of(const DistanceAnalysis& a, int number) {
    return *std::find_if(
        a.lines.begin(), a.lines.end(), [number](const auto& l) { return l.number == number; });
}

/// Differences of sums of a few coordinates of some hundred metres: round-off [m].
constexpr double coordinate_round_off = 1e-9;

TEST(Distances, BetweenTwoLinesSymmetricAndPositive) {
    const auto r = distances(semi_distances_case());
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_GE(r.lines.size(), 2u);
    const auto ab = object_distance(r, {false, 1}, {false, 2}, mooring::DistanceKind::absolute);
    const auto ba = object_distance(r, {false, 2}, {false, 1}, mooring::DistanceKind::absolute);
    ASSERT_TRUE(ab.closest.found && ba.closest.found);
    EXPECT_GT(ab.closest.distance, 0.0);
    EXPECT_NEAR(ab.closest.distance, ba.closest.distance, coordinate_round_off);
    // The points are on the lines: between the anchor and the fairlead in arc length.
    const auto& line1 = line_of(r, 1).polyline;
    EXPECT_GE(ab.closest.first.along, 0.0);
    EXPECT_LE(ab.closest.first.along, line1.along.back());
    // Every pair of lines with a shape is in the table once, with the same distance.
    const auto shaped = std::count_if(
        r.lines.begin(), r.lines.end(), [](const auto& l) { return !l.polyline.nodes.empty(); });
    EXPECT_EQ(static_cast<long>(r.line_pairs.size()), shaped * (shaped - 1) / 2);
    EXPECT_NEAR(r.line_pairs.front().closest.distance, ab.closest.distance, coordinate_round_off);
    // Each line's polyline runs from its anchor to its fairlead.
    const auto& state = semi_distances_case().positioning().lines.front();
    EXPECT_NEAR((line1.nodes.front().head<2>() - state.anchor).norm(), 0.0, coordinate_round_off);
    // The catenary profile closes on the fairlead to the closure tolerance (1e-10 of the line).
    EXPECT_NEAR((line1.nodes.back() - state.fairlead).norm(), 0.0, 1e-6);
}

TEST(Distances, ACurveThroughALineIsAtZero) {
    const auto& c = semi_distances_case();
    const auto initial = distances(c);
    const auto& line = line_of(initial, 3).polyline;
    ASSERT_GT(line.nodes.size(), 10u);
    // A vertical curve through the middle of a segment of the line's profile: the line as the
    // distance sees it (the profile, NEL elements per segment) passes through it.
    const std::size_t k = line.nodes.size() / 2;
    const Vec3 middle = 0.5 * (line.nodes[k] + line.nodes[k + 1]);
    mooring::Curve through;
    through.global = true;
    through.nodes = {middle - Vec3(0, 0, 20), middle + Vec3(0, 0, 20)};
    const std::vector<mooring::Curve> curves{through};
    DistanceRequest request;
    request.curves = &curves;
    const auto r = distances(c, request);
    const auto pair = object_distance(r, {false, 3}, {true, 1}, mooring::DistanceKind::absolute);
    ASSERT_TRUE(pair.closest.found);
    EXPECT_NEAR(pair.closest.distance, 0.0, coordinate_round_off);
    EXPECT_EQ(pair.closest.first.segment, k);
    EXPECT_NEAR(pair.closest.first.along, 0.5 * (line.along[k] + line.along[k + 1]), 1e-6);
    // Horizontally too; vertically the crossing in plan is at the same point.
    const auto h = object_distance(r, {false, 3}, {true, 1}, mooring::DistanceKind::horizontal);
    EXPECT_NEAR(h.closest.distance, 0.0, coordinate_round_off);
    const auto v = object_distance(r, {false, 3}, {true, 1}, mooring::DistanceKind::vertical);
    ASSERT_TRUE(v.closest.found);
    EXPECT_NEAR(v.closest.distance, 0.0, coordinate_round_off);
}

TEST(Distances, AVesselAxesCurveMovesWithTheVessel) {
    const auto& c = semi_distances_case();
    const auto& state = c.positioning().lines.front();
    // A short LOCAL curve through line 1's fairlead and a GLOBAL one through where it is at the
    // mooring file's position.
    mooring::Curve local;
    local.global = false;
    local.nodes = {state.fairlead_local + Vec3(0, 0, -5), state.fairlead_local + Vec3(0, 0, 5)};
    mooring::Curve global;
    global.global = true;
    global.nodes = {state.fairlead + Vec3(0, 0, -5), state.fairlead + Vec3(0, 0, 5)};
    const std::vector<mooring::Curve> curves{local, global};
    DistanceRequest request;
    request.curves = &curves;
    const auto here = distances(c, request);
    request.at_equilibrium = true;
    const auto there = distances(c, request);
    ASSERT_TRUE(here.ok() && there.ok()) << there.message;
    EXPECT_TRUE(there.at_equilibrium);
    const double offset = (there.pose.head<2>() - here.pose.head<2>()).norm();
    ASSERT_GT(offset, 1.0); // the storm moves the vessel some metres
    for (const auto* r : {&here, &there}) {
        const auto d = object_distance(*r, {false, 1}, {true, 1}, mooring::DistanceKind::absolute);
        // The fairlead is the profile's last node: at the curve, to the profile's closure.
        EXPECT_NEAR(d.closest.distance, 0.0, 1e-6);
    }
    EXPECT_NEAR(object_distance(here, {false, 1}, {true, 2}, mooring::DistanceKind::absolute)
                    .closest.distance,
                0.0,
                1e-6);
    // At the equilibrium the earth-fixed curve stays behind; the fairlead moved by the offset
    // and the yaw, at least some metres.
    EXPECT_GT(object_distance(there, {false, 1}, {true, 2}, mooring::DistanceKind::absolute)
                  .closest.distance,
              0.5 * offset);
}

TEST(Distances, TheLineGeometryFileReadsBackAsTheLines) {
    const auto r = distances(semi_distances_case());
    const auto curves = line_geometry_curves(r, {1, 4, 7});
    ASSERT_EQ(curves.size(), 3u);
    mooring::MooringSystem file;
    file.curves = curves;
    const auto back = io::read_mooring_text(io::write_mooring_file(file), "LINEGEOM.DAT").curves;
    ASSERT_EQ(back.size(), 3u);
    const int numbers[] = {1, 4, 7};
    for (std::size_t i = 0; i < back.size(); ++i) {
        const auto& line = line_of(r, numbers[i]).polyline;
        EXPECT_TRUE(back[i].global);
        EXPECT_NE(back[i].description.find(std::to_string(numbers[i])), std::string::npos);
        ASSERT_EQ(back[i].nodes.size(), line.nodes.size());
        for (std::size_t k = 0; k < line.nodes.size(); ++k)
            for (int j = 0; j < 3; ++j)
                // The file's reals have 6 significant digits: half a unit of the sixth.
                EXPECT_NEAR(back[i].nodes[k](j),
                            line.nodes[k](j),
                            5e-6 * std::abs(line.nodes[k](j)) + 1e-9);
    }
    // Every line with a shape (0 = all), more than MIMOSA's 10 curves, reads back in order; a
    // line that is not there is refused.
    const auto shaped = std::count_if(
        r.lines.begin(), r.lines.end(), [](const auto& l) { return !l.polyline.nodes.empty(); });
    ASSERT_GT(shaped, io::mooring_limits::mimosa_max_curves);
    mooring::MooringSystem all;
    all.curves = line_geometry_curves(r, {});
    ASSERT_EQ(static_cast<std::ptrdiff_t>(all.curves.size()), shaped);
    const auto all_back = io::read_mooring_text(io::write_mooring_file(all), "all.dat").curves;
    ASSERT_EQ(all_back.size(), all.curves.size());
    for (std::size_t i = 0; i < all_back.size(); ++i)
        EXPECT_EQ(all_back[i].nodes.size(), all.curves[i].nodes.size())
            << all.curves[i].description;
    EXPECT_THROW((void)line_geometry_curves(r, {99}), InputError);
}

TEST(Distances, AFiniteElementLineIsItsNodes) {
    const Case c = Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                              "semi-400m-fem" / "case.toml");
    const auto r = distances(c);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto& state = c.positioning().lines.front();
    ASSERT_TRUE(state.finite_element);
    const auto& line = line_of(r, state.number).polyline;
    ASSERT_EQ(line.nodes.size(), state.fem->nodes.size());
    // Anchor first, fairlead last, arc lengths of the mesh: the nodes as solved, moved into
    // global axes (round-off of the rotation of coordinates of some hundred metres).
    EXPECT_NEAR((line.nodes.front().head<2>() - state.anchor).norm(), 0.0, coordinate_round_off);
    EXPECT_NEAR((line.nodes.back() - state.fairlead).norm(), 0.0, 1e-6);
    EXPECT_NEAR(line.along.back(), state.fem->nodes.back().arc_length, coordinate_round_off);
}

} // namespace
} // namespace hawser::analysis
