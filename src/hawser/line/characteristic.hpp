#pragma once
// Line characteristics (manual 2.6.1.3, 3.6.1): fairlead tension, its components, suspended length
// and anchor force tabulated against the horizontal distance between the line's ends, from the
// least possible tension (the line hanging straight down) to TMAX, for one or two vertical levels.

#include <string>
#include <vector>

#include "hawser/core/interp.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/fem_statics.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::line {

/// The table for one vertical level.
struct CharacteristicLevel {
    double fairlead_depth = 0.0; ///< global, down positive [m]
    double anchor_depth = 0.0;   ///< global, down positive [m]
    std::vector<CharacteristicPoint> rows;
};

/// The rows a computed characteristic may have: MIMOSA's NPOCHA range (formats.md LC-2), the same
/// as the mooring file's (io::mooring_limits::max_table_points); each row is one line solve.
namespace characteristic_limits {
inline constexpr int min_points = 3;
inline constexpr int max_points = 40;
} // namespace characteristic_limits

struct CharacteristicOptions {
    /// The second vertical level (NVL = 2) has its fairlead this much deeper than the first,
    /// i.e. a vertical span this much smaller [m].
    double second_level_offset = 10.0;
    /// Lowest tension of the table; 0 = the least possible tension (line hanging straight down)
    /// [N].
    double min_tension = 0.0;
    CatenaryOptions catenary;
};

/// The model a characteristic table comes from.
enum class CharacteristicModel {
    given_table,    ///< LINPTY 1: the table of the mooring file
    catenary,       ///< LINPTY 2: the catenary (CAT) in still water
    finite_element, ///< LINPTY 3: the finite-element statics (line/fem_statics.hpp) in still water
};

/// The model's name in CSV and JSON: "given_table", "catenary", "finite_element".
[[nodiscard]] const char* characteristic_model_name(CharacteristicModel model);
/// The model as the text report says it ("finite-element statics (LINPTY 3), still water").
[[nodiscard]] const char* characteristic_model_text(CharacteristicModel model);

struct ComputedCharacteristic {
    /// The levels tabulated; when a finite-element row fails, the level it failed in holds the
    /// rows solved before it (status and message say where it failed).
    std::vector<CharacteristicLevel> levels;
    CharacteristicModel model = CharacteristicModel::catenary;
    double least_tension = 0.0; ///< of the first level [N]
    SolveStatus status = SolveStatus::invalid_input;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Tabulates `points` rows (characteristic_limits: 3..40) evenly spaced in fairlead tension from
/// the least possible tension (or options.min_tension) to `max_tension`, for `levels` vertical
/// levels (1 or 2).
[[nodiscard]] ComputedCharacteristic
compute_characteristic(const LineModel& line,
                       double fairlead_depth,
                       double anchor_depth,
                       int points,
                       double max_tension,
                       int levels,
                       const CharacteristicOptions& options = {});

/// The same table by the finite-element statics of a LINPTY 3 line (manual 2.6.1.1.2), in still
/// water: a characteristic is a property of the line, not of a sea state. The rows are at the
/// catenary's tensions (evenly spaced from the least possible tension, the line hanging straight
/// down, to `max_tension`). Each row above the least tension is the tension-given problem
/// (solve_fem_line_tension), solved from TMAX downwards, each started from the shape of the row
/// above it; the least-tension row is the hanging line of solve_hanging_line (a vertical line,
/// the rest straight on the seabed: no horizontal force, which the bars cannot balance, and the
/// same statics in every model). `model`: the make-up with the NEL of each segment. A row that
/// does not solve ends the level there: status numerical_failure, the rows solved (those above
/// it) kept, and a message naming the vertical level, the row, its tension [N], the last
/// horizontal distance tried [m] and the solver's residual [N]. model = finite_element.
[[nodiscard]] ComputedCharacteristic
compute_fem_characteristic(const LineModel& model,
                           double fairlead_depth,
                           double anchor_depth,
                           int points,
                           double max_tension,
                           int levels,
                           const CharacteristicOptions& options = {},
                           const FemOptions& fem = {});

/// A characteristic table used through interpolation (LINPTY = 1, manual 2.6.1.3): every column
/// is a monotone cubic (PCHIP) of the horizontal distance, extended linearly with the end slopes
/// beyond the table (callers check in_range() and warn).
class TableCharacteristic {
public:
    /// Throws InputError at "TableCharacteristic(rows)" unless there are at least 3 rows of
    /// finite numbers with strictly increasing distance and tension.
    explicit TableCharacteristic(std::vector<CharacteristicPoint> rows);

    [[nodiscard]] CharacteristicPoint at(double horizontal_distance) const;
    /// dT/dx and dH/dx at a distance [N/m].
    [[nodiscard]] double tension_slope(double horizontal_distance) const;
    [[nodiscard]] double horizontal_slope(double horizontal_distance) const;
    /// The distance at which the fairlead tension is `tension` [m]. Throws InputError at
    /// "TableCharacteristic::distance_for_tension(tension)" for a tension beyond the table where
    /// the table's end slope is zero (no distance gives it).
    [[nodiscard]] double distance_for_tension(double tension) const;
    [[nodiscard]] bool in_range(double horizontal_distance) const;
    /// The quantities of a line solution at a distance (method = table, no joints, no profile).
    [[nodiscard]] LineSolution solution_at(double horizontal_distance) const;
    [[nodiscard]] const std::vector<CharacteristicPoint>& rows() const { return rows_; }

private:
    std::vector<CharacteristicPoint> rows_;
    MonotoneCubic tension_, horizontal_, transverse_, vertical_, suspended_, anchor_;
};

/// One row of a characteristic from a line solution.
[[nodiscard]] CharacteristicPoint characteristic_point(const LineSolution& solution);

} // namespace hawser::line
