#pragma once
// JSON forms of single-line results, in SI (N, m, rad), for the command line's JSON output.

#include <string_view>

#include <nlohmann/json.hpp>

#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"

namespace hawser::report {

/// "fully_suspended", "touchdown" or "slack".
[[nodiscard]] std::string_view to_string(line::LineRegime regime) noexcept;
/// "newton", "bracketing", "tension_given" or "table".
[[nodiscard]] std::string_view to_string(line::LineMethod method) noexcept;

/// One line's solution: `line`, the fairlead and anchor tensions and components, the distances,
/// lengths and projections, `top_angle_from_vertical`, `joint_tensions` (anchor side first),
/// `regime`, `stiffness` ([[dH/dx, dH/dz], [dV/dx, dV/dz]] in N/m), `iterations`, `residual` (m)
/// and `method`. All values SI.
[[nodiscard]] nlohmann::json line_solution_json(int line, const line::LineSolution& solution);

/// A computed characteristic: `characteristic` (its number), `least_tension` and `levels`, each
/// with `fairlead_depth`, `anchor_depth` and `rows` of the seven CharacteristicPoint quantities
/// (`horizontal_distance`, `tension`, `horizontal`, `transverse`, `vertical`, `suspended_length`,
/// `anchor_tension`). All values SI.
[[nodiscard]] nlohmann::json
characteristic_json(int number, const line::ComputedCharacteristic& characteristic);

} // namespace hawser::report
