// One sea state of a long-term simulation: the pick catalogue and its selection rules, and the
// values of a sea state equal to the analyses they come from.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/lts.hpp"
#include "hawser/analysis/lts_long_term.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/core/error.hpp"
#include "hawser/longterm/long_term.hpp"

namespace hawser::analysis {
namespace {

// A sea state no mooring of the example holds (see AFailedSeaStateKeepsItsRecordAndItsReason).
constexpr std::string_view unheld_environment =
    "WA JO 10 14 / 3.3 / / 150 0 WI I 100 10 150 CU 10.0 150 0";

const Case& lts_semi() {
    static const Case c = Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" /
                                     "semi-400m" / "case.toml");
    return c;
}

std::vector<std::string> names_of(const std::vector<PickItem>& items) {
    std::vector<std::string> names;
    for (const auto& i : items)
        names.push_back(i.name);
    return names;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(LtsPicks, TheCatalogueHasTheManualsNamesExactly) {
    const auto names = names_of(pick_catalogue(lts_semi()));
    // The names the manual's CYCLE.MAC answers and its ID_RES.DAT shows (dialogue.md 9, [M]),
    // internal blanks included.
    for (const char* name : {"TIME1 on ENVFIL",
                             "TIME2 on ENVFIL",
                             "X_pos Equilibrium",
                             "Y_pos Equilibrium",
                             "YAW      Equilibrium",
                             "Total environmental force,     kN",
                             "Environmental force direction, deg",
                             "Total yaw moment, kNm"})
        EXPECT_TRUE(has(names, name)) << name;
    EXPECT_TRUE(has(names, "Max total tension, kN, line 12"));
    EXPECT_FALSE(has(names, "ROLL     Equilibrium")) << "3-DOF case: no roll";
    // Every name once: the identification file must tell the values apart.
    auto sorted = names;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
}

TEST(LtsPicks, SelectionByNameByBeginningAndByStar) {
    const auto catalogue = pick_catalogue(lts_semi());
    const std::vector<std::string> answers = {"Total environmental force,",
                                              "environmental force direction",
                                              "yaw      equilibrium",
                                              "Max total tension, kN, line 1",
                                              "Max total tension, kN, line *"};
    const auto picks = select_picks(catalogue, answers);
    ASSERT_EQ(picks.size(), 4u + 12u);
    EXPECT_EQ(picks[0].name, "Total environmental force,     kN");
    EXPECT_EQ(picks[1].name, "Environmental force direction, deg");
    EXPECT_EQ(picks[2].name, "YAW      Equilibrium") << "runs of blanks count as one";
    EXPECT_EQ(picks[3].name, "Max total tension, kN, line 1") << "not line 10, 11 or 12";
    EXPECT_EQ(picks[15].name, "Max total tension, kN, line 12");
}

TEST(LtsPicks, AnAnswerThatNamesNothingOrSeveralIsRefused) {
    const auto catalogue = pick_catalogue(lts_semi());
    const std::vector<std::string> unknown = {"Maximum heave"};
    EXPECT_THROW((void)select_picks(catalogue, unknown), InputError);
    const std::vector<std::string> ambiguous = {"Max total"};
    try {
        (void)select_picks(catalogue, ambiguous);
        FAIL() << "an ambiguous answer was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("Max total anchor load, kN, line 1"),
                  std::string::npos)
            << e.what();
    }
}

LtsRecord record_of(const Case& c, int number) {
    LtsRecord r;
    r.number = number;
    r.identification = {2003, 4, 23, 12, static_cast<double>(number)};
    r.sea_state = c.sea_state();
    return r;
}

TEST(LtsSeaState, TheValuesAreThoseOfTheAnalysesTheyComeFrom) {
    const Case& c = lts_semi();
    const auto catalogue = pick_catalogue(c);
    const std::vector<std::string> answers = {"TIME5 on ENVFIL",
                                              "HS on ENVFIL",
                                              "WAVDIR on ENVFIL",
                                              "X_pos Equilibrium",
                                              "YAW      Equilibrium",
                                              "Max total tension, kN, line 3",
                                              "Line with largest max total tension",
                                              "Pretension, kN, line 3",
                                              "Surge LF StD"};
    const auto picks = select_picks(catalogue, answers);
    const auto out = analyse_sea_state(c, record_of(c, 7), picks);
    ASSERT_TRUE(out.ok()) << out.message;
    ASSERT_EQ(out.values.size(), picks.size());
    const auto t = tension(c);
    ASSERT_TRUE(t.ok()) << t.message;
    const auto& line3 = *std::find_if(
        t.tension.lines.begin(), t.tension.lines.end(), [](const auto& l) { return l.line == 3; });
    // The same case, sea state and solvers as the tension analysis: the same numbers to the last
    // bits (the sea state's analysis is deterministic, whatever thread runs it).
    EXPECT_EQ(out.values[0], 7.0);
    EXPECT_EQ(out.values[1], 10.0);                      // the case's JONSWAP Hs
    EXPECT_NEAR(out.values[2], std::numbers::pi, 1e-12); // 180 deg
    EXPECT_EQ(out.values[3], t.equilibrium.solution.pose[0]);
    EXPECT_EQ(out.values[4], t.equilibrium.solution.pose[5]);
    EXPECT_EQ(out.values[5], line3.max.total);
    const auto largest =
        std::max_element(t.tension.lines.begin(),
                         t.tension.lines.end(),
                         [](const auto& a, const auto& b) { return a.max.total < b.max.total; });
    EXPECT_EQ(out.values[6], largest->line);
    const auto lines = line_data(c);
    // The pretension solved from the line's distance at the mooring file's position against the
    // line data solved at the file's pretension: one line, two solves, which agree to the
    // catenary solver's tolerance (far below a newton).
    EXPECT_NEAR(out.values[7], lines.lines[2].solution.fairlead_tension, 1e-3);
    ASSERT_TRUE(t.motion.components[0].lf);
    EXPECT_EQ(out.values[8], t.motion.components[0].lf->sigma);
    // The file's units: kN for the tension, degrees for the heading.
    EXPECT_EQ(picks[5].file_unit, "kN");
    EXPECT_EQ(picks[5].si_unit, "N");
    EXPECT_EQ(picks[4].file_unit, "deg");
    EXPECT_EQ(picks[4].si_unit, "rad");
}

TEST(LtsPicks, EveryItemIsInOnePickListOfTheMenus) {
    const auto catalogue = pick_catalogue(lts_semi(), {.reference_point = false, .swell = true});
    std::size_t listed = 0;
    for (PickList list : {PickList::record,
                          PickList::initialisation,
                          PickList::equilibrium_position,
                          PickList::equilibrium_forces,
                          PickList::maximum_tension,
                          PickList::minimum_tension,
                          PickList::transient,
                          PickList::vessel_motion,
                          PickList::specific_force,
                          PickList::mooring_force,
                          PickList::thruster_force}) {
        const auto items = pick_list(catalogue, list);
        EXPECT_FALSE(items.empty()) << static_cast<int>(list);
        listed += items.size();
    }
    EXPECT_EQ(listed, catalogue.size());
    // The lists the manual's CYCLE.MAC answers (dialogue.md 6.3, 9.3): the position list ends
    // before the forces, which start with the total.
    const auto record = names_of(pick_list(catalogue, PickList::record));
    EXPECT_EQ(record.front(), "TIME1 on ENVFIL");
    EXPECT_EQ(record.back(), "SWELL DIR on ENVFIL");
    const auto position = names_of(pick_list(catalogue, PickList::equilibrium_position));
    EXPECT_EQ(position.front(), "X_pos Equilibrium");
    EXPECT_TRUE(has(position, "YAW      Equilibrium"));
    EXPECT_FALSE(has(position, "Total yaw moment, kNm"));
    const auto forces = names_of(pick_list(catalogue, PickList::equilibrium_forces));
    EXPECT_EQ(forces.front(), "Total environmental force,     kN");
    EXPECT_TRUE(has(forces, "Wave drift moment yaw, kNm"));
    const auto minimum = names_of(pick_list(catalogue, PickList::minimum_tension));
    EXPECT_TRUE(has(minimum, "Min total tension, kN, line 12"));
    EXPECT_TRUE(has(minimum, "Line with smallest min total tension"));
    EXPECT_FALSE(has(minimum, "Max total tension, kN, line 12"));
    EXPECT_TRUE(has(names_of(pick_list(catalogue, PickList::specific_force)),
                    "Spec. force heave Max, m/s2"));
}

TEST(LtsPicks, TheMenusEvaluationIsTheSeaStatesOne) {
    // The menus evaluate picks from the analyses they ran (evaluate_picks on a SeaStateAnalyses
    // they fill), in the case of the record's sea state (Case::with_sea_state): the values of
    // analyse_sea_state, to the last bit (the same solvers on the same inputs).
    const Case& c = lts_semi();
    const auto catalogue = pick_catalogue(c);
    const std::vector<std::string> answers = {"TIME1 on ENVFIL",
                                              "X_pos Equilibrium",
                                              "Total environmental force,",
                                              "Pretension, kN, line 2"};
    const auto picks = select_picks(catalogue, answers);
    const LtsRecord record = record_of(c, 3);
    const auto out = analyse_sea_state(c, record, picks);
    ASSERT_TRUE(out.ok()) << out.message;
    const Case in_record = c.with_sea_state(record.sea_state);
    const auto e = equilibrium(in_record);
    ASSERT_TRUE(e.ok()) << e.message;
    const auto initial = initial_mooring_force(in_record);
    SeaStateAnalyses a;
    a.record = &record;
    a.dof = c.dof();
    a.equilibrium = &e.equilibrium;
    a.initial = &initial;
    const auto values = evaluate_picks(picks, a);
    ASSERT_EQ(values.size(), out.values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(values[i], out.values[i]) << picks[i].name;
    // Without the analyses an item needs, its value is NaN.
    SeaStateAnalyses record_only;
    record_only.record = &record;
    const auto partial = evaluate_picks(picks, record_only);
    EXPECT_EQ(partial[0], out.values[0]);
    EXPECT_TRUE(std::isnan(partial[1]));
    EXPECT_TRUE(std::isnan(partial[3]));
}

TEST(LtsSeaState, AFailedSeaStateKeepsItsRecordAndItsReason) {
    const Case& c = lts_semi();
    const auto picks = select_picks(pick_catalogue(c), default_pick_names(c));
    // A 10 m/s current and a 100 m/s wind from the same side (going to 150 deg, against the
    // lines of corner A) with the storm's waves: no equilibrium within the lines' reach.
    LtsRecord r = record_of(c, 2);
    r.sea_state = c.with_environment(unheld_environment).sea_state();
    const auto out = analyse_sea_state(c, r, picks);
    EXPECT_FALSE(out.ok());
    EXPECT_EQ(out.failure, LtsFailure::no_equilibrium) << out.message;
    EXPECT_FALSE(out.message.empty());
    EXPECT_EQ(out.values[4], 2.0) << "the record's own values are kept";
    EXPECT_TRUE(std::isnan(out.values.back())) << "no tension without an equilibrium";
}

TEST(LtsSeaState, ATransientPickNeedsTheLinesThatBreak) {
    const Case& c = lts_semi();
    const std::vector<std::string> answers = {"Max tension during transient, kN"};
    const auto picks = select_picks(pick_catalogue(c), answers);
    EXPECT_THROW(validate_lts_request(c, picks, {}), InputError);
    LtsRequest request;
    request.transient_breaks = {13};
    EXPECT_THROW(validate_lts_request(c, picks, request), InputError) << "no line 13";
    request.transient_breaks = {1};
    EXPECT_NO_THROW(validate_lts_request(c, picks, request));
    const auto out = analyse_sea_state(c, record_of(c, 1), picks, request);
    ASSERT_TRUE(out.ok()) << out.message;
    TransientRequest t;
    t.transient.broken_lines = {1};
    t.tension_with_motion = false;
    const auto direct = transient(c, t);
    EXPECT_EQ(out.values[0], direct.transient.max_tension.value);
}

} // namespace
} // namespace hawser::analysis

namespace hawser::analysis {
namespace {

TEST(LtsScatter, ARowTurnsTheCasesSeaStateToItsHeading) {
    const Case& c = lts_semi();
    io::ScatterRow row;
    row.hs = 4.0;
    row.tp = 9.0;
    row.heading = std::numbers::pi / 2; // 90 deg: the case's waves go towards 180 deg
    row.probability = 0.02;
    row.current_speed = 0.5;
    const LtsRecord r = scatter_record(c, row, 7);
    ASSERT_TRUE(r.sea_state.waves);
    const auto* j = std::get_if<env::Jonswap>(&r.sea_state.waves->spectrum);
    ASSERT_NE(j, nullptr) << "the case's spectrum type is kept";
    EXPECT_EQ(j->Hs, 4.0);
    EXPECT_EQ(j->Tp, 9.0);
    EXPECT_EQ(j->gamma, 3.3) << "and its peakedness";
    // Directions turned by -90 deg, to round-off of the rotation.
    EXPECT_NEAR(j->direction, std::numbers::pi / 2, 1e-12);
    ASSERT_TRUE(r.sea_state.wind);
    EXPECT_NEAR(r.sea_state.wind->direction, std::numbers::pi / 2, 1e-12);
    EXPECT_EQ(r.sea_state.wind->speed, c.sea_state().wind->speed) << "no wind column: the case's";
    EXPECT_EQ(r.sea_state.current.speed, 0.5);
    EXPECT_NEAR(r.sea_state.current.direction, std::numbers::pi / 2, 1e-12);
    EXPECT_EQ(r.identification[0], 7.0);
    EXPECT_NEAR(r.identification[3], 90.0, 1e-12);
    EXPECT_EQ(r.identification[4], 0.02);
    ASSERT_TRUE(r.probability);
    EXPECT_EQ(*r.probability, 0.02);
}

TEST(LtsLongTerm, TheSumsAreThoseOfTheLongTermFunctions) {
    const Case& c = lts_semi();
    LtsRequest request;
    request.long_term = true;
    LtsAccumulator sums(c, request);
    const auto layout = lts_layout(c);
    ASSERT_EQ(layout.lines.size(), 12u);
    std::vector<longterm::ShortTermExtreme> line1;
    for (int k = 0; k < 3; ++k) {
        LtsOutcome o;
        o.number = k + 1;
        o.statistics.assign(layout.lines.size() * lts_statistics_per_line, 1.0);
        const double mean = 1.0e6 + 1.0e5 * k, sigma = 5.0e4 * (k + 1), tz = 60.0 + 10.0 * k;
        o.statistics[0] = mean;
        o.statistics[1] = sigma;
        o.statistics[2] = tz;
        const double weight = k == 2 ? 0.5 : 0.25;
        sums.add(o, weight);
        line1.push_back(longterm::rayleigh_sea_state(weight, mean, sigma, tz));
    }
    LtsOutcome failed; // a sea state without statistics counts in the weight only
    failed.statistics.assign(layout.lines.size() * lts_statistics_per_line,
                             std::numeric_limits<double>::quiet_NaN());
    sums.add(failed, 0.0);
    const auto r = sums.result();
    EXPECT_EQ(r.sea_states, 4);
    EXPECT_DOUBLE_EQ(r.weight, 1.0);
    ASSERT_EQ(r.lines.size(), 12u);
    EXPECT_EQ(r.lines[0].sea_states, 3);
    const auto direct = longterm::return_value(line1, 100.0);
    ASSERT_TRUE(r.lines[0].n_year.ok()) << r.lines[0].n_year.message;
    // The same states through the same function: the same value.
    EXPECT_EQ(r.lines[0].n_year.value, direct.value);
    EXPECT_FALSE(r.fatigue) << "no fatigue asked for";
}

TEST(LtsLongTerm, ASeaStateWithLongTermStatisticsHasThemFromItsSpectra) {
    const Case& c = lts_semi();
    LtsRequest request;
    request.long_term = true;
    request.fatigue.emplace();
    const auto picks = select_picks(pick_catalogue(c), default_pick_names(c));
    const auto out = analyse_sea_state(c, record_of(c, 1), picks, request);
    ASSERT_TRUE(out.ok()) << out.message;
    const auto t = tension(c);
    const auto& line1 = t.tension.lines.front();
    ASSERT_EQ(out.statistics.size(), 12u * lts_statistics_per_line);
    EXPECT_EQ(out.statistics[0], line1.max.static_tension);
    // sqrt(m0) of the spectra equals the tables' LF and WF standard deviations combined
    // (docs/decisions.md D-108) to the round-off of the spectral sums.
    const double sigma = std::hypot(line1.max.lf_sdev, line1.max.wf_sdev);
    EXPECT_NEAR(out.statistics[1], sigma, 1e-6 * sigma);
    EXPECT_GT(out.statistics[2], 0.0);
    const auto layout = lts_layout(c);
    ASSERT_EQ(out.damage_rates.size(), layout.segments.size());
    EXPECT_GT(out.damage_rates[0], 0.0);
}

} // namespace
} // namespace hawser::analysis
