#pragma once
// Mooring lines placed around the vessel (manual 3.4.3.1, Table 3-1): where each fairlead and
// anchor is in global axes, and the line solved there. INILIN 1 gives the fairlead tension and
// the line's horizontal angle, INILIN 2 the horizontal distance and angle, INILIN 3 the anchor.

#include <memory>
#include <optional>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/env/current.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/line/fem_statics.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

/// The current profile on the lines (theory.md 2.2.3), ready for the line solvers: checked
/// once, each level's velocity (north, east) kept, interpolated as env::profile_current does
/// (component by component, zero above the first level and below the last).
class LineCurrent {
public:
    /// Throws InputError as env::validate.
    explicit LineCurrent(const env::Current& current);
    /// The velocity (north, east) at `depth` below still water [m/s].
    [[nodiscard]] Vec2 at(double depth) const;
    [[nodiscard]] bool empty() const noexcept { return depths_.empty(); }

private:
    std::vector<double> depths_;
    std::vector<Vec2> velocities_;
};

/// The line current of a sea state's current: null without a profile. Throws as LineCurrent.
[[nodiscard]] std::shared_ptr<const LineCurrent> make_line_current(const env::Current& current);

/// The current of `current` in the axes of a line whose x axis is the global horizontal unit
/// vector `plane` (north, east), y to its left, z up, at a depth [m/s]; none (still water) when
/// `current` is null or empty.
[[nodiscard]] line::CurrentAt
current_in_line_axes(const std::shared_ptr<const LineCurrent>& current, const Vec2& plane);
/// The rotation from the axes of a line with x axis `plane` to global axes (north, east,
/// down); its columns are the line's x, y and z [-].
[[nodiscard]] Mat3 line_axes_to_global(const Vec2& plane);

/// How the lines with a make-up are solved beyond the catenary's options.
struct LineSolveOptions {
    line::CatenaryOptions catenary;
    /// The finite-element model of LINPTY 3 lines (its water density also that of the drag on
    /// ICURLI = 1 catenary lines: the case file's [constants]).
    line::FemOptions fem;
    /// The current on the lines with ICURLI = 1; null: still water.
    std::shared_ptr<const LineCurrent> current;
};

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
    bool finite_element = false;    ///< LINPTY = 3: solved by line/fem_statics
    bool current_on_line = false;   ///< ICURLI = 1: the current acts on the line
    std::vector<line::FemSegmentDrag> drag; ///< DIA, CDN, CDL per segment (lines with a make-up)
    /// The x axis of the line's axes (line/fem_statics.hpp): the global horizontal unit vector
    /// (north, east) from the anchor towards the fairlead where the line was placed. A
    /// finite-element line is solved in these fixed axes at every pose, its fairlead off the x
    /// axis when the vessel moves sideways; y is to the left, z up.
    Vec2 plane{1.0, 0.0};
    /// The finite-element solution where the line was placed (LINPTY 3): its 3-D shape, and
    /// where a solve at another pose starts.
    std::shared_ptr<const line::FemStaticSolution> fem;

    [[nodiscard]] bool is_table() const { return table.has_value(); }
    [[nodiscard]] line::LineEnds ends() const;
    /// The anchor's depth, or for a direct-table line (which has none) the fairlead's: a line
    /// of no vertical span (global) [m].
    [[nodiscard]] double anchor_depth_or_fairlead() const {
        return anchor_depth.value_or(fairlead.z());
    }
    /// The current on this line in its axes (x along `plane`, y to its left, z up) at a depth
    /// [m/s]; none (still water) when ICURLI = 0 or `current` is null or empty.
    [[nodiscard]] line::CurrentAt
    current_at(const std::shared_ptr<const LineCurrent>& current) const;
    /// The rotation from the line's axes to global axes (columns: x, y, z of the line) [-].
    [[nodiscard]] Mat3 line_to_global() const;
};

/// The finite-element problem of a line with its fairlead at `fairlead` in the line's axes (as
/// solve_fem_at): its make-up, segment drag, the current of `options` where the line has
/// ICURLI = 1, and `start` (null: LineState::fem). The input points into `state`.
[[nodiscard]] line::FemLineInput fem_line_input(const LineState& state,
                                                const Vec3& fairlead,
                                                const LineSolveOptions& options,
                                                const line::FemStaticSolution* start = nullptr);
/// A finite-element line solved with its fairlead at `fairlead` in the line's axes (x along
/// LineState::plane from the anchor, y to the left, z up from the anchor), in the current of
/// `options`, from `start` (a solution of the same line nearby; null: LineState::fem).
[[nodiscard]] line::FemStaticSolution solve_fem_at(const LineState& state,
                                                   const Vec3& fairlead,
                                                   const LineSolveOptions& options,
                                                   const line::FemStaticSolution* start = nullptr);

/// Global position of a point given in vessel axes (x1 bow, x2 starboard, x3 down).
[[nodiscard]] Vec3 to_global(const VesselPosition& vessel, const Vec3& local);

/// Places and solves one line. Throws InputError for references the file cannot satisfy and for
/// a direct table the line layer refuses (at the characteristic's record), and ConvergenceError
/// naming the line when its solve fails.
[[nodiscard]] LineState initialise_line(const MooringSystem& system,
                                        const LineData& data,
                                        const line::CatenaryOptions& options = {});

/// The same with the finite-element model and the current on the lines of `options`: a
/// LINPTY 3 line is placed by the finite-element model (the tension-given problem for INILIN 1).
[[nodiscard]] LineState
initialise_line(const MooringSystem& system, const LineData& data, const LineSolveOptions& options);

/// Every line of the system, in file order.
[[nodiscard]] std::vector<LineState> initialise_lines(const MooringSystem& system,
                                                      const line::CatenaryOptions& options = {});
[[nodiscard]] std::vector<LineState> initialise_lines(const MooringSystem& system,
                                                      const LineSolveOptions& options);

/// The line solved with a given fairlead tension (its anchor moving along its direction).
[[nodiscard]] line::LineSolution solve_with_tension(const LineState& state,
                                                    double tension,
                                                    const line::CatenaryOptions& options = {});
/// The line solved with a given horizontal distance between its ends.
[[nodiscard]] line::LineSolution solve_with_distance(const LineState& state,
                                                     double horizontal_distance,
                                                     const line::CatenaryOptions& options = {});
/// The same two with the finite-element model for a LINPTY 3 line (its fairlead in its vertical
/// plane, LineState::plane) in the current of `options`; the catenary otherwise.
[[nodiscard]] line::LineSolution
solve_with_tension(const LineState& state, double tension, const LineSolveOptions& options);
[[nodiscard]] line::LineSolution solve_with_distance(const LineState& state,
                                                     double horizontal_distance,
                                                     const LineSolveOptions& options);

} // namespace hawser::mooring
