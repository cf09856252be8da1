// Mooring system file (formats.md section 2): known SI values of the spec's example, exact
// round trips through the writer, both segment orders, the 5-column table, warnings, and one
// InputError per validation rule with its field name, line and column.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/io/mooring_file.hpp"

#include "support/close.hpp"

namespace hawser::io {
namespace {

using mooring::MooringSystem;

const std::filesystem::path data_dir = std::filesystem::path(HAWSER_TEST_DATA_DIR) / "mooring";

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

MooringSystem read(const std::string& text, std::vector<Diagnostic>* warnings = nullptr) {
    return read_mooring_text(text, "test.mim", warnings);
}

// Field-by-field comparison of two models; locations (`at`) differ between files and are skipped.

void expect_same(const line::Segment& a, const line::Segment& b) {
    EXPECT_EQ(a.elements, b.elements);
    EXPECT_EQ(a.buoy, b.buoy);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.breaking_strength, b.breaking_strength);
    EXPECT_EQ(a.wf_elasticity, b.wf_elasticity);
    EXPECT_EQ(a.istrain_given, b.istrain_given);
    EXPECT_EQ(a.diameter, b.diameter);
    EXPECT_EQ(a.modulus, b.modulus);
    EXPECT_EQ(a.elasticity_factor, b.elasticity_factor);
    EXPECT_EQ(a.w, b.w);
    EXPECT_EQ(a.weight_ratio, b.weight_ratio);
    EXPECT_EQ(a.drag_normal, b.drag_normal);
    EXPECT_EQ(a.drag_longitudinal, b.drag_longitudinal);
    ASSERT_EQ(a.stress_strain.size(), b.stress_strain.size());
    for (std::size_t i = 0; i < a.stress_strain.size(); ++i) {
        EXPECT_EQ(a.stress_strain[i].stress, b.stress_strain[i].stress);
        EXPECT_EQ(a.stress_strain[i].strain, b.stress_strain[i].strain);
    }
}

void expect_same(const line::LineCharacteristic& a, const line::LineCharacteristic& b) {
    EXPECT_EQ(a.number, b.number);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.vertical_levels, b.vertical_levels);
    EXPECT_EQ(a.five_column_table, b.five_column_table);
    ASSERT_EQ(a.table.size(), b.table.size());
    for (std::size_t i = 0; i < a.table.size(); ++i) {
        const auto& p = a.table[i];
        const auto& q = b.table[i];
        EXPECT_EQ(p.horizontal_distance, q.horizontal_distance);
        EXPECT_EQ(p.tension, q.tension);
        EXPECT_EQ(p.horizontal, q.horizontal);
        EXPECT_EQ(p.transverse, q.transverse);
        EXPECT_EQ(p.vertical, q.vertical);
        EXPECT_EQ(p.suspended_length, q.suspended_length);
        EXPECT_EQ(p.anchor_tension, q.anchor_tension);
    }
    EXPECT_EQ(a.seabed_contact, b.seabed_contact);
    EXPECT_EQ(a.current_on_line, b.current_on_line);
    EXPECT_EQ(a.seabed_slope, b.seabed_slope);
    EXPECT_EQ(a.fairlead_z, b.fairlead_z);
    EXPECT_EQ(a.anchor_z, b.anchor_z);
    EXPECT_EQ(a.max_tension, b.max_tension);
    EXPECT_EQ(a.friction, b.friction);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i) {
        SCOPED_TRACE("segment " + std::to_string(i + 1));
        expect_same(a.segments[i], b.segments[i]);
    }
}

void expect_same(const line::Buoy& a, const line::Buoy& b) {
    EXPECT_EQ(a.number, b.number);
    ASSERT_EQ(a.force.size(), b.force.size());
    for (std::size_t i = 0; i < a.force.size(); ++i) {
        EXPECT_EQ(a.force[i].z, b.force[i].z);
        EXPECT_EQ(a.force[i].force, b.force[i].force);
    }
    EXPECT_EQ(a.drag_type, b.drag_type);
    EXPECT_EQ(a.drag_horizontal, b.drag_horizontal);
    EXPECT_EQ(a.drag_vertical, b.drag_vertical);
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.added_mass_horizontal, b.added_mass_horizontal);
    EXPECT_EQ(a.added_mass_vertical, b.added_mass_vertical);
}

void expect_same(const mooring::LineData& a, const mooring::LineData& b) {
    EXPECT_EQ(a.number, b.number);
    EXPECT_EQ(a.characteristic, b.characteristic);
    EXPECT_EQ(a.initialisation, b.initialisation);
    EXPECT_EQ(a.winch_operable, b.winch_operable);
    EXPECT_EQ(a.intact, b.intact);
    EXPECT_TRUE(a.fairlead == b.fairlead);
    EXPECT_EQ(a.breaking_strength, b.breaking_strength);
    EXPECT_EQ(a.angle, b.angle);
    EXPECT_EQ(a.tension, b.tension);
    EXPECT_EQ(a.horizontal_distance, b.horizontal_distance);
    EXPECT_TRUE(a.anchor == b.anchor);
    EXPECT_EQ(a.winch_run, b.winch_run);
}

void expect_same(const mooring::ThrusterSystem& a, const mooring::ThrusterSystem& b) {
    EXPECT_EQ(a.description, b.description);
    ASSERT_EQ(a.thrusters.size(), b.thrusters.size());
    for (std::size_t i = 0; i < a.thrusters.size(); ++i) {
        const auto& s = a.thrusters[i];
        const auto& t = b.thrusters[i];
        EXPECT_EQ(s.number, t.number);
        EXPECT_TRUE(s.position == t.position);
        EXPECT_EQ(s.force, t.force);
        EXPECT_EQ(s.direction, t.direction);
        EXPECT_EQ(s.kind, t.kind);
        EXPECT_EQ(s.capacity, t.capacity);
        EXPECT_EQ(s.control, t.control);
    }
}

void expect_same(const mooring::ThrusterAssistance& a, const mooring::ThrusterAssistance& b) {
    EXPECT_EQ(a.description, b.description);
    EXPECT_TRUE(a.position_gain == b.position_gain);
    EXPECT_TRUE(a.velocity_gain == b.velocity_gain);
    EXPECT_TRUE(a.target == b.target);
    EXPECT_EQ(a.target_heading, b.target_heading);
    EXPECT_TRUE(a.reference_point == b.reference_point);
    EXPECT_TRUE(a.constant_force == b.constant_force);
    EXPECT_EQ(a.mask, b.mask);
    EXPECT_EQ(a.heading_priority, b.heading_priority);
    EXPECT_EQ(a.mask_given, b.mask_given);
}

void expect_same(const MooringSystem& a, const MooringSystem& b) {
    ASSERT_EQ(a.vessel.has_value(), b.vessel.has_value());
    if (a.vessel) {
        EXPECT_EQ(a.vessel->description, b.vessel->description);
        EXPECT_EQ(a.vessel->x1, b.vessel->x1);
        EXPECT_EQ(a.vessel->x2, b.vessel->x2);
        EXPECT_EQ(a.vessel->x3, b.vessel->x3);
        EXPECT_EQ(a.vessel->heading, b.vessel->heading);
    }
    ASSERT_EQ(a.lines.size(), b.lines.size());
    for (std::size_t i = 0; i < a.lines.size(); ++i) {
        SCOPED_TRACE("line " + std::to_string(i + 1));
        expect_same(a.lines[i], b.lines[i]);
    }
    ASSERT_EQ(a.characteristics.size(), b.characteristics.size());
    for (std::size_t i = 0; i < a.characteristics.size(); ++i) {
        SCOPED_TRACE("characteristic " + std::to_string(i + 1));
        expect_same(a.characteristics[i], b.characteristics[i]);
    }
    ASSERT_EQ(a.buoys.size(), b.buoys.size());
    for (std::size_t i = 0; i < a.buoys.size(); ++i)
        expect_same(a.buoys[i], b.buoys[i]);
    ASSERT_EQ(a.thrusters.has_value(), b.thrusters.has_value());
    if (a.thrusters) expect_same(*a.thrusters, *b.thrusters);
    ASSERT_EQ(a.assistance.has_value(), b.assistance.has_value());
    if (a.assistance) expect_same(*a.assistance, *b.assistance);
    ASSERT_EQ(a.curves.size(), b.curves.size());
    for (std::size_t i = 0; i < a.curves.size(); ++i) {
        EXPECT_EQ(a.curves[i].description, b.curves[i].description);
        EXPECT_EQ(a.curves[i].global, b.curves[i].global);
        ASSERT_EQ(a.curves[i].nodes.size(), b.curves[i].nodes.size());
        for (std::size_t j = 0; j < a.curves[i].nodes.size(); ++j) {
            EXPECT_TRUE(a.curves[i].nodes[j] == b.curves[i].nodes[j]);
        }
    }
}

// The spec's example (formats.md 2.12) --------------------------------------------------------

class ExampleFile : public ::testing::Test {
protected:
    std::vector<Diagnostic> warnings;
    MooringSystem system = read_mooring_file(data_dir / "example.mim", &warnings);
};

TEST_F(ExampleFile, ReadsWithoutWarnings) {
    EXPECT_TRUE(warnings.empty()) << warnings.front().describe();
    ASSERT_TRUE(system.vessel);
    EXPECT_EQ(system.vessel->description, "Turret FPSO, 2 lines");
    EXPECT_EQ(system.vessel->at.line, 2u);
    EXPECT_FALSE(system.thrusters);
    EXPECT_FALSE(system.assistance);
    EXPECT_TRUE(system.curves.empty());
}

TEST_F(ExampleFile, LinesInSI) {
    ASSERT_EQ(system.lines.size(), 2u);
    const auto& l1 = system.lines[0];
    EXPECT_EQ(l1.number, 1);
    EXPECT_EQ(l1.characteristic, 1);
    EXPECT_EQ(l1.initialisation, mooring::LineInitialisation::fairlead_tension);
    EXPECT_FALSE(l1.winch_operable);
    EXPECT_TRUE(l1.intact);
    EXPECT_EQ(l1.fairlead, Vec2(120.0, 0.0));
    EXPECT_FALSE(l1.breaking_strength);
    // The conversion is one multiplication: 45 deg is pi/4 to the last bit or two.
    EXPECT_TRUE(test::is_close(l1.angle, std::numbers::pi / 4.0, 1e-15, 0.0));
    EXPECT_EQ(l1.tension, 1.2e6); // 1200 kN, exact in binary
    EXPECT_EQ(l1.winch_run, 0.0);
    const auto& l2 = system.lines[1];
    EXPECT_EQ(l2.initialisation, mooring::LineInitialisation::anchor_position);
    EXPECT_EQ(l2.fairlead, Vec2(-80.0, 10.0));
    EXPECT_EQ(l2.anchor, Vec2(-1100.0, 200.0));
    EXPECT_EQ(l2.winch_run, 0.0); // XWINCH omitted
}

TEST_F(ExampleFile, CatenaryCharacteristicInSI) {
    ASSERT_EQ(system.characteristics.size(), 2u);
    const auto& c = system.characteristics[0];
    EXPECT_EQ(c.number, 1);
    EXPECT_EQ(c.source, line::CharacteristicSource::catenary);
    EXPECT_EQ(c.points, 40);
    EXPECT_EQ(c.vertical_levels, 1);
    EXPECT_TRUE(c.seabed_contact);
    EXPECT_FALSE(c.current_on_line);
    EXPECT_EQ(c.seabed_slope, 0.0);
    EXPECT_EQ(c.fairlead_z, 15.0);
    EXPECT_EQ(c.anchor_z, 350.0);
    EXPECT_EQ(c.max_tension, 6.0e6);
    EXPECT_EQ(c.friction, 1.0);
    ASSERT_EQ(c.segments.size(), 2u);
    const auto& s1 = c.segments[0];
    EXPECT_EQ(s1.elements, 20);
    EXPECT_EQ(s1.buoy, 0);
    EXPECT_EQ(s1.length, 900.0);
    EXPECT_EQ(s1.breaking_strength, 7.5e6);
    EXPECT_FALSE(s1.istrain_given);
    EXPECT_EQ(s1.wf_elasticity, line::WaveFrequencyElasticity::given_modulus);
    EXPECT_EQ(s1.diameter, 0.084);
    // Products of decimal inputs and 1000 may differ from the decimal SI value in the last bit.
    EXPECT_TRUE(test::is_close(s1.modulus, 6e10, 1e-15, 0.0)); // 0.6E8 kN/m^2
    EXPECT_TRUE(test::is_close(s1.w, 1350.0, 1e-15, 0.0));     // 1.35 kN/m
    EXPECT_EQ(s1.elasticity_factor, 2.0);
    EXPECT_EQ(s1.weight_ratio, 0.87);
    EXPECT_EQ(s1.drag_normal, 2.4);
    EXPECT_EQ(s1.drag_longitudinal, 1.15);
    EXPECT_TRUE(s1.stress_strain.empty());
    EXPECT_FALSE(s1.is_nonlinear());
    const auto& s2 = c.segments[1];
    EXPECT_EQ(s2.buoy, 1);
    EXPECT_TRUE(s2.istrain_given);
    EXPECT_EQ(s2.wf_elasticity, line::WaveFrequencyElasticity::tangent);
    EXPECT_TRUE(test::is_close(s2.modulus, 2e9, 1e-15, 0.0)); // 0.2E7 kN/m^2
    EXPECT_TRUE(test::is_close(s2.w, 20.0, 1e-15, 0.0));      // 0.02 kN/m
    ASSERT_EQ(s2.stress_strain.size(), 3u);
    EXPECT_EQ(s2.stress_strain[1].stress, 2.0e8); // 2.0E5 kN/m^2, exact
    EXPECT_EQ(s2.stress_strain[1].strain, 0.05);
    EXPECT_EQ(s2.stress_strain[2].stress, 5.0e8);
    EXPECT_TRUE(s2.is_nonlinear());
}

TEST_F(ExampleFile, DirectTableInSI) {
    const auto& c = system.characteristics[1];
    EXPECT_EQ(c.source, line::CharacteristicSource::direct_table);
    EXPECT_EQ(c.points, 3);
    EXPECT_FALSE(c.five_column_table);
    ASSERT_EQ(c.table.size(), 3u);
    EXPECT_EQ(c.table[0].horizontal_distance, 1000.0);
    EXPECT_EQ(c.table[0].tension, 5.0e5);
    EXPECT_EQ(c.table[0].horizontal, 3.0e5);
    EXPECT_EQ(c.table[0].vertical, 4.0e5);
    EXPECT_EQ(c.table[2].suspended_length, 880.0);
    EXPECT_EQ(c.table[2].anchor_tension, 3.0e5);
}

TEST_F(ExampleFile, BuoyInSI) {
    ASSERT_EQ(system.buoys.size(), 1u);
    const auto& b = system.buoys[0];
    ASSERT_EQ(b.force.size(), 1u);
    EXPECT_EQ(b.force[0].force, -5.0e4); // -50 kN: buoyancy, negative = upwards
    EXPECT_EQ(b.force_at(100.0), -5.0e4);
    EXPECT_EQ(b.drag_horizontal, 500.0); // 0.5 kN/(m/s)^2
    EXPECT_EQ(b.mass, 8000.0);           // 8 t
    EXPECT_EQ(b.added_mass_horizontal, 1.0);
}

TEST(MooringFile, SeabedSlopeAndHeadingsAreConvertedToRadians) {
    const auto system = read_mooring_file(data_dir / "interleaved.mim");
    // One multiplication by pi/180: within an ulp or two of the exact radian value.
    EXPECT_TRUE(test::is_close(
        system.characteristics[0].seabed_slope, 2.0 * std::numbers::pi / 180.0, 1e-15, 0.0));
    const auto full = read_mooring_file(data_dir / "full.mim");
    EXPECT_TRUE(test::is_close(full.vessel->heading, 12.5 * std::numbers::pi / 180.0, 1e-15, 0.0));
    EXPECT_TRUE(
        test::is_close(full.thrusters->thrusters[1].direction, std::numbers::pi / 2.0, 1e-15, 0.0));
}

// Every group, defaults, abbreviations ---------------------------------------------------------

TEST(MooringFile, FullFileWithEveryGroup) {
    std::vector<Diagnostic> warnings;
    const auto s = read_mooring_file(data_dir / "full.mim", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front().describe();
    EXPECT_EQ(s.vessel->description,
              "Semi-submersible, 5 lines ' an apostrophe in a text record is kept");
    EXPECT_EQ(s.vessel->x1, 100.5);
    EXPECT_EQ(s.vessel->x3, 3.5);
    ASSERT_EQ(s.lines.size(), 5u); // the fifth line is a second record set under "LINE D"
    EXPECT_EQ(*s.lines[0].breaking_strength, 8.5e6);
    EXPECT_TRUE(s.lines[0].winch_operable);
    EXPECT_EQ(s.lines[0].winch_run, 2.5);
    EXPECT_EQ(s.lines[1].horizontal_distance, 1200.0);
    EXPECT_FALSE(s.lines[1].intact);
    EXPECT_FALSE(s.lines[2].winch_operable); // after '/': IWIRUN default 0
    EXPECT_TRUE(s.lines[2].intact);          // INTACT default 1
    EXPECT_EQ(s.lines[2].anchor, Vec2(-900.25, -850.75));
    EXPECT_FALSE(s.lines[4].winch_operable); // null IWIRUN
    EXPECT_FALSE(s.lines[4].intact);

    ASSERT_EQ(s.characteristics.size(), 3u);
    const auto& c1 = s.characteristics[0];
    EXPECT_EQ(c1.points, 40); // null NPOCHA
    EXPECT_EQ(c1.vertical_levels, 2);
    EXPECT_TRUE(c1.seabed_contact); // null IBOTCO
    EXPECT_EQ(c1.seabed_slope, 0.0);
    EXPECT_EQ(c1.fairlead_z, 20.0);
    EXPECT_EQ(c1.max_tension, 6.0e6); // TMAX omitted
    EXPECT_EQ(c1.friction, 1.0);
    ASSERT_EQ(c1.segments.size(), 3u);
    EXPECT_TRUE(test::is_close(c1.segments[1].modulus, 1.1e10, 1e-15, 0.0)); // 1.1D7 kN/m^2
    EXPECT_EQ(c1.segments[1].stress_strain.size(), 4u);
    EXPECT_TRUE(c1.segments[1].istrain_given);
    EXPECT_EQ(c1.segments[2].buoy, 2);
    const auto& c3 = s.characteristics[2];
    EXPECT_EQ(c3.source, line::CharacteristicSource::finite_element);
    EXPECT_FALSE(c3.seabed_contact);
    EXPECT_TRUE(c3.current_on_line);
    EXPECT_EQ(c3.friction, 0.8);

    ASSERT_EQ(s.buoys.size(), 2u);
    EXPECT_EQ(s.buoys[0].force.size(), 3u);
    EXPECT_EQ(s.buoys[0].force_at(-1.0), -2.5e4); // halfway between -10 and -40 kN
    EXPECT_EQ(s.buoys[1].drag_type, 1);

    ASSERT_EQ(s.curves.size(), 2u);
    EXPECT_TRUE(s.curves[0].global);  // "Global"
    EXPECT_FALSE(s.curves[1].global); // "l" = LOCAL
    EXPECT_EQ(s.curves[0].nodes[2], Vec3(120.0, 15.0, 400.0));

    ASSERT_TRUE(s.thrusters);
    EXPECT_EQ(s.thrusters->description, "Two azimuth thrusters");
    ASSERT_EQ(s.thrusters->thrusters.size(), 2u);
    EXPECT_EQ(s.thrusters->thrusters[0].control, mooring::ThrusterControl::automatic);
    EXPECT_EQ(s.thrusters->thrusters[1].kind, mooring::ThrusterKind::fixed);
    EXPECT_EQ(s.thrusters->thrusters[1].force, 1.5e5);
    EXPECT_EQ(s.thrusters->thrusters[1].capacity, 6.0e5);

    ASSERT_TRUE(s.assistance);
    const auto& a = *s.assistance;
    EXPECT_EQ(a.position_gain(0, 0), 1.0e4); // 10 kN/m
    EXPECT_EQ(a.position_gain(2, 2), 5.0e6); // 5000 kN*m/rad
    EXPECT_EQ(a.velocity_gain(2, 2), 8.0e7); // 8E4 kN*m*s/rad
    EXPECT_EQ(a.target, Vec2(100.5, -20.25));
    EXPECT_EQ(a.constant_force, Vec3(1.0e4, -5.0e3, 2.0e5));
    EXPECT_EQ(a.mask, (std::array<bool, 3>{true, true, false}));
    EXPECT_TRUE(a.heading_priority);
    EXPECT_TRUE(a.mask_given);
}

TEST(MooringFile, FiveColumnTableMapsToSevenColumns) {
    const auto s = read_mooring_file(data_dir / "full.mim");
    const auto& c = s.characteristics[1];
    EXPECT_TRUE(c.five_column_table);
    ASSERT_EQ(c.table.size(), 4u);
    const auto& p = c.table[0]; // 800. 300. 250. 500. 10.
    EXPECT_EQ(p.horizontal_distance, 800.0);
    EXPECT_EQ(p.tension, 3.0e5);
    EXPECT_EQ(p.horizontal, 2.5e5); // TXLC = HTENLC
    EXPECT_EQ(p.transverse, 0.0);   // TYLC = 0
    // TZLC = sqrt(TENSLC^2 - HTENLC^2); sqrt is correctly rounded, the squares are exact here.
    EXPECT_TRUE(test::is_close(p.vertical, std::sqrt(3.0e5 * 3.0e5 - 2.5e5 * 2.5e5), 1e-15, 0.0));
    EXPECT_EQ(p.suspended_length, 500.0);
    EXPECT_EQ(p.anchor_tension, 1.0e4);
    EXPECT_EQ(five_column_vertical_tension(1.0, 2.0), 0.0); // max(0, ...) for HTENLC > TENSLC
}

TEST(MooringFile, InterleavedAndBlockSegmentOrdersGiveTheSameModel) {
    const auto interleaved = read_mooring_file(data_dir / "interleaved.mim");
    const auto block = read_mooring_file(data_dir / "block.mim");
    ASSERT_EQ(interleaved.characteristics.size(), 1u);
    EXPECT_EQ(interleaved.characteristics[0].segments.size(), 3u);
    EXPECT_EQ(interleaved.characteristics[0].segments[2].stress_strain.size(), 2u);
    expect_same(interleaved, block);
}

TEST(MooringFile, IdentifiersMayBeAbbreviatedAndLowerCase) {
    const std::string text = "v p\nText\n/\nb\n1 1\n0 5\n0 0 1 0 0\ne\n";
    const auto s = read(text);
    ASSERT_TRUE(s.vessel);
    EXPECT_EQ(s.vessel->x1, 0.0); // '/' = all defaults
    EXPECT_EQ(s.buoys.size(), 1u);
}

TEST(MooringFile, AnythingAfterEndIsIgnored) {
    std::vector<Diagnostic> warnings;
    const auto s =
        read("B\n1 1\n0 5\n0 0 1 0 0\nEND\ngarbage ,,, 1e999\n" + std::string(100, 'x'), &warnings);
    EXPECT_EQ(s.buoys.size(), 1u);
    EXPECT_TRUE(warnings.empty()); // not even the column-80 warning of the last line
}

TEST(MooringFile, AFileWithoutEndIsReadWithAWarning) {
    std::vector<Diagnostic> warnings;
    const auto s = read("B\n1 1\n0 5\n0 0 1 0 0\n", &warnings);
    EXPECT_EQ(s.buoys.size(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].message, "the file ends without END");
    EXPECT_EQ(warnings[0].at.line, 4u);
}

TEST(MooringFile, WarningsAreCollectedNotPrinted) {
    std::vector<Diagnostic> warnings;
    const std::string text = "LINE CHARACTERISTICS DATA\n1\n2 10\n1\n0 0 100\n"
                             "1 0 5 1 100 1 1000 1 99\n" // a buoy on segment 1, an extra item
                             "1 .1 1e8 1 .1 .9 1 1\n"
                             "BUOY DATA\n1 1\n0 5" +
                             std::string(80, ' ') + "x\n0 0 1 0 0\nEND\n";
    (void)read(text, &warnings);
    ASSERT_EQ(warnings.size(), 3u);
    EXPECT_EQ(warnings[0].at.line, 6u);
    EXPECT_EQ(warnings[0].at.column, 22u);
    EXPECT_NE(warnings[0].message.find("1 item(s) after ISTRAIN ignored"), std::string::npos);
    EXPECT_EQ(warnings[1].at.line, 6u);
    EXPECT_EQ(warnings[1].at.column, 7u);
    EXPECT_NE(warnings[1].message.find("a buoy on segment 1 sits on the anchor"),
              std::string::npos);
    EXPECT_EQ(warnings[2].at.line, 10u);
    EXPECT_EQ(warnings[2].message, "text after column 80 ignored");
}

TEST(MooringFile, MissingControlMaskTakesDefaultsWithAWarningAndRoundTrips) {
    std::string text = slurp(data_dir / "full.mim");
    const auto pos = text.find("1 1 0\n1\nEND");
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, 8, "");
    std::vector<Diagnostic> warnings;
    const auto s = read(text, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].message.find("MASK1 MASK2 MASK6 = 1 1 1 and IHPRTY = 0 assumed"),
              std::string::npos);
    EXPECT_FALSE(s.assistance->mask_given);
    EXPECT_EQ(s.assistance->mask, (std::array<bool, 3>{true, true, true}));
    EXPECT_FALSE(s.assistance->heading_priority);
    const auto again = read(write_mooring_file(s));
    expect_same(s, again);
}

TEST(MooringFile, DescriptionThatLooksLikeAnIdentifierIsWarnedAbout) {
    std::vector<Diagnostic> warnings;
    (void)read("VESSEL POSITION\nLINE DATA\n0 0 0 0\nEND\n", &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].message.find("is the description line missing?"), std::string::npos);
}

TEST(MooringFile, MissingFileIsAnInputError) {
    EXPECT_THROW((void)read_mooring_file(data_dir / "no-such-file.mim"), InputError);
}

// Writing and round trips ----------------------------------------------------------------------

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, ReadWriteReadGivesTheSameModel) {
    const auto original = read_mooring_file(data_dir / GetParam());
    std::vector<Diagnostic> write_warnings;
    const std::string written = write_mooring_file(original, {}, &write_warnings);
    EXPECT_TRUE(write_warnings.empty());
    std::vector<Diagnostic> read_warnings;
    const auto again = read(written, &read_warnings);
    EXPECT_TRUE(read_warnings.empty()) << read_warnings.front().describe();
    expect_same(original, again);
    EXPECT_EQ(write_mooring_file(again), written); // the written form is a fixed point
}

TEST_P(RoundTrip, WrittenLinesFit80Columns) {
    const std::string written = write_mooring_file(read_mooring_file(data_dir / GetParam()));
    std::istringstream lines(written);
    std::string line;
    std::size_t count = 0;
    while (std::getline(lines, line)) {
        EXPECT_LE(line.size(), free_format::line_width) << line;
        ++count;
    }
    EXPECT_GT(count, 5u);
    EXPECT_EQ(written.substr(written.size() - 4), "END\n");
}

INSTANTIATE_TEST_SUITE_P(
    MooringFile,
    RoundTrip,
    ::testing::Values("example.mim", "full.mim", "interleaved.mim", "block.mim"),
    [](const auto& p) { return p.param.substr(0, p.param.find('.')); });

TEST(MooringWriter, FullIdentifiersCommentsAndExplicitOptionalItems) {
    const std::string w = write_mooring_file(read_mooring_file(data_dir / "example.mim"));
    for (const char* expected :
         {"\nVESSEL POSITION\n' CHMOOR\nTurret FPSO, 2 lines\n' XG1VES XG2VES XG3VES XG6VES\n"
          "0. 0. 0. 0.\n",
          "\nLINE DATA\n' ILINE LICHAR INILIN IWIRUN INTACT\n1 1 1 0 1\n' TPX1 TPX2\n120. 0.\n"
          "' ALFA TENS XWINCH\n45. 1200. 0.\n",
          "' X1GANC X2GANC XWINCH\n-1100. 200. 0.\n",
          "' ANBOT TPX3 X3GANC TMAX FRIC\n0. 15. 350. 6000. 1.\n",
          // Block form: both lines A, then each line B with its stress-strain lines.
          "' ISEG IELTYP NEL IBUOY SLENG NEA BRKSTR ISTRAIN\n1 0 20 0 900. 1 7500.\n"
          "2 0 20 1 600. 3 6000. 2\n' ISEG DIA EMOD EMFACT UWIW WATFAC CDN CDL\n"
          "1 0.084 6E7 2. 1.35 0.87 2.4 1.15\n2 0.15 2E6 1. 0.02 0.25 1.2 0.\n"
          "' STRESS STRAIN\n0. 0.\n200000. 0.05\n500000. 0.1\n",
          "' XLLC TENSLC TXLC TYLC TZLC SUSPLC TENALC\n1000. 500. 300. 0. 400. 600. 0.\n",
          "\nBUOY DATA\n' IBUOY NFZ IBDTYP\n1 1 1\n' ZBUOY FBUOY\n0. -50.\n",
          "' CDH CDV BMASS CMH CMV\n0.5 0.5 8. 1. 1.\nEND\n"}) {
        EXPECT_NE(w.find(expected), std::string::npos) << expected << "\n--- in ---\n" << w;
    }
}

TEST(MooringWriter, FiveColumnTablesAreWrittenBackInFiveColumnsWhileTheyStillMatch) {
    auto s = read_mooring_file(data_dir / "full.mim");
    const std::string five = write_mooring_file(s);
    EXPECT_NE(five.find("' XLLC TENSLC HTENLC SUSPLC TENALC\n800. 300. 250. 500. 10.\n"),
              std::string::npos);
    // Once the table holds a transverse component it needs the 7-column form.
    s.characteristics[1].table[0].transverse = 1.0e3;
    const std::string seven = write_mooring_file(s);
    EXPECT_EQ(seven.find("HTENLC"), std::string::npos);
    const auto again = read(seven);
    EXPECT_FALSE(again.characteristics[1].five_column_table);
    EXPECT_EQ(again.characteristics[1].table[0].transverse, 1.0e3);
    EXPECT_EQ(again.characteristics[1].table[0].vertical, s.characteristics[1].table[0].vertical);
}

TEST(MooringWriter, GroupSelectionFollowsTheDialogueItems) {
    const auto s = read_mooring_file(data_dir / "full.mim");
    const auto thrusters_only = read(write_mooring_file(s, {.mooring = false, .thrusters = true}));
    EXPECT_FALSE(thrusters_only.vessel);
    EXPECT_TRUE(thrusters_only.lines.empty());
    EXPECT_TRUE(thrusters_only.curves.empty());
    EXPECT_TRUE(thrusters_only.thrusters);
    EXPECT_TRUE(thrusters_only.assistance);
    const auto mooring_only = read(write_mooring_file(s, {.mooring = true, .thrusters = false}));
    EXPECT_FALSE(mooring_only.thrusters);
    EXPECT_EQ(mooring_only.curves.size(), 2u);
}

TEST(MooringWriter, ValuesComputedInSIRoundTripExactly) {
    auto s = read_mooring_file(data_dir / "example.mim");
    s.lines[0].angle = 0.1234567890123;  // rad, not a round number of degrees
    s.lines[0].tension = 1234567.891011; // N
    s.characteristics[0].segments[0].modulus = std::numbers::pi * 1e10;
    s.buoys[0].mass = 1.0 / 3.0;
    const auto again = read(write_mooring_file(s));
    expect_same(s, again);
}

TEST(MooringWriter, UnwritableDescriptionsAreReplacedWithAWarning) {
    auto s = read_mooring_file(data_dir / "example.mim");
    s.vessel->description = "";
    std::vector<Diagnostic> warnings;
    const auto again = read(write_mooring_file(s, {}, &warnings));
    EXPECT_EQ(again.vessel->description, "(no description)");
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(MooringWriter, ANonFiniteNumberIsReportedAtItsLineAndField) {
    auto s = read_mooring_file(data_dir / "example.mim");
    const std::string good = write_mooring_file(s);
    // The line after the first comment that names TENS.
    const std::size_t comment = good.find("' ALFA TENS XWINCH\n");
    ASSERT_NE(comment, std::string::npos);
    const auto line = static_cast<std::size_t>(
        std::count(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(comment), '\n') + 2);
    s.lines[0].tension = std::numeric_limits<double>::quiet_NaN();
    try {
        (void)write_mooring_file(s);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "<output>");
        EXPECT_EQ(e.where().line, line) << e.describe();
        EXPECT_EQ(e.where().field, "TENS");
        EXPECT_EQ(std::string(e.what()), "TENS: cannot write the non-finite value nan");
    }
}

TEST(MooringWriter, WritesToAFile) {
    const auto s = read_mooring_file(data_dir / "full.mim");
    const auto path = std::filesystem::temp_directory_path() / "hawser_test_write.mim";
    write_mooring_file(s, path);
    expect_same(s, read_mooring_file(path));
    std::filesystem::remove(path);
    EXPECT_THROW(write_mooring_file(s, data_dir / "no-such-dir" / "x.mim"), InputError);
}

// Errors: one InputError per rule, naming the field, at its line and column ---------------------

struct ErrorCase {
    std::string name;
    std::string text;
    std::size_t line;
    std::size_t column;
    std::string message; ///< a part of the message that must be there
};

std::ostream& operator<<(std::ostream& os, const ErrorCase& c) {
    return os << c.name;
}

class MooringFileError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(MooringFileError, IsReportedWithFieldLineAndColumn) {
    const auto& c = GetParam();
    try {
        (void)read(c.text);
        FAIL() << "no error for " << c.name;
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "test.mim");
        EXPECT_EQ(e.where().line, c.line) << e.describe();
        EXPECT_EQ(e.where().column, c.column) << e.describe();
        EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.describe();
        // The field the message names is the location's field.
        if (const auto quote = c.message.find("field '"); quote == 0) {
            const auto end = c.message.find('\'', quote + 7);
            EXPECT_EQ(e.where().field, c.message.substr(quote + 7, end - quote - 7));
        }
    }
}

// Small valid pieces the cases are built from.
const std::string buoy = "BUOY DATA\n1 1\n0 -5\n0 0 1 0 0\n";        // 4 lines
const std::string table_char = "LINE CHARACTERISTICS DATA\n1\n1 3\n" // 6 lines
                               "10 1 1 0 0 5 0\n20 2 2 0 0 10 0\n30 3 3 0 0 15 0\n";
const std::string lines_1 = "LINE DATA\n1 1 1\n0 0\n0 100\n"; // 4 lines

std::string cat_char(const std::string& segments, const std::string& counts = "2 10\n2\n") {
    return "LINE CHARACTERISTICS DATA\n1\n" + counts + "0 0 100\n" + segments;
}
const std::string seg_a1 = "1 0 5 0 100 1 1000\n";
const std::string seg_a2 = "2 0 5 0 100 1 1000\n";
const std::string seg_b1 = "1 .1 1e8 1 .1 .9 1 1\n";
const std::string seg_b2 = "2 .1 1e8 1 .1 .9 1 1\n";

std::vector<ErrorCase> error_cases() {
    const std::string nonlinear_a = "1 0 5 0 100 3 1000 1\n";
    std::string many_buoys;
    for (int i = 1; i <= 21; ++i)
        many_buoys += "B\n" + std::to_string(i) + " 1\n0 1\n0 0 1 0 0\n";
    std::string many_curves;
    for (int i = 1; i <= mooring_limits::max_curves + 1; ++i) // 5 lines each
        many_curves += "C\nc\n2 G\n1 0 0 0\n2 1 1 1\n";
    std::string big_char = "LINE CHARACTERISTICS DATA\n1\n2\n150\n0 0 100\n";
    for (int i = 1; i <= 150; ++i)
        big_char += std::to_string(i) + " 0 1 0 1 1 1\n";
    for (int i = 1; i <= 150; ++i)
        big_char += std::to_string(i) + " 1 1 1 1 1 1 1\n";
    const std::size_t big_lines = 5 + 300;
    return {
        // Syntax.
        {"data_before_identifier",
         "1 2 3\n",
         1,
         1,
         "expected a data group identifier at the start"},
        {"unknown_identifier",
         lines_1 + "LINE DATTA\n",
         5,
         1,
         "unknown data group identifier \"LINE DATTA\""},
        {"ambiguous_identifier",
         "' c\n  LINE\n",
         2,
         3,
         "ambiguous data group identifier \"LINE\": it matches LINE DATA and LINE CHARACTERISTICS "
         "DATA"},
        {"missing_field",
         "LINE DATA\n1 1 1\n0 0\n45.\n",
         4,
         4,
         "field 'TENS' (LINE DATA 1, initialisation record) is missing"},
        {"letter_for_number",
         buoy + cat_char("1 0 5 0 100 1 1000\n1 .1 7.5e9x 1 .1 .9 1 1\n", "2 10\n1\n"),
         11,
         6,
         "field 'EMOD' (LINE CHARACTERISTICS DATA 1, segment line B of segment 1) expects a "
         "number, found \"7.5e9x\""},
        {"real_for_integer",
         "LINE DATA\n1.5 1 1\n",
         2,
         1,
         "field 'ILINE' (LINE DATA, line record) expects an integer, found \"1.5\""},
        {"null_without_default",
         "LINE DATA\n1,,1\n",
         2,
         3,
         "field 'LICHAR' (LINE DATA 1, line record) is a null item but has no default"},
        {"record_missing_before_identifier",
         "LINE DATA\n1 1 1\n0 0\nLINE DATA\n",
         4,
         1,
         "LINE DATA 1, initialisation record (ALFA TENS XWINCH) is missing: found the data group "
         "identifier \"LINE DATA\""},
        {"file_ends_in_group",
         "BUOY DATA\n1 2\n0 1\n",
         3,
         0,
         "the file ends where BUOY DATA 1, force table line 2 (ZBUOY FBUOY) is expected"},
        {"file_ends_before_text",
         "THRUSTER DATA\n",
         1,
         0,
         "THRUSTER DATA, description record (CHTRUS)"},
        {"too_many_records",
         "T\nthr\n1\n1 0 0 1 0 1 10\n2 0 0 1 0 1 10\n",
         5,
         1,
         "expected a data group identifier after the last record of THRUSTER DATA, found \"2 0 0 1 "
         "0 1 10\""},
        {"vessel_twice",
         "V\na\n/\nV\nb\n/\n",
         4,
         1,
         "VESSEL POSITION is given twice (first at line 1)"},
        {"out_of_si_range",
         "LINE DATA\n1 1 1\n0 0\n0 1e306\n",
         4,
         3,
         "field 'TENS' (LINE DATA 1, initialisation record) must be a number whose SI value is "
         "finite"},
        {"bad_repeat_count", "LINE DATA\n1 1 1\n0*0\n", 3, 1, "repeat count"},
        // LINE DATA.
        {"inilin_range",
         "LINE DATA\n1 1 4\n",
         2,
         5,
         "field 'INILIN' (LINE DATA 1, line record) must be between 1 and 3, found \"4\""},
        {"line_number_range",
         "LINE DATA\n101 1 1\n",
         2,
         1,
         "field 'ILINE' (LINE DATA, line record) must be between 1 and 100"},
        {"duplicate_line",
         lines_1 + "LINE DATA\n1 1 1\n",
         6,
         1,
         "must be unique (line 1 is already given at line 2)"},
        {"iwirun_flag",
         "LINE DATA\n1 1 1 2\n",
         2,
         7,
         "field 'IWIRUN' (LINE DATA 1, line record) must be 0 or 1, found \"2\""},
        {"tension_positive",
         "LINE DATA\n1 1 1\n0 0\n10 0\n",
         4,
         4,
         "field 'TENS' (LINE DATA 1, initialisation record) must be greater than 0"},
        {"missing_characteristic",
         "LINE DATA\n3 2 1\n0 0\n0 100\n" + table_char + "END\n",
         2,
         3,
         "field 'LICHAR' (LINE DATA 3, line record) refers to LINE CHARACTERISTICS DATA 2, which "
         "is not in the file"},
        // LINE CHARACTERISTICS DATA.
        {"characteristics_from_1",
         "LINE CHARACTERISTICS DATA\n2\n",
         2,
         1,
         "field 'LICHAR' (LINE CHARACTERISTICS DATA, number record) must be 1 (characteristics are "
         "numbered from 1"},
        {"npocha_low",
         "LINE CHARACTERISTICS DATA\n1\n1 2\n",
         3,
         3,
         "field 'NPOCHA' (LINE CHARACTERISTICS DATA 1, type record) must be between 3 and 40, "
         "found \"2\""},
        {"npocha_high",
         "LINE CHARACTERISTICS DATA\n1\n2 41\n",
         3,
         3,
         "must be between 3 and 40, found \"41\""},
        {"nvl_range",
         "LINE CHARACTERISTICS DATA\n1\n2 10 3\n",
         3,
         6,
         "field 'NVL' (LINE CHARACTERISTICS DATA 1, type record) must be between 1 and 2"},
        {"nvl_direct_table",
         "LINE CHARACTERISTICS DATA\n1\n1 3 2\n",
         3,
         5,
         "field 'NVL' (LINE CHARACTERISTICS DATA 1, type record) must be 1 for a direct table"},
        {"table_item_count",
         "LINE CHARACTERISTICS DATA\n1\n1 3\n10 1 1 0 0 5\n",
         4,
         1,
         "LINE CHARACTERISTICS DATA 1, table line 1 has 6 items; expected 7"},
        {"table_mixed_forms",
         "LINE CHARACTERISTICS DATA\n1\n1 3\n10 1 1 5 0\n20 2 2 0 0 10 0\n",
         5,
         1,
         "table line 2 has 7 items; expected 5 like the first table line"},
        {"xllc_increasing",
         "LINE CHARACTERISTICS DATA\n1\n1 3\n10 1 1 0 0 5 0\n10 2 2 0 0 10 0\n",
         5,
         1,
         "field 'XLLC' (LINE CHARACTERISTICS DATA 1, table line 2) must be greater than the XLLC "
         "of the line before (10 m)"},
        {"tenslc_increasing",
         "LINE CHARACTERISTICS DATA\n1\n1 3\n10 2 1 0 0 5 0\n20 2 2 0 0 10 0\n",
         5,
         4,
         "field 'TENSLC' (LINE CHARACTERISTICS DATA 1, table line 2) must be greater than the "
         "TENSLC of the line before (2 kN)"},
        {"tension_non_negative",
         "LINE CHARACTERISTICS DATA\n1\n1 3\n10 -1 1 0 0 5 0\n",
         4,
         4,
         "field 'TENSLC' (LINE CHARACTERISTICS DATA 1, table line 1) must be 0 or greater"},
        {"nseg_positive",
         cat_char("", "2 10\n0\n"),
         4,
         1,
         "field 'NSEG' (LINE CHARACTERISTICS DATA 1, segment count record) must be 1 or greater"},
        {"nseg_over_200",
         cat_char("", "2 10\n201\n"),
         4,
         1,
         "field 'NSEG' (LINE CHARACTERISTICS DATA 1, segment count record) must be at most 200"},
        {"segments_over_200_in_system",
         big_char + "LINE CHARACTERISTICS DATA\n2\n2\n51\n",
         big_lines + 4,
         1,
         "must be at most 50 (the whole system may have 200 segments and 150 are already given)"},
        {"ibotco_flag",
         cat_char("", "2 10\n1 2\n"),
         4,
         3,
         "field 'IBOTCO' (LINE CHARACTERISTICS DATA 1, segment count record) must be 0 or 1"},
        {"tmax_positive",
         "LINE CHARACTERISTICS DATA\n1\n2\n1\n0 0 100 0\n",
         5,
         9,
         "field 'TMAX' (LINE CHARACTERISTICS DATA 1, seabed and ends record) must be greater than "
         "0"},
        {"anbot_range",
         "LINE CHARACTERISTICS DATA\n1\n2\n1\n90 0 100\n",
         5,
         1,
         "field 'ANBOT' (LINE CHARACTERISTICS DATA 1, seabed and ends record) must be between -90 "
         "and 90 degrees"},
        {"iseg_order",
         cat_char("2 0 5 0 100 1 1000\n"),
         6,
         1,
         "field 'ISEG' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be 1 "
         "(segments are numbered"},
        {"segment_order_probe",
         cat_char(seg_a1 + "3 0 5 0 100 1 1000\n"),
         7,
         1,
         "must be 1 (segment line B, interleaved order) or 2 (segment line A, block order), found "
         "\"3\""},
        {"segment_number_mismatch_block",
         cat_char(seg_a1 + seg_a2 + seg_b1 + "3 .1 1e8 1 .1 .9 1 1\n"),
         9,
         1,
         "field 'ISEG' (LINE CHARACTERISTICS DATA 1, segment line B of segment 2) must be 2, the "
         "ISEG of segment line A (segment number mismatch)"},
        {"segment_number_mismatch_interleaved",
         cat_char(seg_a1 + seg_b1 + seg_a2 + "1 .1 1e8 1 .1 .9 1 1\n"),
         9,
         1,
         "segment line B of segment 2) must be 2, the ISEG of segment line A"},
        {"rigid_segment",
         cat_char("1 1 5 0 100 1 1000\n"),
         6,
         3,
         "field 'IELTYP' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be 0: "
         "rigid segments (IELTYP = 1) are not supported"},
        {"nel_positive",
         cat_char("1 0 0 0 100 1 1000\n"),
         6,
         5,
         "field 'NEL' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be between 1 "
         "and 10000"},
        {"sleng_positive",
         cat_char("1 0 5 0 0 1 1000\n"),
         6,
         9,
         "field 'SLENG' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be greater "
         "than 0"},
        {"nea_low",
         cat_char("1 0 5 0 100 0 1000\n"),
         6,
         13,
         "field 'NEA' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be between 1 "
         "and 10"},
        {"nea_high",
         cat_char("1 0 5 0 100 11 1000\n"),
         6,
         13,
         "must be between 1 and 10, found \"11\""},
        {"nea_fem",
         "LINE CHARACTERISTICS DATA\n1\n3 10\n1\n0 0 100\n1 0 5 0 100 2 1000\n",
         6,
         13,
         "field 'NEA' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be 1 when "
         "the characteristic is computed by FEM"},
        {"brkstr_positive",
         cat_char("1 0 5 0 100 1 -1\n"),
         6,
         15,
         "field 'BRKSTR' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be "
         "greater than 0"},
        {"istrain_range",
         cat_char("1 0 5 0 100 1 1000 3\n"),
         6,
         20,
         "field 'ISTRAIN' (LINE CHARACTERISTICS DATA 1, segment line A of segment 1) must be "
         "between 1 and 2"},
        {"dia_positive",
         cat_char(seg_a1 + "1 0 1e8 1 .1 .9 1 1\n", "2 10\n1\n"),
         7,
         3,
         "field 'DIA' (LINE CHARACTERISTICS DATA 1, segment line B of segment 1) must be greater "
         "than 0"},
        {"emod_positive_when_used",
         cat_char(seg_a1 + "1 .1 0 1 .1 .9 1 1\n", "2 10\n1\n"),
         7,
         6,
         "field 'EMOD' (LINE CHARACTERISTICS DATA 1, segment line B of segment 1) must be greater "
         "than 0"},
        {"watfac_positive",
         cat_char(seg_a1 + "1 .1 1e8 1 .1 0 1 1\n", "2 10\n1\n"),
         7,
         15,
         "field 'WATFAC'"},
        {"cdn_non_negative",
         cat_char(seg_a1 + "1 .1 1e8 1 .1 .9 -1 1\n", "2 10\n1\n"),
         7,
         18,
         "field 'CDN' (LINE CHARACTERISTICS DATA 1, segment line B of segment 1) must be 0 or "
         "greater"},
        {"strain_increasing",
         cat_char(nonlinear_a + seg_b1 + "0 0\n1e5 .02\n2e5 .02\n", "2 10\n1\n"),
         10,
         5,
         "field 'STRAIN' (LINE CHARACTERISTICS DATA 1, stress-strain line 3 of segment 1) must be "
         "greater than the STRAIN of the line before (0.02)"},
        {"stress_strain_missing",
         cat_char(nonlinear_a + seg_b1 + "0 0\n", "2 10\n1\n") + buoy,
         9,
         1,
         "LINE CHARACTERISTICS DATA 1, stress-strain line 2 of segment 1 (STRESS STRAIN) is "
         "missing"},
        {"missing_buoy",
         cat_char("1 0 5 0 100 1 1000\n2 0 5 3 100 1 1000\n" + seg_b1 + seg_b2) + "END\n",
         7,
         7,
         "field 'IBUOY' (LINE CHARACTERISTICS DATA 1, segment line A of segment 2) refers to BUOY "
         "DATA 3, which is not in the file"},
        {"negative_buoy", cat_char("1 0 5 -1 100 1 1000\n", "2 10\n1\n"), 6, 7, "field 'IBUOY'"},
        // BUOY DATA.
        {"buoys_from_1",
         "BUOY DATA\n2 1\n",
         2,
         1,
         "field 'IBUOY' (BUOY DATA, buoy record) must be 1 (buoys are numbered from 1"},
        {"nfz_low",
         "BUOY DATA\n1 0\n",
         2,
         3,
         "field 'NFZ' (BUOY DATA 1, buoy record) must be between 1 and 6, found \"0\""},
        {"nfz_high", "BUOY DATA\n1 7\n", 2, 3, "must be between 1 and 6, found \"7\""},
        {"ibdtyp",
         "BUOY DATA\n1 1 2\n",
         2,
         5,
         "field 'IBDTYP' (BUOY DATA 1, buoy record) must be 1"},
        {"zbuoy_increasing",
         "BUOY DATA\n1 2\n0 1\n-1 2\n",
         4,
         1,
         "field 'ZBUOY' (BUOY DATA 1, force table line 2) must be greater than the ZBUOY of the "
         "line before (0 m)"},
        {"buoy_mass_non_negative",
         "BUOY DATA\n1 1\n0 1\n0 0 -1 0 0\n",
         4,
         5,
         "field 'BMASS' (BUOY DATA 1, drag and mass record) must be 0 or greater"},
        {"too_many_buoys",
         many_buoys,
         82,
         1,
         "field 'IBUOY' (BUOY DATA, buoy record) must be at most 20"},
        // THRUSTER DATA.
        {"nthrus_range",
         "T\nthr\n51\n",
         3,
         1,
         "field 'NTHRUS' (THRUSTER DATA, count record) must be between 0 and 50"},
        {"ithrus_order",
         "T\nthr\n2\n2 0 0 1 0 1 10\n",
         4,
         1,
         "field 'ITHRUS' (THRUSTER DATA, thruster line 1) must be 1"},
        {"tforce_within_capacity",
         "T\nthr\n1\n1 0 0 11 0 1 10\n",
         4,
         7,
         "field 'TFORCE' (THRUSTER DATA, thruster line 1) must be between 0 and FTMAX"},
        {"ithrty_range", "T\nthr\n1\n1 0 0 1 0 3 10\n", 4, 11, "field 'ITHRTY'"},
        {"ftmax_positive", "T\nthr\n1\n1 0 0 0 0 1 0\n", 4, 13, "field 'FTMAX'"},
        // AUTOMATIC THRUSTER ASSISTANCE DATA.
        {"ata_matrix_item",
         "A\nata\n1 2 3\n4 x 6\n",
         4,
         3,
         "field 'ATASTIF(2,2)' (AUTOMATIC THRUSTER ASSISTANCE DATA, stiffness matrix row 2) "
         "expects a number, found \"x\""},
        {"ata_mask_flag",
         "A\nata\n1 0 0\n0 1 0\n0 0 1\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n0 0\n0 0 0\n1 2 1\n",
         12,
         3,
         "field 'MASK2' (AUTOMATIC THRUSTER ASSISTANCE DATA, control mask record) must be 0 or 1"},
        // CURVE DATA.
        {"nnod_low",
         "C\ncurve\n1 GLOBAL\n",
         3,
         1,
         "field 'NNOD' (CURVE DATA 1, node count record) must be between 2 and 500"},
        {"nnod_high", "C\ncurve\n501 GLOBAL\n", 3, 1, "must be between 2 and 500, found \"501\""},
        {"chcoor_word",
         "C\ncurve\n2 GLOBE\n",
         3,
         3,
         "field 'CHCOOR' (CURVE DATA 1, node count record) must be GLOBAL or LOCAL (or a prefix), "
         "found \"GLOBE\""},
        {"chcoor_missing",
         "C\ncurve\n2\n",
         3,
         2,
         "field 'CHCOOR' (CURVE DATA 1, node count record) is missing (a word is required)"},
        {"inod_order",
         "C\ncurve\n2 L\n1 0 0 0\n3 0 0 0\n",
         5,
         1,
         "field 'INOD' (CURVE DATA 1, node line 2) must be 2"},
        {"too_many_curves", many_curves, 501, 1, "more than 100 CURVE DATA groups"},
    };
}

INSTANTIATE_TEST_SUITE_P(MooringFile,
                         MooringFileError,
                         ::testing::ValuesIn(error_cases()),
                         [](const auto& p) { return p.param.name; });

TEST(MooringFileError, EmodMayBeZeroWhenTheTangentModulusIsUsed) {
    // NEA > 1 and ISTRAIN = 2: EMOD is not used (formats.md LC-7).
    const std::string text =
        cat_char("1 0 5 0 100 2 1000 2\n1 .1 0 1 .1 .9 1 1\n0 0\n1e5 .01\n", "2 10\n1\n");
    const auto s = read(text);
    EXPECT_EQ(s.characteristics[0].segments[0].modulus, 0.0);
}

TEST(MooringFileError, MessageCarriesTheFullLocation) {
    try {
        (void)read("LINE DATA\n1 1 1\n0 0\n45. 12x0.\n");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.describe(),
                  "test.mim:4:5: error: field 'TENS' (LINE DATA 1, initialisation record) expects "
                  "a number, found \"12x0.\"");
    }
}

} // namespace
} // namespace hawser::io
