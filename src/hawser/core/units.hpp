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
inline constexpr double hour = 3600.0;                     // s per hour

// Lengths and masses of the SESAM unit table (manual Appendix E1.3).
inline constexpr double metre = 1.0;         // m per m
inline constexpr double cm = 0.01;           // m per cm
inline constexpr double mm = 0.001;          // m per mm
inline constexpr double ft = 0.3048;         // m per international foot
inline constexpr double inch = 0.0254;       // m per international inch
inline constexpr double kilogram = 1.0;      // kg per kg
inline constexpr double long_ton = 1016.047; // kg per UK long ton (as the manual gives it)
inline constexpr double lb = 0.4535924;      // kg per pound (as the manual gives it)
inline constexpr double kips = 453.5924;     // kg per kilopound (as the manual gives it)
inline constexpr double slug = 14.5939;      // kg per slug (as the manual gives it)

/// Angle in degrees -> radians.
constexpr double from_degrees(double degrees) {
    return degrees * degree;
}
/// Angle in radians -> degrees.
constexpr double to_degrees(double radians) {
    return radians / degree;
}

} // namespace hawser::units
