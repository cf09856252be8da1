// The design assessment: a symmetric spread mooring gives symmetric utilisations over headings,
// removing a line never slackens its neighbours, the example's governing condition is found again
// by running every condition on its own, and the order of the results does not depend on the
// number of threads.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/assess.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/core/units.hpp"

#include "support/spread_mooring.hpp"

namespace hawser::analysis {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int spread_lines = 8;
// The equilibrium stops at a correction of 1e-4 m (mooring/equilibrium_solver.hpp): a fairlead
// 1e-4 m off moves a chain's tension by about 15 N of some 2 MN, and the LF motion about it by
// less; 1e-4 of a utilisation covers both with room.
constexpr double symmetry_tolerance = 1e-4;

/// A vessel whose wind force has the same size from every direction, along the wind, and no yaw
/// moment, so that the spread mooring's symmetry is the whole system's.
vessel::Vessel isotropic_vessel() {
    constexpr double mass = 4.0e7;             // [kg]
    constexpr double yaw_inertia = 4.0e10;     // [kg m^2]
    constexpr double wind_coefficient = 2.4e3; // [N s^2/m^2]: 1.5 MN at 25 m/s
    constexpr double damping = 2.0e6;          // [N s/m], some 10 % of critical in surge
    constexpr double yaw_damping = 2.0e9;      // [N m s/rad]
    vessel::Vessel v;
    v.name = "isotropic";
    Mat6 m = Mat6::Zero();
    m(0, 0) = m(1, 1) = m(2, 2) = mass;
    m(3, 3) = m(4, 4) = m(5, 5) = yaw_inertia;
    v.mass = m;
    v.added_mass = 0.5 * m;
    // The coefficients are force components in vessel axes: C (cos b, sin b) for the relative
    // direction b is the same force turning with the wind. A table every degree holds the
    // headings below on its points, and between points linear interpolation moves the force by
    // less than (1 deg)^2 / 8 = 4e-5 of itself.
    constexpr int directions = 360;
    for (int k = 0; k < directions; ++k) {
        const double b = k * 2.0 * pi / directions;
        v.wind.directions.push_back(b);
        Vec6 c = Vec6::Zero();
        c << wind_coefficient * std::cos(b), wind_coefficient * std::sin(b), 0, 0, 0, 0;
        v.wind.values.push_back(c);
    }
    v.wind.six_dof = true;
    Mat6 b = Mat6::Zero();
    b(0, 0) = b(1, 1) = damping;
    b(5, 5) = yaw_damping;
    v.damping.linear = b;
    v.damping.linear_given = true;
    return v;
}

Case spread_case() {
    io::LoadedCase parts;
    parts.file.path = "spread.toml";
    parts.file.motion_options.wf = false; // wind only: no waves, no RAOs
    test::SpreadLayout layout;
    layout.heading_deg = 0.0;
    layout.position = Vec2::Zero();
    parts.mooring = test::spread(spread_lines, layout);
    parts.vessel = isotropic_vessel();
    parts.sea_state.wind = env::Wind{.spectrum = env::Davenport{}, .speed = 25.0, .direction = 0.0};
    return Case::from_parts(std::move(parts));
}

const Case& spread_mooring() {
    static const Case c = spread_case();
    return c;
}

const ConditionAssessment& find(const AssessAnalysis& r,
                                double heading,
                                assess::Condition condition,
                                std::optional<int> line) {
    for (const auto& k : r.conditions)
        if (std::abs(k.heading - heading) < 1e-12 && k.condition == condition &&
            k.broken_line == line)
            return k;
    throw std::logic_error("no such condition");
}

std::vector<double> sorted_utilisations(const ConditionAssessment& k) {
    std::vector<double> u;
    for (const auto& line : k.lines)
        u.push_back(line.check.utilisation);
    std::sort(u.begin(), u.end());
    return u;
}

int next_line(int line, int step) {
    return (line - 1 + step + spread_lines) % spread_lines + 1;
}

TEST(Assess, SymmetricSpreadMooringGivesSymmetricUtilisations) {
    const double step = 2.0 * pi / spread_lines;
    const double first = units::from_degrees(10.0);
    // Turning the wind by one line spacing turns the whole problem onto the next line; mirroring
    // it about line 1 (heading -10 deg) mirrors the lines.
    AssessRequest request;
    request.headings = {first, first + step, 2.0 * pi - first};
    const auto r = assess(spread_mooring(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.conditions.size(), 3u * (1 + 2 * spread_lines));
    for (const double other : {first + step, 2.0 * pi - first}) {
        const auto a = sorted_utilisations(find(r, first, assess::Condition::intact, {}));
        const auto b = sorted_utilisations(find(r, other, assess::Condition::intact, {}));
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            EXPECT_NEAR(a[i], b[i], symmetry_tolerance) << "intact, line rank " << i;
    }
    for (int line = 1; line <= spread_lines; ++line) {
        const int turned = next_line(line, 1);
        const int mirrored = next_line(2 - line, 0); // line k <-> line 2 - k about line 1
        for (const auto condition : {assess::Condition::damaged, assess::Condition::transient}) {
            const auto& k = find(r, first, condition, line);
            const auto& t = find(r, first + step, condition, turned);
            const auto& m = find(r, 2.0 * pi - first, condition, mirrored);
            ASSERT_TRUE(k.ok() && t.ok() && m.ok()) << k.message << t.message << m.message;
            EXPECT_NEAR(k.utilisation, t.utilisation, symmetry_tolerance)
                << assess::to_string(condition) << " line " << line;
            EXPECT_NEAR(k.utilisation, m.utilisation, symmetry_tolerance)
                << assess::to_string(condition) << " line " << line;
        }
    }
}

TEST(Assess, RemovingALineNeverSlackensItsNeighbours) {
    AssessRequest request;
    request.headings = {units::from_degrees(10.0)};
    request.transient = false;
    const auto r = assess(spread_mooring(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto& intact = find(r, request.headings[0], assess::Condition::intact, {});
    const auto mean_of = [](const ConditionAssessment& k, int line) {
        for (const auto& a : k.lines)
            if (a.line == line) return a.tension.mean;
        ADD_FAILURE() << "no line " << line;
        return 0.0;
    };
    for (int line = 1; line <= spread_lines; ++line) {
        const auto& damaged = find(r, request.headings[0], assess::Condition::damaged, line);
        for (const int neighbour : {next_line(line, 1), next_line(line, -1)}) {
            EXPECT_GE(mean_of(damaged, neighbour), mean_of(intact, neighbour))
                << "line " << line << " removed, neighbour " << neighbour;
        }
        // The removed line has no row.
        EXPECT_TRUE(std::none_of(damaged.lines.begin(), damaged.lines.end(), [&](const auto& a) {
            return a.line == line;
        }));
    }
}

TEST(Assess, ResultsDoNotDependOnTheNumberOfThreads) {
    AssessRequest request;
    request.headings = {0.0, units::from_degrees(30.0)};
    request.threads = 1;
    const auto serial = assess(spread_mooring(), request);
    request.threads = 2;
    const auto parallel = assess(spread_mooring(), request);
    ASSERT_EQ(serial.conditions.size(), parallel.conditions.size());
    for (std::size_t i = 0; i < serial.conditions.size(); ++i) {
        const auto& a = serial.conditions[i];
        const auto& b = parallel.conditions[i];
        EXPECT_EQ(a.heading, b.heading);
        EXPECT_EQ(a.condition, b.condition);
        EXPECT_EQ(a.broken_line, b.broken_line);
        // Every condition is one analysis run the same way: the answers are bit for bit equal.
        EXPECT_EQ(a.utilisation, b.utilisation) << i;
    }
}

// ---- the example ----

const Case& semi() {
    static const Case c = Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                     "semi-400m" / "case.toml");
    return c;
}

/// The largest utilisation of one line's tension analysis, segment by segment, as the codes
/// check it (assess/criteria.hpp), computed here from the tension rows themselves.
double largest_utilisation(const tension::LineTension& t,
                           assess::Condition condition,
                           const assess::AssessmentOptions& options) {
    double largest = 0.0;
    for (const auto& s : t.segments) {
        const assess::CharacteristicTension c{
            s.max.static_tension, s.max.total, s.breaking_strength};
        largest = std::max(
            largest,
            assess::check_tension(c, condition, assess::AnalysisType::quasi_static, options)
                .utilisation);
    }
    return largest;
}

TEST(Assess, ExampleGoverningConditionIsFoundAgainByBruteForce) {
    const Case& c = semi();
    const auto r = assess(c);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.governing);
    const auto& options = r.options;
    std::vector<int> lines;
    for (const auto& line : c.mooring().lines)
        lines.push_back(line.number);

    // Every condition on its own, through the single analyses.
    double best = 0.0;
    std::optional<int> best_broken;
    assess::Condition best_condition = assess::Condition::intact;
    int best_line = 0;
    const auto consider =
        [&](double u, assess::Condition condition, std::optional<int> broken, int line) {
            if (u > best) {
                best = u;
                best_condition = condition;
                best_broken = broken;
                best_line = line;
            }
        };
    const auto intact = tension(c);
    ASSERT_TRUE(intact.ok()) << intact.message;
    for (const auto& t : intact.tension.lines)
        consider(largest_utilisation(t, assess::Condition::intact, options),
                 assess::Condition::intact,
                 std::nullopt,
                 t.line);
    for (const int broken : lines) {
        TensionRequest request;
        request.system.broken = {broken};
        const auto damaged = tension(c, request);
        ASSERT_TRUE(damaged.ok()) << damaged.message;
        for (const auto& t : damaged.tension.lines) {
            consider(largest_utilisation(t, assess::Condition::damaged, options),
                     assess::Condition::damaged,
                     broken,
                     t.line);
        }
        TransientRequest transient_request;
        transient_request.transient.broken_lines = {broken};
        const auto run = transient(c, transient_request);
        ASSERT_TRUE(run.ok() && run.tension_maximum && run.tension_maximum->ok()) << run.message;
        const auto& m = *run.tension_maximum;
        double mean = 0.0;
        for (const auto& f : run.intact.forces.mooring.lines)
            if (f.number == m.line) mean = f.solution.fairlead_tension;
        const assess::CharacteristicTension ct{mean, m.with_lf_and_wf.tension, m.breaking_strength};
        consider(assess::check_tension(
                     ct, assess::Condition::transient, assess::AnalysisType::quasi_static, options)
                     .utilisation,
                 assess::Condition::transient,
                 broken,
                 m.line);
    }
    const auto& g = r.conditions[r.governing->condition];
    EXPECT_EQ(g.condition, best_condition);
    EXPECT_EQ(g.broken_line, best_broken);
    EXPECT_EQ(r.governing->line, best_line);
    // The same analyses with the same inputs: the same number to round-off.
    EXPECT_NEAR(r.governing->utilisation, best, 1e-12 * best);
}

TEST(Assess, ExampleNeighboursOfARemovedLineCarryMore) {
    const Case& c = semi();
    const auto intact = tension(c);
    ASSERT_TRUE(intact.ok()) << intact.message;
    const auto& forces = intact.equilibrium.forces.mooring.lines;
    const auto azimuth_of = [&](int line) {
        for (const auto& f : forces)
            if (f.number == line) return f.azimuth;
        return 0.0;
    };
    const auto static_tension = [](const TensionAnalysis& a, int line) {
        for (const auto& t : a.tension.lines)
            if (t.line == line) return t.max.static_tension;
        return -1.0;
    };
    for (const auto& removed : forces) {
        // The two lines whose anchors lie next to the removed one's, either side.
        int left = 0;
        int right = 0;
        double left_gap = 2.0 * pi;
        double right_gap = 2.0 * pi;
        for (const auto& f : forces) {
            if (f.number == removed.number) continue;
            const double gap = std::remainder(f.azimuth - removed.azimuth, 2.0 * pi);
            if (gap > 0.0 && gap < right_gap) {
                right_gap = gap;
                right = f.number;
            }
            if (gap <= 0.0 && -gap < left_gap) {
                left_gap = -gap;
                left = f.number;
            }
        }
        TensionRequest request;
        request.system.broken = {removed.number};
        const auto damaged = tension(c, request);
        ASSERT_TRUE(damaged.ok()) << damaged.message;
        for (const int neighbour : {left, right}) {
            ASSERT_NE(neighbour, 0);
            EXPECT_GE(static_tension(damaged, neighbour), static_tension(intact, neighbour))
                << "line " << removed.number << " removed, neighbour " << neighbour << " at "
                << units::to_degrees(azimuth_of(neighbour)) << " deg";
        }
    }
}

TEST(Assess, ABadConsequenceClassIsRefused) {
    AssessRequest request;
    request.consequence_class = 3;
    try {
        (void)assess(spread_mooring(), request);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().field, "consequence class");
    }
}

} // namespace
} // namespace hawser::analysis
