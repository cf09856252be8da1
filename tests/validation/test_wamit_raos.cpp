// WAMIT's own RAOs (.4) against the RAOs hawser solves from the same run's added mass and damping
// (.1), exciting force (.3), hydrostatics (.hst), mass and external matrices (.mmx or .frc): the
// equations of motion, WAMIT's non-dimensionalisation and the axis conventions must all be right
// for the two to agree (tests/validation/wamit/README.md gives the sources and the deviations).

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hawser/io/wamit.hpp"

#include "support/shared_data.hpp"

namespace hawser::io {
namespace {

namespace fs = std::filesystem;

const fs::path data_dir = fs::path(HAWSER_TEST_DATA_DIR) / "wamit";

/// Per component: the largest |H_solved - H_file| over all frequencies and directions, divided
/// by the largest |H_file| of that component (0 for a component that is zero throughout).
std::array<double, 6> deviations(const vessel::MotionTransferFunctions& file,
                                 const vessel::MotionTransferFunctions& solved) {
    std::array<double, 6> result{};
    EXPECT_EQ(file.frequencies, solved.frequencies);
    EXPECT_EQ(file.directions, solved.directions);
    for (std::size_t c = 0; c < 6; ++c) {
        double largest = 0.0, worst = 0.0;
        for (std::size_t d = 0; d < file.directions.size(); ++d) {
            for (std::size_t f = 0; f < file.frequencies.size(); ++f) {
                largest = std::max(largest, std::abs(file.values[d][c][f]));
                worst = std::max(worst, std::abs(file.values[d][c][f] - solved.values[d][c][f]));
            }
        }
        result[c] = largest > 0.0 ? worst / largest : worst;
    }
    return result;
}

std::array<double, 6> solved_against_file(const fs::path& out, WamitOptions options = {}) {
    const auto from_file = read_wamit(out);
    options.raos = WamitRaoSource::computed;
    const auto solved = read_wamit(out, options);
    EXPECT_TRUE(from_file.motion && solved.motion);
    if (!from_file.motion || !solved.motion) return {};
    return deviations(*from_file.motion, *solved.motion);
}

TEST(WamitRaos, CylinderSolvedMatchesFour) {
    // WAMIT 7.06, mass from sima.mmx. The inputs have 7 significant digits; measured deviations
    // 2e-6 (surge), 2.1e-5 (heave), 3.2e-6 (pitch) of the largest RAO; allowed 1e-4.
    const auto dev = solved_against_file(data_dir / "cylinder" / "sima.out");
    for (std::size_t c = 0; c < 6; ++c)
        EXPECT_LE(dev[c], 1e-4) << "component " << c + 1;
}

TEST(WamitRaos, SemisubSolvedMatchesFour) {
    // WAMIT 6.3, mass and the external roll matrix from semisub.frc (form 2). This WAMIT run's
    // RAOs are not exactly those of its printed coefficients (e.g. the heave RAO in long waves
    // implies C33 0.045 % above the .hst value, see README): measured deviations 1.0e-3 (surge)
    // to 1.05e-2 (yaw) of the largest RAO of each component; allowed 1.5e-2.
    const auto dev = solved_against_file(data_dir / "semisub" / "semisub.out");
    for (std::size_t c = 0; c < 6; ++c)
        EXPECT_LE(dev[c], 1.5e-2) << "component " << c + 1;
}

TEST(WamitRaos, SemisubExternalRollMatrixOfTheFrcIsItsDamping) {
    // semisub.frc gives 2e9 at (4,4) in its second matrix, which form 2 defines as the external
    // damping (IDAMP), not the stiffness (ISTIF). Without it, or with it read as a stiffness, the
    // roll RAOs move by a third of their largest value (measured 0.33 and 0.65).
    const fs::path out = data_dir / "semisub" / "semisub.out";
    WamitOptions no_damping;
    no_damping.external_damping = Mat6::Zero();
    EXPECT_GT(solved_against_file(out, no_damping)[3], 0.2);
    WamitOptions as_stiffness = no_damping;
    Mat6 k = Mat6::Zero();
    k(3, 3) = 2.0e9; // N m/rad; the roll axis is the same in both axis systems
    as_stiffness.external_stiffness = k;
    EXPECT_GT(solved_against_file(out, as_stiffness)[3], 0.2);
    // Given through the options as a damping [N m s/rad] it reproduces the .frc's result.
    WamitOptions as_damping;
    Mat6 b = Mat6::Zero();
    b(3, 3) = 2.0e9;
    as_damping.external_damping = b;
    EXPECT_EQ(solved_against_file(out, as_damping), solved_against_file(out));
}

TEST(WamitRaos, FpsoSolvedMatchesFour) {
    // The full MSS FPSO set (alternative form 1: the mass is rho VOLZ, the centre of gravity above
    // the centre of buoyancy at VCG, the radii of gyration about the origin's axes). Too large to
    // copy (2.5 MB): read from the shared data folder. Measured deviations 1.5e-3
    // (roll) to 4.0e-2 (yaw, in short waves where the yaw RAO is 1 % of its largest value);
    // allowed 5e-2.
    const fs::path out = test::shared_data("mss-fpso-wamit/fpso.out");
    HAWSER_REQUIRE_SHARED_DATA(out);
    const auto dev = solved_against_file(out);
    for (std::size_t c = 0; c < 6; ++c)
        EXPECT_LE(dev[c], 5e-2) << "component " << c + 1;
}

} // namespace
} // namespace hawser::io
