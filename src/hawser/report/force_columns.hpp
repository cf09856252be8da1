#pragma once
// The columns of the force tables (surge, sway, heave, roll, pitch, yaw; surge, sway, yaw in the
// 3-DOF model) with their headings in kN / kNm and their JSON names.

#include <array>

#include "hawser/core/dof.hpp"
#include "hawser/core/units.hpp"
#include "hawser/core/vec.hpp"

namespace hawser::report {

struct ForceColumn {
    Eigen::Index component; ///< 0..5
    const char* heading;    ///< right-aligned over the column
    const char* json;
    bool moment; ///< kNm (else kN)

    /// `value` [N or N m] in kN or kNm.
    [[nodiscard]] double in_kilo(double value) const {
        return value / (moment ? units::kN * units::metre : units::kN);
    }
};

inline constexpr std::array<ForceColumn, 6> full_columns = {{{0, "Surge (kN)", "surge", false},
                                                             {1, "Sway (kN)", "sway", false},
                                                             {2, "Heave (kN)", "heave", false},
                                                             {3, "Roll (kNm)", "roll", true},
                                                             {4, "Pitch (kNm)", "pitch", true},
                                                             {5, "Yaw (kNm)", "yaw", true}}};
inline constexpr std::array<ForceColumn, 3> planar_columns = {
    {full_columns[0], full_columns[1], full_columns[5]}};

/// Calls f(column) for the columns of the model `dof`: planar_columns or full_columns.
template <class F> void for_force_columns(DofModel dof, F&& f) {
    if (dof.six())
        for (const auto& c : full_columns)
            f(c);
    else
        for (const auto& c : planar_columns)
            f(c);
}

} // namespace hawser::report
