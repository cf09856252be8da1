// The plots of finite-element lines (LINPTY 3, examples/semi-400m-fem): the profiles, the plan
// and the elevation draw the nodes of each line's static solution (LineState::fem), out of its
// vertical plane under the current; the catenary lines of the same case keep their catenary.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/report/plot_figure.hpp"

namespace hawser::report {
namespace {

/// The series hold the nodes' coordinates moved to the anchor and turned into global axes:
/// only the round-off of that sum (of ~2 km coordinates) separates them [m].
constexpr double node_round_off = 1e-9;
/// A current of 0.3-1 m/s across a 1.8 km line pushes its middle metres out of its plane; a
/// centimetre is far above round-off and far below that [m].
constexpr double out_of_plane = 0.01;

const analysis::Case& fem_example() {
    static const analysis::Case c = analysis::Case::load(
        std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m-fem" / "case.toml");
    return c;
}

const PlotSeries* series_named(const PlotPanel& p, const std::string& name) {
    for (const auto& s : p.series)
        if (s.name == name) return &s;
    return nullptr;
}

TEST(PlotFigureFem, ProfilesAreTheFiniteElementNodes) {
    const auto& system = fem_example().positioning();
    const auto f = profiles_figure(system);
    int fem_lines = 0;
    for (const auto& line : system.lines) {
        SCOPED_TRACE("line " + std::to_string(line.number));
        const auto* s = series_named(f.panels[0], "line " + std::to_string(line.number));
        if (line.is_table()) continue; // a direct table has no profile
        ASSERT_NE(s, nullptr);
        if (!line.finite_element) {
            // A catenary line: its catenary profile, as before.
            const auto profile = line::line_profile(line.model, line.ends(), line.solution);
            ASSERT_EQ(s->x.size(), profile.size());
            for (std::size_t i = 0; i < profile.size(); ++i) {
                EXPECT_EQ(s->x[i], profile[i].x);
                EXPECT_EQ(s->y[i], -profile[i].depth);
            }
            continue;
        }
        ++fem_lines;
        ASSERT_NE(line.fem, nullptr);
        const auto& nodes = line.fem->nodes;
        // Golden check of the series: node by node, the distance along the line's plane and
        // the height above still water.
        ASSERT_EQ(s->x.size(), nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            EXPECT_NEAR(s->x[i], nodes[i].position.x(), node_round_off) << i;
            EXPECT_NEAR(s->y[i], nodes[i].position.z() - *line.anchor_depth, node_round_off) << i;
        }
        EXPECT_NEAR(s->y.back(), -line.fairlead.z(), 1e-6);
    }
    EXPECT_EQ(fem_lines, 4); // lines 1, 2, 3 and 5 (examples/semi-400m-fem/README.md)
}

TEST(PlotFigureFem, PlanShowsTheNodesOutOfThePlaneUnderCurrent) {
    const auto& system = fem_example().positioning();
    const auto f = layout_figure(system, {}, {.include_curves = false});
    ASSERT_EQ(f.panels.size(), 2U);
    for (const auto& line : system.lines) {
        if (!line.finite_element) continue;
        SCOPED_TRACE("line " + std::to_string(line.number));
        const std::string name = "line " + std::to_string(line.number);
        const auto* plan = series_named(f.panels[0], name);
        const auto* elevation = series_named(f.panels[1], name);
        ASSERT_NE(plan, nullptr);
        ASSERT_NE(elevation, nullptr);
        const auto& nodes = line.fem->nodes;
        ASSERT_EQ(plan->x.size(), nodes.size());
        ASSERT_EQ(elevation->x.size(), nodes.size());
        const Mat3 R = line.line_to_global();
        double widest = 0.0;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const Vec3 g = R * nodes[i].position; // north, east, down from the anchor
            EXPECT_NEAR(plan->x[i], line.anchor.y() + g.y(), node_round_off) << i;
            EXPECT_NEAR(plan->y[i], line.anchor.x() + g.x(), node_round_off) << i;
            // The elevation's plane points north (the default direction 0).
            EXPECT_NEAR(elevation->x[i], line.anchor.x() + g.x(), node_round_off) << i;
            EXPECT_NEAR(elevation->y[i], -(*line.anchor_depth + g.z()), node_round_off) << i;
            widest = std::max(widest, std::abs(nodes[i].position.y()));
        }
        // The ends of the drawn line are the anchor and the fairlead.
        EXPECT_NEAR(plan->x.back(), line.fairlead.y(), 1e-6);
        EXPECT_NEAR(plan->y.back(), line.fairlead.x(), 1e-6);
        // The current pushes the line out of its vertical plane, and the plan shows it.
        EXPECT_GT(widest, out_of_plane);
    }
}

} // namespace
} // namespace hawser::report
