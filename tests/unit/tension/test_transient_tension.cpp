// The maximum tension during the transient after a line break with the significant WF and LF
// motion added (manual 3.7.10): the example's line 12 breaking in the storm. Each tension is the
// line solved again with its fairlead moved along the line's horizontal projection by the
// significant offsets of the motion about the pose of the maximum.

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/response/motion.hpp"

namespace hawser::tension {
namespace {

std::filesystem::path example(const char* file) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / file;
}

// Both sides solve the same line to the closure tolerance (1e-10 of its length): far below 0.1 N.
constexpr double solver_agreement = 0.1; // [N]

TEST(TransientTension, TheSignificantMotionsAreAddedAlongTheLine) {
    const analysis::Case c = analysis::Case::load(example("case.toml"));
    analysis::TransientRequest request;
    request.transient.broken_lines = {12};
    const analysis::TransientAnalysis r = analysis::transient(c, request);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.tension_maximum);
    const TransientTensionMaximum& m = *r.tension_maximum;
    ASSERT_TRUE(m.ok()) << m.message;
    EXPECT_EQ(m.line, r.transient.max_tension.line);
    EXPECT_DOUBLE_EQ(m.time, r.transient.max_tension.time);
    EXPECT_NEAR(m.quasi_static.tension, r.transient.max_tension.value, solver_agreement);
    EXPECT_GT(m.wf_offset, 0.0);
    EXPECT_GT(m.lf_offset, 0.0);
    // Tension grows away from the anchor: each motion adds, both add most.
    EXPECT_GT(m.with_wf.tension, m.quasi_static.tension);
    EXPECT_GT(m.with_lf.tension, m.quasi_static.tension);
    EXPECT_GT(m.with_lf_and_wf.tension, std::max(m.with_wf.tension, m.with_lf.tension));
    EXPECT_NEAR(*m.with_lf_and_wf.safety_factor * m.with_lf_and_wf.tension,
                m.breaking_strength,
                1e-9 * m.breaking_strength);

    // Independently: the motion about the pose of the maximum, its fairlead statistics along the
    // line, and the line solved at the moved fairlead.
    const auto step = std::ranges::find(r.transient.time, m.time) - r.transient.time.begin();
    const Vec6& pose = r.transient.pose[static_cast<std::size_t>(step)];
    mooring::PositioningSystem damaged = c.positioning();
    damaged.lines = r.transient.lines;
    const response::MotionResult motion =
        response::motion_analysis(damaged, c.loads(), *c.vessel(), pose, c.file().motion_options);
    const mooring::MooringForce force =
        mooring::mooring_force(damaged.lines, pose, damaged.positioning);
    std::size_t i = 0;
    while (damaged.lines[i].number != m.line)
        ++i;
    std::size_t f = 0;
    while (motion.fairleads[f].line != m.line)
        ++f;
    // LF statistics are computed the same way on both sides: equal to round-off; WF too.
    EXPECT_NEAR(m.wf_offset, motion.fairleads[f].motion.wf->position.significant, 1e-9);
    EXPECT_NEAR(m.lf_offset, motion.fairleads[f].motion.lf->significant, 1e-9);
    const mooring::LineState& state = damaged.lines[i];
    const line::LineSolution& at_max = force.lines[i].solution;
    const line::LineSolution moved =
        line::solve_line_ends(state.model,
                              {at_max.horizontal_distance + std::hypot(m.wf_offset, m.lf_offset),
                               force.lines[i].fairlead.z(),
                               *state.anchor_depth});
    ASSERT_TRUE(moved.ok()) << moved.message;
    EXPECT_NEAR(m.with_lf_and_wf.tension, moved.fairlead_tension, solver_agreement);
}

} // namespace
} // namespace hawser::tension
