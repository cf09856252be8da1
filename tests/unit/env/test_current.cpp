// Current (theory.md 2.2.3): direction convention, component-wise interpolation of the
// profile, zero outside it.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/env/current.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::env {
namespace {

using test::is_close;
constexpr double degree = std::numbers::pi / 180.0;
// Products of cos/sin with exactly representable inputs: rounding only.
constexpr double rtol = 1e-14;
constexpr double atol = 1e-15;

TEST(Current, GoingToDirectionFromNorthClockwise) {
    Current east;
    east.speed = 2.0;
    east.direction = 90 * degree;
    const Vec2 v = vessel_current(east);
    EXPECT_TRUE(is_close(v.x(), 0.0, 0.0, atol)); // north component
    EXPECT_TRUE(is_close(v.y(), 2.0, rtol, 0.0)); // east component
    const Vec2 south = velocity(0.3, 180 * degree);
    EXPECT_TRUE(is_close(south.x(), -0.3, rtol, 0.0));
}

TEST(Current, ProfileInterpolatesComponentsNotSpeedAndDirection) {
    Current c;
    c.profile = {{.depth = 0.0, .speed = 1.0, .direction = 0.0},
                 {.depth = 100.0, .speed = 1.0, .direction = 90 * degree}};
    // Halfway: (1, 0)/2 + (0, 1)/2 = (0.5, 0.5), speed 0.707 (not 1 as speed interpolation gives).
    const Vec2 v = profile_current(c, 50.0);
    EXPECT_TRUE(is_close(v.x(), 0.5, rtol, atol));
    EXPECT_TRUE(is_close(v.y(), 0.5, rtol, atol));
    const Vec2 quarter = profile_current(c, 25.0);
    EXPECT_TRUE(is_close(quarter.x(), 0.75, rtol, atol));
    EXPECT_TRUE(is_close(quarter.y(), 0.25, rtol, atol));
}

TEST(Current, ProfileIsZeroOutsideItsLevelsAndExactAtThem) {
    Current c;
    c.profile = {{.depth = 10.0, .speed = 0.8, .direction = 45 * degree},
                 {.depth = 50.0, .speed = 0.4, .direction = 45 * degree},
                 {.depth = 200.0, .speed = 0.1, .direction = 90 * degree}};
    EXPECT_EQ(profile_current(c, 0.0), Vec2::Zero());
    EXPECT_EQ(profile_current(c, 9.99), Vec2::Zero());
    EXPECT_EQ(profile_current(c, 200.01), Vec2::Zero());
    for (const auto& level : c.profile) {
        const Vec2 v = profile_current(c, level.depth);
        EXPECT_TRUE(is_close(v.norm(), level.speed, rtol, 0.0)) << level.depth;
    }
    // Between 50 and 200 m at 125 m: t = 0.5: (0.4 (c45, s45) + 0.1 (0, 1)) / 2.
    const Vec2 v = profile_current(c, 125.0);
    EXPECT_TRUE(is_close(v.x(), 0.2 * std::cos(45 * degree), rtol, atol));
    EXPECT_TRUE(is_close(v.y(), 0.2 * std::sin(45 * degree) + 0.05, rtol, atol));
}

TEST(Current, SingleLevelActsAtItsDepthOnly) {
    Current c;
    c.profile = {{.depth = 0.0, .speed = 0.5, .direction = 0.0}};
    EXPECT_TRUE(is_close(profile_current(c, 0.0).x(), 0.5, rtol, 0.0));
    EXPECT_EQ(profile_current(c, 0.1), Vec2::Zero());
    EXPECT_EQ(profile_current(Current{}, 5.0), Vec2::Zero());
}

TEST(Current, RejectsDepthsThatDoNotIncrease) {
    Current c;
    c.profile = {{.depth = 50.0, .speed = 0.5}, {.depth = 50.0, .speed = 0.2}};
    EXPECT_TRUE(test::throws_input_error([&] { (void)profile_current(c, 50.0); },
                                         "Current::profile[1].depth",
                                         "level 2 at 50 m follows 50 m"));
    Current backwards;
    backwards.speed = -0.1;
    EXPECT_TRUE(test::throws_input_error([&] { validate(backwards); }, "Current::speed"));
    Current turning;
    turning.profile = {{.depth = 0.0, .speed = 0.5, .direction = NAN}};
    EXPECT_TRUE(
        test::throws_input_error([&] { validate(turning); }, "Current::profile[0].direction"));
}

} // namespace
} // namespace hawser::env
