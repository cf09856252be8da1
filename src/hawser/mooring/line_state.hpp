#pragma once
// Mooring lines placed around the vessel (manual 3.4.3.1, Table 3-1): where each fairlead and
// anchor is in global axes, and the line solved there. INILIN 1 gives the fairlead tension and
// the line's horizontal angle, INILIN 2 the horizontal distance and angle, INILIN 3 the anchor.

#include <optional>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

/// One line at the vessel's position.
struct LineState {
    int number = 0;
    int characteristic = 0;
    bool intact = true;
    /// INILIN: what a reset of the vessel position keeps (manual 3.4.3.9, mooring/moves.hpp).
    LineInitialisation initialisation = LineInitialisation::fairlead_tension;
    bool winch_operable = false; ///< IWIRUN = 1: a winch move may change the line's length
    /// Global, at the pose where the line was last placed (the initial position, or where a move
    /// put the vessel) [m].
    Vec3 fairlead{0.0, 0.0, 0.0};
    /// The fairlead in vessel axes (TPX1, TPX2, TPX3; TPX3 = 0 for a direct-table line): what
    /// moves with the vessel when its pose changes [m].
    Vec3 fairlead_local{0.0, 0.0, 0.0};
    Vec2 anchor{0.0, 0.0};              ///< global, horizontal [m]
    std::optional<double> anchor_depth; ///< global [m]; unknown for a direct-table line
    double azimuth = 0.0;               ///< global direction fairlead -> anchor, from north [rad]
    double winch_run = 0.0; ///< line hauled in by the winch (shortens the top segment) [m]
    /// The make-up with the winch run applied (empty for a direct-table line).
    line::LineModel model;
    std::optional<line::TableCharacteristic> table; ///< LINPTY = 1
    line::LineSolution solution;                    ///< where the line was last placed
    double breaking_strength = 0.0; ///< weakest segment, or LD-2 BRKSTR for a table line [N]

    [[nodiscard]] bool is_table() const { return table.has_value(); }
    [[nodiscard]] line::LineEnds ends() const;
};

/// Global position of a point given in vessel axes (x1 bow, x2 starboard, x3 down).
[[nodiscard]] Vec3 to_global(const VesselPosition& vessel, const Vec3& local);

/// Places and solves one line. Throws InputError for references the file cannot satisfy and for
/// a direct table the line layer refuses (at the characteristic's record), and ConvergenceError
/// naming the line when its solve fails.
[[nodiscard]] LineState initialise_line(const MooringSystem& system,
                                        const LineData& data,
                                        const line::CatenaryOptions& options = {});

/// Every line of the system, in file order.
[[nodiscard]] std::vector<LineState> initialise_lines(const MooringSystem& system,
                                                      const line::CatenaryOptions& options = {});

/// The line solved with a given fairlead tension (its anchor moving along its direction).
[[nodiscard]] line::LineSolution solve_with_tension(const LineState& state,
                                                    double tension,
                                                    const line::CatenaryOptions& options = {});
/// The line solved with a given horizontal distance between its ends.
[[nodiscard]] line::LineSolution solve_with_distance(const LineState& state,
                                                     double horizontal_distance,
                                                     const line::CatenaryOptions& options = {});

} // namespace hawser::mooring
