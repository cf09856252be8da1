// The analysis layer: a Case loaded once and shared, per-sea-state loads that never go stale, and
// analyses that give the same answer from any thread.

#include <filesystem>
#include <numbers>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/loads/environment_forces.hpp"

namespace hawser::analysis {
namespace {

constexpr double pi = std::numbers::pi;

std::filesystem::path example(const char* file) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / file;
}

const Case& semi() {
    static const Case c = Case::load(example("case.toml"));
    return c;
}

TEST(Case, LoadsEverythingTheCaseNames) {
    const Case& c = semi();
    ASSERT_NE(c.vessel(), nullptr);
    EXPECT_EQ(c.dof(), DofModel::planar());
    ASSERT_TRUE(c.has_positioning());
    EXPECT_EQ(c.positioning().lines.size(), c.mooring().lines.size());
    EXPECT_TRUE(c.sea_state().waves.has_value());
    // A copy shares the loaded state: the same system, not an equal one.
    const Case copy = c;
    EXPECT_EQ(&copy.positioning(), &c.positioning());
}

TEST(Case, AMooringFileAloneIsACaseWithoutVessel) {
    const Case c = Case::load(example("mooring.mim"));
    EXPECT_EQ(c.vessel(), nullptr);
    EXPECT_FALSE(c.sea_state().waves.has_value());
    const LineDataAnalysis lines = line_data(c);
    EXPECT_TRUE(lines.ok()) << lines.message;
    EXPECT_EQ(lines.lines.size(), c.mooring().lines.size());
}

TEST(Case, AMissingFileIsAnInputErrorNamingIt) {
    try {
        (void)Case::load(example("no-such-case.toml"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.describe().find("no-such-case.toml"), std::string::npos) << e.describe();
    }
}

TEST(SeaStateLoads, EveryNewSeaStateRecomputesItsDriftForces) {
    // An LTS loop: one case, many sea states. The drift force of each sea state's loads must be
    // the one computed from scratch for that sea state (drift weights built anew, nothing kept
    // from the sea state before), and the sea states differ enough that a stale weight would
    // show: the force grows with Hs^2.
    const Case& c = semi();
    const mooring::PositioningSystem& system = c.positioning();
    const Vec6 pose = system.initial_pose;
    double previous = 0.0;
    int checked = 0;
    for (const double hs : {4.0, 7.0, 10.0, 13.0}) {
        for (const double direction_deg : {180.0, 225.0}) {
            env::SeaState sea = c.sea_state();
            sea.waves = env::Waves{env::Jonswap{.Hs = hs,
                                                .Tp = 8.0 + 0.5 * hs,
                                                .direction = direction_deg * pi / 180.0},
                                   {}};
            const mooring::SeaStateLoads loads = c.loads_for(sea);
            ASSERT_NE(loads.drift_weights(), nullptr);
            const auto forces = mooring::static_forces(system, loads, pose);
            const auto fresh = loads::environment_forces(
                system.loads, sea, nullptr, pose, Vec6::Zero(), system.load_options);
            ASSERT_TRUE(forces.environment.wave_drift.present);
            // The same arithmetic on the same numbers: equal to round-off of a reordered sum.
            const double scale = fresh.wave_drift.force.norm();
            EXPECT_LT((forces.environment.wave_drift.force - fresh.wave_drift.force).norm(),
                      1e-12 * scale)
                << "Hs " << hs << " m, " << direction_deg << " deg";
            EXPECT_NE(scale, previous);
            previous = scale;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 8);
}

/// The numbers of one pass of analyses: equilibrium, a restoring curve, the motion.
struct Answers {
    Vec6 pose;
    std::vector<double> tensions;
    std::vector<double> restoring;
    std::vector<double> stds;
};

Answers run_analyses(const Case& c) {
    Answers a;
    const auto e = equilibrium(c);
    a.pose = e.equilibrium.solution.pose;
    for (const auto& l : e.equilibrium.forces.mooring.lines)
        a.tensions.push_back(l.solution.fairlead_tension);
    RestoringRequest r;
    r.direction = pi;
    r.offsets = {0.0, 10.0, 20.0};
    for (const auto& p : restoring(c, r).points)
        a.restoring.push_back(p.force[0]);
    MotionRequest m;
    m.system.broken = {12};
    const auto motion_result = motion(c, m);
    EXPECT_TRUE(motion_result.ok()) << motion_result.message;
    for (const auto& s : motion_result.motion.components) {
        a.stds.push_back(s.lf ? s.lf->sigma : 0.0);
        a.stds.push_back(s.total_max.value_or(0.0));
    }
    return a;
}

TEST(Analysis, OneSharedCaseGivesBitIdenticalAnswersFromTwoThreads) {
    const Case& c = semi();
    const Answers serial = run_analyses(c);
    ASSERT_FALSE(serial.tensions.empty());
    ASSERT_GT(serial.stds.front(), 0.0); // the LF surge motion was computed
    Answers first, second;
    std::thread a([&] { first = run_analyses(c); });
    std::thread b([&] { second = run_analyses(c); });
    a.join();
    b.join();
    for (const Answers* t : {&first, &second}) {
        EXPECT_EQ(t->pose, serial.pose);
        EXPECT_EQ(t->tensions, serial.tensions);
        EXPECT_EQ(t->restoring, serial.restoring);
        EXPECT_EQ(t->stds, serial.stds);
    }
}

TEST(Analysis, AVariantLeavesTheCaseAsLoaded) {
    const Case& c = semi();
    EquilibriumRequest broken;
    broken.system.broken = {12};
    const auto e = equilibrium(c, broken);
    ASSERT_TRUE(e.ok()) << e.message;
    EXPECT_FALSE(e.equilibrium.forces.mooring.lines[11].intact);
    EXPECT_TRUE(c.positioning().lines[11].intact);
    broken.system.broken = {13};
    EXPECT_THROW((void)equilibrium(c, broken), InputError);
}

} // namespace
} // namespace hawser::analysis
