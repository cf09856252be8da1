// A case with finite-element lines in a current profile (examples/semi-400m-fem): the lines are
// placed and solved by the FEM, the case's current and water density reach them, the
// equilibrium, line data and profile use them, and the answers do not depend on the thread.

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/statics.hpp"

namespace hawser::analysis {
namespace {

const Case& fem_case() {
    static const Case c = Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                     "semi-400m-fem" / "case.toml");
    return c;
}

bool is_fem(int line) {
    return line == 1 || line == 2 || line == 3 || line == 5; // characteristic 1
}

TEST(FemCase, TheFiniteElementLinesArePlacedInTheCasesCurrent) {
    const Case& c = fem_case();
    ASSERT_TRUE(c.has_positioning());
    const auto options = line_solve_options(c);
    ASSERT_NE(options.current, nullptr);
    EXPECT_EQ(options.fem.water_density, c.file().constants.water_density);
    for (const auto& l : c.positioning().lines) {
        EXPECT_EQ(l.finite_element, is_fem(l.number)) << l.number;
        if (!l.finite_element) continue;
        ASSERT_NE(l.fem, nullptr) << l.number;
        EXPECT_EQ(l.solution.method, line::LineMethod::finite_element);
        // INILIN 1 at 1250 kN by the tension-given problem (1e-9 of the tension).
        if (l.number != 5) {
            EXPECT_NEAR(l.solution.fairlead_tension, 1.25e6, 1e-3);
        }
        // The profile's current crosses the lines' planes: a force across each.
        EXPECT_GT(std::abs(l.solution.fairlead_transverse), 1.0e3) << l.number;
    }
}

TEST(FemCase, TheEquilibriumAndTheLineDataUseTheFiniteElementLines) {
    const Case& c = fem_case();
    const EquilibriumAnalysis e = equilibrium(c);
    ASSERT_TRUE(e.ok()) << e.message;
    for (const auto& l : e.equilibrium.forces.mooring.lines) {
        EXPECT_EQ(l.solution.method == line::LineMethod::finite_element, is_fem(l.number));
        EXPECT_EQ(l.fem != nullptr, is_fem(l.number));
    }
    LineRequest request;
    request.line = 1;
    request.profile = true;
    const LineDataAnalysis data = line_data(c, request);
    ASSERT_TRUE(data.ok()) << data.message;
    const auto& answer = data.lines.front();
    EXPECT_EQ(answer.solution.method, line::LineMethod::finite_element);
    // One profile point per node: 35 + 38 + 8 bars.
    EXPECT_EQ(answer.profile.size(), 82u);
    // The same equilibrium from two threads at once (the Case is shared; each equilibrium owns
    // its warm starts).
    std::vector<Vec6> poses(2);
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < poses.size(); ++k)
        threads.emplace_back([&, k] { poses[k] = equilibrium(c).equilibrium.solution.pose; });
    for (auto& t : threads)
        t.join();
    for (const auto& p : poses)
        EXPECT_EQ(p, e.equilibrium.solution.pose); // the same arithmetic: identical
}

} // namespace
} // namespace hawser::analysis
