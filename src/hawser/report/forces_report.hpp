#pragma once
// The table " * STATIC EXTERNAL FORCES *" (dialogue.md 8.9, manual 3.7.3): wind, current, mean
// wave drift, fixed force and thrusters at the vessel's pose in vessel axes, their total, and
// the resultant's size and global direction. Text in kN and kNm; JSON in SI. Nothing is
// printed here.
//
// Writers of `hawser forces`: forces_report (text), external_forces_json.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/loads/environment_forces.hpp"

namespace hawser::report {

/// One row of the table: a source and its force in vessel axes [N, N m].
struct ForceRow {
    std::string name; ///< "Wind", "Current", "Waves (mean drift)", "Fixed force", "Thrusters"
    std::string key;  ///< its JSON key: "wind", "current", "wave_drift", "fixed", "thrusters"
    bool present = false;
    Vec6 force = Vec6::Zero();
};

/// The static external forces at one pose.
struct ExternalForces {
    Vec6 pose = Vec6::Zero();          ///< global (X1, X2, X3 [m], roll, pitch, heading [rad])
    DofModel dof = DofModel::planar(); ///< the columns: surge, sway, yaw, or all six
    std::vector<ForceRow> rows;
    std::vector<std::string> warnings;

    [[nodiscard]] Vec6 total() const; ///< sum of the present rows
    /// Global direction (from north, clockwise, in [0, 2 pi)) towards which the horizontal total
    /// acts [rad]; 0 when it is zero.
    [[nodiscard]] double direction() const;
};

/// The rows of `forces` (wind, current, wave drift, fixed force), then thrusters when given.
[[nodiscard]] ExternalForces external_forces(const loads::EnvironmentForces& forces,
                                             const Vec6& pose,
                                             DofModel dof,
                                             const std::optional<Vec6>& thrusters = std::nullopt);

/// The table: one row per source present with surge, sway (heave, roll, pitch in 6-DOF) and yaw,
/// the total, then "Total environmental force", its direction and the total yaw moment.
[[nodiscard]] std::string external_forces_table(const ExternalForces& forces,
                                                std::string_view title = "STATIC EXTERNAL FORCES");

/// The environment block of `sea_state` (environment_block), a blank line, then
/// external_forces_table of `forces`.
[[nodiscard]] std::string forces_report(const env::SeaState& sea_state,
                                        const ExternalForces& forces);

/// {"order": [...], "pose": {...}, "sources": {"wind": [...], ...}, "total": [...],
/// "horizontal_force", "direction" (global bearing [rad]), "yaw_moment", "warnings": [...]};
/// forces in N and N m in vessel axes, 3 components (surge, sway, yaw) in 3-DOF, 6 in 6-DOF.
[[nodiscard]] nlohmann::json external_forces_json(const ExternalForces& forces);

} // namespace hawser::report
