#include "hawser/report/json.hpp"

#include <cmath>
#include <numbers>

#include "hawser/core/constants.hpp"
#include "hawser/report/force_columns.hpp"

namespace hawser::report {

namespace {
using constants::full_circle;
} // namespace

std::string dump(const nlohmann::json& j) {
    // Texts from files (identification, curve names) may be Latin-1: an invalid UTF-8 byte
    // becomes U+FFFD instead of an exception (decisions D-191).
    return j.dump(json_indent, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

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
    case line::LineMethod::finite_element:
        return "finite_element";
    }
    return "unknown";
}

nlohmann::json pose_json(const Vec6& p) {
    return {{"x1", p[0]},
            {"x2", p[1]},
            {"x3", p[2]},
            {"roll", p[3]},
            {"pitch", p[4]},
            {"heading", p[5]}};
}

nlohmann::json force_order_json(DofModel dof) {
    nlohmann::json order = nlohmann::json::array();
    for_force_columns(dof, [&](const ForceColumn& c) { order.push_back(c.json); });
    return order;
}

nlohmann::json force_components_json(const Vec6& force, DofModel dof) {
    nlohmann::json a = nlohmann::json::array();
    for_force_columns(dof, [&](const ForceColumn& c) { a.push_back(force[c.component]); });
    return a;
}

nlohmann::json vec3_json(const Vec3& v) {
    return nlohmann::json::array({v[0], v[1], v[2]});
}

nlohmann::json optional_json(const std::optional<double>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

double bearing(double radians) {
    double b = std::fmod(radians, full_circle);
    if (b < 0.0) b += full_circle;
    return b < full_circle ? b : 0.0; // -1e-17 + 2 pi rounds to 2 pi
}

} // namespace hawser::report
