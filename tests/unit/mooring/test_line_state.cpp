// Line initialisation from the vessel position (manual Table 3-1): the three INILIN forms place
// the same line identically.

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/mooring/line_state.hpp"

#include "support/close.hpp"
#include "support/spread_mooring.hpp"

namespace hawser::mooring {
namespace {

using test::is_close;

MooringSystem one_characteristic() {
    MooringSystem system;
    system.vessel = VesselPosition{"test", 100.0, -50.0, 0.0, units::from_degrees(90.0), {}};
    // The spread-mooring chain: 2000 m of 84 mm chain, fairlead 20 m, anchor 420 m deep.
    const line::LineCharacteristic c = test::chain_characteristic(1.0);
    system.characteristics = {c};
    return system;
}

TEST(LineState, FairleadInGlobalAxes) {
    // Heading 90 deg: the bow points east, starboard points south.
    const VesselPosition v{"", 100.0, -50.0, 5.0, units::from_degrees(90.0), {}};
    const Vec3 g = to_global(v, {10.0, 3.0, 20.0});
    EXPECT_TRUE(is_close(g.x(), 100.0 - 3.0, 0.0, 1e-12));
    EXPECT_TRUE(is_close(g.y(), -50.0 + 10.0, 0.0, 1e-12));
    EXPECT_TRUE(is_close(g.z(), 25.0, 0.0, 1e-12));
}

TEST(LineState, ThreeInitialisationsAgree) {
    auto system = one_characteristic();
    LineData by_tension;
    by_tension.number = 1;
    by_tension.characteristic = 1;
    by_tension.initialisation = LineInitialisation::fairlead_tension;
    by_tension.fairlead = {40.0, 40.0};
    by_tension.angle = units::from_degrees(45.0);
    by_tension.tension = 1.2e6;
    system.lines = {by_tension};
    const auto a = initialise_line(system, by_tension);
    ASSERT_TRUE(a.solution.ok());
    // Heading 90 + 45 deg: the anchor lies to the south-east of the fairlead.
    EXPECT_TRUE(is_close(a.azimuth, units::from_degrees(135.0), 0.0, 1e-12));
    EXPECT_LT(a.anchor.x(), a.fairlead.x());
    EXPECT_GT(a.anchor.y(), a.fairlead.y());
    EXPECT_TRUE(is_close(a.solution.fairlead_tension, 1.2e6, 1e-9, 0.0));

    LineData by_distance = by_tension;
    by_distance.initialisation = LineInitialisation::horizontal_distance;
    by_distance.horizontal_distance = a.solution.horizontal_distance;
    const auto b = initialise_line(system, by_distance);
    EXPECT_TRUE(is_close(b.solution.fairlead_tension, 1.2e6, 1e-7, 0.0));

    LineData by_anchor = by_tension;
    by_anchor.initialisation = LineInitialisation::anchor_position;
    by_anchor.anchor = a.anchor;
    const auto c = initialise_line(system, by_anchor);
    EXPECT_TRUE(is_close(c.solution.fairlead_tension, 1.2e6, 1e-7, 0.0));
    EXPECT_TRUE(is_close(c.azimuth, a.azimuth, 0.0, 1e-12));
}

TEST(LineState, WinchRunShortensTheLine) {
    auto system = one_characteristic();
    LineData data;
    data.number = 1;
    data.characteristic = 1;
    data.initialisation = LineInitialisation::horizontal_distance;
    data.horizontal_distance = 1800.0;
    const auto slack = initialise_line(system, data);
    data.winch_run = 20.0;
    const auto hauled = initialise_line(system, data);
    EXPECT_GT(hauled.solution.fairlead_tension, slack.solution.fairlead_tension);
    // Hauling in 20 m equals a line 20 m shorter.
    auto shorter = system;
    shorter.characteristics[0].segments[0].length -= 20.0;
    data.winch_run = 0.0;
    const auto reference = initialise_line(shorter, data);
    EXPECT_TRUE(is_close(
        hauled.solution.fairlead_tension, reference.solution.fairlead_tension, 1e-12, 0.0));
    data.winch_run = 2500.0;
    EXPECT_THROW((void)initialise_line(system, data), InputError);
}

/// Line 4 on characteristic `characteristic`, placed by its horizontal distance (INILIN 2).
LineData line_at_distance(int characteristic, double distance) {
    LineData data;
    data.number = 4;
    data.characteristic = characteristic;
    data.initialisation = LineInitialisation::horizontal_distance;
    data.horizontal_distance = distance;
    return data;
}

/// The InputError initialise_line throws for `data` (a failure, and an empty one, if none).
InputError input_error_of(const MooringSystem& system, const LineData& data) {
    try {
        (void)initialise_line(system, data);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "expected InputError";
    return InputError({}, "");
}

TEST(LineState, MissingCharacteristicIsAnInputError) {
    const InputError e = input_error_of(one_characteristic(), line_at_distance(9, 1800.0));
    EXPECT_NE(std::string(e.what()).find("characteristic 9"), std::string::npos) << e.what();
}

TEST(LineState, RefusedTableIsAnInputErrorAtTheCharacteristic) {
    auto system = one_characteristic();
    line::LineCharacteristic& c = system.characteristics[0];
    c.source = line::CharacteristicSource::direct_table;
    c.table = {{1700.0, 1.0e6}, {1800.0, 2.0e6}}; // fewer rows than a table needs
    c.at = SourceLocation("mooring.mim", 12, 1);
    const InputError e = input_error_of(system, line_at_distance(1, 1750.0));
    EXPECT_EQ(e.where().file, "mooring.mim");
    EXPECT_EQ(e.where().line, 12u);
    EXPECT_NE(std::string(e.what()).find("line characteristic 1: "), std::string::npos) << e.what();
}

TEST(LineState, TensionBelowHangingIsAConvergenceErrorNamingTheLine) {
    auto system = one_characteristic();
    LineData data;
    data.number = 3;
    data.characteristic = 1;
    data.tension = 1.0e5; // below 1350 N/m x 400 m
    try {
        (void)initialise_line(system, data);
        FAIL() << "expected ConvergenceError";
    } catch (const ConvergenceError& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("least possible tension"), std::string::npos);
    }
}

} // namespace
} // namespace hawser::mooring
