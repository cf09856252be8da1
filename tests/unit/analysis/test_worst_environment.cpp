// The worst-environment sweep: the case's own heading gives the case's own equilibrium force,
// and the worst heading of each quantity is the largest of the sweep.

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/worst_environment.hpp"
#include "hawser/assess/headings.hpp"

namespace hawser::analysis {
namespace {

const Case& worst_semi() {
    static const Case c = Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                     "semi-400m" / "case.toml");
    return c;
}

TEST(WorstEnvironment, TheCasesOwnHeadingIsTheCaseAsGiven) {
    const Case& c = worst_semi();
    const double own = *assess::reference_direction(c.sea_state());
    WorstEnvironmentRequest request;
    request.headings = {own};
    const auto r = worst_environment(c, request);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto e = equilibrium(c);
    ASSERT_TRUE(e.ok()) << e.message;
    const Vec6 f = e.equilibrium.forces.environment.total();
    // The same sea state and the same solver: the same force, to round-off of the rotation into
    // global axes.
    EXPECT_NEAR(r.headings[0].force, std::hypot(f[0], f[1]), 1e-9 * r.headings[0].force);
    ASSERT_TRUE(r.headings[0].offset);
    EXPECT_DOUBLE_EQ(*r.headings[0].offset, e.equilibrium.offset_distance);
}

TEST(WorstEnvironment, TheWorstHeadingsAreTheLargestOfTheSweep) {
    WorstEnvironmentRequest request;
    request.line = 12;
    const auto r = worst_environment(worst_semi(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.headings.size(), 24u); // a full turn every 15 degrees
    ASSERT_TRUE(r.worst_force && r.worst_offset && r.worst_line_tension);
    for (const auto& h : r.headings) {
        EXPECT_LE(h.force, r.headings[*r.worst_force].force);
        EXPECT_LE(*h.offset, *r.headings[*r.worst_offset].offset);
        EXPECT_LE(*h.line_tension, *r.headings[*r.worst_line_tension].line_tension);
    }
}

TEST(WorstEnvironment, ALineTheCaseHasNotIsRefused) {
    WorstEnvironmentRequest request;
    request.line = 99;
    try {
        (void)worst_environment(worst_semi(), request);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().field, "line");
    }
}

} // namespace
} // namespace hawser::analysis
