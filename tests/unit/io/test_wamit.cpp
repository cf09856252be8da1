// WAMIT result files (formats.md section 6, docs/user/wamit.md): values of the real data sets in
// tests/data/wamit (cylinder: SINTEF simapy-examples, WAMIT 7.06; semisub: MSS, WAMIT 6.3) read
// off the raw files by hand and converted by hand; the heading and axis conventions on a synthetic
// set with ULEN = 2 that makes every scale exponent visible; symmetry from the heading coverage;
// drift from .8 against .9; RAOs solved from .1/.3/.hst against the .4; errors and warnings.

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/io/wamit.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::io {
namespace {

using test::is_close;
using Complex = std::complex<double>;
namespace fs = std::filesystem;

const fs::path data_dir = fs::path(HAWSER_TEST_DATA_DIR) / "wamit";
const fs::path cylinder_out = data_dir / "cylinder" / "sima.out";
const fs::path semisub_out = data_dir / "semisub" / "semisub.out";

constexpr double pi = std::numbers::pi;
// Values read from files with 7 significant digits, converted with exact factors: the only
// error left is that of the double arithmetic.
constexpr double exact = 1e-12;

/// A fresh directory for the files of one test.
fs::path scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(::testing::TempDir()) /
                   (std::string("wamit_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Copies the files of `set` with the given extensions into `dir`.
void copy_set(const fs::path& out, const fs::path& dir, const std::vector<std::string>& exts) {
    for (const auto& ext : exts) {
        fs::path from = out;
        from.replace_extension(ext);
        fs::copy_file(from, dir / from.filename(), fs::copy_options::overwrite_existing);
    }
}

bool has_warning(const std::vector<Diagnostic>& warnings, const std::string& text) {
    for (const auto& w : warnings)
        if (w.message.find(text) != std::string::npos) return true;
    return false;
}

std::size_t index_of(const std::vector<double>& grid, double x, double tol = 1e-9) {
    for (std::size_t k = 0; k < grid.size(); ++k)
        if (std::abs(grid[k] - x) <= tol) return k;
    ADD_FAILURE() << "value " << x << " not in the grid";
    return 0;
}

/// Index of the direction equal to `degrees` modulo 360.
std::size_t direction_index(const vessel::MotionTransferFunctions& m, double degrees) {
    for (std::size_t k = 0; k < m.directions.size(); ++k) {
        const double d = std::remainder(m.directions[k] - units::from_degrees(degrees), 2.0 * pi);
        if (std::abs(d) < 1e-12) return k;
    }
    ADD_FAILURE() << "direction " << degrees << " deg not in the RAOs";
    return 0;
}

void expect_complex(Complex actual, Complex expected, double rtol) {
    const double scale = std::abs(expected);
    EXPECT_TRUE(is_close(actual.real(), expected.real(), 0.0, rtol * scale));
    EXPECT_TRUE(is_close(actual.imag(), expected.imag(), 0.0, rtol * scale));
}

// ------------------------------------------------------------------------------------------
// The cylinder (WAMIT 7.06, ULEN = 1, g = 9.81, rho = 1025 printed in the .out)

TEST(WamitCylinder, HeaderAndSources) {
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(cylinder_out, {}, &warnings);
    EXPECT_EQ(v.name, "sima");
    ASSERT_TRUE(v.motion);
    // sima.out: "Water depth:        infinite       Water density:     1025.00000"
    EXPECT_EQ(v.motion->water_depth, 0.0);
    EXPECT_TRUE(has_warning(warnings, "alternative form 3")); // sima.frc names Cylinder.frc
    EXPECT_TRUE(has_warning(warnings, "no zero-frequency block"));
    EXPECT_TRUE(has_warning(warnings, "gap of 360 deg")); // one heading only
    EXPECT_TRUE(has_warning(warnings, "surge, sway and yaw only"));
    ASSERT_FALSE(v.descriptions.empty());
    EXPECT_EQ(v.descriptions[0], "WAMIT Version 7.062(x64)");
}

TEST(WamitCylinder, AddedMassAtTheLowestFrequencyInHawserAxes) {
    const auto v = read_wamit(cylinder_out);
    ASSERT_TRUE(v.added_mass);
    const Mat6& A = *v.added_mass;
    // No PER = -1 block: the largest period, 8.9714 s.
    // "0.897140E+01     1     1  6.733691E-01" -> 0.6733691 * 1025 * 1^3 = 690.2033275 kg
    EXPECT_TRUE(is_close(A(0, 0), 690.2033275, exact, 0.0));
    // "0.897140E+01     1     5 -3.523315E-02" -> -0.03523315 * 1025 * 1^4 = -36.11397875 kg m in
    // WAMIT axes; surge keeps its sign, pitch (about y to port) flips: +36.11397875
    EXPECT_TRUE(is_close(A(0, 4), 36.11397875, exact, 0.0));
    // "0.897140E+01     2     4  3.523333E-02" -> 36.11416325; sway flips, roll does not
    EXPECT_TRUE(is_close(A(1, 3), -36.11416325, exact, 0.0));
    // "0.897140E+01     3     3  2.488324E+00" -> 2550.5321 kg (heave flips twice)
    EXPECT_TRUE(is_close(A(2, 2), 2550.5321, exact, 0.0));
    // Entries WAMIT does not print are zero.
    EXPECT_EQ(A(0, 1), 0.0);
    EXPECT_FALSE(std::signbit(A(0, 1)));
}

TEST(WamitCylinder, HydrostaticsFromHst) {
    const auto v = read_wamit(cylinder_out);
    ASSERT_TRUE(v.hydrostatic);
    // sima.hst "3     3   3.136548E+00" -> 3.136548 * 1025 * 9.81 * 1^2 = 31538.774277 N/m
    EXPECT_TRUE(is_close((*v.hydrostatic)(0, 0), 31538.774277, exact, 0.0));
    // "4     4   3.881649E-01" -> 0.3881649 * 10055.25 * 1^4 = 3903.095110725 N m/rad
    EXPECT_TRUE(is_close((*v.hydrostatic)(1, 1), 3903.095110725, exact, 0.0));
}

TEST(WamitCylinder, MassFromMmx) {
    const auto v = read_wamit(cylinder_out);
    ASSERT_TRUE(v.mass);
    // sima.mmx "1     1     1.607481E+03   0.000000E+00   0.000000E+00" (dimensional)
    EXPECT_EQ((*v.mass)(0, 0), 1607.481);
    EXPECT_EQ((*v.mass)(5, 5), 1607.5);
    EXPECT_TRUE(v.mass_six_dof);
}

TEST(WamitCylinder, RaosFromFour) {
    const auto v = read_wamit(cylinder_out);
    ASSERT_TRUE(v.motion);
    const auto& m = *v.motion;
    ASSERT_EQ(m.frequencies.size(), 3u);
    ASSERT_EQ(m.directions.size(), 1u);
    EXPECT_EQ(m.symmetry, vessel::Symmetry::none);
    // beta = 0 (waves travelling +x, towards the bow) -> going-to 0 from x1.
    EXPECT_EQ(m.directions[0], 0.0);
    // Frequencies increase: PER 8.9714, 2.0064, 1.00303 s.
    const std::size_t f = index_of(m.frequencies, 2.0 * pi / 2.00640);
    EXPECT_EQ(f, 1u);
    // sima.4 "0.200640E+01 0.000000E+00 1 5.982656E-01 -8.545095E+01 4.744992E-02 -5.963809E-01":
    // surge phase + 180 deg (formats.md 6.3): -(0.04744992 - 0.5963809 i)
    expect_complex(m.values[0][0][f], {-4.744992e-02, 5.963809e-01}, exact);
    // "... 3 2.142175E+00 -5.535221E+01 1.217891E+00 -1.762287E+00": heave unchanged
    expect_complex(m.values[0][2][f], {1.217891e+00, -1.762287e+00}, exact);
    // "... 5 4.968979E-02 -8.545095E+01 3.941026E-03 -4.953326E-02": pitch unchanged, / ULEN = 1
    // -> rad/m
    expect_complex(m.values[0][4][f], {3.941026e-03, -4.953326e-02}, exact);
}

TEST(WamitCylinder, DriftFromEightAndFromNine) {
    std::vector<Diagnostic> warnings;
    const auto momentum = read_wamit(cylinder_out, {}, &warnings);
    WamitOptions options;
    options.drift = WamitDriftSource::pressure;
    const auto pressure = read_wamit(cylinder_out, options);
    ASSERT_TRUE(momentum.drift && pressure.drift);
    EXPECT_FALSE(momentum.drift->six_dof);
    EXPECT_TRUE(pressure.drift->six_dof);
    const std::size_t f = index_of(momentum.drift->frequencies, 2.0 * pi / 2.00640);
    const Vec6& m = momentum.drift->values[0][f];
    const Vec6& p = pressure.drift->values[0][f];
    // sima.8 "0.200640E+01 0.0 0.0 1 7.646235E-01 0.0 7.646235E-01 0.0"
    //   -> 0.7646235 * 1025 * 9.81 * 1 = 7688.480448375 N/m^2
    EXPECT_TRUE(is_close(m(0), 7688.480448375, exact, 0.0));
    // sima.9 "0.200640E+01 0.0 0.0 1 7.773921E-01 ... 7.773921E-01 ..." -> 7816.871913525 N/m^2
    EXPECT_TRUE(is_close(p(0), 7816.871913525, exact, 0.0));
    // Momentum conservation and pressure integration agree within 2 % at kL = 1.
    EXPECT_TRUE(is_close(p(0), m(0), 0.02, 0.0));
    // sima.9 "... 3 1.102053E+00": heave drift (z up) becomes -11081.418428 N/m^2 along x3 down.
    EXPECT_TRUE(is_close(p(2), -11081.41842825, exact, 0.0));
    // "... 5 4.085958E-01": pitch flips, * L^2: -4108.53291795 N m/m^2
    EXPECT_TRUE(is_close(p(4), -4108.53291795, exact, 0.0));
    // .8 has no heave, roll, pitch.
    EXPECT_EQ(m(2), 0.0);
    EXPECT_EQ(m(4), 0.0);
    // At kL = 4 (PER 1.00303 s) the two methods disagree in sign on this coarse low-order mesh
    // (.8 +0.5005224, .9 -1.433666): the reader prefers .8, as MIMOSA does (docs/user/wamit.md).
    const std::size_t short_wave = index_of(momentum.drift->frequencies, 2.0 * pi / 1.00303);
    EXPECT_TRUE(is_close(momentum.drift->values[0][short_wave](0), 5032.8778626, exact, 0.0));
    EXPECT_TRUE(is_close(pressure.drift->values[0][short_wave](0), -14415.8700465, exact, 0.0));
}

TEST(WamitCylinder, RaosSolvedFromRadiationAndExcitingForceMatchTheFour) {
    const auto from_file = read_wamit(cylinder_out);
    WamitOptions options;
    options.raos = WamitRaoSource::computed;
    const auto solved = read_wamit(cylinder_out, options);
    ASSERT_TRUE(from_file.motion && solved.motion);
    const auto& a = *from_file.motion;
    const auto& b = *solved.motion;
    ASSERT_EQ(a.frequencies, b.frequencies);
    ASSERT_EQ(a.directions, b.directions);
    for (std::size_t c = 0; c < 6; ++c) {
        double largest = 0.0;
        for (const auto& value : a.values[0][c])
            largest = std::max(largest, std::abs(value));
        for (std::size_t f = 0; f < a.frequencies.size(); ++f) {
            // The inputs have 7 significant digits; WAMIT solved with its own doubles. 1e-4 of
            // the largest RAO of the component (measured: 2e-5).
            EXPECT_LE(std::abs(a.values[0][c][f] - b.values[0][c][f]), 1e-4 * largest + 1e-12)
                << "component " << c + 1 << ", frequency " << a.frequencies[f];
        }
    }
}

// ------------------------------------------------------------------------------------------
// The semi-submersible (WAMIT 6.3, zero-frequency block, headings 0..180, .frc form 2)

TEST(WamitSemisub, ZeroFrequencyAddedMass) {
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(semisub_out, {}, &warnings);
    ASSERT_TRUE(v.added_mass);
    const Mat6& A = *v.added_mass;
    EXPECT_FALSE(has_warning(warnings, "no zero-frequency block"));
    // semisub.1 "-0.100000E+01     1     1  1.308480E+04" -> 13411920 kg
    EXPECT_TRUE(is_close(A(0, 0), 13411920.0, exact, 0.0));
    // "-0.100000E+01     1     5 -2.058967E+05" -> -211044117.5 kg m (WAMIT) -> +211044117.5
    EXPECT_TRUE(is_close(A(0, 4), 211044117.5, exact, 0.0));
    // "-0.100000E+01     6     6  4.975603E+07" -> 50999930750 kg m^2
    EXPECT_TRUE(is_close(A(5, 5), 50999930750.0, exact, 0.0));
}

TEST(WamitSemisub, MassHydrostaticsAndNoDrift) {
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(semisub_out, {}, &warnings);
    ASSERT_TRUE(v.mass);
    // semisub.frc (form 2) row 1 "51979800.00 0.00 0.00 0.00 -25989900.00 0.00": M15 = m zG with
    // zG = -0.5 m (z up); in hawser axes zG = +0.5 m (x3 down) and M15 = +25989900.
    EXPECT_EQ((*v.mass)(0, 0), 51979800.0);
    EXPECT_EQ((*v.mass)(0, 4), 25989900.0);
    EXPECT_EQ((*v.mass)(1, 3), -25989900.0);
    ASSERT_TRUE(v.hydrostatic);
    // semisub.hst "3     3   9.731387E+02" -> 973.1387 * 10055.25 = 9785152.913175 N/m
    EXPECT_TRUE(is_close((*v.hydrostatic)(0, 0), 9785152.913175, exact, 0.0));
    // "4     4   2.803592E+05" -> 2819081845.8 N m/rad
    EXPECT_TRUE(is_close((*v.hydrostatic)(1, 1), 2819081845.8, exact, 0.0));
    // The copy has no .8 and no .9.
    EXPECT_FALSE(v.drift);
    EXPECT_TRUE(has_warning(warnings, "no .8 nor .9 file"));
}

TEST(WamitSemisub, HeadingsAndSymmetry) {
    const auto v = read_wamit(semisub_out);
    ASSERT_TRUE(v.motion);
    const auto& m = *v.motion;
    ASSERT_EQ(m.directions.size(), 19u);
    ASSERT_EQ(m.frequencies.size(), 29u);
    // WAMIT headings 0..180 deg: port/starboard symmetric data on the half circle 180..360 deg.
    EXPECT_EQ(m.symmetry, vessel::Symmetry::port_starboard);
    EXPECT_DOUBLE_EQ(m.directions.front(), pi);
    EXPECT_DOUBLE_EQ(m.directions.back(), 2.0 * pi); // beta = 0: going-to 0 = 360 deg
    for (std::size_t k = 1; k < m.directions.size(); ++k)
        EXPECT_GT(m.directions[k], m.directions[k - 1]);
    // beta = 90 deg (travelling to port, +y) -> going-to 270 deg (x2 is starboard).
    const std::size_t beam = direction_index(m, 270.0);
    EXPECT_DOUBLE_EQ(m.directions[beam], units::from_degrees(270.0));
    const std::size_t f = index_of(m.frequencies, 2.0 * pi / 10.0); // 0.62831853 rad/s
    // semisub.4 "0.100000E+02 0.900000E+02 2 1.165896E-01 -8.921227E+01 1.602886E-03
    // -1.165786E-01": sway unchanged (axis flip -1 times the common -1)
    expect_complex(m.values[beam][1][f], {1.602886e-03, -1.165786e-01}, exact);
    // "... 4 1.101588E-02 -8.747478E+01 4.853496E-04 -1.100518E-02": roll phase + 180 deg, / L
    expect_complex(m.values[beam][3][f], {-4.853496e-04, 1.100518e-02}, exact);
    // beta = 30 -> going-to 330 deg; "0.100000E+02 0.300000E+02 6 2.082973E-03 1.771989E+02
    // -2.080484E-03 1.017916E-04": yaw unchanged
    const std::size_t oblique = direction_index(m, 330.0);
    expect_complex(m.values[oblique][5][f], {-2.080484e-03, 1.017916e-04}, exact);
    // "... 1 1.889809E-01 -9.069340E+01 -2.287004E-03 -1.889671E-01": surge + 180 deg
    expect_complex(m.values[oblique][0][f], {2.287004e-03, 1.889671e-01}, exact);
}

// ------------------------------------------------------------------------------------------
// Conventions on a synthetic set: ULEN = 2, finite depth, every value 1 (or 1 + 0.5 i)

struct SyntheticSet {
    fs::path out;
};

const char* synthetic_out = R"( WAMIT  Version 7.062 (synthetic test set)
 Input from Geometric Data File:         box.gdf
 a box, for the conventions
 Gravity:     9.81000                Length scale:        2.00000
 Water depth:      150.00000       Water density:     1000.00000
 Volumes (VOLX,VOLY,VOLZ):           10.0000      10.0000      10.0000
 Center of Buoyancy (Xb,Yb,Zb):     0.200000     0.000000    -1.000000
 Hydrostatic and gravitational restoring coefficients:
 C(3,3),C(3,4),C(3,5):   3.0000       0.10000      0.20000
 C(4,4),C(4,5),C(4,6):               0.50000      0.05000      0.07000
        C(5,5),C(5,6):                            0.60000      0.08000
 Center of Gravity  (Xg,Yg,Zg):                              -0.500000
 Radii of gyration:     1.000000     0.000000     0.000000
                        0.000000     2.000000     0.000000
                        0.000000     0.000000     3.000000
)";

/// Every PER I J of the 6x6 matrices with Abar = 1, Bbar = 0.5 at PER = 8 and 4 s.
std::string synthetic_radiation() {
    std::string text;
    for (const char* per : {"0.800000E+01", "0.400000E+01"})
        for (int i = 1; i <= 6; ++i)
            for (int j = 1; j <= 6; ++j)
                text += std::string("  ") + per + " " + std::to_string(i) + " " +
                        std::to_string(j) + "  1.000000E+00  5.000000E-01\n";
    return text;
}

/// Rows of a .4-like file: every mode with Re = 1, Im = 0.5, for the given headings.
std::string synthetic_response(const std::vector<std::string>& headings, bool drift = false) {
    std::string text;
    for (const char* per : {"0.800000E+01", "0.400000E+01"}) {
        for (const auto& beta : headings) {
            for (int i = 1; i <= 6; ++i) {
                text += std::string("  ") + per + " " + beta + (drift ? " " + beta : "") + " " +
                        std::to_string(i) + "  1.118034E+00  2.656505E+01  1.000000E+00  " +
                        "5.000000E-01\n";
            }
        }
    }
    return text;
}

SyntheticSet make_synthetic(const fs::path& dir, const std::vector<std::string>& headings) {
    write(dir / "box.out", synthetic_out);
    write(dir / "box.1", synthetic_radiation());
    write(dir / "box.4", synthetic_response(headings));
    write(dir / "box.9", synthetic_response(headings, true));
    return {dir / "box.out"};
}

TEST(WamitConventions, ScalesAndSignsOfEveryComponent) {
    const auto set = make_synthetic(scratch_dir(), {"0.0", "90.0", "180.0", "270.0"});
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(set.out, {}, &warnings);
    constexpr double rho = 1000.0, g = 9.81, L = 2.0;
    const std::array<double, 6> T = {1, -1, -1, 1, -1, -1}; // WAMIT axes -> hawser axes
    const std::array<int, 6> r = {0, 0, 0, 1, 1, 1};        // rotation or not

    // Added mass: Abar = 1 -> T_i T_j rho L^(3 + r_i + r_j).
    ASSERT_TRUE(v.added_mass);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            EXPECT_TRUE(is_close((*v.added_mass)(i, j),
                                 T[i] * T[j] * rho * std::pow(L, 3 + r[i] + r[j]),
                                 exact,
                                 0.0))
                << i << "," << j;
    EXPECT_TRUE(is_close((*v.added_mass)(0, 0), 8000.0, exact, 0.0));   // rho L^3
    EXPECT_TRUE(is_close((*v.added_mass)(0, 4), -16000.0, exact, 0.0)); // -rho L^4
    EXPECT_TRUE(is_close((*v.added_mass)(3, 3), 32000.0, exact, 0.0));  // rho L^5

    // Hydrostatics from the .out (no .hst): C34 and C45 change sign, C35 does not.
    ASSERT_TRUE(v.hydrostatic);
    EXPECT_TRUE(has_warning(warnings, "comes from the .out"));
    const double rg = rho * g;
    EXPECT_TRUE(is_close((*v.hydrostatic)(0, 0), 3.0 * rg * 4.0, exact, 0.0));    // L^2
    EXPECT_TRUE(is_close((*v.hydrostatic)(0, 1), -0.1 * rg * 8.0, exact, 0.0));   // C34, L^3
    EXPECT_TRUE(is_close((*v.hydrostatic)(0, 2), 0.2 * rg * 8.0, exact, 0.0));    // C35
    EXPECT_TRUE(is_close((*v.hydrostatic)(1, 0), -0.1 * rg * 8.0, exact, 0.0));   // C43
    EXPECT_TRUE(is_close((*v.hydrostatic)(1, 1), 0.5 * rg * 16.0, exact, 0.0));   // C44, L^4
    EXPECT_TRUE(is_close((*v.hydrostatic)(1, 2), -0.05 * rg * 16.0, exact, 0.0)); // C45
    EXPECT_TRUE(is_close((*v.hydrostatic)(2, 2), 0.6 * rg * 16.0, exact, 0.0));   // C55

    // Mass of the freely floating body (form 1): m = rho VOLZ = 10000 kg, CG (xb, yb, zg) =
    // (0.2, 0, -0.5) in WAMIT axes = (0.2, 0, +0.5) in hawser axes, I = m r^2 about the origin.
    ASSERT_TRUE(v.mass);
    const Mat6& M = *v.mass;
    EXPECT_DOUBLE_EQ(M(0, 0), 10000.0);
    EXPECT_DOUBLE_EQ(M(0, 4), 10000.0 * 0.5);  // m zG (hawser)
    EXPECT_DOUBLE_EQ(M(1, 3), -10000.0 * 0.5); // -m zG
    EXPECT_DOUBLE_EQ(M(1, 5), 10000.0 * 0.2);  // m xG
    EXPECT_DOUBLE_EQ(M(2, 4), -10000.0 * 0.2); // -m xG
    EXPECT_DOUBLE_EQ(M(3, 3), 10000.0 * 1.0);
    EXPECT_DOUBLE_EQ(M(4, 4), 10000.0 * 4.0);
    EXPECT_DOUBLE_EQ(M(5, 5), 10000.0 * 9.0);
    EXPECT_EQ(M, M.transpose());

    // Headings 0, 90, 180, 270 cover the circle: no symmetry; going-to = -beta.
    ASSERT_TRUE(v.motion);
    const auto& m = *v.motion;
    EXPECT_EQ(m.symmetry, vessel::Symmetry::none);
    EXPECT_EQ(m.water_depth, 150.0);
    ASSERT_EQ(m.directions.size(), 4u);
    EXPECT_EQ(m.directions[0], 0.0);                               // beta 0
    EXPECT_DOUBLE_EQ(m.directions[1], units::from_degrees(90.0));  // beta 270
    EXPECT_DOUBLE_EQ(m.directions[2], units::from_degrees(180.0)); // beta 180
    EXPECT_DOUBLE_EQ(m.directions[3], units::from_degrees(270.0)); // beta 90
    EXPECT_EQ(m.frequencies, (std::vector<double>{2.0 * pi / 8.0, 2.0 * pi / 4.0}));
    // RAO = xibar (1 + 0.5 i): surge and roll + 180 deg, the others unchanged; rotations / L.
    const std::array<double, 6> factor = {-1.0, 1.0, 1.0, -1.0, 1.0, 1.0};
    for (std::size_t d = 0; d < 4; ++d)
        for (std::size_t c = 0; c < 6; ++c)
            for (std::size_t f = 0; f < 2; ++f)
                expect_complex(
                    m.values[d][c][f], factor[c] * std::pow(L, -r[c]) * Complex(1.0, 0.5), exact);

    // Drift (.9, no .8): Re = 1 -> T_c rho g L^(1 + r_c): surge +, sway -, heave -, roll +,
    // pitch -, yaw -.
    ASSERT_TRUE(v.drift);
    EXPECT_TRUE(has_warning(warnings, "no .8 file"));
    for (std::size_t c = 0; c < 6; ++c)
        EXPECT_TRUE(is_close(v.drift->values[3][0](static_cast<Eigen::Index>(c)),
                             T[c] * rg * std::pow(L, 1 + r[c]),
                             exact,
                             0.0))
            << c;
    EXPECT_TRUE(is_close(v.drift->values[0][0](1), -rg * 2.0, exact, 0.0)); // sway, N/m^2
    EXPECT_TRUE(is_close(v.drift->values[0][0](5), -rg * 4.0, exact, 0.0)); // yaw, N m/m^2
}

TEST(WamitConventions, PortStarboardAndQuadrantSymmetryFromCoverage) {
    const auto dir = scratch_dir();
    {
        const auto set = make_synthetic(dir, {"0.0", "45.0", "90.0", "135.0", "180.0"});
        const auto v = read_wamit(set.out);
        ASSERT_TRUE(v.motion && v.drift);
        EXPECT_EQ(v.motion->symmetry, vessel::Symmetry::port_starboard);
        EXPECT_EQ(v.drift->symmetry, vessel::Symmetry::port_starboard);
        EXPECT_DOUBLE_EQ(v.motion->directions.front(), pi);      // beta 180
        EXPECT_DOUBLE_EQ(v.motion->directions.back(), 2.0 * pi); // beta 0
    }
    {
        const auto set = make_synthetic(dir, {"0.0", "30.0", "60.0", "90.0"});
        const auto v = read_wamit(set.out);
        ASSERT_TRUE(v.motion);
        EXPECT_EQ(v.motion->symmetry, vessel::Symmetry::quadrant);
        EXPECT_DOUBLE_EQ(v.motion->directions.front(), units::from_degrees(270.0));
        EXPECT_DOUBLE_EQ(v.motion->directions.back(), 2.0 * pi);
    }
    {
        const auto set = make_synthetic(dir, {"90.0", "135.0", "180.0"});
        const auto v = read_wamit(set.out);
        ASSERT_TRUE(v.motion);
        EXPECT_EQ(v.motion->symmetry, vessel::Symmetry::quadrant);
        EXPECT_DOUBLE_EQ(v.motion->directions.front(), pi);
        EXPECT_DOUBLE_EQ(v.motion->directions.back(), units::from_degrees(270.0));
    }
    {
        // Part of a half circle: no symmetry, and a warning about the gap.
        const auto set = make_synthetic(dir, {"0.0", "45.0", "90.0", "135.0"});
        std::vector<Diagnostic> warnings;
        const auto v = read_wamit(set.out, {}, &warnings);
        ASSERT_TRUE(v.motion);
        EXPECT_EQ(v.motion->symmetry, vessel::Symmetry::none);
        EXPECT_TRUE(has_warning(warnings, "gap of 225 deg"));
    }
}

TEST(WamitConventions, RepeatedHeadingMinus180And180) {
    const auto dir = scratch_dir();
    const auto set = make_synthetic(dir, {"-180.0", "-90.0", "0.0", "90.0", "180.0"});
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(set.out, {}, &warnings);
    ASSERT_TRUE(v.motion);
    EXPECT_EQ(v.motion->directions.size(), 4u);
    EXPECT_EQ(v.motion->symmetry, vessel::Symmetry::none);
    EXPECT_TRUE(has_warning(warnings, "heading 180 deg is the direction of heading -180 deg"));
}

TEST(WamitConventions, FrcFormTwoWithoutTitleGivesMassAndExternalMatrices) {
    // The layout of the IEA 15 MW second-order .frc: no title line, IOPTN(1-16) first, a comment
    // after each count. Form 2 wins over the form-1 data (radii of gyration) of the .out.
    const auto dir = scratch_dir();
    const auto set = make_synthetic(dir, {"0.0", "90.0", "180.0", "270.0"});
    std::string frc = " 1 1 1 1 0 0 0 0 1 0 0 1 0 0 0 0  IOPTN(1-16)\n 1025    RHO\n"
                      " 0    0    -2.32    XCG\n 1    IMASS\n";
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j)
            frc += i == j                                     ? " 2.01E+07"
                   : (i == 0 && j == 4) || (i == 4 && j == 0) ? " -4.66E+07"
                                                              : " 0.0";
        frc += "\n";
    }
    frc += " 0    IDAMP\n 1    ISTIF\n";
    for (int i = 0; i < 6; ++i)
        frc += i == 0 ? " 7.192e+04 0 0 0 0 0\n" : " 0 0 0 0 0 0\n";
    frc += " 0    NBETAH\n 0    NFIELD\n";
    write(dir / "box.frc", frc);
    write(dir / "box.3", synthetic_response({"0.0", "90.0", "180.0", "270.0"}));
    WamitOptions options;
    options.raos = WamitRaoSource::computed;
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(set.out, options, &warnings);
    ASSERT_TRUE(v.mass);
    // "-4.66E+07" at (1,5) in WAMIT axes (m zG, zG < 0 up) -> +4.66e7 in hawser axes.
    EXPECT_EQ((*v.mass)(0, 0), 2.01e7);
    EXPECT_EQ((*v.mass)(0, 4), 4.66e7);
    EXPECT_EQ((*v.mass)(3, 3), 2.01e7);
    EXPECT_TRUE(v.motion);
    bool named = false;
    for (const auto& d : v.descriptions)
        named = named || d.find("mass from " + (dir / "box.frc").string()) != std::string::npos;
    EXPECT_TRUE(named);
    // A malformed matrix row is an error of the .frc.
    write(dir / "box.frc", " 1 1 1 1 0 0 0 0 1\n 1025\n 0 0 0\n 1\n 1 2 3\n");
    try {
        (void)read_wamit(set.out);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.where().file.find("box.frc"), std::string::npos);
        EXPECT_EQ(e.where().line, 5u);
        EXPECT_NE(std::string(e.what()).find("row 1 of the matrix of IMASS"), std::string::npos);
    }
}

TEST(WamitConventions, HeaderLinesOfNumericFilesAreSkipped) {
    const auto dir = scratch_dir();
    copy_set(cylinder_out, dir, {".out", ".1", ".4", ".8", ".hst", ".mmx"});
    const std::string header =
        " WAMIT Numeric Output -- Filename  sima.1   23-Feb-2022  11:28:32\n";
    write(dir / "sima.1", header + slurp(dir / "sima.1"));
    write(dir / "sima.4", header + slurp(dir / "sima.4"));
    const auto with = read_wamit(dir / "sima.out");
    const auto without = read_wamit(cylinder_out);
    EXPECT_EQ(*with.added_mass, *without.added_mass);
    EXPECT_EQ(with.motion->values, without.motion->values);
}

TEST(WamitOptionsTest, DensityAndMassOverrideTheFiles) {
    WamitOptions options;
    options.density = 1000.0;
    Mat6 mass = Mat6::Identity() * 2000.0;
    options.mass = mass;
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(cylinder_out, options, &warnings);
    // 0.6733691 * 1000 = 673.3691 kg
    EXPECT_TRUE(is_close((*v.added_mass)(0, 0), 673.3691, exact, 0.0));
    EXPECT_EQ(*v.mass, mass);
    EXPECT_TRUE(has_warning(warnings, "replaces the .out's 1025 kg/m^3"));
    options.density = 0.0;
    EXPECT_TRUE(test::throws_input_error([&] { (void)read_wamit(cylinder_out, options); },
                                         "WamitOptions::density",
                                         "must be positive, found 0"));
}

// ------------------------------------------------------------------------------------------
// Missing files and errors

TEST(WamitErrors, MissingOutFile) {
    try {
        (void)read_wamit(data_dir / "nowhere" / "none.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.where().file.find("none.out"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
    }
}

TEST(WamitErrors, OnlyTheOutFileGivesWarningsAndEmptyData) {
    const auto dir = scratch_dir();
    copy_set(cylinder_out, dir, {".out"});
    std::vector<Diagnostic> warnings;
    const auto v = read_wamit(dir / "sima.out", {}, &warnings);
    EXPECT_FALSE(v.added_mass);
    EXPECT_FALSE(v.motion);
    EXPECT_FALSE(v.drift);
    EXPECT_FALSE(v.mass);
    ASSERT_TRUE(v.hydrostatic); // from the .out's C(3,3) lines
    // "C(3,3),C(3,4),C(3,5):   3.1365" -> 3.1365 * 10055.25 = 31538.291625 N/m
    EXPECT_TRUE(is_close((*v.hydrostatic)(0, 0), 31538.291625, exact, 0.0));
    EXPECT_TRUE(has_warning(warnings, "no .1 file"));
    EXPECT_TRUE(has_warning(warnings, "no .hst file"));
    EXPECT_TRUE(has_warning(warnings, "cannot compute the RAOs"));
    EXPECT_TRUE(has_warning(warnings, "no .8 nor .9 file"));
    for (const auto& w : warnings)
        EXPECT_NE(w.at.file.find("sima."), std::string::npos) << w.describe();
}

TEST(WamitErrors, GarbledNumberNamesFileLineColumnAndField) {
    const auto dir = scratch_dir();
    copy_set(cylinder_out, dir, {".out", ".1", ".4", ".8", ".hst", ".mmx"});
    std::string text = slurp(dir / "sima.1");
    // Line 5: "  0.100303E+01     3     3  1.662556E+00  8.740880E-03"; Abar starts in column 29.
    const auto at = text.find("1.662556E+00");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 12, "1.66x556E+00");
    write(dir / "sima.1", text);
    try {
        (void)read_wamit(dir / "sima.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.where().file.find("sima.1"), std::string::npos);
        EXPECT_EQ(e.where().line, 5u);
        EXPECT_EQ(e.where().column, 29u);
        EXPECT_EQ(std::string(e.what()), "field 'Abar' expects a number, found \"1.66x556E+00\"");
    }
}

TEST(WamitErrors, ShortLineAndBadPeriod) {
    const auto dir = scratch_dir();
    copy_set(cylinder_out, dir, {".out", ".1", ".4", ".8", ".hst", ".mmx"});
    const std::string one = slurp(dir / "sima.1");
    write(dir / "sima.1", one + "  0.500000E+01     1     1  1.0\n");
    try {
        (void)read_wamit(dir / "sima.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 31u);
        EXPECT_NE(std::string(e.what()).find("'Bbar' is missing"), std::string::npos);
    }
    write(dir / "sima.1", one);
    const std::string four = slurp(dir / "sima.4");
    write(dir / "sima.4", four + "  -0.200000E+01  0.000000E+00     1  1.0  0.0  1.0  0.0\n");
    try {
        (void)read_wamit(dir / "sima.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.where().file.find("sima.4"), std::string::npos);
        EXPECT_EQ(e.where().line, 19u);
        EXPECT_EQ(e.where().column, 3u);
        EXPECT_NE(std::string(e.what()).find("'PER' expects a wave period"), std::string::npos);
    }
}

TEST(WamitErrors, IncompleteGridIsAnError) {
    const auto dir = scratch_dir();
    copy_set(cylinder_out, dir, {".out", ".1", ".hst", ".mmx"});
    // The second period lacks heading 90.
    write(dir / "sima.4",
          "  0.800000E+01  0.000000E+00     1  1.0  0.0  1.0  0.0\n"
          "  0.800000E+01  0.900000E+02     1  1.0  0.0  1.0  0.0\n"
          "  0.400000E+01  0.000000E+00     1  1.0  0.0  1.0  0.0\n");
    try {
        (void)read_wamit(dir / "sima.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no rows for PER = 4 s, heading 90 deg"),
                  std::string::npos);
    }
}

TEST(WamitErrors, OutWithoutGravityAndGarbledOut) {
    const auto dir = scratch_dir();
    write(dir / "x.out", " Length scale:  1.0\n Water depth: infinite\n");
    try {
        (void)read_wamit(dir / "x.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no 'Gravity:' line"), std::string::npos);
        EXPECT_EQ(e.where().line, 3u);
    }
    write(dir / "x.out", " Gravity:     9.8x1000                Length scale:        1.00000\n");
    try {
        (void)read_wamit(dir / "x.out");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 1u);
        EXPECT_EQ(e.where().column, 15u);
        EXPECT_EQ(std::string(e.what()), "'Gravity:' expects a number, found \"9.8x1000\"");
    }
}

TEST(WamitErrors, OverflowInSiUnitsIsAnError) {
    // ULEN = 1e100: the roll added mass would be Abar rho L^5 = 1e503 kg m^2.
    const auto dir = scratch_dir();
    const auto set = make_synthetic(dir, {"0.0", "180.0"});
    std::string out = synthetic_out;
    const std::string scale = "Length scale:        2.00000";
    out.replace(out.find(scale), scale.size(), "Length scale:        1.0E+100");
    write(set.out, out);
    try {
        (void)read_wamit(set.out);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.where().file.find("box.1"), std::string::npos);
        EXPECT_EQ(std::string(e.what()),
                  "the added mass overflows in SI units (a value or ULEN too large)");
    }
}

TEST(WamitErrors, RequestedSourcesThatAreMissing) {
    const auto dir = scratch_dir();
    copy_set(cylinder_out, dir, {".out", ".1", ".hst"});
    WamitOptions options;
    options.raos = WamitRaoSource::rao_file;
    EXPECT_THROW((void)read_wamit(dir / "sima.out", options), InputError);
    options.raos = WamitRaoSource::computed; // no .3 and no mass
    try {
        (void)read_wamit(dir / "sima.out", options);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(".3 or .2"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("the mass"), std::string::npos);
    }
    options.raos = WamitRaoSource::automatic;
    options.drift = WamitDriftSource::momentum;
    EXPECT_THROW((void)read_wamit(dir / "sima.out", options), InputError);
}

} // namespace
} // namespace hawser::io
