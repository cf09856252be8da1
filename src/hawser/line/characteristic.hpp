#pragma once
// Line characteristics (manual 2.6.1.3, 3.6.1): fairlead tension, its components, suspended length
// and anchor force tabulated against the horizontal distance between the line's ends, from the
// least possible tension (the line hanging straight down) to TMAX, for one or two vertical levels.

#include <string>
#include <vector>

#include "hawser/core/interp.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/line/catenary.hpp"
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

struct ComputedCharacteristic {
    std::vector<CharacteristicLevel> levels;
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
