// A case with finite-element lines in a current profile (examples/semi-400m-fem): the lines are
// placed and solved by the FEM, the case's current and water density reach them, the
// equilibrium, line data and profile use them, and the answers do not depend on the thread.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/line_dynamics.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/report/tension_report.hpp"

namespace hawser::analysis {
namespace {

std::filesystem::path fem_case_path() {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m-fem" / "case.toml";
}

const Case& fem_case() {
    static const Case c = Case::load(fem_case_path());
    return c;
}

/// The example's case file with `from` replaced by `to` (which must be there).
Case fem_case_edited(const std::string& from, const std::string& to) {
    std::ifstream in(fem_case_path());
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return Case::from_text(s, fem_case_path());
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

TEST(FemCase, TheLineDynamicsSolveTheLineInTheCasesCurrentAndWater) {
    LineDynamicsRequest request;
    request.line = 1;
    request.amplitude = 2.0;
    request.period = 10.0;
    const LineDynamicsAnswer current = line_dynamics(fem_case(), request);
    ASSERT_TRUE(current.ok()) << current.message;
    // The profile crosses the line's plane: the static shape leaves it (a line in still water
    // lies in it to rounding).
    double sideways = 0.0;
    for (const auto& n : current.nodes)
        sideways = std::max(sideways, std::abs(n.position.y()));
    EXPECT_GT(sideways, 1.0);
    // The placed line's own solution: INILIN 1 at 1250 kN (1e-9 of the tension).
    EXPECT_NEAR(current.mean_fairlead_tension, 1.25e6, 1e-3);

    // Still water: the same line, another shape and drag, another answer (the current's mean
    // velocity enters the linearised drag: 0.4 % apart, where rounding is some 1e-9).
    const std::string profile = "CU 1.0 180 3 0 1.0 180 150 0.7 160 400 0.3 140";
    const std::string still = "CU 1.0 180 0";
    const LineDynamicsAnswer calm = line_dynamics(fem_case_edited(profile, still), request);
    ASSERT_TRUE(calm.ok()) << calm.message;
    for (const auto& n : calm.nodes)
        EXPECT_EQ(n.position.y(), 0.0); // no force across the plane: exactly in it
    EXPECT_GT(std::abs(calm.fairlead_tension_amplitude - current.fairlead_tension_amplitude),
              1e-3 * current.fairlead_tension_amplitude);

    // The case's water density: the drag, and so the damped tension, changes with it (20 %
    // denser water moves the amplitude by well over 0.1 %).
    const LineDynamicsAnswer dense =
        line_dynamics(fem_case_edited("water_density = 1025.0", "water_density = 1230.0")
                          .with_environment("WA JO 10 14 / 3.3 / / 180 0 WI I 30 10 180 " + still),
                      request);
    ASSERT_TRUE(dense.ok()) << dense.message;
    EXPECT_GT(std::abs(dense.fairlead_tension_amplitude - calm.fairlead_tension_amplitude),
              1e-3 * calm.fairlead_tension_amplitude);
}

TEST(FemCase, TheTensionTableByTheFiniteElementModelHasEveryFemLinesValues) {
    TensionRequest request;
    request.tension = fem_case().file().tension_options;
    request.tension->method = tension::TensionMethod::fem;
    const TensionAnalysis r = tension(fem_case(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    for (const auto& t : r.tension.lines) {
        if (!is_fem(t.line)) continue;
        ASSERT_TRUE(t.ok()) << t.message;
        EXPECT_FALSE(t.not_applicable) << t.line;
        ASSERT_TRUE(t.fem_max && t.fem_min && t.dynamic_max) << t.line;
        for (const tension::TensionRow* row : {&t.max, &t.anchor.max}) {
            EXPECT_TRUE(std::isfinite(row->wf_sdev) && row->wf_sdev > 0.0) << t.line;
            EXPECT_TRUE(std::isfinite(row->wf_extreme) && row->wf_extreme > 0.0) << t.line;
            EXPECT_TRUE(std::isfinite(row->total) && row->total > 0.0) << t.line;
        }
        for (const auto& s : t.segments)
            EXPECT_TRUE(std::isfinite(s.max.wf_sdev) && s.max.wf_sdev > 0.0)
                << t.line << " segment " << s.segment;
        ASSERT_TRUE(t.safety_factor.has_value());
        EXPECT_GT(*t.safety_factor, 1.0) << t.line;
    }
    const std::string table = report::tension_report(r.tension);
    EXPECT_NE(table.find("finite element model"), std::string::npos) << table;
    EXPECT_EQ(table.find("nan"), std::string::npos) << table;
}

} // namespace
} // namespace hawser::analysis
