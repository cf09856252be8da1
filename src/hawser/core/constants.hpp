#pragma once
// Physical constants. These are defaults: every analysis takes them as inputs (the case file
// may override them) and prints the values it used.

#include <numbers>

namespace hawser::constants {

/// 2 pi: a full circle [rad], and the factor of omega = 2 pi f [-].
inline constexpr double two_pi = 2.0 * std::numbers::pi;
inline constexpr double full_circle = two_pi;
/// A full circle [deg].
inline constexpr double full_circle_deg = 360.0;

/// Acceleration of gravity used by MIMOSA and by the reference numbers of the theory [m/s^2].
inline constexpr double standard_gravity = 9.81;
/// Density of sea water [kg/m^3].
inline constexpr double sea_water_density = 1025.0;

} // namespace hawser::constants
