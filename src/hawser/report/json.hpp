#pragma once
// What every JSON writer of report/ shares: the document text, and the JSON forms of the values
// that several results carry (a pose, a force in the force tables' order, an optional number, a
// direction, the names of the line solver's enums). Every JSON hawser writes is SI: m, N, N m,
// kg, s and rad; degrees and kN appear only in the text tables.

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"

namespace hawser::report {

/// Indentation of every JSON document hawser writes.
inline constexpr int json_indent = 2;

/// The text of the JSON document `j`: indented by json_indent, ending in '\n'. A string that is
/// not valid UTF-8 (a Latin-1 text from a file) has each invalid byte replaced by U+FFFD.
[[nodiscard]] std::string dump(const nlohmann::json& j);

/// "fully_suspended", "touchdown" or "slack".
[[nodiscard]] std::string_view to_string(line::LineRegime regime) noexcept;
/// "newton", "bracketing", "tension_given" or "table".
[[nodiscard]] std::string_view to_string(line::LineMethod method) noexcept;

/// {"x1", "x2", "x3", "roll", "pitch", "heading"} of a pose; SI (m, rad).
[[nodiscard]] nlohmann::json pose_json(const Vec6& pose);

/// The names of the force components in the force tables' order: ["surge", "sway", "yaw"] in
/// the 3-DOF model, all six in the 6-DOF model.
[[nodiscard]] nlohmann::json force_order_json(DofModel dof);

/// A force (vessel or global axes) in the order of force_order_json [N, N m].
[[nodiscard]] nlohmann::json force_components_json(const Vec6& force, DofModel dof);

/// [x, y, z].
[[nodiscard]] nlohmann::json vec3_json(const Vec3& v);

/// The number, or null.
[[nodiscard]] nlohmann::json optional_json(const std::optional<double>& value);

/// A direction `radians` as a bearing in [0, 2 pi) [rad].
[[nodiscard]] double bearing(double radians);

} // namespace hawser::report
