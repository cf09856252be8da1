// Numerical wave spectrum file (formats.md 5): the manual's example read to known SI values,
// exact write -> read round trip, and one InputError per rule with its field, line and column.

#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hawser/io/numerical_spectrum.hpp"

#include "support/close.hpp"

namespace hawser::io {
namespace {

using test::is_close;
constexpr double degree = std::numbers::pi / 180.0;
const std::filesystem::path example =
    std::filesystem::path(HAWSER_TEST_DATA_DIR) / "env" / "manual_example.spc";

std::string error_of(const std::string& text) {
    try {
        (void)read_numerical_spectrum(text, "s.spc");
    } catch (const InputError& e) {
        return e.describe();
    }
    return "no error";
}

TEST(NumericalSpectrumFile, ReadsTheManualsExample) {
    const env::NumericalSpectrum s = read_numerical_spectrum_file(example);
    EXPECT_EQ(s.file, example.string());
    ASSERT_EQ(s.directions.size(), 3U);
    EXPECT_EQ(s.directions[1], 140.0 * degree); // going-to degrees -> radians
    ASSERT_EQ(s.omega.size(), 11U);
    EXPECT_EQ(s.omega[3], 0.8796);
    EXPECT_EQ(s.density[1][3], 3.1247); // m^2 s/rad, no conversion
    // Between rows 4 and 5 the density is linear: halfway 140 deg is (3.1247 + 1.5364) / 2.
    const env::WaveSpectrum spectrum = s;
    const auto components = env::directional_components(spectrum, {.exponent = 2.0});
    ASSERT_EQ(components.size(), 3U);
    // Halfway between two table frequencies: rounding of the midpoint only.
    EXPECT_TRUE(is_close(
        env::density(components[1], 0.5 * (0.8796 + 1.0053)), 0.5 * (3.1247 + 1.5364), 1e-14, 0.0));
    EXPECT_EQ(env::density(components[1], 1.8), 0.0); // zero outside the table
}

TEST(NumericalSpectrumFile, WriteReadRoundTripIsExact) {
    env::NumericalSpectrum s = read_numerical_spectrum_file(example);
    s.directions[0] = 123.456789 * degree;
    s.density[2][5] = 1.0 / 3.0;
    const env::NumericalSpectrum again = read_numerical_spectrum(write_numerical_spectrum(s), "x");
    EXPECT_EQ(again.omega, s.omega);
    EXPECT_EQ(again.directions, s.directions);
    EXPECT_EQ(again.density, s.density);
}

TEST(NumericalSpectrumFile, LinesMayBeLongerThan80Columns) {
    std::string header = "0.", row1 = "0.5", row2 = "1.0";
    for (int k = 0; k < 30; ++k) {
        header += ' ';
        header += std::to_string(k * 10);
        row1 += " 0.0001";
        row2 += " 0.0002";
    }
    ASSERT_GT(header.size(), 80U);
    const auto s = read_numerical_spectrum(header + "\n" + row1 + "\n" + row2 + "\n", "wide.spc");
    EXPECT_EQ(s.directions.size(), 30U);
    EXPECT_EQ(s.density[29][1], 0.0002);
}

TEST(NumericalSpectrumFile, ErrorsNameTheFieldLineAndColumn) {
    EXPECT_EQ(error_of("' c\n0. 120 140\n0.5 1 2\n0.6 1\n"),
              "s.spc:4:6: error: field 'density 2' (numerical spectrum, frequency row 2) is "
              "missing (a number is required)");
    EXPECT_EQ(error_of("0. 120 140\n0.5 1 2\n0.6 1 2 3\n"),
              "s.spc:3:9: error: field 'density 3' (numerical spectrum, frequency row 2) is one "
              "item too many: the direction row has 2 directions");
    EXPECT_EQ(error_of("0. 120 140\n0.5 1 2\n0.5 1 2\n"),
              "s.spc:3:1: error: field 'frequency' (numerical spectrum, frequency row 2) must be "
              "larger than the previous row's 0.5 rad/s, found 0.5");
    EXPECT_EQ(error_of("0. 120 140\n0.5 1 2\n0.6 1 -2\n"),
              "s.spc:3:7: error: field 'density 2' (numerical spectrum, frequency row 2) must be "
              ">= 0, found -2");
    EXPECT_EQ(error_of("0. 120 120\n0.5 1 2\n0.6 1 2\n"),
              "s.spc:1:8: error: field 'direction 2' (numerical spectrum, direction row) repeats "
              "direction 1 (120 deg)");
    EXPECT_EQ(error_of("0. 120 1x0\n"),
              "s.spc:1:8: error: field 'direction 2' (numerical spectrum, direction row) expects "
              "a number, found \"1x0\"");
    EXPECT_EQ(error_of("0. 120\n0.5 1\n"),
              "s.spc:2: error: numerical spectrum: 1 frequency rows, at least 2 are required");
    EXPECT_EQ(error_of("' only comments\n"),
              "s.spc:1: error: numerical spectrum: the file has no direction row");
    EXPECT_THROW((void)read_numerical_spectrum_file("/nonexistent/x.spc"), InputError);
}

} // namespace
} // namespace hawser::io
