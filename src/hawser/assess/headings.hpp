#pragma once
// The headings of an assessment (docs/user/assess.md): a heading is the waves' propagation
// direction; the wind, the current and a swell keep their offsets from it as the case gives
// them, so the whole sea state turns about the vertical.

#include <optional>
#include <vector>

#include "hawser/env/sea_state.hpp"

namespace hawser::assess {

/// The propagation direction a sea state's heading is measured by: the waves' mean direction
/// (the first part of an Ochi–Hubble spectrum, the first column of a numerical one), else the
/// swell's, the wind's, the current's when there are no waves; absent for a calm sea [rad].
[[nodiscard]] std::optional<double> reference_direction(const env::SeaState& sea_state);

/// `sea_state` with every direction (waves, swell, wind, current and its profile) turned by
/// `rotation` (clockwise seen from above) [rad].
[[nodiscard]] env::SeaState rotated(env::SeaState sea_state, double rotation);

/// `sea_state` turned so that its reference direction is `heading` [rad]; unchanged for a calm
/// sea.
[[nodiscard]] env::SeaState at_heading(const env::SeaState& sea_state, double heading);

/// `sea_state` with the wind's direction `wind_offset` from its reference direction and the
/// current's (its profile turned with it, so the profile keeps its veer) `current_offset` from it,
/// clockwise [rad]; an offset that is absent, or a part the sea state has not, stays as given.
/// Unchanged for a calm sea.
[[nodiscard]] env::SeaState misaligned(env::SeaState sea_state,
                                       std::optional<double> wind_offset,
                                       std::optional<double> current_offset);

/// The largest number of headings of one assessment: one per degree.
inline constexpr std::size_t max_headings = 360;

} // namespace hawser::assess
