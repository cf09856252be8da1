// MOSSI vessel description file (formats.md section 3): known SI values of the two test decks
// (3-DOF with ISYM 1, 6-DOF with 12 headings and drift damping), the direction conversion
// coming-from -> going-to, rotational RAOs times the wave number, exact round trips through the
// writer, warnings, and one InputError per rule with its line, column and field.

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hawser/core/constants.hpp"
#include "hawser/io/mossi.hpp"
#include "hawser/io/wamit.hpp"
#include "hawser/vessel/interpolation.hpp"
#include "hawser/vessel/wave_number.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::io {
namespace {

using test::is_close;
using vessel::Symmetry;
using vessel::Vessel;
using cplx = std::complex<double>;

constexpr double pi = std::numbers::pi;
const std::filesystem::path data_dir = std::filesystem::path(HAWSER_TEST_DATA_DIR) / "mossi";

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

double deg(double degrees) {
    return degrees * pi / 180.0;
}

Vessel read(const std::string& text,
            std::vector<Diagnostic>* warnings = nullptr,
            const MossiOptions& options = {}) {
    return read_mossi_text(text, "test.mos", warnings, options);
}

/// The InputError of reading `text`; fails the test when there is none.
InputError error_of(const std::string& text, const MossiOptions& options = {}) {
    try {
        (void)read(text, nullptr, options);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError({}, "none");
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// `text` with the first line that starts with `start` replaced by `line` (or removed).
std::string
replace_line(const std::string& text, const std::string& start, const std::string& line) {
    const std::size_t at = text.find("\n" + start);
    EXPECT_NE(at, std::string::npos) << start;
    const std::size_t end = text.find('\n', at + 1);
    return text.substr(0, at + 1) + (line.empty() ? "" : line + "\n") + text.substr(end + 1);
}

// Field-by-field comparison (name and location differ between files).

void expect_same(const vessel::DirectionalCoefficients& a,
                 const vessel::DirectionalCoefficients& b) {
    EXPECT_EQ(a.directions, b.directions);
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t i = 0; i < a.values.size(); ++i)
        EXPECT_EQ(a.values[i], b.values[i]);
    EXPECT_EQ(a.six_dof, b.six_dof);
    EXPECT_EQ(a.symmetry, b.symmetry);
}

void expect_same(const Vessel& a, const Vessel& b) {
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.added_mass, b.added_mass);
    EXPECT_EQ(a.mass_six_dof, b.mass_six_dof);
    EXPECT_EQ(a.hydrostatic, b.hydrostatic);
    expect_same(a.current_quadratic, b.current_quadratic);
    expect_same(a.current_linear, b.current_linear);
    expect_same(a.wind, b.wind);
    EXPECT_EQ(a.damping.point_of_attack, b.damping.point_of_attack);
    EXPECT_EQ(a.damping.quadratic, b.damping.quadratic);
    EXPECT_EQ(a.damping.linear, b.damping.linear);
    EXPECT_EQ(a.damping.quadratic_given, b.damping.quadratic_given);
    EXPECT_EQ(a.damping.linear_given, b.damping.linear_given);
    EXPECT_EQ(a.damping.six_dof, b.damping.six_dof);
    ASSERT_EQ(a.motion.has_value(), b.motion.has_value());
    if (a.motion) {
        EXPECT_EQ(a.motion->frequencies, b.motion->frequencies);
        EXPECT_EQ(a.motion->directions, b.motion->directions);
        EXPECT_EQ(a.motion->symmetry, b.motion->symmetry);
        EXPECT_EQ(a.motion->water_depth, b.motion->water_depth);
        EXPECT_EQ(a.motion->values, b.motion->values);
    }
    ASSERT_EQ(a.drift.has_value(), b.drift.has_value());
    if (a.drift) {
        EXPECT_EQ(a.drift->frequencies, b.drift->frequencies);
        EXPECT_EQ(a.drift->directions, b.drift->directions);
        EXPECT_EQ(a.drift->symmetry, b.drift->symmetry);
        EXPECT_EQ(a.drift->six_dof, b.drift->six_dof);
        EXPECT_EQ(a.drift->values, b.drift->values);
        EXPECT_EQ(a.drift->damping, b.drift->damping);
    }
    EXPECT_EQ(a.descriptions, b.descriptions);
    EXPECT_EQ(a.description_identifiers, b.description_identifiers);
}

void expect_lines_fit(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        EXPECT_LE(line.size(), 80u) << "line " << number << ": " << line;
    }
}

/// The (amplitude, phase) pairs of the first `count` RAO lines of a written file: the lines that
/// follow the water depth line 30300.
std::vector<std::pair<double, double>> rao_pairs(const std::string& text, std::size_t count) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line) && line.rfind("30300", 0) != 0) {
    }
    std::vector<std::pair<double, double>> pairs;
    while (pairs.size() < count && std::getline(in, line)) {
        std::istringstream items(line);
        std::string identifier, amplitude, phase;
        items >> identifier >> amplitude >> phase;
        pairs.emplace_back(std::stod(amplitude), std::stod(phase));
    }
    return pairs;
}

/// max |H_b - H_a| / |H_a| over the values of two tables on the same grid (0 where both are 0).
double max_relative_difference(const vessel::MotionTransferFunctions& a,
                               const vessel::MotionTransferFunctions& b) {
    double worst = 0.0;
    EXPECT_EQ(a.values.size(), b.values.size());
    for (std::size_t d = 0; d < a.values.size() && d < b.values.size(); ++d) {
        for (std::size_t c = 0; c < 6; ++c) {
            for (std::size_t f = 0; f < a.values[d][c].size(); ++f) {
                const cplx ha = a.values[d][c][f];
                const cplx hb = b.values[d][c][f];
                if (ha == hb) continue;
                worst = std::max(worst, std::abs(hb - ha) / std::abs(ha));
            }
        }
    }
    return worst;
}

/// A file pair |H| / k, arg H read back as |H| k e^{i arg H}: a few roundings of about 1.1e-16
/// each (the division and multiplication by k, the degree conversions, cos and sin) [-].
constexpr double rao_round_off = 1e-15;

/// Writes, checks the width, reads back and compares; returns the text written.
std::string expect_round_trip(const Vessel& v, bool quiet = true) {
    std::vector<Diagnostic> warnings;
    const std::string text = write_mossi_file(v, {}, &warnings);
    if (quiet) {
        for (const auto& w : warnings)
            ADD_FAILURE() << w.describe();
    }
    expect_lines_fit(text);
    const Vessel again = read(text);
    expect_same(v, again);
    EXPECT_EQ(write_mossi_file(again), text);
    return text;
}

// The 3-DOF deck -----------------------------------------------------------------------------

class SemiDeck : public ::testing::Test {
protected:
    void SetUp() override {
        text = slurp(data_dir / "semi_3dof.mos");
        v = read(text, &warnings);
    }
    std::string text;
    std::vector<Diagnostic> warnings;
    Vessel v;
};

TEST_F(SemiDeck, SkipsLeadingTextAndReadsWithoutWarnings) {
    for (const auto& w : warnings)
        ADD_FAILURE() << w.describe();
    EXPECT_EQ(v.name, "test.mos");
    ASSERT_EQ(v.descriptions.size(), 4u);
    EXPECT_EQ(v.descriptions[0], "SEMI-A mass and added mass (3-DOF)");
    EXPECT_EQ(v.description_identifiers, (std::vector<int>{11000, 20000, 30000, 40000}));
}

TEST_F(SemiDeck, MassIn3DofForm) {
    ASSERT_TRUE(v.mass && v.added_mass);
    EXPECT_FALSE(v.mass_six_dof);
    EXPECT_EQ((*v.mass)(0, 0), 4.2e7);  // m11 [kg]
    EXPECT_EQ((*v.mass)(5, 5), 3.1e10); // m66 [kg m^2]
    EXPECT_EQ((*v.mass)(2, 2), 0.0);    // heave not given in 3-DOF form
    EXPECT_EQ((*v.added_mass)(1, 1), 2.1e7);
    EXPECT_FALSE(v.hydrostatic);
}

TEST_F(SemiDeck, CurrentCoefficientsStayGoingTo) {
    const auto& cq = v.current_quadratic;
    ASSERT_EQ(cq.directions.size(), 5u);
    EXPECT_EQ(cq.directions[1], deg(45));
    EXPECT_EQ(cq.values[0](0), 1.2e5); // CQ1 at 0 deg going-to [N s^2/m^2]
    EXPECT_EQ(cq.values[2](5), -4.0e5);
    EXPECT_FALSE(cq.six_dof);
    EXPECT_EQ(cq.symmetry, Symmetry::port_starboard); // last direction 180 (formats.md 3.5)
    EXPECT_TRUE(v.current_linear.empty());
}

TEST_F(SemiDeck, DampingIn3DofForm) {
    const auto& d = v.damping;
    EXPECT_TRUE(d.quadratic_given && d.linear_given);
    EXPECT_FALSE(d.six_dof);
    EXPECT_EQ(d.point_of_attack, Vec3(2.5, 0.0, 0.0));
    EXPECT_EQ(d.quadratic(5), 5.0e9); // 23503 is cdq6 in the 3-DOF form
    EXPECT_EQ(d.quadratic(2), 0.0);
    EXPECT_EQ(d.linear(1, 5), 1.0e6);
    EXPECT_EQ(d.linear(5, 5), 8.0e9);
}

TEST_F(SemiDeck, WindComingFromBecomesGoingTo) {
    // File: coming from 0, 90, 180 deg. Inside: going to 180, 270, 0 deg, sorted.
    const auto& w = v.wind;
    ASSERT_EQ(w.directions.size(), 3u);
    EXPECT_EQ(w.directions[0], 0.0);
    EXPECT_EQ(w.directions[1], pi); // wind from ahead (0 deg) blows towards 180 deg
    EXPECT_TRUE(is_close(w.directions[2], 1.5 * pi, 1e-15, 0.0));
    EXPECT_EQ(w.values[1](0), 1.1e4);  // the file's 24101 line
    EXPECT_EQ(w.values[0](0), -1.1e4); // the file's 24103 line
    EXPECT_EQ(w.symmetry, Symmetry::port_starboard);
}

TEST_F(SemiDeck, MotionTransferFunctionsHeadSeasAndRotations) {
    ASSERT_TRUE(v.motion);
    const auto& rao = *v.motion;
    EXPECT_EQ(rao.frequencies, (std::vector<double>{0.2, 0.4, 0.6, 0.8, 1.0, 1.2}));
    EXPECT_EQ(rao.symmetry, Symmetry::port_starboard); // ISYM 1
    EXPECT_EQ(rao.water_depth, 300.0);
    // Waves coming from 0 deg (head seas) travel towards 180 deg = pi.
    ASSERT_EQ(rao.directions.size(), 3u);
    EXPECT_EQ(rao.directions[0], 0.0); // coming from 180
    EXPECT_EQ(rao.directions[1], pi);  // coming from 0
    EXPECT_TRUE(is_close(rao.directions[2], 1.5 * pi, 1e-15, 0.0));
    // 31101 0.8802 90.: surge, head seas, 0.2 rad/s: 0.8802 m/m leading by 90 deg.
    const cplx surge = rao.values[1][0][0];
    EXPECT_TRUE(is_close(surge.real(), 0.0, 0.0, 1e-15));
    EXPECT_EQ(surge.imag(), 0.8802);
    // 31303 0.1038 -30.: heave at 0.6 rad/s.
    EXPECT_TRUE(is_close(std::abs(rao.values[1][2][2]), 0.1038, 1e-15, 0.0));
    EXPECT_TRUE(is_close(std::arg(rao.values[1][2][2]), deg(-30), 1e-15, 0.0));
    // 32401 0.3 -35.: roll per unit wave slope, beam seas from 90 deg (going to 270 deg), at
    // 0.2 rad/s in 300 m of water, times k (finite depth: k h = 1.39, k 13 % above omega^2/g).
    const double k = vessel::wave_number(0.2, 300.0, constants::standard_gravity);
    EXPECT_TRUE(is_close(k, 0.00462109522489256, 1e-13, 0.0));
    const cplx roll = rao.values[2][3][0];
    EXPECT_TRUE(is_close(std::abs(roll), 0.3 * k, 1e-15, 0.0)); // [rad/m]
    EXPECT_TRUE(is_close(std::arg(roll), deg(-35), 1e-14, 0.0));
    // Translations are not scaled.
    EXPECT_TRUE(is_close(std::abs(rao.values[2][1][0]), 0.8802, 1e-15, 0.0));
}

TEST_F(SemiDeck, DriftCoefficientsWithConjecturedSymmetry) {
    ASSERT_TRUE(v.drift);
    const auto& drift = *v.drift;
    EXPECT_EQ(drift.symmetry, Symmetry::port_starboard); // last direction 180
    EXPECT_FALSE(drift.six_dof);
    EXPECT_TRUE(drift.damping.empty());
    EXPECT_EQ(drift.frequencies, (std::vector<double>{0.3, 0.6, 0.9, 1.2}));
    EXPECT_EQ(drift.directions[1], pi);       // coming from 0
    EXPECT_EQ(drift.values[1][0](0), -900.0); // 41101 WDC1 [N/m^2]
    EXPECT_EQ(drift.values[2][3](5), 2.4e5);  // 41204 WDC6 (coming from 90) [N m/m^2]
    EXPECT_EQ(drift.values[2][3](2), 0.0);
}

TEST_F(SemiDeck, RoundTripIsExact) {
    expect_round_trip(v);
}

TEST_F(SemiDeck, InterpolationOfTheReadDataMirrorsTheHalfCircle) {
    const vessel::MotionInterpolator h(*v.motion);
    // Going-to 90 deg (waves from 270 = from port) is the image of going-to 270 (from 90).
    for (std::size_t f = 0; f < 6; ++f) {
        const double omega = v.motion->frequencies[f];
        EXPECT_EQ(h.value(1, omega, deg(90)), -v.motion->values[2][1][f]); // sway: s = -1
        EXPECT_EQ(h.value(2, omega, deg(90)), v.motion->values[2][2][f]);  // heave: s = +1
    }
}

// The 6-DOF deck -----------------------------------------------------------------------------

class ShipDeck : public ::testing::Test {
protected:
    void SetUp() override {
        text = slurp(data_dir / "ship_6dof.mos");
        MossiOptions options;
        options.dof = DofModel::full();
        options.require_mass = true;
        v = read(text, &warnings, options);
    }
    std::string text;
    std::vector<Diagnostic> warnings;
    Vessel v;
};

TEST_F(ShipDeck, ReadsFor6DofWithoutWarnings) {
    for (const auto& w : warnings)
        ADD_FAILURE() << w.describe();
    ASSERT_TRUE(v.mass && v.added_mass && v.hydrostatic);
    EXPECT_TRUE(v.mass_six_dof);
    EXPECT_EQ((*v.mass)(4, 0), -4.0e8); // m51 [kg m]
    EXPECT_EQ((*v.added_mass)(1, 5), 2.0e8);
    EXPECT_EQ((*v.hydrostatic)(0, 0), 1.1e8);  // k33 [N/m]
    EXPECT_EQ((*v.hydrostatic)(0, 2), -2.2e8); // k35
    EXPECT_EQ((*v.hydrostatic)(2, 2), 7.5e11); // k55 [N m/rad]
}

TEST_F(ShipDeck, CoefficientsAndDampingIn6DofForm) {
    EXPECT_TRUE(v.current_quadratic.six_dof);
    EXPECT_EQ(v.current_quadratic.symmetry, Symmetry::none); // last direction 270
    EXPECT_EQ(v.current_quadratic.values[1](3), -3.0e6);     // CQ4 at 90 deg
    EXPECT_EQ(v.current_linear.symmetry, Symmetry::port_starboard);
    EXPECT_EQ(v.current_linear.values[0](0), 1.0e3);
    // Wind coming from 0, 90, 180, 270 -> going to 180, 270, 0, 90.
    EXPECT_EQ(v.wind.directions[0], 0.0);
    EXPECT_EQ(v.wind.values[0](0), -3000.0); // the file's 24103 line (from 180)
    EXPECT_EQ(v.wind.values[1](3), -1.0e5);  // going to 90 = from 270
    EXPECT_EQ(v.wind.symmetry, Symmetry::none);
    EXPECT_TRUE(v.damping.six_dof);
    EXPECT_EQ(v.damping.point_of_attack, Vec3(-5.0, 0.0, 4.0));
    EXPECT_EQ(v.damping.quadratic(2), 1.0e6); // 23503 is cdq3 in the 6-DOF form
    EXPECT_EQ(v.damping.quadratic(5), 4.0e11);
    EXPECT_EQ(v.damping.linear(4, 4), 5.0e9);
}

TEST_F(ShipDeck, TwelveHeadingsWithDigitCycling) {
    const auto& rao = *v.motion;
    EXPECT_EQ(rao.water_depth, 0.0); // 30300 without WDEPTH: infinite depth
    EXPECT_EQ(rao.symmetry, Symmetry::none);
    ASSERT_EQ(rao.directions.size(), 12u);
    // Direction 10 (coming from 270 deg, lines 30xff) goes to 90 deg: index 3.
    EXPECT_TRUE(is_close(rao.directions[3], deg(90), 1e-15, 0.0));
    // 30201 0.7967 145.: sway of direction 10 at 0.3 rad/s.
    EXPECT_TRUE(is_close(std::abs(rao.values[3][1][0]), 0.7967, 1e-15, 0.0));
    EXPECT_TRUE(is_close(std::arg(rao.values[3][1][0]), deg(145), 1e-15, 0.0));
    // 30401 1.771 115.: roll of direction 10, deep water: times omega^2 / g.
    const double k = 0.09 / constants::standard_gravity;
    EXPECT_TRUE(is_close(std::abs(rao.values[3][3][0]), 1.771 * k, 1e-15, 0.0));
    // Direction 11 (lines 31xff again, the second time) comes from 300, goes to 120: index 4.
    EXPECT_TRUE(is_close(rao.directions[4], deg(120), 1e-15, 0.0));
}

TEST_F(ShipDeck, DriftDamping) {
    const auto& drift = *v.drift;
    EXPECT_TRUE(drift.six_dof);
    EXPECT_EQ(drift.symmetry, Symmetry::none);
    ASSERT_EQ(drift.damping.size(), 12u);
    // Direction 1 (from 0, to 180 deg: index 6), 0.4 rad/s: 42101 1700. 0. 0. 0. 100. ... 4.1E5.
    const Mat3& b = drift.damping[6][0];
    EXPECT_EQ(b(0, 0), 1700.0); // B11 [N s/m^3]
    EXPECT_EQ(b(1, 1), 100.0);
    EXPECT_EQ(b(2, 2), 4.1e5); // B66 [N s/m]
    // Direction 11 (from 300, to 120: index 4), the second 42101 line: 500. -43.3 ...
    EXPECT_EQ(drift.damping[4][0](0, 1), -43.3);
    EXPECT_EQ(drift.damping[4][0](1, 2), 1.732e4);
}

TEST_F(ShipDeck, RoundTripIsExact) {
    const std::string written = expect_round_trip(v);
    EXPECT_TRUE(contains(written, "\n30101 0. 0.\n")); // direction 10, surge, digit cycled
    EXPECT_TRUE(contains(written, "\n40100 3 12 DAMPCOEFF\n"));
    EXPECT_TRUE(contains(written, "\n30300\n"));
}

// Forms and options --------------------------------------------------------------------------

TEST(MossiOptionsTest, SixDofModelRefuses3DofMass) {
    const std::string semi = slurp(data_dir / "semi_3dof.mos");
    MossiOptions options;
    options.dof = DofModel::full();
    const InputError e = error_of(semi, options);
    EXPECT_TRUE(contains(e.what(), "6-DOF model needs 6x6 mass matrices")) << e.what();
    EXPECT_EQ(e.where().line, 7u); // 11101
}

TEST(MossiOptionsTest, SixDofModelNeedsStiffnessWithMass) {
    std::string ship = slurp(data_dir / "ship_6dof.mos");
    for (const char* id : {"12000", "12100", "12101", "12102", "12103"})
        ship = replace_line(ship, id, "");
    MossiOptions options;
    options.dof = DofModel::full();
    EXPECT_NO_THROW((void)read(ship, nullptr, options)); // not read for its mass
    options.require_mass = true;
    const InputError e = error_of(ship, options);
    EXPECT_TRUE(contains(e.what(), "6-DOF model needs the hydrostatic stiffness")) << e.what();
}

TEST(MossiOptionsTest, MassRequiredOnlyWhenAsked) {
    const std::string rao_only = "30100 1\n30101 0.5\n30200 1\n30201 0.\n"
                                 "31101 1 0\n31201 0 0\n31301 1 0\n"
                                 "31401 0 0\n31501 1 0\n31601 0 0\n";
    const Vessel v = read(rao_only);
    EXPECT_FALSE(v.mass);
    ASSERT_TRUE(v.motion);
    MossiOptions options;
    options.require_mass = true;
    EXPECT_TRUE(contains(error_of(rao_only, options).what(), "no structural mass data"));
}

TEST(MossiOptionsTest, SixDofModelWarnsFor3DofCoefficients) {
    const std::string semi = slurp(data_dir / "semi_3dof.mos");
    std::string no_mass = semi;
    for (const char* id : {"11100", "11101", "11102", "11103", "11201", "11202", "11203"})
        no_mass = replace_line(no_mass, id, "");
    MossiOptions options;
    options.dof = DofModel::full();
    std::vector<Diagnostic> warnings;
    (void)read(no_mass, &warnings, options);
    // Current, quadratic and linear damping, wind, drift.
    ASSERT_EQ(warnings.size(), 5u);
    EXPECT_TRUE(
        contains(warnings[0].message, "quadratic current coefficients given in 3-DOF form"));
    EXPECT_TRUE(contains(warnings[4].message, "drift coefficients given in 3-DOF form"));
}

TEST(MossiOptionsTest, GravityMustBePositive) {
    MossiOptions options;
    options.gravity = 0.0;
    EXPECT_TRUE(test::throws_input_error([&] { (void)read("", nullptr, options); },
                                         "MossiOptions::gravity",
                                         "gravity 0 must be positive"));
    MossiWriteOptions write_options;
    write_options.gravity = -1.0;
    EXPECT_TRUE(test::throws_input_error([&] { (void)write_mossi_file(Vessel{}, write_options); },
                                         "MossiWriteOptions::gravity"));
}

TEST(MossiOptionsTest, GravityScalesRotationalRaos) {
    const std::string text = "30100 1\n30101 0.5\n30200 1\n30201 0.\n31101 1 0\n31201 0 0\n"
                             "31301 1 0\n31401 2 0\n31501 1 0\n31601 0 0\n";
    MossiOptions options;
    options.gravity = 10.0;
    const Vessel v = read(text, nullptr, options);
    EXPECT_EQ(v.motion->values[0][3][0], cplx(2.0 * 0.025, 0.0)); // 2 k, k = 0.25 / 10
    MossiWriteOptions write_options;
    write_options.gravity = 10.0;
    const std::string written = write_mossi_file(v, write_options);
    EXPECT_TRUE(contains(written, "\n31401 2. 0.\n")) << written;
}

// File layout --------------------------------------------------------------------------------

TEST(MossiLayout, CommentsBlankLinesCrLfAndSeparators) {
    const std::string text = "leading text 12345678\r\n"
                             "\r\n"
                             "11000 It's a text line, kept as written  \r\n"
                             "' a comment line\r\n"
                             "11101 1,2,3 ' trailing comment\r\n"
                             "\r\n"
                             "11102 4 , 5 ,6\r\n"
                             "11103 3*7.5\r\n";
    const Vessel v = read(text);
    EXPECT_EQ(v.descriptions, std::vector<std::string>{"It's a text line, kept as written"});
    EXPECT_EQ((*v.mass)(0, 1), 2.0);
    EXPECT_EQ((*v.mass)(1, 5), 6.0);
    EXPECT_EQ((*v.mass)(5, 5), 7.5);
}

TEST(MossiLayout, GroupsInAnyOrderAndTextLinesSortedForTheWriter) {
    const std::string text = "40000 drift text\n"
                             "40100 1 1\n40201 0.5\n40301 0.\n41101 1 2 3\n"
                             "11000 mass text\n"
                             "11101 1 0 0\n11102 0 1 0\n11103 0 0 1\n";
    const Vessel v = read(text);
    EXPECT_EQ(v.descriptions, (std::vector<std::string>{"mass text", "drift text"}));
    EXPECT_EQ(v.drift->symmetry, Symmetry::none);
    expect_round_trip(v);
}

TEST(MossiLayout, WarningsForColumn80ExtraItemsAndUnknownIdentifiers) {
    const std::string long_line = "11101 1 0 0" + std::string(69, ' ') + "9";
    const std::string text = long_line + "\n11102 0 1 0\n11103 0 0 1\n" +
                             "12101 1 2 3 4\n12102 0 0 0\n12103 0 0 0\n"
                             "15100 some MOSSI item hawser does not use\n"
                             "15101 1 2 3\n"
                             "50000 another group\n";
    std::vector<Diagnostic> warnings;
    const Vessel v = read(text, &warnings);
    ASSERT_EQ(warnings.size(), 3u);
    EXPECT_EQ(warnings[0].at.line, 1u);
    EXPECT_EQ(warnings[0].at.column, 81u);
    EXPECT_TRUE(contains(warnings[0].message, "column 80"));
    EXPECT_TRUE(contains(warnings[1].message, "1 item(s) after k35 ignored"))
        << warnings[1].message;
    EXPECT_EQ(warnings[1].at.column, 13u);
    EXPECT_TRUE(contains(warnings[2].message, "3 line(s) with identifiers hawser does not use"))
        << warnings[2].message;
    EXPECT_EQ(warnings[2].at.line, 7u);
    EXPECT_EQ((*v.mass)(0, 0), 1.0);
}

TEST(MossiLayout, EmptyFileWarns) {
    std::vector<Diagnostic> warnings;
    const Vessel v = read("just a title\nand no data\n", &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(contains(warnings[0].message, "no MOSSI data line"));
    EXPECT_FALSE(v.mass || v.motion || v.drift);
}

TEST(MossiLayout, OptionalHeaderLinesAndDefaults) {
    // 11100, 12100, 23500 and 23600 may be left out; NDIRLI, ISYM, WDEPTH, r3 default.
    const std::string text = "11101 1 0 0\n11102 0 1 0\n11103 0 0 1\n"
                             "12101 1 0 0\n12102 0 1 0\n12103 0 0 1\n"
                             "23100 1\n23101 10. 1 2 3\n"
                             "23501 1\n23502 2\n23503 3\n"
                             "23601 1 0 0\n23602 0 1 0\n23603 0 0 1\n"
                             "30100 1\n30101 0.5\n30200 1\n30201 0.\n"
                             "31101 1 0\n31201 0 0\n31301 1 0\n31401 0 0\n31501 1 0\n31601 0 0\n";
    const Vessel v = read(text);
    EXPECT_TRUE(v.current_linear.empty());
    EXPECT_EQ(v.damping.point_of_attack, Vec3::Zero());
    EXPECT_EQ(v.damping.quadratic(5), 3.0);
    EXPECT_EQ(v.motion->water_depth, 0.0);
    EXPECT_EQ(v.motion->symmetry, Symmetry::none);
    expect_round_trip(v);
}

TEST(MossiLayout, NegativeWaterDepthIsInfinite) {
    const std::string text = "30100 1\n30101 0.5\n30200 1\n30201 0.\n30300 -1\n"
                             "31101 1 0\n31201 0 0\n31301 1 0\n31401 1 0\n31501 1 0\n31601 0 0\n";
    const Vessel v = read(text);
    EXPECT_EQ(v.motion->water_depth, 0.0);
    EXPECT_EQ(v.motion->values[0][3][0].real(), 0.25 / constants::standard_gravity);
}

TEST(MossiLayout, QuadrantSymmetryForms) {
    // ISYM 2 on [0, 90]; drift conjectured quadrant from the last direction 90 and, as an
    // extension, from [90, 180].
    std::string text = "30100 1\n30101 0.5\n30200 3 2\n30201 0. 45. 90.\n";
    for (int d = 1; d <= 3; ++d) {
        for (int c = 1; c <= 6; ++c)
            text += fmt::format("3{}{}01 0.5 10.\n", d, c);
    }
    text += "40100 1 2\n40201 0.5\n40301 90. 180.\n41101 1 2 3\n41201 4 5 6\n";
    const Vessel v = read(text);
    EXPECT_EQ(v.motion->symmetry, Symmetry::quadrant);
    EXPECT_EQ(v.drift->symmetry, Symmetry::quadrant);
    expect_round_trip(v);
    const Vessel q = read("40100 1 2\n40201 0.5\n40301 0. 90.\n41101 1 2 3\n41201 4 5 6\n");
    EXPECT_EQ(q.drift->symmetry, Symmetry::quadrant);
}

TEST(MossiLayout, DirectionsCrossingZero) {
    // Coming from -90 .. 180 with port/starboard conjecture (last 180); read -> write -> read.
    const std::string text = "24100 4\n24101 -90. 1 2 3\n24102 0. 4 5 6\n24103 90. 7 8 9\n"
                             "24104 180. 1 1 1\n";
    const Vessel v = read(text);
    EXPECT_EQ(v.wind.symmetry, Symmetry::port_starboard);
    EXPECT_EQ(v.wind.directions[0], 0.0);                             // from 180
    EXPECT_TRUE(is_close(v.wind.directions[1], deg(90), 1e-15, 0.0)); // from -90
    const std::string written = expect_round_trip(v);
    EXPECT_TRUE(contains(written, "24101 -90. 1. 2. 3.")) << written;
}

TEST(MossiLayout, SetsThatEndAt90Or180OnlyModulo360KeepNoSymmetry) {
    // The conjecture looks at the last direction as written: 360 and 810 are not 180 or 90. The
    // writer then cuts the circle elsewhere so that a reader draws the same conclusion.
    for (const std::string dirs : {"90. 360.", "810.", "-180."}) {
        const int n = dirs == "90. 360." ? 2 : 1;
        std::string text = fmt::format("40100 1 {}\n40201 0.5\n40301 {}\n", n, dirs);
        for (int d = 1; d <= n; ++d)
            text += fmt::format("41{}01 1 2 3\n", d);
        const Vessel v = read(text);
        EXPECT_EQ(v.drift->symmetry, Symmetry::none) << dirs;
        const std::string written = expect_round_trip(v);
        EXPECT_FALSE(contains(written, "40301 90.\n")) << written;
    }
}

TEST(MossiLayout, DampcoeffIsCaseInsensitive) {
    const std::string text = "40100 1 1 Dampcoeff\n40201 0.5\n40301 0.\n41101 1 2 3\n"
                             "42101 1 2 3 4 5 6 7 8 9\n";
    const Vessel v = read(text);
    ASSERT_EQ(v.drift->damping.size(), 1u);
    EXPECT_EQ(v.drift->damping[0][0](2, 1), 8.0); // WDDC62
}

// Errors -------------------------------------------------------------------------------------

TEST(MossiErrors, WrongIdentifierSequence) {
    const std::string semi = slurp(data_dir / "semi_3dof.mos");
    const std::string bad = replace_line(semi, "31205 ", "31206 0. 0.");
    const InputError e = error_of(bad);
    EXPECT_TRUE(contains(e.what(), "expected identifier 31205, found 31206")) << e.what();
    EXPECT_TRUE(contains(e.what(), "direction 1, sway, frequency 5")) << e.what();
    EXPECT_EQ(e.where().line, 52u);
    EXPECT_EQ(e.where().column, 1u);
    EXPECT_TRUE(contains(e.describe(), "test.mos:52:1: error:")) << e.describe();
}

TEST(MossiErrors, OldFormatIsRefused) {
    const std::string old = "VESSEL X\n"
                            "20000 MASSES, CURRENT AND WIND DRAG COEFFICIENTS\n"
                            "22100 .420E+08 .766E11 0.321 .55 .508\n"
                            "23100 1\n23101 0. 1 2 3\n";
    const InputError e = error_of(old);
    EXPECT_TRUE(contains(e.what(), "old MOSSI format not supported")) << e.what();
    EXPECT_EQ(e.where().line, 3u);
}

TEST(MossiErrors, BadNumbersNameLineColumnAndField) {
    const std::string semi = slurp(data_dir / "semi_3dof.mos");
    const InputError e = error_of(replace_line(semi, "11102 ", "11102 0.0 4.2E7x 0.0"));
    EXPECT_EQ(e.where().line, 8u);
    EXPECT_EQ(e.where().column, 11u);
    EXPECT_TRUE(contains(e.what(),
                         "field 'm22' (11102 structural mass, row 2) expects a number, "
                         "found \"4.2E7x\""))
        << e.what();
    const InputError a = error_of(replace_line(semi, "32403 ", "32403 0.06 -4x5."));
    EXPECT_TRUE(contains(a.what(), "field 'PHASE'")) << a.what();
    EXPECT_TRUE(contains(a.what(), "direction 2, roll, frequency 3")) << a.what();
    const InputError w = error_of(replace_line(semi, "30101 ", "30101 0.2 0.4 .6.6 0.8 1."));
    EXPECT_TRUE(contains(w.what(), "field 'w03'")) << w.what();
    const InputError c = error_of(replace_line(semi, "23100 ", "23100 5.5 0"));
    EXPECT_TRUE(contains(c.what(), "field 'NDIRCU'") && contains(c.what(), "expects an integer"));
    const InputError m = error_of(replace_line(semi, "11102 ", "11102 0.0 4.2E7"));
    EXPECT_TRUE(contains(m.what(), "needs 3 values like row 1")) << m.what();
}

TEST(MossiErrors, LineWithoutIdentifier) {
    const InputError e = error_of("11101 1 0 0\n1.0 0 1 0\n11103 0 0 1\n");
    EXPECT_TRUE(contains(e.what(), "expected a line starting with a 5-digit identifier"))
        << e.what();
    EXPECT_EQ(e.where().line, 2u);
}

TEST(MossiErrors, FileEndsInsideABlock) {
    const InputError e = error_of("11101 1 0 0\n11102 0 1 0\n");
    EXPECT_TRUE(contains(e.what(), "the file ends where identifier 11103")) << e.what();
    EXPECT_EQ(e.where().line, 3u);
}

TEST(MossiErrors, GroupsMustNotBeMixed) {
    const std::string text = "11101 1 0 0\n11102 0 1 0\n11103 0 0 1\n"
                             "24100 1\n24101 0. 1 2 3\n"
                             "11201 1 0 0\n11202 0 1 0\n11203 0 0 1\n";
    const InputError e = error_of(text);
    EXPECT_TRUE(contains(e.what(), "lines of group 1 must not be mixed")) << e.what();
    EXPECT_EQ(e.where().line, 6u);
}

TEST(MossiErrors, BlockGivenTwiceAndOutOfSequence) {
    const std::string mass = "11101 1 0 0\n11102 0 1 0\n11103 0 0 1\n";
    EXPECT_TRUE(contains(error_of(mass + mass).what(), "structural mass (11101..) given twice"));
    const InputError e = error_of("11102 0 1 0\n");
    EXPECT_TRUE(contains(e.what(), "identifier 11102 is out of sequence")) << e.what();
    EXPECT_TRUE(contains(error_of("31101 1 0\n").what(), "starts with identifier 30100"));
}

TEST(MossiErrors, FormsDetectedByItemCount) {
    EXPECT_TRUE(contains(error_of("11101 1 0 0 0\n").what(), "needs 3 values (3-DOF form"));
    EXPECT_TRUE(contains(error_of("23100 1\n23101 0. 1 2\n").what(), "needs Dir and 3 values"));
    EXPECT_TRUE(contains(error_of("24100 2\n24101 0. 1 2 3\n24102 90. 1 2 3 4 5 6\n").what(),
                         "needs 4 items like direction 1"));
    EXPECT_TRUE(contains(error_of("40100 1 2\n40201 .5\n40301 0. 180.\n41101 1 2 3 4\n").what(),
                         "needs 3 values (3-DOF form: WDC1 WDC2 WDC6) or 6"));
    EXPECT_TRUE(contains(error_of("23601 1 0 0 0 0\n").what(), "row 1 needs 3 values"));
}

TEST(MossiErrors, CountsDirectionsAndSymmetry) {
    const std::string freq = "30100 1\n30101 0.5\n";
    EXPECT_TRUE(contains(error_of("30100 0\n").what(), "must be between 1 and 99, found 0"));
    EXPECT_TRUE(contains(error_of("30100 100\n").what(), "must be between 1 and 99, found 100"));
    EXPECT_TRUE(contains(error_of(freq + "30200 2 3\n").what(), "field 'ISYM'"));
    EXPECT_TRUE(contains(error_of(freq + "30200 2 1\n30201 0. 90.\n").what(),
                         "ISYM = 1 (port/starboard symmetry) needs the directions to run from 0 to "
                         "180 deg"));
    EXPECT_TRUE(contains(error_of(freq + "30200 2 2\n30201 0. 180.\n").what(), "ISYM = 2"));
    EXPECT_TRUE(contains(error_of(freq + "30200 2\n30201 90. 90.\n").what(),
                         "must be greater than the value before it"));
    EXPECT_TRUE(contains(error_of(freq + "30200 2\n30201 0. 360.\n").what(),
                         "must be less than 360 deg after the first direction"));
    EXPECT_TRUE(contains(error_of("30100 1\n30101 0.\n").what(), "must be greater than 0"));
    EXPECT_TRUE(contains(error_of("30100 2\n30101 0.5 0.4\n").what(), "greater than the value"));
    EXPECT_TRUE(contains(error_of("30100 2\n30101 0.5 0.6 0.7\n").what(), "5 value(s) per line"));
    const InputError q = error_of("40100 1 3\n40201 0.5\n40301 30. 60. 90.\n");
    EXPECT_TRUE(contains(q.what(), "needs the first direction to be 0 deg, found 30 deg"))
        << q.what();
    EXPECT_EQ(q.where().column, 15u); // the last direction
    EXPECT_TRUE(contains(error_of("40100 1 1 DAMPING\n").what(), "must be DAMPCOEFF"));
    EXPECT_TRUE(contains(error_of("40100 1 1\n40201 -0.5\n").what(), "must be 0 or greater"));
}

TEST(MossiErrors, RaoThatOverflows) {
    // Roll per unit wave slope times k = 25 / 9.81 at 5 rad/s overflows.
    std::string text = "30100 1\n30101 5.\n30200 1\n30201 0.\n31101 1E308 0\n31201 0 0\n"
                       "31301 0 0\n31401 1E308 0\n";
    EXPECT_TRUE(contains(error_of(text).what(), "SI value is not finite"));
}

TEST(MossiErrors, MissingFile) {
    EXPECT_THROW((void)read_mossi_file(data_dir / "no_such_file.mos"), InputError);
}

// Writer -------------------------------------------------------------------------------------

TEST(MossiWriter, FileRoundTrip) {
    const Vessel v = read_mossi_file(data_dir / "ship_6dof.mos");
    EXPECT_EQ(v.name, (data_dir / "ship_6dof.mos").string());
    const auto path = std::filesystem::temp_directory_path() / "hawser_test_ship.mos";
    write_mossi_file(v, path);
    expect_same(v, read_mossi_file(path));
    std::filesystem::remove(path);
}

TEST(MossiWriter, FullPrecisionValuesReadBackExactly) {
    // Random 17-digit file values: each number converts back to the same double.
    std::mt19937_64 random(20240611);
    std::uniform_real_distribution<double> amplitude(0.0, 3.0);
    std::uniform_real_distribution<double> phase(-180.0, 180.0);
    std::string text = "30100 3\n30101 0.31415926535897931 0.62831853071795862 1.2345678901234567\n"
                       "30200 3\n30201 0.12345678901234567 123.45678901234567 359.99999999999994\n"
                       "30300 123.456789\n";
    for (int d = 1; d <= 3; ++d) {
        for (int c = 1; c <= 6; ++c) {
            for (int f = 1; f <= 3; ++f) {
                text += fmt::format(
                    "3{}{}{:02} {:.17g} {:.17g}\n", d, c, f, amplitude(random), phase(random));
            }
        }
    }
    text += "24100 2\n24101 -179.99999999999997 1.2345678901234567E5 -2 3\n"
            "24102 0.30000000000000004 1 2 3\n";
    const Vessel v = read(text);
    expect_round_trip(v);
}

TEST(MossiWriter, PhasesBeyondOneTurnAndNegativeAmplitudes) {
    // The reader takes the phase modulo 360 deg and accepts a negative amplitude (found by the
    // fuzzer: -161 at 0.1 deg, a phase of 9030100 deg). The writer gives each value as a modulus
    // with its phase in (-180, 180]: the same complex numbers, to round-off.
    const std::string text = "30100 1\n30101 0.5\n30200 1\n30201 0.\n"
                             "31101 -161 .1\n31201 0.5 9030100\n31301 0.7 -270\n"
                             "31401 -0.3 -359.9\n31501 2 540.5\n31601 -1E-3 179.99999999999997\n";
    const Vessel v = read(text);
    EXPECT_TRUE(is_close(v.motion->values[0][0][0].real(), -161.0 * std::cos(deg(0.1)), 1e-15, 0));
    const std::string written = write_mossi_file(v);
    const auto pairs = rao_pairs(written, 6);
    ASSERT_EQ(pairs.size(), 6u);
    for (const auto& [amplitude, phase] : pairs) {
        EXPECT_GE(amplitude, 0.0);
        EXPECT_GT(phase, -180.0);
        EXPECT_LE(phase, 180.0);
    }
    EXPECT_EQ(pairs[0].first, 161.0);
    EXPECT_TRUE(is_close(pairs[0].second, 0.1 - 180.0, 1e-14, 0.0));
    EXPECT_TRUE(is_close(pairs[3].second, 180.0 - 359.9, 1e-12, 0.0)); // -0.3 at -359.9 deg
    EXPECT_LE(max_relative_difference(*v.motion, *read(written).motion), rao_round_off);
}

TEST(MossiWriter, NegativeRealRaoIsWrittenAsItsModulus) {
    // H = -0.5 (surge in antiphase with the wave): amplitude 0.5 at 180 deg, not -0.5 at 0 deg.
    // sin(180 deg) in double is 1.2e-16, so the value reads back to round-off, with a warning.
    Vessel v;
    vessel::MotionTransferFunctions rao;
    rao.frequencies = {0.5};
    rao.directions = {0.0};
    rao.values.assign(1, std::vector<std::vector<cplx>>(6, std::vector<cplx>(1)));
    rao.values[0][0][0] = cplx(-0.5, 0.0);
    rao.values[0][2][0] = cplx(-1.25, -0.0); // arg = -180 deg: written as +180
    rao.values[0][4][0] = cplx(-0.02, 0.01); // pitch [rad/m], over k in the file
    v.motion = rao;
    std::vector<Diagnostic> warnings;
    const std::string written = write_mossi_file(v, {}, &warnings);
    const auto pairs = rao_pairs(written, 6);
    ASSERT_EQ(pairs.size(), 6u);
    EXPECT_EQ(pairs[0], std::make_pair(0.5, 180.0));
    EXPECT_EQ(pairs[2], std::make_pair(1.25, 180.0));
    const double k = vessel::wave_number(0.5, 0.0);
    EXPECT_TRUE(is_close(pairs[4].first, std::abs(cplx(-0.02, 0.01)) / k, 1e-15, 0.0));
    EXPECT_TRUE(is_close(pairs[4].second, std::arg(cplx(-0.02, 0.01)) * 180.0 / pi, 1e-15, 0.0));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(contains(warnings[0].message, "no file value that converts back to exactly"))
        << warnings[0].message;
    EXPECT_LE(max_relative_difference(*v.motion, *read(written).motion), rao_round_off);
}

TEST(MossiWriter, ConvertedFpsoRaosAreModuliWithTheirValues) {
    // The MSS FPSO with its RAOs solved from .1/.3/.hst (as `hawser convert` does without the
    // .4): 6612 values, of which 927 were once written as negative amplitudes with the phase
    // turned by 180 deg. Run only where the shared data set is present.
    const std::filesystem::path out =
        std::filesystem::path(HAWSER_SHARED_DATA_DIR) / "mss-fpso-wamit" / "fpso.out";
    if (!std::filesystem::exists(out)) GTEST_SKIP() << "shared data set not present: " << out;
    WamitOptions options;
    options.raos = WamitRaoSource::computed;
    const Vessel fpso = read_wamit(out, options);
    ASSERT_TRUE(fpso.motion);
    const auto& rao = *fpso.motion;
    const std::size_t count = rao.directions.size() * 6 * rao.frequencies.size();
    EXPECT_EQ(count, 6612u);
    const std::string written = write_mossi_file(fpso);
    const auto pairs = rao_pairs(written, count);
    ASSERT_EQ(pairs.size(), count);
    std::size_t negative = 0, outside = 0;
    for (const auto& [amplitude, phase] : pairs) {
        negative += amplitude < 0.0 ? 1 : 0;
        outside += phase <= -180.0 || phase > 180.0 ? 1 : 0;
    }
    EXPECT_EQ(negative, 0u);
    EXPECT_EQ(outside, 0u);
    const Vessel again = read(written);
    ASSERT_TRUE(again.motion);
    // On the full circle, where the order of the directions no longer depends on the file's.
    auto given = vessel::expand(rao);
    const auto back = vessel::expand(*again.motion);
    EXPECT_EQ(back.directions, given.directions);
    // The 58 frequencies are written with fewer digits to fit 80 columns (the writer warns), and
    // a rotation is written per unit wave slope, over k(omega): read back at the shortened
    // omega it is H k(omega read) / k(omega). The expected values carry that factor, so that
    // what is compared is the amplitude and phase written.
    ASSERT_EQ(back.frequencies.size(), given.frequencies.size());
    for (std::size_t f = 0; f < given.frequencies.size(); ++f) {
        // Shortened by a few digits at most: 10 significant digits are left.
        EXPECT_TRUE(is_close(back.frequencies[f], given.frequencies[f], 1e-10, 0.0));
        const double k_ratio = vessel::wave_number(back.frequencies[f], rao.water_depth) /
                               vessel::wave_number(given.frequencies[f], rao.water_depth);
        for (auto& direction : given.values) {
            for (std::size_t c = 3; c < 6; ++c)
                direction[c][f] *= k_ratio;
        }
    }
    EXPECT_LE(max_relative_difference(given, back), rao_round_off);
}

TEST(MossiWriter, TextLinesKeepWhatTheReaderGave) {
    // A text right after the identifier (",text": the comma ends the identifier item) keeps its
    // 75 characters; a carriage return inside a text is kept.
    const std::string text = "11000," + std::string(74, 'c') + "\n20000 a\rb\n";
    const Vessel v = read(text);
    ASSERT_EQ(v.descriptions.size(), 2u);
    EXPECT_EQ(v.descriptions[0].size(), 75u);
    EXPECT_EQ(v.descriptions[1], "a\rb");
    const std::string written = expect_round_trip(v);
    EXPECT_TRUE(contains(written, "\n11000,ccc")) << written;
}

TEST(MossiWriter, CompactNumbersOnDriftDampingLines) {
    // Nine 17-digit numbers cannot fit 80 columns: written shorter, with a warning.
    Vessel v = read("40100 1 1 DAMPCOEFF\n40201 0.5\n40301 0.\n41101 1 2 3\n"
                    "42101 1 2 3 4 5 6 7 8 9\n");
    Mat3& b = v.drift->damping[0][0];
    b << 1.2345678901234567e5, -2.3456789012345678e5, 3.4567890123456789e5, 4.0, 5.0, 6.0,
        -7.0e-7 / 3.0, 8.0, 9.8765432109876543e-3;
    std::vector<Diagnostic> warnings;
    const std::string written = write_mossi_file(v, {}, &warnings);
    expect_lines_fit(written);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(contains(warnings[0].message, "fewer digits to fit 80 columns"));
    const Vessel back = read(written);
    const Mat3& again = back.drift->damping[0][0];
    for (Eigen::Index i = 0; i < 9; ++i)
        EXPECT_TRUE(is_close(again(i), b(i), 1e-4, 0.0)) << i; // at least 5 digits kept
}

TEST(MossiWriter, SymmetryTheDirectionsCannotCarryIsMirroredOut) {
    // A port/starboard table that does not end at 180 deg (e.g. from another program).
    vessel::DriftCoefficients drift;
    drift.frequencies = {0.5};
    drift.directions = {deg(180), deg(240)}; // coming from 0 and 60
    drift.symmetry = Symmetry::port_starboard;
    Vec6 a = Vec6::Zero();
    a << 1, 2, 0, 0, 0, 3;
    drift.values = {{a}, {a * 2.0}};
    Vessel v;
    v.drift = drift;
    std::vector<Diagnostic> warnings;
    const std::string written = write_mossi_file(v, {}, &warnings);
    // The mirror images (-60 deg) need not be exact file values: a second warning may say so.
    ASSERT_GE(warnings.size(), 1u);
    EXPECT_TRUE(contains(warnings[0].message, "mirrored to the full circle"))
        << warnings[0].message;
    const Vessel again = read(written);
    const auto full = vessel::expand(drift);
    EXPECT_EQ(again.drift->symmetry, Symmetry::none);
    ASSERT_EQ(again.drift->directions.size(), full.directions.size());
    for (std::size_t i = 0; i < full.directions.size(); ++i) {
        EXPECT_TRUE(is_close(again.drift->directions[i], full.directions[i], 0, 1e-14));
        EXPECT_EQ(again.drift->values[i], full.values[i]);
    }
}

TEST(MossiWriter, DirectionsOutsideTheCircleAndUnlabelledTexts) {
    Vessel v;
    v.descriptions = {"from a WAMIT run", "SHIP-C mass"};
    v.description_identifiers = {}; // not from MOSSI text lines
    v.wind.directions = {deg(-90), deg(90)};
    v.wind.values = {Vec6::Ones(), Vec6::Ones() * 2.0};
    std::vector<Diagnostic> warnings;
    const std::string written = write_mossi_file(v, {}, &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_TRUE(contains(written, "\n' from a WAMIT run\n' SHIP-C mass\n")) << written;
    const Vessel again = read(written);
    EXPECT_TRUE(again.descriptions.empty());
    ASSERT_EQ(again.wind.directions.size(), 2u);
    EXPECT_TRUE(is_close(again.wind.directions[0], deg(90), 1e-15, 0.0));
    EXPECT_TRUE(is_close(again.wind.directions[1], deg(270), 1e-15, 0.0));
    EXPECT_TRUE(again.wind.six_dof); // components 3-5 are not zero: 6-DOF form
    EXPECT_EQ(again.wind.values[0], Vec6::Ones() * 2.0);
}

TEST(MossiWriter, LongDescriptionIsCut) {
    Vessel v;
    v.descriptions = {std::string(90, 'x')};
    v.description_identifiers = {11000};
    std::vector<Diagnostic> warnings;
    const std::string written = write_mossi_file(v, {}, &warnings);
    expect_lines_fit(written);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(read(written).descriptions[0], std::string(74, 'x'));
}

TEST(MossiWriter, RejectsWhatTheFormatCannotHold) {
    Vessel v;
    vessel::MotionTransferFunctions rao;
    for (int i = 1; i <= 100; ++i)
        rao.frequencies.push_back(0.01 * i);
    rao.directions = {0.0};
    rao.values.assign(1, std::vector<std::vector<cplx>>(6, std::vector<cplx>(100)));
    v.motion = rao;
    EXPECT_TRUE(test::throws_input_error([&] { (void)write_mossi_file(v); },
                                         "MotionTransferFunctions::frequencies",
                                         "NW = 100 cannot be written")); // NW > 99
    v.motion->frequencies.resize(99);
    EXPECT_TRUE(test::throws_input_error([&] { (void)write_mossi_file(v); },
                                         "MotionTransferFunctions::values",
                                         "99 frequencies but 100 values")); // sizes differ
    Vessel nan;
    nan.mass = Mat6::Identity() * NAN;
    // The first real of the first mass line (item 1 is its identifier), at that line of the
    // output.
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)write_mossi_file(nan); }, "item 2", "cannot write the non-finite value nan"));
    try {
        (void)write_mossi_file(nan);
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "<output>");
        EXPECT_EQ(e.where().line, 3u) << e.describe(); // the title, 11100, then 11101
    }
}

} // namespace
} // namespace hawser::io
