#pragma once
// Tables of the positioning system (manual 3.7.1, 3.7.2): its stiffness at a pose, and the
// restoring force against offset and the restoring moment against heading rotation (lines,
// thrusters and ATA); their CSV and JSON forms. Text in kN, kNm and degrees, the stiffness
// matrix in SI; CSV and JSON in SI. Nothing is printed here.
//
// Writers of each result: the stiffness of `hawser stiffness`: stiffness_report (text),
// stiffness_json; a restoring curve: restoring_report (text), restoring_csv, restoring_json; a
// yaw restoring curve: yaw_restoring_report (text), yaw_restoring_csv, yaw_restoring_json.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::report {

/// " * POSITIONING SYSTEM STIFFNESS (<vessel|global> axes, about the vessel origin) *", the
/// units, and the matrix (surge, sway, yaw in 3-DOF; all six in 6-DOF) in %14.5g.
[[nodiscard]] std::string
stiffness_report(const Mat6& stiffness, DofModel dof, mooring::StiffnessAxes axes);

/// {"order": ["surge", "sway", "yaw"] (or all six), "stiffness": [[...], ...]}; SI (N/m, N/rad,
/// N m/m, N m/rad).
[[nodiscard]] nlohmann::json stiffness_json(const Mat6& stiffness, DofModel dof);

/// " * RESTORING FORCE, OFFSET TOWARDS <direction> DEG *": per offset the surge, sway and yaw
/// force (vessel axes) and the largest line tension. `direction`: global, from north clockwise
/// [rad].
[[nodiscard]] std::string restoring_report(double direction,
                                           const std::vector<mooring::PositioningPoint>& points);

/// CSV `offset_m,surge_N,sway_N,yaw_Nm,tension_line<n>_N...`, one row per offset, `%.9g`.
[[nodiscard]] std::string restoring_csv(const std::vector<mooring::PositioningPoint>& points,
                                        const std::vector<mooring::LineState>& lines);

/// {"direction" [rad], "offsets" [m], "force": [[surge, sway, yaw], ...] (vessel axes [N, N m]),
/// "lines": [{"line", "tension": [...] [N]}]}.
[[nodiscard]] nlohmann::json restoring_json(double direction,
                                            const std::vector<mooring::PositioningPoint>& points,
                                            const std::vector<mooring::LineState>& lines);

/// "offset <x> m: <message>" for each point that failed (for stderr).
[[nodiscard]] std::string restoring_failures(const std::vector<mooring::PositioningPoint>& points);

/// " * RESTORING MOMENT, HEADING ROTATION *": per rotation (in degrees) the surge, sway and yaw
/// force (vessel axes) and the largest line tension.
[[nodiscard]] std::string
yaw_restoring_report(const std::vector<mooring::PositioningPoint>& points);

/// CSV `rotation_deg,surge_N,sway_N,yaw_Nm,tension_line<n>_N...`, one row per rotation, `%.9g`.
[[nodiscard]] std::string yaw_restoring_csv(const std::vector<mooring::PositioningPoint>& points,
                                            const std::vector<mooring::LineState>& lines);

/// {"rotation" [rad], "force": [[surge, sway, yaw], ...] (vessel axes [N, N m]), "lines":
/// [{"line", "tension": [...] [N]}]}.
[[nodiscard]] nlohmann::json
yaw_restoring_json(const std::vector<mooring::PositioningPoint>& points,
                   const std::vector<mooring::LineState>& lines);

/// "rotation <x> deg: <message>" for each point that failed (for stderr).
[[nodiscard]] std::string
yaw_restoring_failures(const std::vector<mooring::PositioningPoint>& points);

} // namespace hawser::report
