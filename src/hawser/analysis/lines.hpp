#pragma once
// Single-line analyses (manual 3.6): every line at its initialised position, or solved at a given
// fairlead tension or horizontal distance, its profile; and the characteristic table of a line.

#include <optional>
#include <string>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/mooring/line_state.hpp"

namespace hawser::analysis {

struct LineRequest {
    std::optional<int> line;        ///< one line (InputError, field "line", if absent)
    std::optional<double> tension;  ///< solve at this fairlead tension [N]
    std::optional<double> distance; ///< solve at this horizontal distance [m]
    bool profile = false;           ///< also the line's profile (NotApplicable for a direct table)
};

/// One line's answer.
struct LineAnswer : AnalysisStatus {
    int number = 0;
    bool table = false; ///< a direct characteristic (LINPTY = 1): no make-up, no profile
    line::LineSolution solution;
    line::LineEnds ends;                     ///< of the solution
    std::vector<line::ProfilePoint> profile; ///< anchor to fairlead, when asked for
};

struct LineDataAnalysis : AnalysisStatus {
    std::vector<LineAnswer> lines; ///< in file order; each with its own status
    int failures = 0;              ///< lines that did not solve (or have no profile)
};

/// The lines of `c` (all, or request.line) as asked. A line that fails is reported with its
/// status and message; the others are still answered. NotApplicable for the profile of a line
/// with a direct characteristic.
[[nodiscard]] LineDataAnalysis line_data(const Case& c, const LineRequest& request = {});

struct CharacteristicAnalysis : AnalysisStatus {
    int line = 0;
    int characteristic = 0; ///< ICHAR
    /// The given table of a direct-characteristic line; else empty.
    std::vector<line::CharacteristicPoint> given;
    /// The computed table of a line with a make-up (one or two vertical levels); for a direct
    /// table, the given table as one level.
    line::ComputedCharacteristic table;
    [[nodiscard]] bool is_given() const noexcept { return !given.empty(); }
    /// A finite-element table that stopped at a row: not ok, with the rows solved before it
    /// (those of higher tension, the levels before) to show beside the failure.
    [[nodiscard]] bool partial() const noexcept {
        return !ok() && table.model == line::CharacteristicModel::finite_element &&
               !table.levels.empty() && !table.levels.front().rows.empty();
    }
};

/// The characteristic of line `number` (manual 2.6.1.3). Status numerical_failure with the
/// solver's message when a row cannot be solved.
[[nodiscard]] CharacteristicAnalysis characteristics(const Case& c, int number);

/// Where one line outside any case is solved (a library caller's line).
struct SingleLineRequest {
    /// Where the ends are; with `tension` only the depths count.
    line::LineEnds ends;
    std::optional<double> tension; ///< solve at this fairlead tension instead [N]
    bool profile = false;          ///< also the line's profile
    line::CatenaryOptions options;
};

/// The line `model` (segments anchor first, seabed) where `request` says, by the CAT method
/// (manual 3.6.2): tensions, geometry, the 2x2 stiffness and, when asked, the profile.
/// InputError at "solve_line(model)" for a line without segments; status and message of the
/// line solver when it does not converge.
[[nodiscard]] LineAnswer solve_line(const line::LineModel& model, const SingleLineRequest& request);

} // namespace hawser::analysis
