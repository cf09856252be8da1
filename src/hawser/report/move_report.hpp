#pragma once
// Tables of a vessel move (dialogue.md 5.9 item 4, manual 3.7.4, 3.4.3.9): the position before
// and after, and " * LINE TENSIONS AFTER MOVE *" (tension before and after, horizontal distance,
// winch run, azimuth, safety factor); and their JSON form in SI. Nothing is printed here.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/mooring/moves.hpp"

namespace hawser::report {

/// " * VESSEL MOVED *": the mode, the position and heading before and after (X3, roll and pitch
/// in 6-DOF); then " * LINE TENSIONS AFTER MOVE *". A failed move says so with its message; one
/// stopped before the lines were solved at the new position lists only the lines that stopped it.
[[nodiscard]] std::string move_tables(const mooring::MoveResult& move, bool six_dof);

/// {"mode", "converged", "message", "iterations", "residual", "pose_before": {...},
/// "pose_after": {...}, "force_before": [...], "force_after": [...] (vessel axes, the force-table
/// order), "lines": [{"line", "intact", "winch_operable", "tension_before", "tension_after",
/// "distance_before", "distance_after", "azimuth_before_deg", "azimuth_after_deg",
/// "anchor_before", "anchor_after", "projection", "winch_change", "winch_run",
/// "safety_factor", "status"}]}; SI.
[[nodiscard]] nlohmann::json move_json(const mooring::MoveResult& move, bool six_dof);

/// {"x1", "x2", "x3", "roll", "pitch", "heading"} of a pose; SI (m, rad).
[[nodiscard]] nlohmann::json pose_json(const Vec6& pose);

} // namespace hawser::report
