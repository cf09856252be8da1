#pragma once
// The worst environment of a case (manual 3.5 item 4, "MAXIMUM FORCE (worst combination of
// environment)"; dialogue.md 5.7, D-07): the whole sea state turned heading by heading as the
// assessment turns it (assess/headings.hpp), and at each heading the environmental force on the
// vessel at its equilibrium, the equilibrium offset and, when asked, one line's largest tension;
// the heading that maximises each, with its value. Asked for, the wind's and the current's
// offsets from the waves are searched too (misalignment): every heading with every offset.

#include <numbers>
#include <optional>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"

namespace hawser::analysis {

/// The direction step of the sweep when no headings are given (dialogue.md 5.7) [rad].
inline constexpr double worst_environment_step = std::numbers::pi / 12.0;

struct WorstEnvironmentRequest {
    /// Wave propagation directions, global [rad]; empty = a full turn every 15 degrees.
    std::vector<double> headings;
    /// The wind's directions relative to the waves' (clockwise) to search at every heading
    /// [rad]; empty = the case's own offset only. Likewise the current's (its profile turned
    /// with it).
    std::vector<double> wind_offsets;
    std::vector<double> current_offsets;
    /// Also this line's largest tension (a tension analysis per heading); none = not computed.
    std::optional<int> line;
    int threads = 0; ///< of the heading loop; 0 = as many as the machine has
};

/// The most environments of one sweep (headings times wind offsets times current offsets): a
/// degree's resolution in each of two directions.
inline constexpr std::size_t worst_environment_max_combinations = 360 * 360;

/// One environment of the sweep.
struct HeadingEnvironment : AnalysisStatus {
    double heading = 0.0; ///< wave propagation direction, global [rad]
    /// The wind's and the current's directions relative to the waves' as searched; none = the
    /// case's own [rad].
    std::optional<double> wind_offset;
    std::optional<double> current_offset;
    double force = 0.0;                 ///< horizontal environmental force at the equilibrium [N]
    double force_direction = 0.0;       ///< its direction, global bearing [rad]
    std::optional<double> offset;       ///< the equilibrium's offset from the file's position [m]
    std::optional<double> line_tension; ///< the line's maximum total tension [N]
};

struct WorstEnvironmentAnalysis : AnalysisStatus {
    std::optional<int> line;
    /// In the order asked: heading by heading, then wind offset, then current offset.
    std::vector<HeadingEnvironment> headings;
    /// Indices into `headings` of the largest force, offset and line tension (the first of a
    /// tie); none when no heading has the value.
    std::optional<std::size_t> worst_force;
    std::optional<std::size_t> worst_offset;
    std::optional<std::size_t> worst_line_tension;
};

/// The sweep. InputError at "line" for a line the case has not intact, at "headings" for more
/// than assess::max_headings, at "wind_offsets" / "current_offsets" for more combinations than
/// worst_environment_max_combinations, and as `equilibrium` and `tension` for a case without the
/// vessel data they need. A heading whose analysis fails keeps its status; the result's status is
/// then numerical_failure.
[[nodiscard]] WorstEnvironmentAnalysis worst_environment(const Case& c,
                                                         const WorstEnvironmentRequest& request);

} // namespace hawser::analysis
