// Vessel files of every format (io/vessel_file.hpp): the extension chooses the reader (any case),
// an unknown extension is an InputError naming the file and the accepted extensions, the
// constants reach the reader that uses them, the readers' warnings come through, and a WAMIT set
// read, written as MOSSI and read again keeps its data.

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/io/case_file.hpp"
#include "hawser/io/mossi.hpp"
#include "hawser/io/sesam.hpp"
#include "hawser/io/vessel_file.hpp"
#include "hawser/io/wamit.hpp"
#include "hawser/vessel/wave_number.hpp"

#include "support/close.hpp"

namespace hawser::io {
namespace {

namespace fs = std::filesystem;
using test::is_close;

const fs::path data_dir = fs::path(HAWSER_TEST_DATA_DIR);
const fs::path mossi_file = data_dir / "mossi" / "semi_3dof.mos";
const fs::path wamit_out = data_dir / "wamit" / "semisub" / "semisub.out";
const fs::path sesam_file = data_dir / "sesam" / "units_m_kg.SIF";

/// A fresh directory for the files of one test.
fs::path scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(::testing::TempDir()) /
                   (std::string("vessel_file_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

bool has_warning(const std::vector<Diagnostic>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(), [&](const Diagnostic& w) {
        return w.message.find(text) != std::string::npos;
    });
}

// Dispatch --------------------------------------------------------------------------------------

TEST(VesselFormat, ByExtensionInAnyCase) {
    EXPECT_EQ(vessel_format("a/semi.mos"), VesselFormat::mossi);
    EXPECT_EQ(vessel_format("SEMI.MOS"), VesselFormat::mossi);
    EXPECT_EQ(vessel_format("run/semisub.out"), VesselFormat::wamit);
    EXPECT_EQ(vessel_format("SEMISUB.Out"), VesselFormat::wamit);
    EXPECT_EQ(vessel_format("WADAM1.SIF"), VesselFormat::sesam);
    EXPECT_EQ(vessel_format("wadam1.sif"), VesselFormat::sesam);
    EXPECT_EQ(vessel_format("WADAM1.SIN"), VesselFormat::sesam);
    EXPECT_EQ(vessel_format("wadam1.siu"), VesselFormat::sesam);
    EXPECT_EQ(vessel_format("semisub.1"), std::nullopt);
    EXPECT_EQ(vessel_format("mos"), std::nullopt);
    EXPECT_EQ(vessel_format("vessel.mos.bak"), std::nullopt);
}

TEST(VesselFile, MossiByItsExtension) {
    std::vector<Diagnostic> warnings;
    const auto v = read_vessel_file(mossi_file, {}, &warnings);
    const auto direct = read_mossi_file(mossi_file);
    ASSERT_TRUE(v.mass);
    EXPECT_EQ(*v.mass, *direct.mass);
    EXPECT_EQ(v.current_quadratic.values, direct.current_quadratic.values);
    EXPECT_EQ(v.at.file, mossi_file.string());
}

TEST(VesselFile, UpperCaseExtensionIsTheSameFormat) {
    const auto dir = scratch_dir();
    fs::copy_file(mossi_file, dir / "SEMI.MOS");
    const auto v = read_vessel_file(dir / "SEMI.MOS");
    ASSERT_TRUE(v.mass);
    EXPECT_EQ(*v.mass, *read_mossi_file(mossi_file).mass);
}

TEST(VesselFile, WamitByItsOutFileWithTheReadersWarnings) {
    std::vector<Diagnostic> warnings;
    const auto v = read_vessel_file(wamit_out, {}, &warnings);
    ASSERT_TRUE(v.mass);
    // semisub.frc (form 2), row 1: "51979800.00 ..." (kg, no conversion).
    EXPECT_EQ((*v.mass)(0, 0), 51979800.0);
    EXPECT_TRUE(v.motion);
    // tests/data/wamit/semisub has neither .8 nor .9: the WAMIT reader says so.
    EXPECT_TRUE(has_warning(warnings, "no .8 nor .9 file")) << warnings.size();
}

TEST(VesselFile, SesamByItsExtensionInLowerCase) {
    const auto dir = scratch_dir();
    fs::copy_file(sesam_file, dir / "units_m_kg.sif");
    const auto v = read_vessel_file(dir / "units_m_kg.sif");
    const auto direct = read_sesam_file(sesam_file);
    ASSERT_TRUE(v.mass);
    EXPECT_EQ(*v.mass, *direct.mass);
}

TEST(VesselFile, BinarySesamIsRefusedByTheSesamReader) {
    const auto path = scratch_dir() / "G1.SIN";
    std::ofstream(path, std::ios::binary) << '\x01';
    try {
        (void)read_vessel_file(path);
        FAIL() << "no error for a binary SESAM file";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "binary SESAM files not supported, convert to SIF");
    }
}

TEST(VesselFile, UnknownExtensionNamesTheFileAndTheAcceptedOnes) {
    const fs::path path = data_dir / "mossi" / "README.md";
    try {
        (void)read_vessel_file(path);
        FAIL() << "no error for " << path;
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, path.string());
        const std::string message = e.what();
        for (const char* ext : {".mos (MOSSI)", ".out (WAMIT)", ".sif (SESAM)"})
            EXPECT_NE(message.find(ext), std::string::npos) << message;
        EXPECT_NE(e.describe().find("README.md"), std::string::npos) << e.describe();
    }
}

TEST(VesselFile, MissingFileOfAKnownFormatIsTheReadersError) {
    EXPECT_THROW((void)read_vessel_file(data_dir / "mossi" / "no-such-file.mos"), InputError);
}

// Options ---------------------------------------------------------------------------------------

TEST(VesselFileOptions, GravityReachesTheMossiReader) {
    // semi_3dof.mos 32401 "0.3 -35." is roll per unit wave slope at 0.2 rad/s, WDEPTH 300 m:
    // in the model it is 0.3 k(0.2 rad/s, 300 m, g), so it follows g through the wave number.
    VesselFileOptions options;
    options.gravity = 9.80665;
    options.mossi.gravity = 1.0; // overwritten by options.gravity
    const auto v = read_vessel_file(mossi_file, options);
    ASSERT_TRUE(v.motion);
    const double k = vessel::wave_number(0.2, 300.0, 9.80665);
    // The file's coming-from 0, 90, 180 deg are going-to 180, 270, 0 deg, sorted 0, 180, 270:
    // coming-from 90 deg is the third direction.
    ASSERT_EQ(v.motion->directions.size(), 3u);
    // 1e-14: one conversion from degrees.
    EXPECT_TRUE(is_close(v.motion->directions[2], 1.5 * std::numbers::pi, 0.0, 1e-14));
    // 1e-12: one multiplication by k and a polar-to-complex conversion of file values; k with
    // g = 9.81 would be 3.4e-4 larger.
    EXPECT_TRUE(is_close(std::abs(v.motion->values[2][3][0]), 0.3 * k, 1e-12, 0.0));
}

TEST(VesselFileOptions, WaterDensityReachesTheWamitReader) {
    VesselFileOptions options;
    options.water_density = 1000.0;
    options.wamit.density = 1.0; // overwritten by options.water_density
    std::vector<Diagnostic> warnings;
    const auto fresh = read_vessel_file(wamit_out, options, &warnings);
    const auto sea = read_vessel_file(wamit_out); // the .out's 1025 kg/m^3
    ASSERT_TRUE(fresh.added_mass && sea.added_mass);
    // A = Abar rho L^3: the ratio is the density ratio; 1e-14 covers one product per value.
    EXPECT_TRUE(
        is_close((*fresh.added_mass)(0, 0), (*sea.added_mass)(0, 0) * 1000.0 / 1025.0, 1e-14, 0.0));
    EXPECT_TRUE(has_warning(warnings, "1000")) << "no warning about the overriding density";
}

TEST(VesselFileOptions, FromTheCaseFile) {
    const auto c = read_case_text("mooring = \"m.mim\"\ndof = 6\n[constants]\n"
                                  "gravity = 9.80665\nwater_density = 1020.0\n",
                                  "case.toml");
    const auto options = vessel_file_options(c);
    EXPECT_EQ(options.gravity, 9.80665);
    EXPECT_EQ(options.water_density, 1020.0);
    EXPECT_TRUE(options.mossi.dof.six());
    const auto three = vessel_file_options(read_case_text("mooring = \"m.mim\"\n", "case.toml"));
    EXPECT_FALSE(three.mossi.dof.six());
}

// Round trip ------------------------------------------------------------------------------------

TEST(VesselFileRoundTrip, WamitWrittenAsMossiReadsBack) {
    const auto wamit = read_vessel_file(wamit_out);
    const std::string first = write_mossi_file(wamit);
    const auto back = read_mossi_text(first, "semisub.mos");
    // Mass, added mass and hydrostatics are written with the digits that read back exactly.
    EXPECT_EQ(*back.mass, *wamit.mass);
    EXPECT_EQ(*back.added_mass, *wamit.added_mass);
    EXPECT_EQ(*back.hydrostatic, *wamit.hydrostatic);
    EXPECT_EQ(back.mass_six_dof, wamit.mass_six_dof);
    ASSERT_TRUE(back.motion);
    const auto& a = *wamit.motion;
    const auto& b = *back.motion;
    ASSERT_EQ(a.frequencies.size(), b.frequencies.size());
    ASSERT_EQ(a.directions.size(), b.directions.size());
    EXPECT_EQ(a.symmetry, b.symmetry);
    // Frequencies: five to a line fit 80 columns with 13 significant digits.
    for (std::size_t f = 0; f < a.frequencies.size(); ++f)
        EXPECT_TRUE(is_close(b.frequencies[f], a.frequencies[f], 1e-12, 0.0));
    // Directions: the same set, laid out differently (WAMIT keeps the half circle contiguous,
    // [pi, 2 pi]; the MOSSI reader sorts in [0, 2 pi)). Matched modulo 2 pi to 1e-12 rad (a
    // degree conversion and a turn by pi).
    const auto matching = [&](double angle) {
        for (std::size_t e = 0; e < b.directions.size(); ++e) {
            const double turns = (b.directions[e] - angle) / (2.0 * std::numbers::pi);
            if (std::abs(turns - std::round(turns)) * 2.0 * std::numbers::pi <= 1e-12) return e;
        }
        ADD_FAILURE() << "direction " << angle << " not read back";
        return std::size_t{0};
    };
    // RAOs: amplitude and phase to 17 digits, rotations through k(omega) with the 13-digit
    // frequency (k ~ omega^2): within 1e-11 of the component's largest value.
    for (std::size_t d = 0; d < a.values.size(); ++d) {
        const std::size_t e = matching(a.directions[d]);
        for (std::size_t c = 0; c < a.values[d].size(); ++c) {
            double scale = 0.0;
            for (const auto& h : a.values[d][c])
                scale = std::max(scale, std::abs(h));
            for (std::size_t f = 0; f < a.values[d][c].size(); ++f)
                EXPECT_LE(std::abs(b.values[e][c][f] - a.values[d][c][f]), 1e-11 * scale)
                    << "direction " << d << " component " << c << " frequency " << f;
        }
    }
    // From the second writing on, the text is a fixed point.
    const std::string second = write_mossi_file(back);
    const std::string third = write_mossi_file(read_mossi_text(second, "semisub.mos"));
    EXPECT_EQ(second, third);
}

} // namespace
} // namespace hawser::io
