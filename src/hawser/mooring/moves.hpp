#pragma once
// Moving the moored vessel (manual 2.6.1.5, 3.4.3.9, 3.7.4; docs/theory/moves.md): to a new pose
// with the winches locked (lines keep their lengths, tensions follow from the geometry), by
// running the winches (3-DOF: each line's length changes by the projection of its fairlead's
// move on its direction, which keeps its tension as far as that projection allows), and a reset
// of the vessel position that re-places every line according to its INILIN. Also the persistent
// breaking and restoring of lines, and the mooring system whose initialisation reproduces a set
// of placed lines (what the next analysis of a moved system starts from).
//
// Every function is pure: the lines in, the moved lines and a report out. A line that cannot be
// solved at the new pose does not throw: the result carries its status and a message naming the
// line and its closure error.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

/// How the vessel was moved.
enum class MoveMode {
    winches_locked,  ///< lines keep their lengths (manual 3.7.4, 2.)
    winches_running, ///< lengths change by the fairleads' moves along the lines (3.7.4, 1.)
    reset,           ///< RESET VESSEL POSITION: lines re-placed by their INILIN (3.4.3.9)
};

/// "winches locked", "winches running", "reset".
[[nodiscard]] std::string_view to_string(MoveMode mode) noexcept;

/// One line before and after a move.
struct LineMove {
    int number = 0;
    bool intact = true;
    bool winch_operable = false;       ///< IWIRUN = 1
    double tension_before = 0.0;       ///< fairlead tension; 0 for a broken line [N]
    double tension_after = 0.0;        ///< fairlead tension; 0 for a broken or failed line [N]
    double distance_before = 0.0;      ///< horizontal, fairlead to anchor [m]
    double distance_after = 0.0;       ///< horizontal, fairlead to anchor [m]
    double azimuth_before = 0.0;       ///< global direction fairlead -> anchor, from north [rad]
    double azimuth_after = 0.0;        ///< the same after the move [rad]
    Vec2 anchor_before = Vec2::Zero(); ///< global (north, east) [m]
    Vec2 anchor_after = Vec2::Zero();  ///< global; moves only in a reset (INILIN 1, 2) [m]
    /// The fairlead's horizontal move projected on the line's direction before the move, positive
    /// towards the anchor (the line slackens) [m].
    double projection = 0.0;
    /// Line hauled in by this move (negative: paid out): the projection for a running winch that
    /// may be operated, else 0 [m].
    double winch_change = 0.0;
    double winch_run = 0.0;                      ///< hauled in in all, after the move [m]
    std::optional<double> safety_factor;         ///< breaking strength / tension after the move [-]
    SolveStatus status = SolveStatus::converged; ///< of the line's solve after the move
    double residual = 0.0;                       ///< its closure error [m]
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The outcome of a move (style.md E1: status, iterations, residual, message).
struct MoveResult {
    MoveMode mode = MoveMode::winches_locked;
    Vec6 pose_before = Vec6::Zero();
    Vec6 pose_after = Vec6::Zero();
    /// The lines after the move, placed at pose_after (fairlead, azimuth and solution there):
    /// what every later analysis of the moved system uses.
    std::vector<LineState> lines;
    std::vector<LineMove> moves; ///< per line, input order
    MooringForce force_before;   ///< the lines' force at pose_before
    MooringForce force_after;    ///< the moved lines' force at pose_after
    SolveStatus status = SolveStatus::converged;
    int iterations = 0;    ///< line-solver iterations after the move, summed
    double residual = 0.0; ///< largest closure error after the move [m]
    std::string message;   ///< "12 lines moved ..." or every failed line with its numbers
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Forces the vessel from `from` to `to` with the winches locked: the anchors stay, the lines
/// keep their lengths, and their tensions follow from the new geometry (the force is
/// mooring_force(lines, to)). In 6-DOF (options.dof.six()) heave, roll and pitch of `to` move the
/// fairleads too; in 3-DOF they are ignored.
[[nodiscard]] MoveResult move_with_winches_locked(const std::vector<LineState>& lines,
                                                  const Vec6& from,
                                                  const Vec6& to,
                                                  const PositioningOptions& options = {});

/// Moves the vessel from `from` by `by` = (dx1 north, dx2 east [m], dpsi [rad]) by running the
/// winches (manual 3.7.4; 3-DOF only: status invalid_input with options.dof.six()). Each intact
/// line whose winch may be operated hauls in the projection s = (f' - f) . e of its fairlead's
/// horizontal move on its direction e (fairlead -> anchor) before the move (pays out -s when the
/// fairlead moved away from the anchor): its winch run (line hauled in, taken off the top
/// segment) grows by s. The anchors stay. A line the winch
/// cannot shorten that far (the winch run would reach the top segment's length) is refused
/// (status invalid_input, naming the line).
[[nodiscard]] MoveResult move_by_winches(const std::vector<LineState>& lines,
                                         const Vec6& from,
                                         const Vec3& by,
                                         const PositioningOptions& options = {});

/// RESET VESSEL POSITION (manual 3.4.3.9): the vessel is put at `to` and every line (broken ones
/// too) is re-placed as initialise_lines places it, from its state at `from`: INILIN 1 keeps the
/// fairlead tension and the line's horizontal angle relative to the vessel (the anchor moves),
/// INILIN 2 keeps the horizontal distance and the angle (the anchor moves), INILIN 3 keeps the
/// anchor (the tension changes). Winch runs are kept.
[[nodiscard]] MoveResult reset_vessel_position(const std::vector<LineState>& lines,
                                               const Vec6& from,
                                               const Vec6& to,
                                               const PositioningOptions& options = {});

/// Every line placed at `pose` with its anchor and length unchanged (the lines of a locked move
/// without the report). A broken line is placed too, for a later restore; a line that fails to
/// solve keeps the failed solution, with its status.
[[nodiscard]] std::vector<LineState> place_lines(const std::vector<LineState>& lines,
                                                 const Vec6& pose,
                                                 const PositioningOptions& options = {});

/// Marks the lines `numbers` broken (intact = false) or restored (true). Every analysis given
/// these lines afterwards (mooring_force, the equilibrium, the stiffness, restoring curves, the
/// transient) treats a broken line as carrying no force. Throws InputError naming a
/// number that is not a line.
void set_lines_intact(std::vector<LineState>& lines, std::span<const int> numbers, bool intact);

/// The mooring system whose initialisation (initialise_lines) at `pose` gives `lines` placed at
/// `pose`: VESSEL POSITION = pose (x1, x2, x3, heading; roll and pitch have no place in the file)
/// and every line's LINE DATA with its INILIN kept and the values that reproduce it there: ALFA
/// and TENS (INILIN 1), ALFA and XHOR (INILIN 2), the anchor (INILIN 3; also for an INILIN 1 line
/// without a solution there), the winch run and INTACT. Throws InputError at
/// "mooring_system_at(lines)" when a line of `lines` is not in `system`.
[[nodiscard]] MooringSystem mooring_system_at(const MooringSystem& system,
                                              const std::vector<LineState>& lines,
                                              const Vec6& pose);

} // namespace hawser::mooring
