// What a library caller (the Python module) uses beyond the command line: a case from the text
// of a case file, the case in another sea state, one line outside any case, and the spectra
// behind a motion's statistics.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"

namespace hawser::analysis {
namespace {

std::filesystem::path example_file(const char* file) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / file;
}

std::string text_of(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The trapezoid rule of `y` over `x`.
double trapezoid(const std::vector<double>& x, const std::vector<double>& y) {
    double area = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i)
        area += 0.5 * (x[i] - x[i - 1]) * (y[i] + y[i - 1]);
    return area;
}

TEST(LibraryCaller, CaseFromTextIsTheLoadedCase) {
    const Case loaded = Case::load(example_file("case.toml"));
    const Case from_text =
        Case::from_text(text_of(example_file("case.toml")), example_file("case.toml"));
    const auto a = equilibrium(loaded);
    const auto b = equilibrium(from_text);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a.equilibrium.solution.pose, b.equilibrium.solution.pose); // same inputs: bit for bit
}

TEST(LibraryCaller, AnotherSeaStateLeavesTheCaseAsItWas) {
    const Case c = Case::load(example_file("case.toml"));
    const Case calm = c.with_environment("WA NONE");
    EXPECT_FALSE(calm.sea_state().waves.has_value());
    EXPECT_TRUE(c.sea_state().waves.has_value());
    EXPECT_LT(equilibrium(calm).equilibrium.offset_distance,
              equilibrium(c).equilibrium.offset_distance);
}

TEST(LibraryCaller, ABadEnvironmentLineIsLocatedInTheLine) {
    const Case c = Case::load(example_file("case.toml"));
    try {
        (void)c.with_environment("WA JO 10 14 / 3.3 / / 180 0 WI X 30");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "environment");
        EXPECT_EQ(e.where().line, 1U);
        EXPECT_GT(e.where().column, 0U);
    }
}

TEST(LibraryCaller, OneLineOutsideAnyCaseIsTheCasesLine) {
    const Case c = Case::load(example_file("mooring.mim"));
    const auto& state = c.positioning().lines.front();
    SingleLineRequest request;
    request.ends = {
        state.solution.horizontal_distance, state.fairlead.z(), state.anchor_depth.value_or(0.0)};
    const LineAnswer a = solve_line(state.model, request);
    ASSERT_TRUE(a.ok()) << a.message;
    // Initialised at its fairlead tension, the line comes back to it at its own distance within
    // the closure tolerance (1e-10 of the length, a tension change far below 1 N).
    EXPECT_NEAR(a.solution.fairlead_tension, state.solution.fairlead_tension, 1.0);
    EXPECT_THROW((void)solve_line(line::LineModel{}, request), InputError);
}

TEST(LibraryCaller, MotionSpectraHoldTheVariances) {
    const Case c = Case::load(example_file("case.toml"));
    const auto r = motion(c);
    ASSERT_TRUE(r.ok()) << r.message;
    const MotionSpectra s = motion_spectra(r.motion);
    ASSERT_EQ(s.wf.size(), 6U);
    const double sigma = r.motion.components[0].wf->position.sigma;
    // The statistics integrate the same spectrum on the same grid: equal to round-off.
    EXPECT_NEAR(trapezoid(s.wf_omega, s.wf[0]), sigma * sigma, 1e-9 * sigma * sigma);
    ASSERT_EQ(s.lf_dofs.size(), 3U);
    ASSERT_EQ(s.lf_wave.size(), 3U);
    const double lf = r.motion.components[0].lf->sigma;
    EXPECT_NEAR(trapezoid(s.lf_omega, s.lf_wave[0]) + trapezoid(s.lf_omega, s.lf_wind[0]),
                lf * lf,
                1e-9 * lf * lf);
}

} // namespace
} // namespace hawser::analysis
