// Quasi-static line tension (2.70)-(2.75): the positions of the construction on a line whose
// tension is linear in the distance (so every increment is known in closed form), both branches
// of the WF-base rule (2.74), and the example's tensions recomputed independently through the
// line solver at the offsets the motion analysis gives.

#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/tension/quasi_static.hpp"

namespace hawser::tension {
namespace {

// A direct-table line whose tension rises linearly with the distance: T = T0 + k (x - x0).
constexpr double x0 = 1000.0;         // [m]
constexpr double t0 = 1.0e6;          // [N]
constexpr double slope = 2.0e4;       // k [N/m]
constexpr double table_start = 900.0; // [m]
constexpr double table_step = 25.0;   // [m]
constexpr int table_rows = 9;

double linear_tension(double x) {
    return t0 + slope * (x - x0);
}

mooring::LineState linear_table_line() {
    std::vector<line::CharacteristicPoint> rows;
    for (int i = 0; i < table_rows; ++i) {
        line::CharacteristicPoint p;
        p.horizontal_distance = table_start + table_step * i;
        p.tension = linear_tension(p.horizontal_distance);
        p.horizontal = p.tension;
        p.anchor_tension = 0.5 * p.tension;
        rows.push_back(p);
    }
    mooring::LineState state;
    state.number = 7;
    state.table = line::TableCharacteristic(rows);
    state.breaking_strength = 8.0e6;
    state.solution = state.table->solution_at(x0);
    return state;
}

FairleadOffsets constant_offsets(OffsetStatistics lf, OffsetStatistics wf) {
    return {[lf](const Vec2&) { return lf; }, [wf](const Vec2&) { return wf; }};
}

// The monotone cubic of a linear table is that line (its slopes are the secants), so the tensions
// are exact to round-off of numbers of 1e6 N: 1e-6 N.
constexpr double exact = 1e-6; // [N]

TEST(QuasiStaticTension, ALinearLineGivesStiffnessTimesTheOffsets) {
    const mooring::LineState state = linear_table_line();
    const LinePlane plane(state, state.solution, false, {});
    const OffsetStatistics lf{1.3, 2.6, 5.2};
    const QuasiStaticTension q = quasi_static_tension(plane, constant_offsets(lf, {}));
    ASSERT_TRUE(q.ok()) << q.message;
    EXPECT_NEAR(q.mean.solution.fairlead_tension, t0, exact);
    EXPECT_NEAR(q.max.lf_sdev.solution.fairlead_tension - t0, slope * lf.sdev, exact);
    EXPECT_NEAR(q.max.lf_significant.solution.fairlead_tension - t0, slope * lf.significant, exact);
    EXPECT_NEAR(q.max.lf_extreme.solution.fairlead_tension - t0, slope * lf.extreme, exact);
    // The minimum side: the same offsets towards the anchor.
    EXPECT_NEAR(q.min.lf_sdev.solution.fairlead_tension - t0, -slope * lf.sdev, exact);
    EXPECT_NEAR(q.min.lf_extreme.solution.fairlead_tension - t0, -slope * lf.extreme, exact);
    // Without WF motion xi_1 = xi_sign^LF < xi_2 = xi_extr^LF: the WF base is the LF extreme and
    // the total is the static + LF extreme tension.
    EXPECT_TRUE(q.max.base_after_lf_extreme);
    EXPECT_NEAR(q.max.wf_extreme.solution.fairlead_tension, t0 + slope * lf.extreme, exact);
}

TEST(QuasiStaticTension, TheWfBaseFollowsTheLfExtremeWhenLfDominates) {
    // xi_1 = |2 + 2| = 4 < xi_2 = |6 + 1| = 7: r_b = r0 + 6 + (1 - 2) = r0 + 5 m (2.74).
    const mooring::LineState state = linear_table_line();
    const LinePlane plane(state, state.solution, false, {});
    const QuasiStaticTension q =
        quasi_static_tension(plane, constant_offsets({1.0, 2.0, 6.0}, {0.5, 1.0, 2.0}));
    ASSERT_TRUE(q.ok()) << q.message;
    EXPECT_TRUE(q.max.base_after_lf_extreme);
    EXPECT_NEAR(q.max.wf_base.position.x(), x0 + 5.0, 1e-12 * x0);
    EXPECT_NEAR(q.max.wf_extreme.position.x(), x0 + 7.0, 1e-12 * x0);
    EXPECT_NEAR(q.max.wf_extreme.solution.fairlead_tension, linear_tension(x0 + 7.0), exact);
    EXPECT_TRUE(q.min.base_after_lf_extreme);
    EXPECT_NEAR(q.min.wf_base.position.x(), x0 - 5.0, 1e-12 * x0);
    EXPECT_NEAR(q.min.wf_extreme.position.x(), x0 - 7.0, 1e-12 * x0);
}

TEST(QuasiStaticTension, TheWfBaseIsR1WhenWfDominates) {
    // xi_1 = |2 + 8| = 10 >= xi_2 = |2 + 4| = 6: r_b = r1 = r0 + 2 m, total at r0 + 10 m.
    const mooring::LineState state = linear_table_line();
    const LinePlane plane(state, state.solution, false, {});
    const QuasiStaticTension q =
        quasi_static_tension(plane, constant_offsets({1.0, 2.0, 2.0}, {2.0, 4.0, 8.0}));
    ASSERT_TRUE(q.ok()) << q.message;
    EXPECT_FALSE(q.max.base_after_lf_extreme);
    EXPECT_NEAR(q.max.wf_base.position.x(), x0 + 2.0, 1e-12 * x0);
    EXPECT_NEAR(q.max.wf_sdev.solution.fairlead_tension - q.max.wf_base.solution.fairlead_tension,
                slope * 2.0,
                exact);
    EXPECT_NEAR(q.max.wf_extreme.position.x(), x0 + 10.0, 1e-12 * x0);
}

TEST(QuasiStaticTension, TheBranchPointBelongsToR1) {
    // xi_1 = |1 + 3| = 4 = xi_2 = |3 + 1| = 4: the corrected (2.74) takes r_b = r1 when xi_1 >=
    // xi_2.
    const mooring::LineState state = linear_table_line();
    const LinePlane plane(state, state.solution, false, {});
    const QuasiStaticTension q =
        quasi_static_tension(plane, constant_offsets({0.5, 1.0, 3.0}, {0.5, 1.0, 3.0}));
    ASSERT_TRUE(q.ok()) << q.message;
    EXPECT_FALSE(q.max.base_after_lf_extreme);
    EXPECT_NEAR(q.max.wf_base.position.x(), x0 + 1.0, 1e-12 * x0);
}

// The shipped example in its storm ----------------------------------------------------------

std::filesystem::path example(const char* file) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / file;
}

// Both sides solve the same line to the closure tolerance (1e-10 of its length, 0.2 um): with
// line stiffnesses of some 1e5 N/m the tensions agree to far better than 0.1 N.
constexpr double solver_agreement = 0.1; // [N]

TEST(QuasiStaticTension, TheExampleLfTensionIsTheLineSolvedAtTheFairleadOffset) {
    const analysis::Case c = analysis::Case::load(example("case.toml"));
    const analysis::TensionAnalysis r = analysis::tension(c);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.tension.lines.size(), r.motion.fairleads.size());
    const mooring::MooringForce mean = mooring::mooring_force(
        c.positioning().lines, r.equilibrium.solution.pose, c.positioning().positioning);
    for (std::size_t i = 0; i < r.tension.lines.size(); ++i) {
        const mooring::LineState& state = c.positioning().lines[i];
        if (state.is_table()) continue;
        const LineTension& t = r.tension.lines[i];
        ASSERT_TRUE(t.ok()) << t.message;
        // The motion analysis's own statistics of the fairlead along the line (3-DOF: the
        // gradient is horizontal, away from the anchor).
        const auto& lf = *r.motion.fairleads[i].motion.lf;
        const line::LineSolution& m = mean.lines[i].solution;
        const double depth = mean.lines[i].fairlead.z();
        const double anchor_depth = *state.anchor_depth;
        const auto tension_at = [&](double offset) {
            const line::LineSolution s = line::solve_line_ends(
                state.model, {m.horizontal_distance + offset, depth, anchor_depth});
            EXPECT_TRUE(s.ok()) << s.message;
            return s.fairlead_tension;
        };
        EXPECT_NEAR(t.max.static_tension, m.fairlead_tension, solver_agreement)
            << "line " << t.line;
        EXPECT_NEAR(t.max.lf_sdev, tension_at(lf.sigma) - m.fairlead_tension, solver_agreement)
            << "line " << t.line;
        EXPECT_NEAR(t.max.lf_extreme, tension_at(lf.max) - m.fairlead_tension, solver_agreement)
            << "line " << t.line;
        EXPECT_NEAR(t.min.lf_extreme, tension_at(-lf.max) - m.fairlead_tension, solver_agreement)
            << "line " << t.line;
        // The total: the WF extreme offset from the WF base along the same horizontal direction.
        const auto& wf = *r.motion.fairleads[i].motion.wf;
        const double base = t.quasi_static.max.wf_base.position.x() - m.horizontal_distance;
        EXPECT_NEAR(t.max.total, tension_at(base + wf.position.extreme.value), solver_agreement)
            << "line " << t.line;
        // Segment and anchor rows come from the same solutions: the top segment is the fairlead.
        ASSERT_FALSE(t.segments.empty());
        EXPECT_NEAR(t.segments.back().max.total, t.max.total, solver_agreement);
        EXPECT_LE(t.anchor.max.total, t.max.total);
    }
}

TEST(QuasiStaticTension, InSixDofTheGradientHasItsVerticalPart) {
    const analysis::Case c = analysis::Case::load(example("case-6dof.toml"));
    const analysis::TensionAnalysis r = analysis::tension(c);
    ASSERT_TRUE(r.ok()) << r.message;
    const mooring::LineState& state = c.positioning().lines[0];
    const LineTension& t = r.tension.lines[0];
    const QuasiStaticTension& q = t.quasi_static;
    // A catenary's top tension grows as the fairlead rises: dT/dz > 0.
    EXPECT_GT(q.max.lf_direction.y(), 0.0);
    EXPECT_NEAR(q.max.lf_direction.norm(), 1.0, 1e-12);
    // The sample at r0 + sigma u0 is the line solved there, recomputed through the line solver.
    const Vec2 at = q.max.lf_sdev.position;
    const double anchor_depth = *state.anchor_depth;
    const line::LineSolution s =
        line::solve_line_ends(state.model, {at.x(), anchor_depth - at.y(), anchor_depth});
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_NEAR(q.max.lf_sdev.solution.fairlead_tension, s.fairlead_tension, solver_agreement);
    EXPECT_NEAR((at - q.mean.position).dot(q.max.lf_direction), q.max.lf.sdev, 1e-9);
}

} // namespace
} // namespace hawser::tension
