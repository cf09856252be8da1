// The worst-environment sweep: the case's own heading gives the case's own equilibrium force,
// and the worst heading of each quantity is the largest of the sweep.

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/worst_environment.hpp"
#include "hawser/assess/headings.hpp"
#include "hawser/core/units.hpp"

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

TEST(WorstEnvironment, TheCasesOwnOffsetsGiveTheHeadingOnlyAnswer) {
    // The example: waves, wind and current all towards 180 deg, so its own offsets are zero.
    const Case& c = worst_semi();
    WorstEnvironmentRequest plain;
    plain.headings = {units::from_degrees(90.0)};
    WorstEnvironmentRequest searched = plain;
    searched.wind_offsets = {0.0};
    searched.current_offsets = {0.0};
    const auto a = worst_environment(c, plain);
    const auto b = worst_environment(c, searched);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
    ASSERT_EQ(b.headings.size(), 1u);
    EXPECT_FALSE(a.headings[0].wind_offset);
    ASSERT_TRUE(b.headings[0].wind_offset && b.headings[0].current_offset);
    // The same sea state up to the round-off of turning its directions twice.
    EXPECT_NEAR(b.headings[0].force, a.headings[0].force, 1e-9 * a.headings[0].force);
}

TEST(WorstEnvironment, TheMisalignmentSearchCoversEveryCombinationInOrder) {
    WorstEnvironmentRequest request;
    request.headings = {0.0, units::from_degrees(45.0)};
    request.wind_offsets = {units::from_degrees(-30.0), 0.0, units::from_degrees(30.0)};
    request.current_offsets = {units::from_degrees(-90.0), units::from_degrees(90.0)};
    const auto r = worst_environment(worst_semi(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.headings.size(), 2u * 3u * 2u);
    std::size_t i = 0;
    for (const double heading : request.headings)
        for (const double wind : request.wind_offsets)
            for (const double current : request.current_offsets) {
                EXPECT_EQ(r.headings[i].heading, heading);
                EXPECT_EQ(*r.headings[i].wind_offset, wind);
                EXPECT_EQ(*r.headings[i].current_offset, current);
                ++i;
            }
    ASSERT_TRUE(r.worst_force);
    for (const auto& h : r.headings)
        EXPECT_LE(h.force, r.headings[*r.worst_force].force);
    // Wind and current across the waves push the vessel another way than with them: the force
    // changes with the offsets at one heading (the search is not a no-op).
    EXPECT_GT(std::abs(r.headings[0].force - r.headings[5].force), 0.01 * r.headings[0].force);
}

TEST(WorstEnvironment, TooManyCombinationsAreRefused) {
    WorstEnvironmentRequest request;
    for (int k = 0; k < 360; ++k) {
        request.wind_offsets.push_back(units::from_degrees(k));
        request.current_offsets.push_back(units::from_degrees(k));
    }
    request.headings = {0.0, 1.0};
    try {
        (void)worst_environment(worst_semi(), request);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().field, "current_offsets");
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
