#pragma once
// Physical constants. These are defaults: every analysis takes them as inputs (the case file
// may override them) and prints the values it used.

namespace hawser::constants {

/// Acceleration of gravity used by MIMOSA and by the reference numbers of the theory [m/s^2].
inline constexpr double standard_gravity = 9.81;
/// Density of sea water [kg/m^3].
inline constexpr double sea_water_density = 1025.0;

} // namespace hawser::constants
