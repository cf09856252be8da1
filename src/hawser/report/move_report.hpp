#pragma once
// Tables of a vessel move (dialogue.md 5.9 item 4, manual 3.7.4, 3.4.3.9): the position before
// and after, and " * LINE TENSIONS AFTER MOVE *" (tension before and after, horizontal distance,
// winch run, azimuth, safety factor); and their JSON form in SI. Nothing is printed here.
//
// Writers of `hawser move`: move_report (text), move_json.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "hawser/core/dof.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::report {

/// " * VESSEL MOVED *": the mode, the position and heading before and after (X3, roll and pitch
/// in 6-DOF); then " * LINE TENSIONS AFTER MOVE *". A failed move says so with its message; one
/// stopped before the lines were solved at the new position lists only the lines that stopped it.
/// With `equilibrium` (of the moved system), a blank line and its position block, line tensions
/// and force balance follow.
[[nodiscard]] std::string move_report(const mooring::MoveResult& move,
                                      DofModel dof,
                                      const std::optional<mooring::Equilibrium>& equilibrium);

/// {"mode", "converged", "message", "iterations", "residual", "pose_before": {...},
/// "pose_after": {...}, "force_order", "force_before": [...], "force_after": [...] (vessel axes,
/// the force-table order), "lines": [{"line", "intact", "winch_operable", "tension_before",
/// "tension_after", "distance_before", "distance_after", "azimuth_before", "azimuth_after"
/// (global bearings [rad]), "anchor_before", "anchor_after", "projection", "winch_change",
/// "winch_run", "safety_factor", "status"}]}; with `equilibrium` also "equilibrium":
/// equilibrium_state_json. SI.
[[nodiscard]] nlohmann::json move_json(const mooring::MoveResult& move,
                                       DofModel dof,
                                       const std::optional<mooring::Equilibrium>& equilibrium);

} // namespace hawser::report
