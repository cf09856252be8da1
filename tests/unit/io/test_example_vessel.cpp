// The vessel of examples/semi-400m (scripts/make_example_vessel.sh): it reads with the blocks
// it is meant to have, and it is exactly the conversion of the shared MSS WAMIT set merged with
// the estimated coefficients (needs the shared data set: skipped without it, a failure in CI).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/io/mossi.hpp"
#include "hawser/io/vessel_file.hpp"
#include "hawser/io/vessel_merge.hpp"

#include "support/shared_data.hpp"

namespace hawser::io {
namespace {

namespace fs = std::filesystem;

const fs::path example_dir = fs::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m";
const fs::path shared_semisub = test::shared_data("mss-semisub-wamit/semisub.out");

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The lines of `text` that are not comment lines (first character an apostrophe).
std::string data_lines(const std::string& text) {
    std::istringstream in(text);
    std::string line, kept;
    while (std::getline(in, line))
        if (line.empty() || line.front() != '\'') kept += line + '\n';
    return kept;
}

TEST(ExampleVessel, ReadsWithEveryBlockItIsMeantToHave) {
    std::vector<Diagnostic> warnings;
    const auto v = read_vessel_file(example_dir / "vessel.mos", {}, &warnings);
    const std::vector<VesselBlock> expected{VesselBlock::mass,
                                            VesselBlock::added_mass,
                                            VesselBlock::hydrostatic,
                                            VesselBlock::current_quadratic,
                                            VesselBlock::damping_linear,
                                            VesselBlock::wind,
                                            VesselBlock::motion,
                                            VesselBlock::drift};
    EXPECT_EQ(vessel_blocks(v), expected);
    EXPECT_TRUE(warnings.empty()) << warnings.front().describe();
    // semisub.frc: 51 979 800 kg (= rho * 50 709 m^3).
    EXPECT_EQ((*v.mass)(0, 0), 51979800.0);
    // semisub.frc's external roll damping, heave and pitch damping (6-DOF form), and the
    // columns' drag as yaw damping (scripts/make_example_coefficients.py, D-208); none in
    // surge and sway, which the current and the wave drift damp.
    EXPECT_EQ(v.damping.linear(3, 3), 2.0e9);
    EXPECT_EQ(v.damping.linear(5, 5), 4.2375e8);
    EXPECT_EQ(v.damping.linear.row(5).norm(), 4.2375e8) << "yaw damping couples nothing";
    EXPECT_TRUE(v.damping.six_dof);
    for (const int i : {0, 1})
        EXPECT_EQ(v.damping.linear.row(i).norm(), 0.0);
    EXPECT_EQ(v.current_quadratic.symmetry, vessel::Symmetry::port_starboard);
    EXPECT_EQ(v.wind.symmetry, vessel::Symmetry::port_starboard);
    EXPECT_EQ(v.drift->symmetry, vessel::Symmetry::port_starboard);
}

TEST(ExampleVessel, CoefficientsKeepTheirConventions) {
    const auto v = read_vessel_file(example_dir / "vessel.mos");
    const auto at = [](const vessel::DirectionalCoefficients& c, double degrees) {
        for (std::size_t i = 0; i < c.directions.size(); ++i)
            if (std::abs(c.directions[i] - degrees * std::numbers::pi / 180.0) < 1e-12)
                return c.values[i];
        ADD_FAILURE() << "no direction " << degrees;
        return Vec6(Vec6::Zero());
    };
    // Current going to starboard (23110 "90.0 0.0000E+00 1.3887E+06 0.0000E+00") pushes the
    // vessel to starboard.
    EXPECT_EQ(at(v.current_quadratic, 90.0)(1), 1.3887e6);
    // Wind coming from ahead (24101 "0.0 -1.9599E+03 ...") goes to 180 deg and pushes aft.
    EXPECT_EQ(at(v.wind, 180.0)(0), -1.9599e3);
    // Wind from 90 deg (starboard) goes to 270 deg: to port, bow to port (superstructure forward).
    EXPECT_EQ(at(v.wind, 270.0)(1), -1.6999e3);
    EXPECT_EQ(at(v.wind, 270.0)(5), -7.8001e3);
}

TEST(ExampleVessel, IsTheConversionOfTheSharedDataSetAndTheCoefficients) {
    HAWSER_REQUIRE_SHARED_DATA(shared_semisub);
    const auto wamit = read_vessel_file(shared_semisub);
    const auto coefficients = read_vessel_file(example_dir / "coefficients.mos");
    const std::string rebuilt = write_mossi_file(merge_vessel(wamit, coefficients));
    // Comment lines carry paths (relative in the committed file); the data must be identical.
    EXPECT_EQ(data_lines(rebuilt), data_lines(slurp(example_dir / "vessel.mos")))
        << "regenerate with scripts/make_example_vessel.sh";
}

} // namespace
} // namespace hawser::io
