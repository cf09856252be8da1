// SESAM interface files (formats.md section 7): the public WADAM result gives known values at
// chosen records (read off the raw file, converted by hand in the comments); the same made-up
// vessel in five unit systems gives the same SI model; the unit detection rule; the warning for
// units outside the manual's table; refusal of the binary forms; the symmetry options; and one
// InputError per layout rule with its record, field, line and column.

#include <array>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/io/sesam.hpp"

#include "support/close.hpp"

namespace hawser::io {
namespace {

using vessel::Symmetry;
using cplx = std::complex<double>;

constexpr double pi = std::numbers::pi;
const std::filesystem::path data_dir = std::filesystem::path(HAWSER_TEST_DATA_DIR) / "sesam";

constexpr double file_rtol = 1e-8; ///< E16.8 carries 9 significant digits
constexpr double unit_rtol = 1e-7; ///< through a unit conversion and back

vessel::Vessel read(const std::string& text,
                    std::vector<Diagnostic>* warnings = nullptr,
                    const SesamOptions& options = {}) {
    return read_sesam_text(text, "test.SIF", options, warnings);
}

bool has_warning(const std::vector<Diagnostic>& warnings, std::string_view part) {
    for (const auto& w : warnings) {
        if (w.message.find(part) != std::string::npos) return true;
    }
    return false;
}

std::string all(const std::vector<Diagnostic>& warnings) {
    std::string text;
    for (const auto& w : warnings)
        text += w.describe() + "\n";
    return text;
}

void expect_close(cplx actual, cplx expected, double rtol, const std::string& what) {
    const double atol = rtol * std::abs(expected);
    EXPECT_TRUE(test::is_close(actual.real(), expected.real(), 0.0, atol)) << what << " (real)";
    EXPECT_TRUE(test::is_close(actual.imag(), expected.imag(), 0.0, atol)) << what << " (imag)";
}

std::size_t index_of(const std::vector<double>& values, double value, double rtol) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (std::abs(values[i] - value) <= rtol * std::abs(value)) return i;
    }
    ADD_FAILURE() << "value " << value << " not found";
    return 0;
}

// A small SIF writer for the inline cases: name in columns 1-8, four E16.8 fields per line.
std::string rec(std::string_view name, const std::vector<double>& values) {
    std::string out;
    for (std::size_t k = 0; k < values.size(); k += 4) {
        out += k == 0 ? fmt::format("{:<8}", name) : std::string(8, ' ');
        for (std::size_t j = k; j < std::min(values.size(), k + 4); ++j)
            out += fmt::format("{:16.8E}", values[j]);
        out += '\n';
    }
    return out;
}

std::string wglobdef(double g = 9.80665, double rho = 1025.0, double depth = 100.0) {
    return rec("WGLOBDEF", {5, g, rho, 1, depth});
}

/// WDRESREF + W1MOTION + W2HDRIFT for every heading (degrees) and frequency; the values encode
/// their heading and frequency positions: surge = (d+1) + i*(f+1), yaw drift = 10*(d+1) + (f+1).
std::string grid(const std::vector<double>& headings_deg, const std::vector<double>& frequencies) {
    std::string refs;
    std::string motion;
    std::string drift;
    int iwres = 0;
    for (std::size_t d = 0; d < headings_deg.size(); ++d) {
        for (std::size_t f = 0; f < frequencies.size(); ++f) {
            ++iwres;
            const double beta = headings_deg[d] * pi / 180.0;
            refs += rec("WDRESREF",
                        {10,
                         double(iwres),
                         1,
                         2,
                         1,
                         double(d + 1),
                         beta,
                         2,
                         double(f + 1),
                         frequencies[f]});
            const double a = double(d + 1);
            const double b = double(f + 1);
            motion +=
                rec("W1MOTION", {16, 1, double(iwres), 1, a, b, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0});
            drift += rec("W2HDRIFT", {6, 1, double(iwres), a, b, 10 * a + b});
        }
    }
    return refs + motion + drift;
}

std::size_t lines_in(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The public WADAM file -----------------------------------------------------------------------

// tests/data/sesam/slowdrift_G1.SIF (freesif, MIT; see the README there). WGLOBDEF gives
// g = 9.81 and rho = 1.025E-03: length m, mass 10^6 kg (not in the manual's table).
class RealFile : public ::testing::Test {
protected:
    void SetUp() override { v = read_sesam_file(data_dir / "slowdrift_G1.SIF", {}, &warnings); }
    vessel::Vessel v;
    std::vector<Diagnostic> warnings;
};

TEST_F(RealFile, WarnsAboutItsUnitsSayingWhatWasFoundAndAssumed) {
    ASSERT_TRUE(has_warning(warnings, "SESAM units not in the manual's table")) << all(warnings);
    for (const auto& w : warnings) {
        if (w.message.find("units") == std::string::npos) continue;
        EXPECT_NE(w.message.find("g = 9.81"), std::string::npos) << w.message;
        EXPECT_NE(w.message.find("rho = 0.001025"), std::string::npos) << w.message;
        EXPECT_NE(w.message.find("length unit m"), std::string::npos) << w.message;
        EXPECT_NE(w.message.find("assumed the mass unit 1e+06 kg"), std::string::npos) << w.message;
        EXPECT_EQ(w.at.line, 494u);  // the WGLOBDEF data record (line 493 is its header record)
        EXPECT_EQ(w.at.column, 43u); // RHO, columns 41-56
    }
    // The longest period is 15 s; Appendix E asks for 35 s or more.
    EXPECT_TRUE(has_warning(warnings, "period 15 s")) << all(warnings);
    EXPECT_EQ(warnings.size(), 2u) << all(warnings);
}

TEST_F(RealFile, BodyMassAndInertiaInHawserAxes) {
    ASSERT_TRUE(v.mass);
    const Mat6& m = *v.mass;
    // Line 2594, W1MATRIX IMTYP 11, HMAT(1,1) = 3.21915579E+00 [10^6 kg] -> 3.21915579e6 kg.
    EXPECT_TRUE(test::is_close(m(0, 0), 3.21915579e6, file_rtol, 0.0));
    // Line 2599, HMAT(4,4) = 1.12018219E+02 [10^6 kg m^2] -> 1.12018219e8 kg m^2.
    EXPECT_TRUE(test::is_close(m(3, 3), 1.12018219e8, file_rtol, 0.0));
    // Line 2601, HMAT(5,5) = 8.23676147E+02 -> 8.23676147e8 kg m^2.
    EXPECT_TRUE(test::is_close(m(4, 4), 8.23676147e8, file_rtol, 0.0));
    // Line 2595, HMAT(5,1) = -1.13073874E+01 [10^6 kg m] = m*zG with zG = -3.51 m (z up). In
    // hawser's axes (z down) the sign changes: +1.13073874e7 kg m, and M(1,5) the same.
    EXPECT_TRUE(test::is_close(m(4, 0), 1.13073874e7, file_rtol, 0.0));
    EXPECT_TRUE(test::is_close(m(0, 4), 1.13073874e7, file_rtol, 0.0));
    // Line 2596, HMAT(4,2) = +1.13073874E+01 = -m*zG: sway flips, roll does not -> -1.13073874e7.
    EXPECT_TRUE(test::is_close(m(3, 1), -1.13073874e7, file_rtol, 0.0));
    EXPECT_TRUE(v.mass_six_dof);
}

TEST_F(RealFile, AddedMassAtTheSmallestFrequencyReadColumnByColumn) {
    ASSERT_TRUE(v.added_mass);
    const Mat6& a = *v.added_mass;
    // Lines 3297-3307: W1MATRIX 65, IWRES 32 = 0.418879032 rad/s (WDRESREF line 106), IMTYP 12.
    // Element 1 = 7.75428832E-01 [10^6 kg] -> A11 = 7.75428832e5 kg.
    EXPECT_TRUE(test::is_close(a(0, 0), 7.75428832e5, file_rtol, 0.0));
    // Element 15 = 6.70969105E+00 -> A33 = 6.70969105e6 kg.
    EXPECT_TRUE(test::is_close(a(2, 2), 6.70969105e6, file_rtol, 0.0));
    // Element 5 = -1.20602856E+01 is HMAT(5,1) (column by column); element 25 = -1.20907278E+01
    // is HMAT(1,5). Surge-pitch changes sign (pitch flips): A51 = +1.20602856e7 kg m,
    // A15 = +1.20907278e7 kg m.
    EXPECT_TRUE(test::is_close(a(4, 0), 1.20602856e7, file_rtol, 0.0));
    EXPECT_TRUE(test::is_close(a(0, 4), 1.20907278e7, file_rtol, 0.0));
}

TEST_F(RealFile, MotionGridDirectionsAndDepth) {
    ASSERT_TRUE(v.motion);
    const auto& m = *v.motion;
    ASSERT_EQ(m.frequencies.size(), 32u);
    // WDRESREF: 6.28318548 rad/s (1 s) down to 0.418879032 rad/s (15 s); hawser increasing.
    EXPECT_TRUE(test::is_close(m.frequencies.front(), 0.418879032, file_rtol, 0.0));
    EXPECT_TRUE(test::is_close(m.frequencies.back(), 6.28318548, file_rtol, 0.0));
    // WADAM headings 0, 45, 90, 135, 180 deg (going to, towards port) -> going-to towards
    // starboard 360 - beta: 360, 315, 270, 225, 180 deg; both ends of [0, 180]: port/starboard.
    ASSERT_EQ(m.directions.size(), 5u);
    for (std::size_t d = 0; d < 5; ++d) {
        EXPECT_NEAR(m.directions[d], pi + double(d) * pi / 4.0, 1e-6) << d;
    }
    EXPECT_EQ(m.directions.front(), pi);      // snapped exactly
    EXPECT_EQ(m.directions.back(), 2.0 * pi); // snapped exactly
    EXPECT_EQ(m.symmetry, Symmetry::port_starboard);
    EXPECT_EQ(m.water_depth, 83.0); // WGLOBDEF line 495: 8.30000000E+01 m
    ASSERT_EQ(m.values.size(), 5u);
    ASSERT_EQ(m.values[0].size(), 6u);
    ASSERT_EQ(m.values[0][0].size(), 32u);
}

TEST_F(RealFile, MotionTransferFunctionAtOneRecord) {
    const auto& m = *v.motion;
    // Lines 2461-2464: W1MOTION IWRES 128 = WDRESREF line 394: heading 2.35619450 rad (135 deg),
    // 0.418879032 rad/s. hawser direction 360 - 135 = 225 deg (index 1), frequency index 0.
    // Surge and roll change phase by 180 deg (E1.2); rotations are rad/m already (length m).
    const std::array<cplx, 6> expected = {
        cplx{4.33112308e-03, -6.77669346e-01},  // surge: -(-4.33112308E-03 + 6.77669346E-01 i)
        cplx{3.23951803e-03, -7.16884792e-01},  // sway as on the file
        cplx{1.90594244e+00, -1.19504131e-01},  // heave as on the file
        cplx{9.40235739e-04, -1.86881237e-03},  // roll: -(-9.40235739E-04 + 1.86881237E-03 i)
        cplx{-7.66122947e-04, -4.12117457e-03}, // pitch [rad/m] as on the file
        cplx{8.42949934e-03, -2.62615085e-05},  // yaw [rad/m] as on the file
    };
    for (std::size_t c = 0; c < 6; ++c) {
        expect_close(m.values[1][c][0], expected[c], file_rtol, fmt::format("component {}", c + 1));
    }
}

TEST_F(RealFile, HorizontalDriftAtOneRecord) {
    ASSERT_TRUE(v.drift);
    const auto& d = *v.drift;
    EXPECT_FALSE(d.six_dof);
    EXPECT_EQ(d.symmetry, Symmetry::port_starboard);
    // Lines 723-724: W2HDRIFT IWRES 110 = WDRESREF line 340: heading 135 deg, 1.47839653 rad/s.
    // Surge -3.74489054E-02 [MN/m^2] -> -37448.9054 N/m^2; sway 6.48860484E-02 -> -64886.0484
    // N/m^2 (y flips); yaw 5.55202030E-02 [MN m/m^2] -> -55520.2030 N m/m^2 (z flips).
    const std::size_t f = index_of(d.frequencies, 1.47839653, file_rtol);
    const Vec6& value = d.values[1][f];
    EXPECT_TRUE(test::is_close(value(0), -37448.9054, file_rtol, 0.0));
    EXPECT_TRUE(test::is_close(value(1), -64886.0484, file_rtol, 0.0));
    EXPECT_TRUE(test::is_close(value(5), -55520.2030, file_rtol, 0.0));
    EXPECT_EQ(value(2), 0.0);
    EXPECT_EQ(value(3), 0.0);
    EXPECT_EQ(value(4), 0.0);
}

TEST_F(RealFile, PhysicalSignsAfterConversion) {
    // Waves going aft (hawser 180 deg) push the vessel aft; waves going to port (270 deg) push it
    // to port (negative x2). At the largest frequency the far-field drift is clearly non-zero.
    const auto& d = *v.drift;
    const std::size_t last = d.frequencies.size() - 1;
    EXPECT_LT(d.values[0][last](0), 0.0); // 180 deg
    EXPECT_LT(d.values[2][last](1), 0.0); // 270 deg
    EXPECT_GT(d.values[4][last](0), 0.0); // 360 deg: going forward
}

TEST_F(RealFile, DescriptionsNameTheRecordsUsed) {
    std::string text;
    for (const auto& s : v.descriptions)
        text += s + "\n";
    EXPECT_NE(text.find("PROGRAM: SESAM WADAM VERSION: 9.0-04"), std::string::npos) << text;
    EXPECT_NE(text.find("W2HDRIFT"), std::string::npos) << text;
    EXPECT_NE(text.find("W2MDRIFT also on the file, not used"), std::string::npos) << text;
    EXPECT_EQ(v.name, "slowdrift_G1");
}

TEST(SesamFile, SixComponentDriftOnRequest) {
    SesamOptions options;
    options.drift = SesamDriftSource::six_component;
    const auto v = read_sesam_file(data_dir / "slowdrift_G1.SIF", options);
    ASSERT_TRUE(v.drift);
    EXPECT_TRUE(v.drift->six_dof);
    // Lines 826-828: W2MDRIFT IWRES 1 (0 deg, 6.28318548 rad/s): 1.18546570E-02 5.78303880E-04
    // 2.31949787E-04 5.05333446E-05 7.96105713E-03 -1.24610197E-02 [MN/m^2, MN m/m^2]; the half
    // turn about x changes the signs of sway, heave, pitch and yaw.
    const Vec6& value = v.drift->values[4].back(); // 360 deg, largest frequency
    const std::array<double, 6> expected = {
        1.18546570e4, -5.78303880e2, -2.31949787e2, 5.05333446e1, -7.96105713e3, 1.24610197e4};
    for (int c = 0; c < 6; ++c) {
        EXPECT_TRUE(test::is_close(value(c), expected[static_cast<std::size_t>(c)], file_rtol, 0.0))
            << c;
    }
}

TEST(SesamFile, AssumeSiKeepsTheNumbersAsMimosaDoes) {
    SesamOptions options;
    options.unknown_units = SesamUnknownUnits::assume_si;
    std::vector<Diagnostic> warnings;
    const auto v = read_sesam_file(data_dir / "slowdrift_G1.SIF", options, &warnings);
    EXPECT_TRUE(test::is_close((*v.mass)(0, 0), 3.21915579, file_rtol, 0.0));
    EXPECT_TRUE(has_warning(warnings, "no conversion made, data taken as SI")) << all(warnings);
}

TEST(SesamFile, RefuseUnknownUnitsOnRequest) {
    SesamOptions options;
    options.unknown_units = SesamUnknownUnits::refuse;
    try {
        (void)read_sesam_file(data_dir / "slowdrift_G1.SIF", options);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 494u);
        EXPECT_NE(std::string(e.what()).find("SESAM units not recognised"), std::string::npos);
    }
}

// Units: the same vessel in five unit systems ----------------------------------------------------

// scripts/make_sesam_unit_snippets.py wrote tests/data/sesam/units_*.SIF from one SI vessel:
// mass 2e7 kg, inertias 4e9, 8e9, 9e9 kg m^2, M15 = m*zG = -1e8 kg m (z up); added mass at
// 0.15 rad/s A11 1e6 kg, A15 2e7, A51 2.5e7 kg m; WADAM headings 0 and 180 deg; depth 200 m;
// W1MOTION at 0 deg surge 0.1 - 0.8i, pitch 0.001 + 0.004i rad/m; W2HDRIFT at 0 deg surge 2e4,
// sway 1e3 N/m^2, yaw 5e4 N m/m^2.
struct UnitCase {
    std::string file;
    std::string length;
    std::string mass;
    std::string hand; ///< one value converted by hand, for the record
};

std::ostream& operator<<(std::ostream& os, const UnitCase& c) {
    return os << c.file;
}

class SesamUnitsCase : public ::testing::TestWithParam<UnitCase> {};

TEST_P(SesamUnitsCase, GiveTheSameSiVessel) {
    const auto& c = GetParam();
    std::vector<Diagnostic> warnings;
    const auto v = read_sesam_file(data_dir / c.file, {}, &warnings);
    EXPECT_TRUE(warnings.empty()) << all(warnings);
    bool named = false;
    for (const auto& s : v.descriptions) {
        if (s.find(fmt::format("units: {} and {}", c.length, c.mass)) == 0) named = true;
    }
    EXPECT_TRUE(named) << c.hand;

    ASSERT_TRUE(v.mass && v.added_mass && v.motion && v.drift);
    const Mat6& m = *v.mass;
    EXPECT_TRUE(test::is_close(m(0, 0), 2.0e7, unit_rtol, 0.0)) << c.hand;
    EXPECT_TRUE(test::is_close(m(3, 3), 4.0e9, unit_rtol, 0.0));
    EXPECT_TRUE(test::is_close(m(5, 5), 9.0e9, unit_rtol, 0.0));
    EXPECT_TRUE(test::is_close(m(0, 4), 1.0e8, unit_rtol, 0.0)); // z down: +m*zG
    const Mat6& a = *v.added_mass;
    EXPECT_TRUE(test::is_close(a(0, 0), 1.0e6, unit_rtol, 0.0));
    EXPECT_TRUE(test::is_close(a(0, 4), -2.0e7, unit_rtol, 0.0)); // surge-pitch flips
    EXPECT_TRUE(test::is_close(a(4, 0), -2.5e7, unit_rtol, 0.0));

    const auto& mo = *v.motion;
    EXPECT_TRUE(test::is_close(mo.water_depth, 200.0, unit_rtol, 0.0));
    EXPECT_EQ(mo.symmetry, Symmetry::port_starboard);
    ASSERT_EQ(mo.directions.size(), 2u);
    EXPECT_EQ(mo.directions[1], 2.0 * pi); // WADAM 0 deg
    expect_close(mo.values[1][0][0], {-0.1, 0.8}, unit_rtol, "surge");
    expect_close(mo.values[1][3][0], {-0.0005, 0.0002}, unit_rtol, "roll");
    expect_close(mo.values[1][4][0], {0.001, 0.004}, unit_rtol, "pitch");
    expect_close(mo.values[1][5][0], {0.0003, 0.0001}, unit_rtol, "yaw");

    const Vec6& drift = v.drift->values[1][0];
    EXPECT_TRUE(test::is_close(drift(0), 2.0e4, unit_rtol, 0.0));
    EXPECT_TRUE(test::is_close(drift(1), -1.0e3, unit_rtol, 0.0));
    EXPECT_TRUE(test::is_close(drift(5), -5.0e4, unit_rtol, 0.0));
}

INSTANTIATE_TEST_SUITE_P(
    Files,
    SesamUnitsCase,
    ::testing::Values(
        // g 9.80665 m/s^2, rho 1025 kg/m^3: SI.
        UnitCase{"units_m_kg.SIF", "m", "kg", "mass 2.00000000E+07 kg"},
        // g 9806.65 mm/s^2; rho 1.025E-09 t/mm^3 (tonne and long ton both fit: mm -> tonne);
        // mass 2.00000000E+04 t * 1000 = 2e7 kg; I44 4.0E+12 t mm^2 * 1000 * 1e-6 = 4e9 kg m^2.
        UnitCase{"units_mm_tonne.SIF", "mm", "tonne", "mass 2.0E+04 t -> 2e7 kg"},
        // g 32.1740486 ft/s^2; rho 63.9886554 lb/ft^3; mass 4.40924495E+07 lb * 0.4535924 =
        // 2.0000000e7 kg; drift surge 1.34393786E+04 lb/(ft s^2) * 0.4535924 / 0.3048 = 2e4 N/m^2.
        UnitCase{"units_ft_lb.SIF", "ft", "lb", "mass 4.40924495E+07 lb -> 2e7 kg"},
        // g 386.088583 in/s^2; rho 3.70304719E-05 kips/in^3; mass 4.40924495E+04 kips * 453.5924.
        UnitCase{"units_in_kips.SIF", "in", "kips", "mass 4.40924495E+04 kips -> 2e7 kg"},
        // g 32.1740486 ft/s^2; rho 2.85663633E-02 ton/ft^3 (tonne and long ton both fit: ft -> long
        // ton); mass 1.96841288E+04 ton * 1016.047 = 2e7 kg.
        UnitCase{"units_ft_longton.SIF", "ft", "long ton", "mass 1.96841E+04 ton -> 2e7 kg"}));

TEST(SesamUnits, DetectionRule) {
    const auto check = [](double g, double rho, std::string_view length, std::string_view mass) {
        const SesamUnits u = detect_sesam_units(g, rho);
        EXPECT_EQ(u.length_name, length) << g << " " << rho;
        EXPECT_EQ(u.mass_name, mass) << g << " " << rho;
    };
    check(9.80665, 1025.0, "m", "kg");
    check(9.81, 1000.0, "m", "kg");            // fresh water is within 5 %
    check(981.0, 1.025e-3, "cm", "kg");        // kg/cm^3
    check(9806.65, 1.025e-9, "mm", "tonne");   // t/mm^3; the long ton fits too
    check(9.81, 1.025, "m", "tonne");          // t/m^3; the long ton fits too
    check(32.174, 0.029026, "ft", "long ton"); // a tonne density in ft: still the long ton
    check(32.174, 63.99, "ft", "lb");
    check(32.174, 1.9888, "ft", "slug");
    check(386.09, 3.7031e-5, "in", "kips");
    check(386.09, 0.037031, "in", "lb");
    check(9.81, 0.5, "m", "");          // rho fits nothing
    check(1.0, 1025.0, "", "");         // g fits no length unit
    check(9.81, -1025.0, "", "");       // nonsense
    check(9.81 * 1.03, 1025.0, "", ""); // 3 % off standard gravity
}

TEST(SesamUnits, DecimalMassUnitIsFlagged) {
    const SesamUnits u = detect_sesam_units(9.81, 1.025e-3);
    EXPECT_EQ(u.length_name, "m");
    EXPECT_EQ(u.mass_name, "1e+06 kg");
    EXPECT_EQ(u.mass, 1.0e6);
    EXPECT_TRUE(u.decimal_mass);
    EXPECT_TRUE(u.recognised());
    const SesamUnits none = detect_sesam_units(9.81, 0.5);
    EXPECT_FALSE(none.recognised());
    EXPECT_FALSE(none.decimal_mass);
}

TEST(SesamUnits, UnknownLengthIsReadAsSiWithAWarning) {
    std::vector<Diagnostic> warnings;
    const auto v = read(wglobdef(1.0, 1025.0, 50.0) + grid({0, 180}, {0.5}), &warnings);
    ASSERT_TRUE(has_warning(warnings, "g matches no length unit")) << all(warnings);
    EXPECT_TRUE(has_warning(warnings, "no conversion made")) << all(warnings);
    EXPECT_EQ(v.motion->water_depth, 50.0);
}

TEST(SesamUnits, MissingWglobdefIsReadAsSiWithAWarning) {
    std::vector<Diagnostic> warnings;
    const auto v = read(grid({0, 180}, {0.5}), &warnings);
    EXPECT_TRUE(has_warning(warnings, "no WGLOBDEF record")) << all(warnings);
    EXPECT_EQ(v.motion->water_depth, 0.0); // infinite
    SesamOptions refuse;
    refuse.unknown_units = SesamUnknownUnits::refuse;
    EXPECT_THROW((void)read(grid({0, 180}, {0.5}), nullptr, refuse), InputError);
}

TEST(SesamUnits, InfiniteDepthWhenIdepthIsZero) {
    const auto v = read(rec("WGLOBDEF", {4, 9.81, 1025, 0}) + grid({0, 180}, {0.5}));
    EXPECT_EQ(v.motion->water_depth, 0.0);
}

// Recognition -------------------------------------------------------------------------------------

TEST(SesamRecognition, ByExtensionCaseInsensitive) {
    EXPECT_EQ(sesam_form("a/b/WADAM1.SIF"), SesamForm::formatted);
    EXPECT_EQ(sesam_form("wadam1.sif"), SesamForm::formatted);
    EXPECT_EQ(sesam_form("WADAM1.Sin"), SesamForm::direct_access);
    EXPECT_EQ(sesam_form("WADAM1.siu"), SesamForm::sequential);
    EXPECT_EQ(sesam_form("vessel.mos"), std::nullopt);
    EXPECT_EQ(sesam_form("SIF"), std::nullopt);
}

TEST(SesamRecognition, BinaryFormsAreRefused) {
    const auto dir = std::filesystem::temp_directory_path() / "hawser_test_sesam";
    std::filesystem::create_directories(dir);
    for (const char* name : {"G1.SIN", "G1.siu"}) {
        const auto path = dir / name;
        {
            std::ofstream out(path, std::ios::binary);
            const char bytes[] = {'\x00', '\x01', '\x7f', '\xff'};
            out.write(bytes, sizeof bytes);
        }
        try {
            (void)read_sesam_file(path);
            FAIL() << "no error for " << name;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), "binary SESAM files not supported, convert to SIF");
            EXPECT_EQ(e.where().file, path.string());
        }
        std::filesystem::remove(path);
    }
}

TEST(SesamRecognition, OtherExtensionsAndMissingFiles) {
    EXPECT_THROW((void)read_sesam_file(data_dir / "README.md"), InputError);
    EXPECT_THROW((void)read_sesam_file(data_dir / "no-such-file.SIF"), InputError);
}

// Symmetry
// ------------------------------------------------------------------------------------------

TEST(SesamSymmetry, InferredFromTheHeadings) {
    const auto sym = [](const std::vector<double>& headings) {
        return read(wglobdef() + grid(headings, {0.5, 1.0})).motion->symmetry;
    };
    EXPECT_EQ(sym({0, 45, 90, 135, 180}), Symmetry::port_starboard);
    EXPECT_EQ(sym({0, 90}), Symmetry::quadrant);
    EXPECT_EQ(sym({90, 135, 180}), Symmetry::quadrant);
    EXPECT_EQ(sym({0, 90, 180, 270}), Symmetry::none);
}

TEST(SesamSymmetry, QuadrantDirections) {
    // WADAM [0, 90] -> hawser [270, 360]; [90, 180] -> [180, 270].
    const auto a = read(wglobdef() + grid({0, 45, 90}, {0.5})).motion->directions;
    ASSERT_EQ(a.size(), 3u);
    EXPECT_DOUBLE_EQ(a[0], 1.5 * pi);
    EXPECT_NEAR(a[1], 1.75 * pi, 1e-8); // 45 deg written with 9 digits
    EXPECT_EQ(a[2], 2.0 * pi);
    const auto b = read(wglobdef() + grid({90, 180}, {0.5})).motion->directions;
    EXPECT_EQ(b[0], pi);
    EXPECT_DOUBLE_EQ(b[1], 1.5 * pi);
}

TEST(SesamSymmetry, FullCircleIsSortedGoingTo) {
    // WADAM 0, 90, 180, 270 -> hawser 0, 270, 180, 90 -> sorted 0, 90, 180, 270 (WADAM 270, ...).
    const auto v = read(wglobdef() + grid({0, 90, 180, 270}, {0.5}));
    const auto& m = *v.motion;
    ASSERT_EQ(m.directions.size(), 4u);
    EXPECT_EQ(m.directions[0], 0.0);
    EXPECT_DOUBLE_EQ(m.directions[1], 0.5 * pi);
    EXPECT_DOUBLE_EQ(m.directions[3], 1.5 * pi);
    // The surge value encodes the WADAM heading position (d + 1), with the E1.2 sign change:
    // hawser 90 deg is WADAM 270 deg, the 4th heading.
    expect_close(m.values[1][0][0], {-4.0, -1.0}, 1e-12, "surge at 90 deg");
    expect_close(m.values[0][0][0], {-1.0, -1.0}, 1e-12, "surge at 0 deg");
}

TEST(SesamSymmetry, FrequenciesAreSortedIncreasing) {
    const auto v = read(wglobdef() + grid({0, 180}, {1.5, 0.5, 1.0}));
    const auto& m = *v.motion;
    ASSERT_EQ(m.frequencies.size(), 3u);
    EXPECT_EQ(m.frequencies[0], 0.5);
    EXPECT_EQ(m.frequencies[2], 1.5);
    // Surge imaginary part encodes the file's frequency position (f + 1): 0.5 rad/s was second.
    expect_close(m.values[0][0][0], {-2.0, -2.0}, 1e-12, "heading 180, 0.5 rad/s");
    expect_close(m.values[0][0][2], {-2.0, -1.0}, 1e-12, "heading 180, 1.5 rad/s");
}

TEST(SesamSymmetry, HalfCircleWithoutBothEndsWarns) {
    std::vector<Diagnostic> warnings;
    const auto v = read(wglobdef() + grid({0, 45, 90, 135}, {0.5}), &warnings);
    EXPECT_EQ(v.motion->symmetry, Symmetry::none);
    EXPECT_TRUE(has_warning(warnings, "fit none of the symmetry options")) << all(warnings);
}

TEST(SesamSymmetry, ForcedOptionMustMatchTheHeadings) {
    SesamOptions options;
    options.symmetry = Symmetry::quadrant;
    try {
        (void)read(wglobdef() + grid({0, 45, 90, 135, 180}, {0.5}), nullptr, options);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("[0, 90] or [90, 180]"), std::string::npos)
            << e.describe();
    }
    options.symmetry = Symmetry::none;
    const auto v = read(wglobdef() + grid({0, 45, 90, 135, 180}, {0.5}), nullptr, options);
    EXPECT_EQ(v.motion->symmetry, Symmetry::none);
    EXPECT_EQ(v.motion->directions.front(), 0.0); // WADAM 0 deg as 0, not 360
    // The drift keeps its inferred symmetry.
    EXPECT_EQ(v.drift->symmetry, Symmetry::port_starboard);
}

// Records
// ---------------------------------------------------------------------------------------------

TEST(SesamRecords, HeaderRecordsTextAndNulLinesArePassedOver) {
    const std::string text = rec("IDENT", {1, 1, 0, 0}) + rec("DATE", {1, 0, 2, 72}) +
                             "        DATE:     04-SEP-2014\n" + "        PROGRAM:  SESAM WADAM\n" +
                             rec("TEXT", {1, 0, 1, 72}) + std::string(72, '\0') + "\r\n" +
                             rec("WGLOBDEF", {-4, 0, 1, 0}) + wglobdef() +
                             rec("W1MOTION", {-4, 2, 1, 160}) + grid({0, 180}, {0.5}) +
                             rec("IEND", {1, 0, 0, 0});
    std::vector<Diagnostic> warnings;
    const auto v = read(text, &warnings);
    EXPECT_TRUE(warnings.empty()) << all(warnings);
    EXPECT_EQ(v.descriptions[1], "DATE: 04-SEP-2014");
    EXPECT_EQ(v.descriptions[2], "PROGRAM: SESAM WADAM");
}

TEST(SesamRecords, CrLfAndLowerCaseNames) {
    std::string text = wglobdef() + grid({0, 180}, {0.5});
    std::string crlf;
    for (const char c : text) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    crlf.replace(0, 8, "wglobdef");
    const auto v = read(crlf);
    EXPECT_EQ(v.motion->water_depth, 100.0);
}

TEST(SesamRecords, BodyIsChosenThroughWbodcon) {
    // Two bodies: body 2 has condition 7; its W1MOTION records carry IBCOND 7.
    std::string text = wglobdef() + rec("WBODCON", {7, 3, 1, 1, 1, 1, 0}) +
                       rec("WBODCON", {7, 7, 2, 1, 1, 1, 0}) + grid({0, 180}, {0.5});
    text += rec("W1MOTION", {16, 7, 1, 1, 5, 6, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    text += rec("W1MOTION", {16, 7, 2, 1, 5, 6, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    SesamOptions options;
    options.body = 2;
    const auto v = read(text, nullptr, options);
    expect_close(v.motion->values[0][0][0], {-5.0, -6.0}, 1e-12, "body 2 surge");
    EXPECT_FALSE(v.drift); // W2HDRIFT only for IBCOND 1
    options.body = 3;
    EXPECT_THROW((void)read(text, nullptr, options), InputError);
}

TEST(SesamRecords, AddedMassAtTheSmallestFrequency) {
    std::string text = wglobdef() + grid({0, 180}, {0.5, 0.2, 1.0});
    for (int iwres : {1, 2, 3}) {
        std::vector<double> m = {42, double(iwres), 1, 1, double(iwres), 12};
        for (int k = 0; k < 36; ++k)
            m.push_back(k % 7 == 0 ? 100.0 * iwres : 0.0);
        text += rec("W1MATRIX", m);
    }
    std::vector<Diagnostic> warnings;
    const auto v = read(text, &warnings);
    ASSERT_TRUE(v.added_mass);
    EXPECT_EQ((*v.added_mass)(0, 0), 200.0); // IWRES 2 = 0.2 rad/s
    EXPECT_FALSE(v.mass);
    EXPECT_TRUE(has_warning(warnings, "Appendix E1.1.2")) << all(warnings); // 31.4 s < 35 s
}

TEST(SesamRecords, RealMotionValues) {
    std::string text = wglobdef() + rec("WDRESREF", {10, 1, 1, 2, 1, 1, 0.0, 2, 1, 0.5}) +
                       rec("WDRESREF", {10, 2, 1, 2, 1, 2, pi, 2, 1, 0.5}) +
                       rec("W1MOTION", {10, 1, 1, 0, 1, 2, 3, 4, 5, 6}) +
                       rec("W1MOTION", {10, 1, 2, 0, 1, 2, 3, 4, 5, 6});
    const auto v = read(text);
    expect_close(v.motion->values[0][3][0], {-4.0, 0.0}, 1e-12, "roll");
    expect_close(v.motion->values[0][5][0], {6.0, 0.0}, 1e-12, "yaw");
}

TEST(SesamRecords, DriftDampingIsRecognisedButNotRead) {
    std::vector<Diagnostic> warnings;
    (void)read(wglobdef() + grid({0, 180}, {0.5}) + rec("W2WDDMAT", {5, 1, 1, 0, 0}), &warnings);
    EXPECT_TRUE(has_warning(warnings, "1 W2WDDMAT records (wave-drift damping) not read"))
        << all(warnings);
}

TEST(SesamRecords, SixComponentDriftWhenNoHorizontalDrift) {
    std::string text = wglobdef() + rec("WDRESREF", {10, 1, 1, 2, 1, 1, 0.0, 2, 1, 0.5}) +
                       rec("WDRESREF", {10, 2, 1, 2, 1, 2, pi, 2, 1, 0.5}) +
                       rec("W2MDRIFT", {9, 1, 1, 1, 2, 3, 4, 5, 6}) +
                       rec("W2MDRIFT", {9, 1, 2, 1, 2, 3, 4, 5, 6});
    const auto v = read(text);
    ASSERT_TRUE(v.drift);
    EXPECT_TRUE(v.drift->six_dof);
    EXPECT_EQ(v.drift->values[0][0](4), -5.0);
    SesamOptions options;
    options.drift = SesamDriftSource::horizontal;
    EXPECT_THROW((void)read(text, nullptr, options), InputError);
}

TEST(SesamRecords, TextAfterColumn72Warns) {
    std::string text = wglobdef() + grid({0, 180}, {0.5});
    text.insert(text.find('\n'), "   extra");
    std::vector<Diagnostic> warnings;
    (void)read(text, &warnings);
    ASSERT_EQ(warnings.size(), 1u) << all(warnings);
    EXPECT_EQ(warnings[0].at.line, 1u);
    EXPECT_EQ(warnings[0].at.column, 73u);
}

TEST(SesamRecords, NoVesselDataIsAnError) {
    EXPECT_THROW((void)read(wglobdef()), InputError);
    EXPECT_THROW((void)read(""), InputError);
}

// Errors: the record, the field, its line and column ----------------------------------------------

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

class SesamError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SesamError, IsReportedWithRecordFieldLineAndColumn) {
    const auto& c = GetParam();
    try {
        (void)read(c.text);
        FAIL() << "no error for " << c.name;
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "test.SIF");
        EXPECT_EQ(e.where().line, c.line) << e.describe();
        EXPECT_EQ(e.where().column, c.column) << e.describe();
        EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.describe();
    }
}

std::string replace_once(std::string text, std::string_view from, std::string_view to) {
    const auto at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::vector<ErrorCase> error_cases() {
    const std::string head = wglobdef();            // 2 lines
    const std::string good = grid({0, 180}, {0.5}); // 2x3 WDRESREF, 2x4 W1MOTION, 2x2 W2HDRIFT
    const std::size_t motion_line = lines_in(head) + 6 + 1; // first W1MOTION
    const std::size_t drift_line = lines_in(head) + 6 + 8 + 1;
    // W1MOTION line 2 holds RE(1) IM(1) RE(2) IM(2); garble IM(1), columns 25-40.
    std::string garbled = good;
    {
        const auto first = garbled.find("W1MOTION");
        const auto line2 = garbled.find('\n', first) + 1;
        garbled.replace(line2 + 24, 16, "   1.0000000x+00");
    }
    std::string gap = good;
    {
        const auto first = gap.find("W1MOTION");
        const auto line2 = gap.find('\n', first) + 1;
        gap.replace(line2 + 24, 16, std::string(16, ' '));
    }
    std::string short_motion = good;
    {
        const auto first = short_motion.find("W1MOTION");
        const auto line4 =
            short_motion.find('\n',
                              short_motion.find('\n', short_motion.find('\n', first) + 1) + 1) +
            1;
        short_motion.erase(line4 + 8 + 48, 16); // drop IM(6)
    }
    const std::string missing = grid({0, 180}, {0.5, 1.0});
    const std::string missing_cut =
        missing.substr(0, missing.find("W1MOTION")) +
        missing.substr(missing.find("W1MOTION")).substr(4 * 73); // drop the first W1MOTION
    return {
        {"bad number",
         head + garbled,
         motion_line + 1,
         28,
         "field 'IM(1)' (W1MOTION record at line " + std::to_string(motion_line) +
             ") expects a number, found \"1.0000000x+00\""},
        {"blank field inside a line",
         head + gap,
         motion_line + 1,
         25,
         "field 'IM(1)' (W1MOTION record at line " + std::to_string(motion_line) +
             ") is blank but more fields follow"},
        {"NFIELD does not count the fields",
         head + short_motion,
         motion_line,
         11,
         "field 'NFIELD' (W1MOTION record at line " + std::to_string(motion_line) +
             ") is 16 but the record has 15 fields"},
        {"record name with a digit first",
         head + replace_once(good, "W2HDRIFT", "2WHDRIFT"),
         drift_line,
         1,
         "expected a record name"},
        {"continuation line first", "        " + head.substr(8) + good, 1, 1, "continuation line"},
        {"non-integral IBCOND",
         head + replace_once(good,
                             "W2HDRIFT  6.00000000E+00  1.00000000E+00",
                             "W2HDRIFT  6.00000000E+00  1.50000000E+00"),
         drift_line,
         27,
         "field 'IBCOND' (W2HDRIFT record at line " + std::to_string(drift_line) +
             ") must be an integer, found 1.5"},
        {"ICOMPL not 0 or 1",
         head + replace_once(good,
                             "W1MOTION  1.60000000E+01  1.00000000E+00  1.00000000E+00  "
                             "1.00000000E+00",
                             "W1MOTION  1.60000000E+01  1.00000000E+00  1.00000000E+00  "
                             "2.00000000E+00"),
         motion_line,
         59,
         "field 'ICOMPL' (W1MOTION record at line " + std::to_string(motion_line) +
             ") must be 0 (real) or 1 (complex), found 2"},
        {"IWRES without WDRESREF",
         head + replace_once(good,
                             "W2HDRIFT  6.00000000E+00  1.00000000E+00  1.00000000E+00",
                             "W2HDRIFT  6.00000000E+00  1.00000000E+00  9.00000000E+00"),
         drift_line,
         43,
         "field 'IWRES' (W2HDRIFT record at line " + std::to_string(drift_line) +
             ") refers to 9: there is no WDRESREF record with this IWRES"},
        {"a heading without all frequencies",
         head + missing_cut,
         lines_in(head) + 12 + 1,
         1,
         "no W1MOTION record for WADAM heading 0 deg and frequency 0.5 rad/s"},
        {"repeated heading and frequency",
         head + good + rec("W2HDRIFT", {6, 1, 2, 0, 0, 0}),
         drift_line + 4,
         43,
         "repeats heading 180 deg and frequency 0.5 rad/s of line " +
             std::to_string(drift_line + 2)},
        {"WDRESREF field count",
         head + rec("WDRESREF", {9, 1, 1, 2, 1, 1, 0.0, 2, 1}) + good,
         lines_in(head) + 1,
         11,
         "must be 4 + NUMTYP*(1 + 2*NRESRF) = 10, found 9"},
        {"same direction twice",
         head + grid({0, 360}, {0.5}),
         lines_in(head) + 3 * 1 + 2,
         43,
         "direction indices 1 and 2 are the same direction"},
        {"time-domain reference",
         head + rec("WDRESREF", {7, 1, 1, 1, 3, 1, 10.0}) + rec("W2HDRIFT", {6, 1, 1, 0, 0, 0}),
         lines_in(head) + 3,
         43,
         "has no direction (only frequency-domain results are read)"},
        {"DATE text beyond the end",
         rec("DATE", {1, 0, 5, 72}) + "        x\n",
         1,
         43,
         "announces 5 text lines but the file ends after 1"},
        {"zero frequency",
         head + grid({0, 180}, {0.0}),
         lines_in(head) + 3,
         27,
         "must be a frequency greater than 0, found 0"},
        {"depth not positive",
         wglobdef(9.81, 1025, -5.0) + good,
         2,
         10,
         "field 'DEPTH' (WGLOBDEF record at line 1) must be greater than 0, found -5"},
        {"W1MATRIX too short",
         head + good + rec("W1MATRIX", {6, 1, 1, 1, 0, 11}),
         lines_in(head + good) + 1,
         11,
         "field 'NFIELD' (W1MATRIX record at line " + std::to_string(lines_in(head + good) + 1) +
             ") must be 42"},
    };
}

INSTANTIATE_TEST_SUITE_P(Rules, SesamError, ::testing::ValuesIn(error_cases()));

} // namespace
} // namespace hawser::io
