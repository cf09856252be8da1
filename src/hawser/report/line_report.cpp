#include "hawser/report/line_report.hpp"

#include <cctype>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

// The joint label of the manual; from joint 9 on it no longer fits before the colon, and the
// shorter form keeps the colon in column 48 up to three-digit segment numbers.
std::string joint_label(std::size_t lower_segment) {
    std::string label = fmt::format(
        "Tension at connection between segments {} and {}", lower_segment, lower_segment + 1);
    if (label.size() + 1 >= colon_column)
        label = fmt::format(
            "Tension at connection of segments {} and {}", lower_segment, lower_segment + 1);
    return label;
}

std::string capitalised(std::string text) {
    if (!text.empty())
        text.front() = static_cast<char>(std::toupper(static_cast<unsigned char>(text.front())));
    return text;
}

// Column headings of §8.10; each number is right-justified to the end of its heading.
constexpr std::string_view characteristic_heading = " Hor. dist.  Tension  Hor. comp.  Transv. "
                                                    "comp.  Vert. comp.  Susp. length  Anchor "
                                                    "force\n";
constexpr std::string_view characteristic_units = "    (m)       (kN)      (kN)         (kN)"
                                                  "           (kN)          (m)           (kN)\n";
constexpr int characteristic_decimals = 2;

std::string characteristic_rows(const std::vector<line::CharacteristicPoint>& rows) {
    constexpr int d = characteristic_decimals;
    std::string text{characteristic_heading};
    text += characteristic_units;
    for (const auto& p : rows) {
        text += fixed(p.horizontal_distance, 11, d);
        text += fixed(p.tension / units::kN, 9, d);
        text += fixed(p.horizontal / units::kN, 12, d);
        text += fixed(p.transverse / units::kN, 15, d);
        text += fixed(p.vertical / units::kN, 13, d);
        text += fixed(p.suspended_length, 14, d);
        text += fixed(p.anchor_tension / units::kN, 14, d);
        text += '\n';
    }
    return text;
}

std::string characteristic_title(int number) {
    return title_block(fmt::format("LINE CHARACTERISTIC NO.{:3d}", number));
}

constexpr std::string_view characteristic_csv_header =
    "level,horizontal_distance_m,tension_kN,horizontal_kN,transverse_kN,vertical_kN,"
    "suspended_length_m,anchor_tension_kN,model\n";

void append_csv_rows(std::string& csv,
                     std::size_t level,
                     const std::vector<line::CharacteristicPoint>& rows,
                     line::CharacteristicModel model) {
    for (const auto& p : rows) {
        csv += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n",
                           level,
                           p.horizontal_distance,
                           p.tension / units::kN,
                           p.horizontal / units::kN,
                           p.transverse / units::kN,
                           p.vertical / units::kN,
                           p.suspended_length,
                           p.anchor_tension / units::kN,
                           line::characteristic_model_name(model));
    }
}

std::string characteristic_model_line(line::CharacteristicModel model) {
    return labelled_line("Model", line::characteristic_model_text(model));
}

} // namespace

std::string
line_data_block(int line_number, const line::LineSolution& solution, std::string_view method) {
    const auto& s = solution;
    std::string text = title_block(fmt::format("COMPUTATION OF LINE DATA ({} - analysis)", method));
    text += labelled_line("Line number", fmt::format("{:8d}", line_number));
    if (!s.ok()) {
        text += fmt::format(" *** Line data not found: {} ***\n", s.message);
        return text;
    }
    text += labelled_value("Line tension", s.fairlead_tension / units::kN, "kN");
    text +=
        labelled_value("Horizontal component of tension", s.fairlead_horizontal / units::kN, "kN");
    text += labelled_value("Vertical component of tension", s.fairlead_vertical / units::kN, "kN");
    text += labelled_value("Tension at anchor", s.anchor_tension / units::kN, "kN");
    text += labelled_value("Horizontal distance to anchor", s.horizontal_distance, "m");
    // A characteristic table holds no geometry beyond the suspended length: say so rather
    // than print zeros.
    const bool table = s.method == line::LineMethod::table;
    const auto length_line = [&](std::string_view label, double value) {
        return table ? labelled_line(label, "     n/a (direct characteristic)")
                     : labelled_value(label, value, "m");
    };
    text += length_line("Length on seabed", s.length_on_seabed);
    text += labelled_value("Suspended length", s.suspended_length, "m");
    text += length_line("Horizontal projection of suspended length", s.suspended_horizontal);
    text += length_line("Vertical projection of suspended length", s.suspended_vertical);
    text += labelled_value(
        "Angle at upper end from vertical", units::to_degrees(s.top_angle_from_vertical), "deg");
    for (std::size_t j = 0; j < s.joint_tensions.size(); ++j)
        text += labelled_value(joint_label(j + 1), s.joint_tensions[j] / units::kN, "kN");
    if (s.regime == line::LineRegime::slack)
        text += fmt::format(" ** {} **\n", capitalised(s.message));
    return text;
}

std::string lines_report(const std::vector<SolvedLine>& lines) {
    std::string text;
    for (const auto& l : lines) {
        const bool fem = l.solution.method == line::LineMethod::finite_element;
        text += line_data_block(l.number,
                                l.solution,
                                l.table ? "table"
                                : fem   ? "FEM"
                                        : "CAT") +
                '\n';
    }
    return text;
}

nlohmann::json lines_json(const std::vector<SolvedLine>& lines) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& l : lines)
        all.push_back(line_solution_json(l.number, l.solution));
    return {{"lines", all}};
}

nlohmann::json line_solution_json(int line, const line::LineSolution& s) {
    const auto& K = s.stiffness;
    return {
        {"line", line},
        {"fairlead_tension", s.fairlead_tension},
        {"fairlead_horizontal", s.fairlead_horizontal},
        {"fairlead_vertical", s.fairlead_vertical},
        {"anchor_tension", s.anchor_tension},
        {"anchor_horizontal", s.anchor_horizontal},
        {"anchor_vertical", s.anchor_vertical},
        {"horizontal_distance", s.horizontal_distance},
        {"length_on_seabed", s.length_on_seabed},
        {"suspended_length", s.suspended_length},
        {"top_angle_from_vertical", s.top_angle_from_vertical},
        {"joint_tensions", s.joint_tensions},
        {"vertical_span", s.vertical_span},
        {"suspended_horizontal", s.suspended_horizontal},
        {"suspended_vertical", s.suspended_vertical},
        {"regime", std::string(to_string(s.regime))},
        {"stiffness", {{K(0, 0), K(0, 1)}, {K(1, 0), K(1, 1)}}},
        {"iterations", s.iterations},
        {"residual", s.residual},
        {"method", std::string(to_string(s.method))},
        {"status", std::string(hawser::to_string(s.status))},
        {"message", s.message},
    };
}

std::string characteristic_table(int characteristic_number,
                                 const line::ComputedCharacteristic& characteristic) {
    std::string text = characteristic_title(characteristic_number);
    text += characteristic_model_line(characteristic.model);
    const auto& levels = characteristic.levels;
    for (std::size_t k = 0; k < levels.size(); ++k) {
        if (k > 0) text += '\n';
        if (levels.size() > 1 || !characteristic.ok())
            text += labelled_line("Vertical level", fmt::format("{:8d}", k + 1));
        text += labelled_value("Fairlead depth", levels[k].fairlead_depth, "m");
        text += labelled_value("Anchor depth", levels[k].anchor_depth, "m");
        text += characteristic_rows(levels[k].rows);
    }
    if (!characteristic.ok())
        text +=
            fmt::format(" *** Line characteristic not computed: {} ***\n", characteristic.message);
    return text;
}

std::string characteristic_table(int characteristic_number,
                                 const std::vector<line::CharacteristicPoint>& rows) {
    return characteristic_title(characteristic_number) +
           characteristic_model_line(line::CharacteristicModel::given_table) +
           characteristic_rows(rows);
}

std::string characteristic_csv(const line::ComputedCharacteristic& characteristic) {
    std::string csv{characteristic_csv_header};
    for (std::size_t k = 0; k < characteristic.levels.size(); ++k)
        append_csv_rows(csv, k + 1, characteristic.levels[k].rows, characteristic.model);
    return csv;
}

std::string characteristic_csv(const std::vector<line::CharacteristicPoint>& rows) {
    std::string csv{characteristic_csv_header};
    append_csv_rows(csv, 1, rows, line::CharacteristicModel::given_table);
    return csv;
}

nlohmann::json characteristic_json(int number, const line::ComputedCharacteristic& characteristic) {
    auto levels = nlohmann::json::array();
    for (const auto& level : characteristic.levels) {
        auto rows = nlohmann::json::array();
        for (const auto& p : level.rows) {
            rows.push_back({
                {"horizontal_distance", p.horizontal_distance},
                {"tension", p.tension},
                {"horizontal", p.horizontal},
                {"transverse", p.transverse},
                {"vertical", p.vertical},
                {"suspended_length", p.suspended_length},
                {"anchor_tension", p.anchor_tension},
            });
        }
        levels.push_back({{"fairlead_depth", level.fairlead_depth},
                          {"anchor_depth", level.anchor_depth},
                          {"rows", std::move(rows)}});
    }
    nlohmann::json j{{"characteristic", number},
                     {"model", line::characteristic_model_name(characteristic.model)},
                     {"converged", characteristic.ok()},
                     {"least_tension", characteristic.least_tension},
                     {"levels", std::move(levels)}};
    if (!characteristic.ok()) j["failure"] = characteristic.message;
    return j;
}

nlohmann::json characteristic_json(int number,
                                   const std::vector<line::CharacteristicPoint>& rows,
                                   double fairlead_depth) {
    line::ComputedCharacteristic given;
    given.levels.push_back({fairlead_depth, fairlead_depth, rows});
    given.status = SolveStatus::converged;
    given.model = line::CharacteristicModel::given_table;
    return characteristic_json(number, given);
}

std::string line_profile_csv(const std::vector<line::ProfilePoint>& profile) {
    std::string csv = "arc_length_m,x_m,depth_m,tension_kN,segment\n";
    for (const auto& p : profile)
        csv += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{}\n",
                           p.arc_length,
                           p.x,
                           p.depth,
                           p.tension / units::kN,
                           p.segment);
    return csv;
}

} // namespace hawser::report
