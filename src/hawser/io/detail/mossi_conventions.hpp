#pragma once
// MOSSI conventions shared by the reader and the writer (formats.md section 3): identifiers,
// the conversions from file values to the model (the writer inverts exactly these functions, so
// that what it writes reads back to the same doubles) and the symmetry rules on the file's
// direction sets. Internal to io/.

#include <array>
#include <complex>
#include <string>
#include <string_view>

#include "hawser/vessel/vessel.hpp"

namespace hawser::io::mossi_detail {

// Identifiers (formats.md 3.4-3.7).
inline constexpr int group_size = 10000;          ///< the first digit of an identifier is its group
inline constexpr int text_mass = 11000;           ///< group 1 description
inline constexpr int mass_header = 11100;         ///< three dummies, then 11101.. rows
inline constexpr int added_mass_header = 11200;   ///< (no such line) 11201.. rows
inline constexpr int text_stiffness = 12000;      ///< hydrostatic stiffness description
inline constexpr int stiffness_header = 12100;    ///< two dummies, then 12101..12103
inline constexpr int text_group_2 = 20000;        ///< group 2 description
inline constexpr int current_header = 23100;      ///< NDIRCU NDIRLI, then 231xx and 232xx
inline constexpr int current_linear_base = 23200; ///< 232xx lines are 23200 + direction
inline constexpr int attack_point = 23500;        ///< r1 r2 [r3], then 23501.. cdq
inline constexpr int linear_damping_header = 23600; ///< three dummies, then 23601.. rows
inline constexpr int wind_header = 24100;           ///< NDIRWI, then 241xx
inline constexpr int text_group_3 = 30000;          ///< group 3 description
inline constexpr int frequency_header = 30100;      ///< NW, then 30101.. frequencies
inline constexpr int direction_header = 30200;      ///< NDIR ISYM, then 30201.. directions
inline constexpr int water_depth_line = 30300;      ///< [WDEPTH]
inline constexpr int text_group_4 = 40000;          ///< group 4 description
inline constexpr int drift_header = 40100;          ///< NWWAC NDIRWA [MDSTR]
inline constexpr int drift_frequencies = 40200;     ///< 40201.. frequencies
inline constexpr int drift_directions = 40300;      ///< 40301.. directions
inline constexpr int drift_base = 41000;            ///< 41dff coefficients
inline constexpr int drift_damping_base = 42000;    ///< 42dff damping coefficients

/// The text-line identifiers, in the order the writer emits them.
inline constexpr std::array<int, 5> text_identifiers = {
    text_mass, text_stiffness, text_group_2, text_group_3, text_group_4};

inline constexpr int max_count = 99;      ///< largest NW, NDIR, NDIRCU, ... (two-digit field)
inline constexpr int values_per_line = 5; ///< frequencies or directions per line
inline constexpr int cycle = 10;          ///< direction digit of 3dcff/41dff/42dff cycles mod 10
inline constexpr std::string_view drift_damping_keyword = "DAMPCOEFF"; ///< MDSTR

/// Line identifier of value `frequency` (1-based) of `component` (1..6) of `direction`
/// (1-based) in group 3: 3 d c ff with d = direction mod 10.
[[nodiscard]] constexpr int rao_identifier(int direction, int component, int frequency) {
    return text_group_3 + 1000 * (direction % cycle) + 100 * component + frequency;
}
/// Line identifier of drift coefficient (base drift_base) or damping (drift_damping_base)
/// `frequency` of `direction`, both 1-based: 4 1|2 d ff.
[[nodiscard]] constexpr int drift_identifier(int base, int direction, int frequency) {
    return base + 100 * (direction % cycle) + frequency;
}

/// Names of the six components, for messages.
inline constexpr std::array<std::string_view, vessel::dof> component_names = {
    "surge", "sway", "heave", "roll", "pitch", "yaw"};
/// Model indices of the 3-DOF components 1, 2, 6.
inline constexpr std::array<int, 3> three_dof_components = {0, 1, 5};
/// 1-based component numbers of a 3-DOF or 6-DOF record.
[[nodiscard]] std::string_view component_numbers(bool six_dof);

// Directions.

/// Direction convention of a block (formats.md 3.3, A-08).
enum class Convention {
    going_to,    ///< current coefficients 23xxx
    coming_from, ///< RAOs, drift, wind: turned by 180 degrees
};

/// The model direction [rad, in [0, 2 pi)] of a file direction [deg].
[[nodiscard]] double direction_from_file(double degrees, Convention convention);

/// The file direction in [lowest, lowest + 360) [deg] whose direction_from_file is `radians`
/// (taken modulo 2 pi) exactly, with the fewest significant digits; `exact` false when the search
/// finds none (then the nearest). `lowest` is in [-360, 360].
struct FileDirection {
    double degrees = 0.0;
    bool exact = true;
};
[[nodiscard]] FileDirection
direction_to_file(double radians, Convention convention, double lowest = 0.0);

// Motion transfer functions.

/// The model RAO of a file pair: amplitude * scale * e^{i phase} (scale = 1 for translations,
/// the wave number for rotations; the phase taken modulo 360 degrees).
[[nodiscard]] std::complex<double>
rao_from_file(double amplitude, double phase_degrees, double scale);

/// The file pair of `value`: the amplitude a modulus (>= 0) and the phase in (-180, 180] degrees,
/// the pair whose rao_from_file is `value` exactly with the fewest digits; `exact` false when
/// the search finds none (then |value| / scale and its argument, within a few ulps of `value`).
struct FilePair {
    double amplitude = 0.0;
    double phase_degrees = 0.0;
    bool exact = true;
};
[[nodiscard]] FilePair rao_to_file(std::complex<double> value, double scale);

// Symmetry (formats.md 3.6, 3.7). Directions are the file's, in degrees, increasing.

/// Directions closer than this to 0, 90 or 180 degrees count as those directions [deg].
inline constexpr double symmetry_tolerance_deg = 1e-6;

/// The symmetry conjectured from the last direction (group 4 and, [P], the coefficient blocks):
/// last 180 -> port/starboard (quadrant when the first is 90, an extension matching the SESAM
/// rules), last 90 -> quadrant, which needs the first to be 0. `error` explains a failure.
struct SymmetryRule {
    vessel::Symmetry symmetry = vessel::Symmetry::none;
    std::string error; ///< empty when the directions are usable
};
[[nodiscard]] SymmetryRule conjecture_symmetry(double first_deg, double last_deg);

/// Why the directions do not fit the ISYM code `symmetry` (ISYM 1 needs [0, 180], ISYM 2
/// [0, 90] or [90, 180], both ends given); empty when they do.
[[nodiscard]] std::string
symmetry_coverage_error(vessel::Symmetry symmetry, double first_deg, double last_deg);

/// ISYM of a symmetry and back.
[[nodiscard]] int isym(vessel::Symmetry symmetry);

} // namespace hawser::io::mossi_detail
