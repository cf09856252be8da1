#pragma once
// Tables of the transient motion after lines break (manual 2.5.2, 3.7.10; dialogue.md 8.6): the
// extremes of the run, the motion of the followed point and the time series; their CSV and JSON
// forms. Text in kN, m and degrees; CSV in the units its header names; JSON in SI. Nothing is
// printed here.
//
// Writers of `hawser transient`: transient_report (text), transient_csv, transient_json.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "hawser/core/vec.hpp"
#include "hawser/mooring/transient.hpp"
#include "hawser/tension/transient_tension.hpp"

namespace hawser::report {

/// " * TRANSIENT MOTION *": the broken lines, the largest tension, the least safety factor and
/// the largest offset with their times; the point block (point_motion_block) when the run has
/// steps; then the time series (time, X1, X2, heading, largest tension, the point's X1 and X2).
[[nodiscard]] std::string transient_report(const mooring::TransientResult& result,
                                           const mooring::TransientOptions& options);

/// The manual's PRINT RESULTS of TRANSIENT MOTION OF SELECTED POINT (dialogue.md 8.6): the
/// point, its largest offset along the direction, and its largest and least distance from the
/// fixed point, each with its time.
[[nodiscard]] std::string point_motion_block(const Vec3& point,
                                             const mooring::PointMotionSummary& motion);

/// CSV `time_s,x1_m,x2_m,heading_deg,tension_line<n>_N...,point_x1_m,point_x2_m,point_x3_m`, one
/// row per step, `%.9g`.
[[nodiscard]] std::string transient_csv(const mooring::TransientResult& result);

/// {"broken_lines", "point" (vessel axes), "time", "pose": [{x1, ..., heading}, ...], "lines":
/// [{"line", "tension": [...]}], "point_track": [[X1, X2, X3], ...], "max_tension": {"value",
/// "time", "line"}, "min_safety_factor": {...} (null without one), "max_offset": {...},
/// "point_motion": {"direction", "fixed_point", "max_offset_along", "max_distance",
/// "min_distance", "max_offset"}, "final_pose", "converged", "message", "steps"}; SI (m, N,
/// rad, s), global axes but the point.
[[nodiscard]] nlohmann::json transient_json(const mooring::TransientResult& result,
                                            const mooring::TransientOptions& options);

/// MAXIMUM TENSION DURING TRANSIENT MOTION (dialogue.md 8.6, manual 3.7.10): the largest
/// quasi-static tension and its time, and the same with the significant WF, LF and LF + WF motion
/// added, each with its safety factor; or why it could not be computed.
/// "Maximum tension in line <T> kN at time <t> s": the largest fairlead tension [kN] of row
/// `row` of `result.tensions` and its time [s]; "" without that row's tensions.
[[nodiscard]] std::string transient_line_maximum(const mooring::TransientResult& result,
                                                 std::size_t row);

[[nodiscard]] std::string transient_tension_block(const tension::TransientTensionMaximum& maximum);
/// {"line", "time", "quasi_static", "with_wf", "with_lf", "with_lf_and_wf" (each {"tension",
/// "safety_factor"}), "wf_offset", "lf_offset", "breaking_strength", "status", "message"}; SI.
[[nodiscard]] nlohmann::json
transient_tension_json(const tension::TransientTensionMaximum& maximum);

/// "vessel kept at its last position (X1 m N, X2 m E, heading deg): <file>" (for stderr).
[[nodiscard]] std::string final_position_note(const Vec6& pose, std::string_view file);

} // namespace hawser::report
