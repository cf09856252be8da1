#include "hawser/report/json.hpp"

#include <string>

namespace hawser::report {

std::string_view to_string(line::LineRegime regime) noexcept {
    switch (regime) {
    case line::LineRegime::fully_suspended:
        return "fully_suspended";
    case line::LineRegime::touchdown:
        return "touchdown";
    case line::LineRegime::slack:
        return "slack";
    }
    return "unknown";
}

std::string_view to_string(line::LineMethod method) noexcept {
    switch (method) {
    case line::LineMethod::newton:
        return "newton";
    case line::LineMethod::bracketing:
        return "bracketing";
    case line::LineMethod::tension_given:
        return "tension_given";
    case line::LineMethod::table:
        return "table";
    }
    return "unknown";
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
    return {{"characteristic", number},
            {"least_tension", characteristic.least_tension},
            {"levels", std::move(levels)}};
}

} // namespace hawser::report
