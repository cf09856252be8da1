// The tension optimisation of a case (analysis/optimise.hpp) on the shipped example: the largest
// tension does not grow, the winched system rests where it was optimised with the optimum
// tensions, and the problems the method cannot take are refused with their reason.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hawser/analysis/optimise.hpp"
#include "hawser/analysis/statics.hpp"

namespace hawser::analysis {
namespace {

std::filesystem::path example(const char* file) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / file;
}

const Case& example_case() {
    static const Case c = Case::load(example("case.toml"));
    return c;
}

/// The example with every line's winch operable (lines 10-12 have IWIRUN = 0 in the file), in a
/// folder of its own.
const Case& all_winches_case() {
    static const Case c = [] {
        // One folder per process: ctest runs the tests of this file in parallel processes.
        const auto dir = std::filesystem::temp_directory_path() /
                         ("hawser-optimise-all-winches-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        for (const char* f : {"case.toml", "vessel.mos", "coefficients.mos"})
            std::filesystem::copy_file(
                example(f), dir / f, std::filesystem::copy_options::overwrite_existing);
        std::ifstream in(example("mooring.mim"));
        std::stringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        for (const char* line : {"10 4 1 0", "11 4 2 0", "12 4 3 0"}) {
            const auto at = s.find(line);
            EXPECT_NE(at, std::string::npos) << line;
            if (at != std::string::npos) s[at + 7] = '1';
        }
        std::ofstream(dir / "mooring.mim") << s;
        Case loaded = Case::load(dir / "case.toml"); // reads every file at once
        std::filesystem::remove_all(dir);
        return loaded;
    }();
    return c;
}

TEST(Optimise, ExampleMinimaxDoesNotRaiseTheLargestTension) {
    const OptimiseAnalysis r = optimise(example_case());
    ASSERT_TRUE(r.ok()) << r.message;
    // The start is an equilibrium, so the present tensions are feasible: the optimum cannot be
    // larger (1e-6 relative: the SLP's LP tolerance on the scaled problem, with margin).
    EXPECT_LE(r.largest_after, r.largest_before * (1.0 + 1e-6));
    ASSERT_EQ(r.lines.size(), 12U);
    EXPECT_FALSE(r.lines[11].free); // IWIRUN = 0
}

TEST(Optimise, AllWinchesLowerTheLargestTensionAndTheSystemRestsThere) {
    const OptimiseAnalysis r = optimise(all_winches_case());
    ASSERT_TRUE(r.ok()) << r.message;
    // With every line free the storm's most loaded line (12) can shed load to its neighbours.
    EXPECT_LT(r.largest_after, 0.98 * r.largest_before);
    // The winched lines give the optimum at the position, so the position is an equilibrium:
    // the new equilibrium is where the optimisation was (the equilibrium solver's tolerance on
    // a system of ~1e5 N/m stiffness: 1 cm) and the final tensions are the optimum ones (0.1 %:
    // the winch refinement is 1e-7, the rest is the equilibrium's small shift times stiffness).
    EXPECT_LT(r.equilibrium_shift, 0.01);
    for (const auto& l : r.lines) {
        if (!l.intact) continue;
        EXPECT_NEAR(l.final_horizontal, l.optimum, 1e-3 * l.optimum) << "line " << l.number;
        EXPECT_GE(l.optimum, l.lower * (1.0 - 1e-9)) << l.number;
    }
    EXPECT_NEAR(r.largest_final, r.largest_after, 1e-3 * r.largest_after);
}

TEST(Optimise, DynamicOffsetLowersTheLargestTensionAtTheOffset) {
    OptimiseRequest q;
    q.offset = Vec2(10.0, 0.0);
    const OptimiseAnalysis r = optimise(all_winches_case(), q);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE(r.largest_after, r.largest_before * (1.0 + 1e-6)); // as above
    ASSERT_TRUE(r.minimax);
    // The offset 10 m north (global) with the heading 20 deg: line 5 (ALFA 135 deg, its anchor
    // 155 deg from north) is stretched by about 9 m and line 11 (ALFA 315 deg, 335 deg) slackened
    // as much; at a line stiffness of some tens of kN/m its tension at the offset differs from
    // the static one by far more than 0.1 %.
    ASSERT_EQ(r.lines.size(), 12U);
    const OptimisedLineRow& south = r.lines[4];
    const OptimisedLineRow& north = r.lines[10];
    ASSERT_EQ(south.number, 5);
    ASSERT_EQ(north.number, 11);
    EXPECT_GT(south.offset_optimum, south.optimum * (1.0 + 1e-3));
    EXPECT_GT(south.offset_initial, south.initial * (1.0 + 1e-3));
    EXPECT_LT(north.offset_optimum, north.optimum * (1.0 - 1e-3));
    EXPECT_LT(north.offset_initial, north.initial * (1.0 - 1e-3));
}

TEST(Optimise, LeastSquaresKeepsTheResultant) {
    OptimiseRequest q;
    q.method = OptimiseMethod::least_squares;
    const OptimiseAnalysis r = optimise(all_winches_case(), q);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.least_squares);
    EXPECT_LE(r.least_squares->objective_after, r.least_squares->objective_before);
    // The resultant kept and the start an equilibrium: the system stays put (1 cm as above).
    EXPECT_LT(r.equilibrium_shift, 0.01);
    EXPECT_FALSE(r.thrusters.empty()); // the example's manual thrusters take part
}

TEST(Optimise, TheOptimisedSystemReproducesTheWinchedEquilibrium) {
    // The mooring file of the accepted optimum (lines winched, manual thrusters set, the vessel
    // at rest): a case built on it rests where the winched system came to rest, with its final
    // tensions. Least squares winches every line and moves both manual thrusters.
    OptimiseRequest q;
    q.method = OptimiseMethod::least_squares;
    const OptimiseAnalysis r = optimise(all_winches_case(), q);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.optimised_system);
    ASSERT_TRUE(r.equilibrium);
    const Case accepted = all_winches_case().with_mooring(*r.optimised_system);
    const EquilibriumAnalysis e = equilibrium(accepted);
    ASSERT_TRUE(e.ok()) << e.message;
    // The same equilibrium (1 cm, 1e-4 rad: the solver's tolerance on a ~1e5 N/m system) ...
    const Vec6& before = r.equilibrium->solution.pose;
    const Vec6& after = e.equilibrium.solution.pose;
    EXPECT_LT((after.head<2>() - before.head<2>()).norm(), 0.01);
    EXPECT_NEAR(after[5], before[5], 1e-4);
    // ... and the same fairlead tensions (0.1 %: that shift times the line stiffness).
    const auto& lines = e.equilibrium.forces.mooring.lines;
    ASSERT_EQ(lines.size(), r.lines.size());
    int winched = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        EXPECT_NEAR(lines[i].solution.fairlead_tension,
                    r.lines[i].final_tension,
                    1e-3 * r.lines[i].final_tension)
            << "line " << r.lines[i].number;
        const auto* data = r.optimised_system->find_line(r.lines[i].number);
        ASSERT_NE(data, nullptr);
        EXPECT_DOUBLE_EQ(data->winch_run, r.lines[i].winch_run);
        if (r.lines[i].winch_change != 0.0) ++winched;
    }
    EXPECT_GT(winched, 0);
    // The manual thrusters carry the optimum: within the file's 0 <= TFORCE <= FTMAX.
    ASSERT_TRUE(r.optimised_system->thrusters);
    for (const auto& row : r.thrusters) {
        const auto& ts = r.optimised_system->thrusters->thrusters;
        const auto t = std::find_if(ts.begin(), ts.end(), [&](const mooring::Thruster& x) {
            return x.number == row.number;
        });
        ASSERT_NE(t, ts.end());
        EXPECT_GE(t->force, 0.0);
        EXPECT_LE(t->force, t->capacity);
        // Its force vector is the optimum (1 N: round-off of a few hundred kN).
        const Vec2 vector = t->force * Vec2(std::cos(t->direction), std::sin(t->direction));
        EXPECT_LT((vector - row.optimum).norm(), 1.0) << "thruster " << row.number;
    }
}

TEST(Optimise, LeastSquaresKeepsAnAzimuthThrusterWithinItsCapacity) {
    // Manual thruster 4 (azimuth, 600 kN) at 550 kN at 45 deg and the tunnel thruster 5 at its
    // 250 kN, with line 5 the only free line: the three planar equations leave one free element,
    // and keeping the resultant while thruster 5 sheds load needs more of thruster 4 than it
    // has. Bounded by +-600 kN per component its force would come out near 670 kN; within its
    // capacity polygon (16 sides, decisions D-203) it saturates at 600 cos(pi/16) kN or more.
    constexpr double kN = 1e3;
    mooring::MooringSystem m = example_case().mooring();
    ASSERT_TRUE(m.thrusters);
    for (auto& t : m.thrusters->thrusters) {
        if (t.number == 4) {
            t.force = 550 * kN;
            t.direction = M_PI / 4.0;
        }
        if (t.number == 5) t.force = 250 * kN;
    }
    const Case c = example_case().with_mooring(m);
    OptimiseRequest q;
    q.method = OptimiseMethod::least_squares;
    q.limits.fixed = {1, 2, 3, 4, 6, 7, 8, 9}; // 10-12 have IWIRUN = 0
    const OptimiseAnalysis r = optimise(c, q);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.least_squares);
    EXPECT_FALSE(r.least_squares->at_bound.empty()); // a thruster saturates
    bool seen = false;
    for (const auto& t : r.thrusters) {
        // The active set holds the force exactly on a side or bound: rounding only (1e-9).
        EXPECT_LE(t.optimum.norm(), t.capacity * (1.0 + 1e-9)) << "thruster " << t.number;
        if (t.number == 4) {
            seen = true;
            // Saturated on a side of the polygon: at least capacity cos(pi/16) (rounding only),
            // more than a box of +-capacity/sqrt(2) per component gives along its axes.
            EXPECT_GE(t.optimum.norm(),
                      t.capacity * std::cos(M_PI / mooring::azimuth_polygon_sides) * (1.0 - 1e-9));
        }
    }
    EXPECT_TRUE(seen);
}

TEST(Optimise, LeastSquaresOfTheThrustersAloneWinchesNoLine) {
    // The lines left out (the menu's "Include mooring lines ? N"): only the manual thrusters
    // share their resultant; no line is free or winched.
    OptimiseRequest q;
    q.method = OptimiseMethod::least_squares;
    q.include_lines = false;
    q.weighting = {{4, true, {}, {}, 2.0}};
    const OptimiseAnalysis r = optimise(example_case(), q);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_FALSE(r.thrusters.empty());
    for (const auto& l : r.lines) {
        EXPECT_FALSE(l.free) << "line " << l.number;
        EXPECT_EQ(l.winch_change, 0.0) << "line " << l.number;
    }
    OptimiseRequest bad = q;
    bad.weighting = {{99, false, {}, {}, 1.0}};
    EXPECT_THROW((void)optimise(example_case(), bad), InputError);
    bad.weighting = {{4, true, {}, {}, 0.0}};
    EXPECT_THROW((void)optimise(example_case(), bad), InputError);
}

TEST(Optimise, LeastSquaresOfChosenLinesKeepsTheOthers) {
    OptimiseRequest q;
    q.method = OptimiseMethod::least_squares;
    q.least_squares_lines = {2, 5};
    const OptimiseAnalysis r = optimise(example_case(), q);
    ASSERT_TRUE(r.ok()) << r.message;
    for (const auto& l : r.lines)
        EXPECT_EQ(l.free, l.number == 2 || l.number == 5) << "line " << l.number;
    q.least_squares_lines = {42};
    EXPECT_THROW((void)optimise(example_case(), q), InputError);
}

TEST(Optimise, InfeasibleLimitsSayNoTensionsHoldTheVessel) {
    OptimiseRequest q;
    q.limits.min_tension = 100e3;
    q.limits.max_tension = 400e3; // below what the storm needs of the lines
    const OptimiseAnalysis r = optimise(all_winches_case(), q);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.status, SolveStatus::numerical_failure);
    EXPECT_NE(r.message.find("no set of line tensions"), std::string::npos) << r.message;
}

TEST(Optimise, SixDofIsRefused) {
    const Case c = Case::load(example("case-6dof.toml"));
    const OptimiseAnalysis r = optimise(c);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("3-DOF"), std::string::npos);
}

TEST(Optimise, EveryLineFixedIsRefused) {
    OptimiseRequest q;
    q.limits.fixed = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const OptimiseAnalysis r = optimise(example_case(), q);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("no line may be winched"), std::string::npos) << r.message;
}

TEST(Optimise, FixedNumberThatIsNoLineIsAnInputError) {
    OptimiseRequest q;
    q.limits.fixed = {99};
    EXPECT_THROW((void)optimise(example_case(), q), InputError);
}

} // namespace
} // namespace hawser::analysis
