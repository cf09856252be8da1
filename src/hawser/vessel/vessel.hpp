#pragma once
// Domain model of a vessel as its hydrodynamic data describe it (MOSSI file, WAMIT results,
// SESAM interface file): mass and added mass, hydrostatic stiffness, current and wind
// coefficients, damping, first-order motion transfer functions and wave-drift coefficients.
// Plain data in SI; io/ converts units and direction conventions. Inside hawser every direction
// is a propagation ("going to") direction relative to the vessel x1 axis, in radians, measured
// towards x2 (starboard). Components are indexed 0..5 = surge, sway, heave, roll, pitch, yaw.

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/core/vec.hpp"

namespace hawser::vessel {

/// Number of rigid-body motion components.
inline constexpr int dof = 6;

/// Symmetry of direction-dependent data (MOSSI ISYM, inferred for drift data and converted
/// WAMIT/SESAM data): the data hold only the directions given; the rest follow by mirroring.
enum class Symmetry {
    none,           ///< the directions cover the whole circle
    port_starboard, ///< mirror about the x1-x3 plane (ISYM = 1; data on a half circle)
    quadrant,       ///< mirror about both vertical planes (ISYM = 2; data on a quadrant)
};

/// Coefficients of a force model against the relative direction (current or wind, MOSSI
/// 231xx/232xx/241xx): one value per component per direction.
struct DirectionalCoefficients {
    std::vector<double> directions; ///< going-to, relative, increasing [rad]
    /// Per direction; units per the model (N·s²/m², N·m·s²/m², ...).
    std::vector<Vec6> values;
    bool six_dof = false; ///< the file gave all six components (else 1, 2, 6 only)
    /// Symmetry of the data: MOSSI conjectures it from the last direction given (formats.md 3.5,
    /// 3.7); interpolation mirrors the directions given to the full circle accordingly.
    Symmetry symmetry = Symmetry::none;
    [[nodiscard]] bool empty() const { return directions.empty(); }
};

/// Additional vessel damping (MOSSI 235xx quadratic, 236xx linear; theory.md 2.3.4).
struct Damping {
    Vec3 point_of_attack{0.0, 0.0, 0.0}; ///< of the quadratic translational force [m]
    Vec6 quadratic = Vec6::Zero();       ///< cdq1..cdq6 [N·s²/m², N·m·s²]
    Mat6 linear = Mat6::Zero();          ///< linear damping matrix [N·s/m, N·s, N·m·s]
    bool quadratic_given = false;
    bool linear_given = false;
    bool six_dof = false; ///< given in 6-DOF form (else rows/columns 1, 2, 6); when only one
                          ///< of the two blocks was, the other has zeros in components 3-5
};

/// First-order motion transfer functions: complex response per unit wave amplitude, phase a lead
/// relative to the wave elevation at the vessel origin, time dependence e^{jωt}.
/// Translations [m/m]; rotations [rad/m] (already multiplied by the wave number).
struct MotionTransferFunctions {
    std::vector<double> frequencies; ///< strictly increasing [rad/s]
    std::vector<double> directions;  ///< going-to, relative, as given (before mirroring) [rad]
    Symmetry symmetry = Symmetry::none;
    /// values[direction][component][frequency]
    std::vector<std::vector<std::vector<std::complex<double>>>> values;
    double water_depth = 0.0; ///< used for the wave number; 0 = infinite depth [m]
};

/// Mean wave-drift coefficients (force per squared wave amplitude in regular waves, MOSSI 41xxx)
/// and, optionally, wave-drift damping coefficients (42xxx).
struct DriftCoefficients {
    std::vector<double> frequencies;       ///< strictly increasing [rad/s]
    std::vector<double> directions;        ///< going-to, relative, as given [rad]
    Symmetry symmetry = Symmetry::none;    ///< inferred from the last direction (manual B.4)
    std::vector<std::vector<Vec6>> values; ///< [direction][frequency], N/m², N·m/m²
    bool six_dof = false;                  ///< given with six components (else 1, 2, 6)
    /// Optional [direction][frequency] 3x3 matrices B_ij, rows and columns surge, sway, yaw
    /// (eq. 2.33): N·s/m³, N·s/m², N·s/m.
    std::vector<std::vector<Mat3>> damping;
};

/// Everything hawser knows about a vessel's hydrodynamics. Absent data are empty optionals or
/// empty tables, never silent zeros.
struct Vessel {
    std::string name; ///< file or data-set name, for reports

    // Group 1 of MOSSI
    /// Structural mass about the vessel origin [kg, kg·m, kg·m²].
    std::optional<Mat6> mass;
    std::optional<Mat6> added_mass; ///< zero/low-frequency added mass [kg, kg·m, kg·m²]
    bool mass_six_dof = false;      ///< mass and added mass were given as 6x6 (else 1, 2, 6)
    /// Heave, roll, pitch restoring including gravity [N/m, N, N·m/rad].
    std::optional<Mat3> hydrostatic;

    // Group 2
    DirectionalCoefficients current_quadratic; ///< C_Q [N·s²/m², N·m·s²/m²]
    DirectionalCoefficients current_linear;    ///< C_L [N·s/m, N·m·s/m]
    DirectionalCoefficients wind;              ///< C_wi [N·s²/m², N·m·s²/m²]
    Damping damping;

    // Groups 3 and 4
    std::optional<MotionTransferFunctions> motion;
    std::optional<DriftCoefficients> drift;

    /// Description texts of the MOSSI text lines 11000, 12000, 20000, 30000, 40000 (kept for
    /// round trips), or what the WAMIT/SESAM reader found.
    std::vector<std::string> descriptions;
    /// MOSSI identifier of the text line each description came from (11000, 12000, 20000, 30000
    /// or 40000), parallel to `descriptions`; shorter (usually empty) when texts come from
    /// elsewhere. The MOSSI writer puts each text back on its line.
    std::vector<int> description_identifiers;
    SourceLocation at; ///< the file it came from
};

} // namespace hawser::vessel
