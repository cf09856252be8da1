#pragma once
// Conversion factors between the units files speak and SI. Multiply a value in the named unit
// by the factor to get SI: `tension_kN * units::kN` is in N. Only io/ and report/ use these.

#include <numbers>

namespace hawser::units {

inline constexpr double N = 1.0;                           // N per N
inline constexpr double kN = 1.0e3;                        // N per kN
inline constexpr double MN = 1.0e6;                        // N per MN
inline constexpr double kN_per_m2 = 1.0e3;                 // Pa per kN/m^2
inline constexpr double kN_per_m = 1.0e3;                  // N/m per kN/m
inline constexpr double kNm = 1.0e3;                       // N*m per kN*m
inline constexpr double tonne = 1.0e3;                     // kg per tonne
inline constexpr double degree = std::numbers::pi / 180.0; // rad per degree

/// Angle in degrees -> radians.
constexpr double from_degrees(double degrees) {
    return degrees * degree;
}
/// Angle in radians -> degrees.
constexpr double to_degrees(double radians) {
    return radians / degree;
}

} // namespace hawser::units
