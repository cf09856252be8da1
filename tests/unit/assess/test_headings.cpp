// The headings of an assessment and of the worst-environment search: turning a sea state as a
// whole keeps every part's offset from the waves; misaligning it sets the wind's and the
// current's offsets and leaves the waves where they are.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/assess/headings.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/environment_line.hpp"

namespace hawser::assess {
namespace {

// Waves towards 180 deg, wind towards 200, current towards 150 with a profile that veers from
// 150 at the surface to 120 at 100 m.
env::SeaState headings_sea_state() {
    auto s = io::read_environment_groups(
        "WA JO 8 12 / 3.3 / / 180 0 WI I 25 10 200 CU 0.8 150 0", {}, {"headings test"});
    s.current.profile = {{0.0, 0.8, units::from_degrees(150.0)},
                         {100.0, 0.4, units::from_degrees(120.0)}};
    return s;
}

// The directions are sums of a few angles of order pi: equal to a few ulps of 2 pi.
constexpr double direction_tolerance = 1e-12;

TEST(Headings, TheReferenceIsTheWavesDirection) {
    EXPECT_NEAR(*reference_direction(headings_sea_state()),
                units::from_degrees(180.0),
                direction_tolerance);
}

TEST(Headings, TurningKeepsEveryOffsetFromTheWaves) {
    const auto s = at_heading(headings_sea_state(), units::from_degrees(30.0));
    EXPECT_NEAR(*reference_direction(s), units::from_degrees(30.0), direction_tolerance);
    EXPECT_NEAR(s.wind->direction, units::from_degrees(50.0), direction_tolerance);
    EXPECT_NEAR(s.current.direction, 0.0, direction_tolerance);
    EXPECT_NEAR(s.current.profile[1].direction, units::from_degrees(330.0), direction_tolerance);
}

TEST(Headings, TheCasesOwnOffsetsGiveTheCaseAsGiven) {
    const auto given = headings_sea_state();
    const auto s = misaligned(given, units::from_degrees(20.0), units::from_degrees(-30.0));
    EXPECT_NEAR(s.wind->direction, given.wind->direction, direction_tolerance);
    EXPECT_NEAR(s.current.direction, given.current.direction, direction_tolerance);
    EXPECT_NEAR(
        s.current.profile[1].direction, given.current.profile[1].direction, direction_tolerance);
}

TEST(Headings, MisalignmentSetsTheWindAndTheCurrentFromTheWaves) {
    const auto given = headings_sea_state();
    const auto s = misaligned(given, units::from_degrees(-90.0), units::from_degrees(45.0));
    EXPECT_NEAR(*reference_direction(s), *reference_direction(given), direction_tolerance);
    EXPECT_NEAR(s.wind->direction, units::from_degrees(90.0), direction_tolerance);
    EXPECT_NEAR(s.current.direction, units::from_degrees(225.0), direction_tolerance);
    // The profile turns with the current: its veer of 30 degrees stays.
    EXPECT_NEAR(s.current.profile[0].direction, units::from_degrees(225.0), direction_tolerance);
    EXPECT_NEAR(s.current.profile[1].direction, units::from_degrees(195.0), direction_tolerance);
    // Speeds are not touched.
    EXPECT_EQ(s.wind->speed, given.wind->speed);
    EXPECT_EQ(s.current.profile[1].speed, given.current.profile[1].speed);
}

TEST(Headings, AnAbsentOffsetLeavesThatPartAsGiven) {
    const auto given = headings_sea_state();
    const auto s = misaligned(given, std::nullopt, units::from_degrees(10.0));
    EXPECT_EQ(s.wind->direction, given.wind->direction);
    EXPECT_NEAR(s.current.direction, units::from_degrees(190.0), direction_tolerance);
}

} // namespace
} // namespace hawser::assess
