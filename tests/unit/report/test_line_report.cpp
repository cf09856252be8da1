// The single-line result tables (dialogue.md §8.1, §8.10), their CSV and JSON forms: layout
// (colon in column 48, F8.2), unit conversion (N -> kN, rad -> deg at the boundary only) and
// that every number printed is the solution's own.

#include <cctype>
#include <cmath>
#include <cstddef>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/line_report.hpp"
#include "hawser/report/tables.hpp"

#include "support/close.hpp"

namespace hawser::report {
namespace {

using test::is_close;

constexpr double N_per_kN = 1.0e3; // written out on purpose: the test must not share the factor
constexpr double deg_per_rad = 180.0 / 3.14159265358979323846;
// F8.2 rounds to 0.005; a little more for the binary representation of the printed decimal.
constexpr double f82_atol = 0.005 + 1e-9;
// %.9g keeps 9 significant digits.
constexpr double g9_rtol = 1e-8;

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

std::vector<std::string> split(const std::string& row, char sep) {
    std::vector<std::string> fields;
    std::istringstream in(row);
    for (std::string field; std::getline(in, field, sep);)
        fields.push_back(field);
    return fields;
}

line::CatenarySegment segment(double length, double w, double EA) {
    line::CatenarySegment s;
    s.length = length;
    s.w = w;
    s.elasticity = line::Elasticity::linear(EA);
    s.breaking_strength = 8.0e6;
    s.elements = 10;
    return s;
}

// The line of this test: 2000 m of 84 mm chain on a seabed with friction 1, 400 m of water below
// the fairlead.
line::LineModel chain_line() {
    line::LineModel m;
    m.segments.push_back(segment(2000.0, 1350.0, 6.0e8));
    m.friction = 1.0;
    return m;
}

// Chain / wire / chain: two joints, both under tension at composite_ends.
line::LineModel composite_line() {
    line::LineModel m;
    m.segments.push_back(segment(300.0, 1350.0, 6.0e8));
    m.segments.push_back(segment(1200.0, 380.0, 7.5e8));
    m.segments.push_back(segment(200.0, 1350.0, 6.0e8));
    m.friction = 1.0;
    return m;
}

constexpr line::LineEnds chain_ends{1800.0, 20.0, 420.0};
constexpr line::LineEnds composite_ends{1600.0, 20.0, 420.0};

// The labelled lines of a block: label (without the dots) -> text after the colon.
struct Labelled {
    std::string label, value;
};
std::vector<Labelled> labelled_lines(const std::string& block) {
    std::vector<Labelled> out;
    for (const auto& l : lines_of(block)) {
        const auto colon = l.find(':');
        if (colon == std::string::npos) continue;
        std::string label = l.substr(1, colon - 1);
        label.erase(label.find_last_not_of(" .") + 1);
        out.push_back({label, l.substr(colon + 1)});
    }
    return out;
}

// The number of a "  1174.64 kN" value, checking the F8.2 field and the unit.
double value_in(const Labelled& l, std::string_view unit) {
    EXPECT_EQ(l.value.substr(0, 1), " ") << l.label;
    EXPECT_EQ(l.value.substr(9), " " + std::string(unit)) << l.label;
    const std::string field = l.value.substr(1, 8);
    EXPECT_EQ(field.size(), 8u);
    EXPECT_NE(field.find('.'), std::string::npos);
    EXPECT_EQ(field.size() - field.find('.') - 1, 2u) << "two decimals: " << field;
    return std::stod(field);
}

const Labelled& find(const std::vector<Labelled>& lines, std::string_view label) {
    for (const auto& l : lines)
        if (l.label == label) return l;
    ADD_FAILURE() << "no line '" << label << "'";
    static const Labelled none{};
    return none;
}

// ---------------------------------------------------------------------------------------------
// Layout helpers

TEST(ReportTables, LabelledLinePutsTheColonInColumn48) {
    for (std::size_t n : {1u, 20u, 40u, 43u, 44u, 45u, 46u}) {
        const std::string line = labelled_line(std::string(n, 'x'), "v");
        EXPECT_EQ(line.find(':'), colon_column - 1) << "label of " << n << " characters: " << line;
        EXPECT_EQ(line.substr(colon_column - 1), ": v\n");
        if (n + 1 <= 44) { // room for the blank and at least one dot
            EXPECT_EQ(line.substr(n + 1, 2), " .") << line;
            EXPECT_EQ(line.substr(colon_column - 3, 2), ". ") << line;
        }
    }
    // The manual's example: labels of 47 characters (with the leading blank) touch the colon.
    EXPECT_EQ(labelled_line("Tension at connection between segments 1 and 2", "x"),
              " Tension at connection between segments 1 and 2: x\n");
    EXPECT_EQ(labelled_line("Line tension", " 1174.64 kN"),
              " Line tension ................................ :  1174.64 kN\n");
}

TEST(ReportTables, FixedIsFortranF82WithoutNegativeZero) {
    EXPECT_EQ(fixed(1174.644, 8, 2), " 1174.64");
    EXPECT_EQ(fixed(-3.14159, 8, 2), "   -3.14");
    EXPECT_EQ(fixed(-0.001, 8, 2), "    0.00");
    EXPECT_EQ(fixed(-0.0, 8, 2), "    0.00");
    EXPECT_EQ(fixed(123456.789, 8, 2), "123456.79"); // widens rather than printing ********
}

TEST(ReportTables, TitleIsUnderlinedFromColumnTwo) {
    EXPECT_EQ(title_block("COMPUTATION OF LINE DATA (CAT - analysis)"),
              " * COMPUTATION OF LINE DATA (CAT - analysis) *\n"
              " ---------------------------------------------\n");
}

// ---------------------------------------------------------------------------------------------
// COMPUTATION OF LINE DATA

class LineDataBlock : public ::testing::Test {
protected:
    void SetUp() override {
        solution = line::solve_line_ends(chain_line(), chain_ends);
        ASSERT_TRUE(solution.ok()) << solution.message;
        ASSERT_EQ(solution.regime, line::LineRegime::touchdown);
        block = line_data_block(7, solution);
    }
    line::LineSolution solution;
    std::string block;
};

TEST_F(LineDataBlock, HasTheManualsTitleAndColonInColumn48) {
    const auto lines = lines_of(block);
    ASSERT_GE(lines.size(), 13u);
    EXPECT_EQ(lines[0], " * COMPUTATION OF LINE DATA (CAT - analysis) *");
    EXPECT_EQ(lines[1], " ---------------------------------------------");
    for (std::size_t i = 2; i < lines.size(); ++i) {
        EXPECT_EQ(lines[i].find(':'), colon_column - 1) << "line " << i << ": " << lines[i];
        EXPECT_EQ(lines[i].substr(colon_column, 1), " ") << lines[i];
    }
    EXPECT_EQ(lines[2], " Line number ................................. :        7");
    EXPECT_EQ(lines.size(), 13u) << "one segment: no joint lines\n" << block;
    EXPECT_EQ(block.find("Tension at connection"), std::string::npos);
}

// Every labelled value of the block is the solution's, in kN, m and degrees.
void expect_block_shows(const std::string& block, const line::LineSolution& s) {
    const auto lines = labelled_lines(block);
    const struct {
        std::string_view label, unit;
        double expected;
    } rows[] = {
        {"Line tension", "kN", s.fairlead_tension / N_per_kN},
        {"Horizontal component of tension", "kN", s.fairlead_horizontal / N_per_kN},
        {"Vertical component of tension", "kN", s.fairlead_vertical / N_per_kN},
        {"Tension at anchor", "kN", s.anchor_tension / N_per_kN},
        {"Horizontal distance to anchor", "m", s.horizontal_distance},
        {"Length on seabed", "m", s.length_on_seabed},
        {"Suspended length", "m", s.suspended_length},
        {"Horizontal projection of suspended length", "m", s.suspended_horizontal},
        {"Vertical projection of suspended length", "m", s.suspended_vertical},
        {"Angle at upper end from vertical", "deg", s.top_angle_from_vertical * deg_per_rad},
    };
    for (const auto& row : rows) {
        EXPECT_TRUE(
            is_close(value_in(find(lines, row.label), row.unit), row.expected, 0.0, f82_atol))
            << row.label;
    }
}

TEST_F(LineDataBlock, PrintsTheSolutionInKilonewtonsMetresAndDegrees) {
    expect_block_shows(block, solution);
    // Guard against a test that passes on zeros: the case has real tension, touchdown and angle.
    EXPECT_GT(solution.fairlead_tension, 1.0e5);
    EXPECT_GT(solution.length_on_seabed, 10.0);
    EXPECT_GT(solution.top_angle_from_vertical, 0.1);
    EXPECT_TRUE(
        is_close(value_in(find(labelled_lines(block), "Horizontal distance to anchor"), "m"),
                 1800.0,
                 0.0,
                 f82_atol));
}

TEST(LineData, PrintsTheAnchorLoadOfATighterLine) {
    // 100 m further out the friction no longer takes all the tension: the anchor is loaded.
    const auto s = line::solve_line_ends(chain_line(), {1900.0, 20.0, 420.0});
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_GT(s.anchor_tension, 1.0e5);
    expect_block_shows(line_data_block(1, s), s);
}

TEST_F(LineDataBlock, MethodNameGoesIntoTheTitle) {
    EXPECT_EQ(lines_of(line_data_block(1, solution, "FEM"))[0],
              " * COMPUTATION OF LINE DATA (FEM - analysis) *");
}

TEST(LineData, OneConnectionLinePerJointAnchorSideFirst) {
    const auto s = line::solve_line_ends(composite_line(), composite_ends);
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(s.joint_tensions.size(), 2u);
    const auto block = line_data_block(2, s);
    const auto lines = labelled_lines(block);
    EXPECT_EQ(lines.size(), 13u) << block;
    EXPECT_TRUE(
        is_close(value_in(find(lines, "Tension at connection between segments 1 and 2"), "kN"),
                 s.joint_tensions[0] / N_per_kN,
                 0.0,
                 f82_atol));
    EXPECT_TRUE(
        is_close(value_in(find(lines, "Tension at connection between segments 2 and 3"), "kN"),
                 s.joint_tensions[1] / N_per_kN,
                 0.0,
                 f82_atol));
    EXPECT_LT(block.find("segments 1 and 2"), block.find("segments 2 and 3"));
    EXPECT_GT(s.joint_tensions[0], 1.0e5); // a real tension, so that N vs kN would show
    EXPECT_LT(s.joint_tensions[0], s.joint_tensions[1]); // anchor side first: tension grows upward
    for (const auto& l : lines_of(block)) {
        if (l.find(':') != std::string::npos) {
            EXPECT_EQ(l.find(':'), colon_column - 1) << l;
        }
    }
}

TEST(LineData, JointLabelsOfTwoDigitSegmentsKeepTheColumn) {
    line::LineSolution s;
    s.status = SolveStatus::converged;
    s.joint_tensions.assign(11, 1.0e6); // 12 segments
    const auto block = line_data_block(1, s);
    std::size_t joints = 0;
    for (const auto& l : lines_of(block)) {
        if (l.find("Tension at connection") == std::string::npos) continue;
        ++joints;
        EXPECT_EQ(l.find(':'), colon_column - 1) << l;
        EXPECT_EQ(l.substr(colon_column - 1), ":  1000.00 kN") << l;
    }
    EXPECT_EQ(joints, 11u);
    EXPECT_NE(block.find("segments 8 and 9"), std::string::npos);
    EXPECT_NE(block.find("segments 11 and 12"), std::string::npos);
}

TEST(LineData, SlackLineSaysSoWithTheSolversMessage) {
    const auto s = line::solve_line_ends(chain_line(), {100.0, 20.0, 420.0});
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(s.regime, line::LineRegime::slack);
    const auto lines = lines_of(line_data_block(1, s));
    ASSERT_FALSE(lines.empty());
    const std::string& note = lines.back();
    EXPECT_EQ(note.rfind(" ** Slack line:", 0), 0u) << note;
    EXPECT_NE(note.find(s.message.substr(1)), std::string::npos) << note << " / " << s.message;
    // The converged values are still printed above it.
    EXPECT_NE(lines[3].find("Line tension"), std::string::npos);
}

TEST(LineData, UnconvergedSolutionPrintsNoValues) {
    line::LineSolution s;
    s.status = SolveStatus::numerical_failure;
    s.message = "anchor closure error 3 m after 60 iterations";
    const auto block = line_data_block(4, s);
    EXPECT_EQ(block.find("Line tension"), std::string::npos);
    EXPECT_NE(
        block.find("*** Line data not found: anchor closure error 3 m after 60 iterations ***"),
        std::string::npos)
        << block;
}

// ---------------------------------------------------------------------------------------------
// JSON

TEST(LineSolutionJson, HasExactlyTheKeysInSI) {
    const auto s = line::solve_line_ends(composite_line(), composite_ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const auto j = line_solution_json(3, s);
    const std::set<std::string> expected_keys = {"line",
                                                 "fairlead_tension",
                                                 "fairlead_horizontal",
                                                 "fairlead_vertical",
                                                 "anchor_tension",
                                                 "anchor_horizontal",
                                                 "anchor_vertical",
                                                 "horizontal_distance",
                                                 "length_on_seabed",
                                                 "suspended_length",
                                                 "top_angle_from_vertical",
                                                 "joint_tensions",
                                                 "vertical_span",
                                                 "suspended_horizontal",
                                                 "suspended_vertical",
                                                 "regime",
                                                 "stiffness",
                                                 "iterations",
                                                 "residual",
                                                 "method",
                                                 "status",
                                                 "message"};
    std::set<std::string> keys;
    for (const auto& item : j.items())
        keys.insert(item.key());
    EXPECT_EQ(keys, expected_keys);

    EXPECT_EQ(j["line"].get<int>(), 3);
    const struct {
        const char* key;
        double value;
    } values[] = {{"fairlead_tension", s.fairlead_tension},
                  {"fairlead_horizontal", s.fairlead_horizontal},
                  {"fairlead_vertical", s.fairlead_vertical},
                  {"anchor_tension", s.anchor_tension},
                  {"anchor_horizontal", s.anchor_horizontal},
                  {"anchor_vertical", s.anchor_vertical},
                  {"horizontal_distance", s.horizontal_distance},
                  {"length_on_seabed", s.length_on_seabed},
                  {"suspended_length", s.suspended_length},
                  {"top_angle_from_vertical", s.top_angle_from_vertical},
                  {"vertical_span", s.vertical_span},
                  {"suspended_horizontal", s.suspended_horizontal},
                  {"suspended_vertical", s.suspended_vertical},
                  {"residual", s.residual}};
    for (const auto& v : values)
        EXPECT_DOUBLE_EQ(j[v.key].get<double>(), v.value) << v.key;
    EXPECT_EQ(j["joint_tensions"].get<std::vector<double>>(),
              std::vector<double>(s.joint_tensions.begin(), s.joint_tensions.end()));
    EXPECT_EQ(j["iterations"].get<int>(), s.iterations);
    EXPECT_EQ(j["regime"], "touchdown");
    EXPECT_EQ(j["method"], "newton");
    EXPECT_EQ(j["status"], "converged");
    EXPECT_EQ(j["message"], s.message);
    ASSERT_EQ(j["stiffness"].size(), 2u);
    for (int r = 0; r < 2; ++r) {
        ASSERT_EQ(j["stiffness"][r].size(), 2u);
        for (int c = 0; c < 2; ++c)
            EXPECT_DOUBLE_EQ(j["stiffness"][r][c].get<double>(), s.stiffness(r, c));
    }
    EXPECT_GT(j["stiffness"][0][0].get<double>(), 0.0); // dH/dx, not the transpose's zero
    // SI, not kN: the tension is the struct's number of newtons.
    EXPECT_GT(j["fairlead_tension"].get<double>(), 1.0e5);
    // Survives a text round trip with full precision.
    const auto back = nlohmann::json::parse(j.dump());
    EXPECT_EQ(back["fairlead_tension"].get<double>(), s.fairlead_tension);
}

TEST(LineSolutionJson, RegimeNames) {
    line::LineSolution s;
    s.regime = line::LineRegime::slack;
    s.method = line::LineMethod::bracketing;
    EXPECT_EQ(line_solution_json(1, s)["regime"], "slack");
    EXPECT_EQ(line_solution_json(1, s)["method"], "bracketing");
    s.regime = line::LineRegime::fully_suspended;
    s.method = line::LineMethod::tension_given;
    EXPECT_EQ(line_solution_json(1, s)["regime"], "fully_suspended");
    EXPECT_EQ(line_solution_json(1, s)["method"], "tension_given");
}

TEST(LinesReport, EveryLinesBlockAndTheJsonList) {
    const auto s = line::solve_line_ends(composite_line(), composite_ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const std::vector<SolvedLine> lines = {{3, s, false}, {8, s, true}};
    EXPECT_EQ(lines_report(lines),
              line_data_block(3, s, "CAT") + '\n' + line_data_block(8, s, "table") + '\n');
    const auto j = lines_json(lines);
    ASSERT_EQ(j.size(), 1u);
    ASSERT_EQ(j.at("lines").size(), 2u);
    EXPECT_EQ(j["lines"][0], line_solution_json(3, s));
    EXPECT_EQ(j["lines"][1], line_solution_json(8, s));
    EXPECT_EQ(lines_json({}).dump(), R"({"lines":[]})");
}

// ---------------------------------------------------------------------------------------------
// Characteristics

constexpr double tmax = 3.0e6; // [N]

class CharacteristicReport : public ::testing::Test {
protected:
    void SetUp() override {
        one = line::compute_characteristic(chain_line(), 20.0, 420.0, 12, tmax, 1);
        two = line::compute_characteristic(chain_line(), 20.0, 420.0, 5, tmax, 2);
        ASSERT_TRUE(one.ok()) << one.message;
        ASSERT_TRUE(two.ok()) << two.message;
    }
    line::ComputedCharacteristic one, two;
};

// Checks a §8.10 data row against the point: seven numbers, kN where the header says so.
void expect_row(const std::string& row, const line::CharacteristicPoint& p) {
    std::istringstream in(row);
    double v[7] = {};
    for (double& x : v)
        ASSERT_TRUE(in >> x) << row;
    const double expected[7] = {p.horizontal_distance,
                                p.tension / N_per_kN,
                                p.horizontal / N_per_kN,
                                p.transverse / N_per_kN,
                                p.vertical / N_per_kN,
                                p.suspended_length,
                                p.anchor_tension / N_per_kN};
    for (int k = 0; k < 7; ++k)
        EXPECT_TRUE(is_close(v[k], expected[k], 0.0, f82_atol)) << row;
}

TEST_F(CharacteristicReport, TableHasTitleHeadersAndOneRowPerPoint) {
    const auto lines = lines_of(characteristic_table(1, one));
    ASSERT_EQ(lines.size(), 2u + 1u + 2u + 2u + 12u);
    EXPECT_EQ(lines[0], " * LINE CHARACTERISTIC NO.  1 *");
    EXPECT_EQ(lines[1], " ------------------------------");
    // The model that made the table.
    const auto model = labelled_lines(lines[2]);
    ASSERT_EQ(model.size(), 1u) << lines[2];
    EXPECT_EQ(model[0].label, "Model");
    EXPECT_EQ(model[0].value, " catenary (LINPTY 2), still water"); // after ": "
    EXPECT_EQ(lines[3].find(':'), colon_column - 1);
    EXPECT_TRUE(is_close(value_in(labelled_lines(lines[3])[0], "m"), 20.0, 0.0, f82_atol));
    EXPECT_TRUE(is_close(value_in(labelled_lines(lines[4])[0], "m"), 420.0, 0.0, f82_atol));
    EXPECT_EQ(lines[5],
              " Hor. dist.  Tension  Hor. comp.  Transv. comp.  Vert. comp.  Susp. "
              "length  Anchor force");
    EXPECT_EQ(lines[6],
              "    (m)       (kN)      (kN)         (kN)           (kN)          (m)"
              "           (kN)");
    for (std::size_t k = 0; k < 12; ++k)
        expect_row(lines[7 + k], one.levels[0].rows[k]);
    // Each number ends under the end of its heading.
    const std::string& row = lines[7 + 11];
    for (std::size_t end : {11u, 20u, 32u, 47u, 60u, 74u, 88u}) {
        EXPECT_NE(row[end - 1], ' ') << row;
        if (end < row.size()) {
            EXPECT_EQ(row[end], ' ') << row;
        }
    }
    EXPECT_EQ(row.size(), lines[5].size());
}

TEST_F(CharacteristicReport, TwoLevelsGiveTwoTablesWithTheirDepths) {
    const auto text = characteristic_table(12, two);
    const auto lines = lines_of(text);
    EXPECT_EQ(lines[0], " * LINE CHARACTERISTIC NO. 12 *");
    std::vector<std::size_t> headings;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].rfind(" Hor. dist.", 0) == 0) headings.push_back(i);
    ASSERT_EQ(headings.size(), 2u) << text;
    for (std::size_t k = 0; k < 2; ++k) {
        const auto& level = two.levels[k];
        const auto labelled = labelled_lines(
            lines[headings[k] - 3] + "\n" + lines[headings[k] - 2] + "\n" + lines[headings[k] - 1]);
        ASSERT_EQ(labelled.size(), 3u) << text;
        EXPECT_EQ(labelled[0].label, "Vertical level");
        EXPECT_EQ(std::stoi(labelled[0].value), static_cast<int>(k + 1));
        EXPECT_EQ(labelled[1].label, "Fairlead depth");
        EXPECT_TRUE(is_close(value_in(labelled[1], "m"), level.fairlead_depth, 0.0, f82_atol));
        EXPECT_EQ(labelled[2].label, "Anchor depth");
        EXPECT_TRUE(is_close(value_in(labelled[2], "m"), level.anchor_depth, 0.0, f82_atol));
        for (std::size_t r = 0; r < level.rows.size(); ++r)
            expect_row(lines[headings[k] + 2 + r], level.rows[r]);
    }
    EXPECT_NE(two.levels[0].fairlead_depth, two.levels[1].fairlead_depth);
}

TEST(CharacteristicTable, DirectTableHasNoDepths) {
    const std::vector<line::CharacteristicPoint> rows = {
        {1000.0, 1.2e6, 1.0e6, 5.0e4, 6.0e5, 700.0, 8.0e5},
        {1100.0, 2.4e6, 2.1e6, 0.0, 1.1e6, 900.0, 1.9e6},
    };
    const auto lines = lines_of(characteristic_table(3, rows));
    ASSERT_EQ(lines.size(), 7u);
    EXPECT_EQ(lines[0], " * LINE CHARACTERISTIC NO.  3 *");
    EXPECT_EQ(labelled_lines(lines[2])[0].value, " given table (LINPTY 1)");
    EXPECT_EQ(lines[3].rfind(" Hor. dist.", 0), 0u);
    expect_row(lines[5], rows[0]);
    expect_row(lines[6], rows[1]);
    EXPECT_EQ(lines[5],
              "    1000.00  1200.00     1000.00          50.00       600.00        "
              "700.00        800.00");
}

TEST(CharacteristicTable, FailureIsStated) {
    line::ComputedCharacteristic c;
    c.status = SolveStatus::numerical_failure;
    c.message = "vertical level 1: TMAX 1 N is not above the lowest tension";
    const auto text = characteristic_table(1, c);
    EXPECT_NE(text.find("*** Line characteristic not computed: vertical level 1: TMAX"),
              std::string::npos)
        << text;
}

TEST_F(CharacteristicReport, AFiniteElementTableThatStoppedShowsItsRowsAndWhy) {
    line::ComputedCharacteristic partial = one;
    partial.model = line::CharacteristicModel::finite_element;
    partial.status = SolveStatus::numerical_failure;
    partial.message = "vertical level 1: row 3 (tension 5e+05 N) not solved";
    const auto text = characteristic_table(1, partial);
    EXPECT_NE(text.find("finite-element statics (LINPTY 3), still water"), std::string::npos)
        << text;
    EXPECT_NE(text.find("*** Line characteristic not computed: vertical level 1: row 3"),
              std::string::npos)
        << text;
    std::size_t rows = 0;
    for (const auto& l : lines_of(text)) {
        const auto first = l.find_first_not_of(' ');
        if (first != std::string::npos && std::isdigit(static_cast<unsigned char>(l[first])))
            ++rows;
    }
    EXPECT_EQ(rows, partial.levels[0].rows.size()) << text;
    const auto j = characteristic_json(1, partial);
    EXPECT_EQ(j["model"].get<std::string>(), "finite_element");
    EXPECT_FALSE(j["converged"].get<bool>());
    EXPECT_EQ(j["failure"].get<std::string>(), partial.message);
    const auto csv = lines_of(characteristic_csv(partial));
    ASSERT_EQ(csv.size(), 1u + partial.levels[0].rows.size());
    EXPECT_TRUE(csv[1].ends_with(",finite_element")) << csv[1];
}

const std::string csv_header = "level,horizontal_distance_m,tension_kN,horizontal_kN,transverse_kN,"
                               "vertical_kN,suspended_length_m,anchor_tension_kN,model";

TEST_F(CharacteristicReport, CsvHasTheHeaderAndOneRowPerPoint) {
    const auto lines = lines_of(characteristic_csv(two));
    ASSERT_EQ(lines.size(), 1u + 2u * 5u);
    EXPECT_EQ(lines[0], csv_header);
    for (std::size_t k = 0; k < 2; ++k) {
        for (std::size_t r = 0; r < 5; ++r) {
            const auto f = split(lines[1 + 5 * k + r], ',');
            ASSERT_EQ(f.size(), 9u);
            EXPECT_EQ(f[0], std::to_string(k + 1));
            EXPECT_EQ(f[8], "catenary");
            const auto& p = two.levels[k].rows[r];
            const double expected[7] = {p.horizontal_distance,
                                        p.tension / N_per_kN,
                                        p.horizontal / N_per_kN,
                                        p.transverse / N_per_kN,
                                        p.vertical / N_per_kN,
                                        p.suspended_length,
                                        p.anchor_tension / N_per_kN};
            for (int c = 0; c < 7; ++c)
                EXPECT_TRUE(is_close(std::stod(f[c + 1]), expected[c], g9_rtol, 1e-12)) << f[c + 1];
        }
    }
    EXPECT_EQ(lines_of(characteristic_csv(one)).size(), 13u);
}

TEST(CharacteristicCsv, DirectTableIsLevelOneWithNineDigits) {
    const std::vector<line::CharacteristicPoint> rows = {
        {1234.56789012, 1234567.891, 1.0e6, 0.0, 6.0e5, 700.25, 8.0e5}};
    const auto lines = lines_of(characteristic_csv(rows));
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0], csv_header);
    EXPECT_EQ(lines[1], "1,1234.56789,1234.56789,1000,0,600,700.25,800,given_table");
}

TEST_F(CharacteristicReport, JsonIsSI) {
    const auto j = characteristic_json(5, two);
    EXPECT_EQ(j["characteristic"].get<int>(), 5);
    EXPECT_EQ(j["model"].get<std::string>(), "catenary");
    EXPECT_TRUE(j["converged"].get<bool>());
    EXPECT_FALSE(j.contains("failure"));
    EXPECT_DOUBLE_EQ(j["least_tension"].get<double>(), two.least_tension);
    ASSERT_EQ(j["levels"].size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        const auto& level = j["levels"][k];
        EXPECT_DOUBLE_EQ(level["fairlead_depth"].get<double>(), two.levels[k].fairlead_depth);
        EXPECT_DOUBLE_EQ(level["anchor_depth"].get<double>(), two.levels[k].anchor_depth);
        ASSERT_EQ(level["rows"].size(), two.levels[k].rows.size());
        for (std::size_t r = 0; r < two.levels[k].rows.size(); ++r) {
            const auto& p = two.levels[k].rows[r];
            const auto& row = level["rows"][r];
            EXPECT_EQ(row.size(), 7u);
            EXPECT_DOUBLE_EQ(row["horizontal_distance"].get<double>(), p.horizontal_distance);
            EXPECT_DOUBLE_EQ(row["tension"].get<double>(), p.tension);
            EXPECT_DOUBLE_EQ(row["horizontal"].get<double>(), p.horizontal);
            EXPECT_DOUBLE_EQ(row["transverse"].get<double>(), p.transverse);
            EXPECT_DOUBLE_EQ(row["vertical"].get<double>(), p.vertical);
            EXPECT_DOUBLE_EQ(row["suspended_length"].get<double>(), p.suspended_length);
            EXPECT_DOUBLE_EQ(row["anchor_tension"].get<double>(), p.anchor_tension);
        }
    }
}

TEST(CharacteristicJson, DirectTableIsOneLevelAtTheFairleadDepth) {
    const std::vector<line::CharacteristicPoint> rows = {
        {1500.0, 1.2e6, 1.0e6, 0.0, 6.6e5, 700.0, 8.0e5},
        {1600.0, 2.0e6, 1.8e6, 0.0, 8.7e5, 800.0, 1.6e6}};
    const auto j = characteristic_json(5, rows, 20.0);
    EXPECT_EQ(j["characteristic"].get<int>(), 5);
    EXPECT_EQ(j["model"].get<std::string>(), "given_table");
    EXPECT_EQ(j["least_tension"].get<double>(), 0.0);
    ASSERT_EQ(j["levels"].size(), 1u);
    EXPECT_EQ(j["levels"][0]["fairlead_depth"].get<double>(), 20.0);
    EXPECT_EQ(j["levels"][0]["anchor_depth"].get<double>(), 20.0);
    ASSERT_EQ(j["levels"][0]["rows"].size(), 2u);
    EXPECT_EQ(j["levels"][0]["rows"][1]["tension"].get<double>(), 2.0e6); // N, as given
}

// ---------------------------------------------------------------------------------------------
// Profile

TEST(LineProfileCsv, OneRowPerNodeInKilonewtons) {
    const auto line = composite_line();
    const auto s = line::solve_line_ends(line, composite_ends);
    ASSERT_TRUE(s.ok()) << s.message;
    const auto profile = line::line_profile(line, composite_ends, s);
    ASSERT_GT(profile.size(), 10u);
    const auto lines = lines_of(line_profile_csv(profile));
    ASSERT_EQ(lines.size(), profile.size() + 1);
    EXPECT_EQ(lines[0], "arc_length_m,x_m,depth_m,tension_kN,segment");
    for (std::size_t i = 0; i < profile.size(); ++i) {
        const auto f = split(lines[i + 1], ',');
        ASSERT_EQ(f.size(), 5u);
        const auto& p = profile[i];
        EXPECT_TRUE(is_close(std::stod(f[0]), p.arc_length, g9_rtol, 1e-9));
        EXPECT_TRUE(is_close(std::stod(f[1]), p.x, g9_rtol, 1e-9));
        EXPECT_TRUE(is_close(std::stod(f[2]), p.depth, g9_rtol, 1e-9));
        EXPECT_TRUE(is_close(std::stod(f[3]), p.tension / N_per_kN, g9_rtol, 1e-12));
        EXPECT_EQ(std::stoi(f[4]), p.segment);
    }
    EXPECT_GT(profile.back().tension, 1.0e5); // so that N vs kN would show
}

} // namespace
} // namespace hawser::report

namespace hawser::report {
namespace {

TEST(LineData, DirectCharacteristicPrintsNoGeometryItHasNot) {
    std::vector<line::CharacteristicPoint> rows;
    for (int k = 0; k < 5; ++k)
        rows.push_back({1000.0 + 50.0 * k,
                        1.0e6 + 2.0e5 * k,
                        8.0e5 + 1.5e5 * k,
                        0.0,
                        6.0e5 + 1.0e5 * k,
                        800.0 + 20.0 * k,
                        1.0e5 * k});
    const line::TableCharacteristic table(rows);
    const auto text = line_data_block(8, table.solution_at(1100.0), "table");
    EXPECT_NE(text.find("Length on seabed ............................ :      n/a"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("Line tension ................................ :  1400.00 kN"),
              std::string::npos)
        << text;
}

} // namespace
} // namespace hawser::report
