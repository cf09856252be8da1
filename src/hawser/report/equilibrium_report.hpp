#pragma once
// Tables of the equilibrium position (dialogue.md 5.9 item 5, 8.9): the position, the
// environmental forces there, the line tensions with their safety factors, the force balance and
// the thruster forces; and their JSON form in SI. Nothing is printed here.
//
// Writers of `hawser equilibrium`: equilibrium_report (text), equilibrium_json. The blocks and
// equilibrium_state_json are their parts, which move_report and move_json share.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "hawser/core/dof.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::report {

/// The equilibrium report: the position block, the reference point block (when there is a
/// point), the environmental forces at equilibrium, the line tensions, the force balance and
/// the thruster forces (when there are thrusters or an ATA), separated by blank lines.
[[nodiscard]] std::string
equilibrium_report(const mooring::Equilibrium& equilibrium,
                   DofModel dof,
                   const std::optional<mooring::ReferencePointForce>& reference_point);

/// equilibrium_state_json plus "reference_point": reference_point_json, or null without a
/// point.
[[nodiscard]] nlohmann::json
equilibrium_json(const mooring::Equilibrium& equilibrium,
                 DofModel dof,
                 const std::optional<mooring::ReferencePointForce>& reference_point);

/// "*** Equilibrium position not found ***" and the solver's message (for stderr, by the
/// analyses that cannot go on without the equilibrium).
[[nodiscard]] std::string equilibrium_not_found(const mooring::Equilibrium& equilibrium);

/// " * EQUILIBRIUM POSITION *": X1, X2 (Z, roll, pitch in 6-DOF), heading, offset and its
/// direction; a failed solve prints "*** Equilibrium position not found ***" and the solver's
/// message, then the best position found.
[[nodiscard]] std::string equilibrium_position_block(const mooring::Equilibrium& equilibrium,
                                                     DofModel dof);

/// " * LINE TENSIONS AT EQUILIBRIUM *": per line the fairlead tension, horizontal and vertical
/// components, horizontal distance, global azimuth, the safety factor at the fairlead and the
/// least over the segments; broken and failed lines say so.
[[nodiscard]] std::string
line_tensions_table(const mooring::MooringForce& mooring,
                    std::string_view title = "LINE TENSIONS AT EQUILIBRIUM");

/// " * STATIC FORCE FROM MOORING SYSTEM *" (dialogue.md 5.9 item 2): the lines' force on the
/// vessel at `mooring`'s pose, vessel axes (surge, sway, yaw; all six in 6-DOF) in kN and kNm,
/// then line_tensions_table of the lines there (title "LINE TENSIONS").
[[nodiscard]] std::string mooring_force_table(const mooring::MooringForce& mooring, DofModel dof);

/// " * FORCE BALANCE *": mooring, thrusters, environment, hydrostatics (6-DOF) and the residual.
[[nodiscard]] std::string force_balance_table(const mooring::StaticForces& forces, DofModel dof);

/// " * THRUSTER FORCES *": each thruster's force, direction and utilisation, and the ATA's
/// demand and saturation. Empty when there are neither thrusters nor an ATA.
[[nodiscard]] std::string thruster_forces_table(const mooring::ThrustForces& thrust);

/// {"converged", "message", "iterations", "residual", "pose": {...}, "offset",
/// "offset_direction", "forces": {"order", "mooring", "thrusters", "wind", "current",
/// "wave_drift", "fixed", "hydrostatic", "total"}, "lines": [{"line", "intact", "tension",
/// "horizontal", "vertical", "horizontal_distance", "azimuth", "safety_factor",
/// "least_segment_safety_factor", "regime", "status"}]}; SI (directions are global bearings in
/// [0, 2 pi) rad), forces in vessel axes.
[[nodiscard]] nlohmann::json equilibrium_state_json(const mooring::Equilibrium& equilibrium,
                                                    DofModel dof);

/// " * REFERENCE POINT *" (manual 3.4.3.8, 3.7.5): the point in vessel axes, its global position
/// and its offset from its position at the initial pose, global axes (X3 in 6-DOF), and its
/// horizontal offset and direction.
[[nodiscard]] std::string reference_point_block(const mooring::ReferencePointForce& point,
                                                DofModel dof);

/// {"point": [x, y, z], "position": [X1, X2, X3], "offset": [dX1, dX2, dX3],
/// "horizontal_offset", "offset_direction" (global bearing [rad]), "force": [...]} (mooring force
/// about the point, vessel axes); SI.
[[nodiscard]] nlohmann::json reference_point_json(const mooring::ReferencePointForce& point,
                                                  DofModel dof);

} // namespace hawser::report
