#pragma once
// Domain model of a mooring line's make-up: segments, buoys/clump weights, seabed, and the
// directly given characteristic table (mooring file group LINE CHARACTERISTICS DATA, BUOY DATA).
// Plain data in SI; io/ converts the file units. Segments are numbered from the anchor.

#include <optional>
#include <vector>

#include "hawser/core/error.hpp"

namespace hawser::line {

/// One point of a segment's non-linear stress–strain curve (LC-8).
struct StressStrainPoint {
    double stress = 0.0; ///< [Pa]
    double strain = 0.0; ///< [-]
};

/// Which modulus the wave-frequency tension uses for a segment with a non-linear curve (ISTRAIN).
enum class WaveFrequencyElasticity {
    given_modulus = 1, ///< EMOD, a line of specified slope
    tangent = 2,       ///< slope of the stress–strain curve at the mean point
};

/// One homogeneous piece of a line (records LC-6 and LC-7 of the mooring file).
struct Segment {
    int elements = 1;               ///< NEL: elements for the profile, FEM and dynamics [-]
    int buoy = 0;                   ///< IBUOY: BUOY DATA number at the lower end, 0 = none
    double length = 0.0;            ///< SLENG: unstretched length [m]
    double breaking_strength = 0.0; ///< BRKSTR [N]
    WaveFrequencyElasticity wf_elasticity = WaveFrequencyElasticity::given_modulus; ///< ISTRAIN
    bool istrain_given = false;     ///< ISTRAIN was written in the file (kept for round trips)
    double diameter = 0.0;          ///< DIA: nominal diameter [m]
    double modulus = 0.0;           ///< EMOD: modulus of elasticity [Pa]
    double elasticity_factor = 1.0; ///< EMFACT: 2 for chain, 1 for rope [-]
    double w = 0.0;                 ///< UWIW: submerged weight per unit length [N/m]
    double weight_ratio = 1.0;      ///< WATFAC: weight in water / weight in air [-]
    double drag_normal = 0.0;       ///< CDN [-]
    double drag_longitudinal = 0.0; ///< CDL [-]
    std::vector<StressStrainPoint> stress_strain; ///< LC-8; empty or one point = linear (EMOD)

    /// Effective cross-section EMFACT·π·DIA²/4 on which stress acts [m^2].
    [[nodiscard]] double effective_area() const;
    /// Axial stiffness EMOD·EMFACT·π·DIA²/4 [N].
    [[nodiscard]] double axial_stiffness() const;
    /// True when the static/LF elasticity follows the stress–strain curve (NEA > 1).
    [[nodiscard]] bool is_nonlinear() const { return stress_strain.size() > 1; }

    SourceLocation at; ///< where the segment's first record stood
};

/// One point of a buoy's vertical force table (BD-2).
struct BuoyForcePoint {
    double z = 0.0;     ///< ZBUOY: depth below still water, positive down [m]
    double force = 0.0; ///< FBUOY: vertical force, positive down (clump), negative up (buoy) [N]
};

/// A buoy or clump weight type (BUOY DATA). Force and drag refer to the whole body.
struct Buoy {
    int number = 0;                     ///< IBUOY
    std::vector<BuoyForcePoint> force;  ///< NFZ points, z increasing; one point = constant force
    int drag_type = 1;                  ///< IBDTYP (only 1 is defined)
    double drag_horizontal = 0.0;       ///< CDH [N/(m/s)^2]
    double drag_vertical = 0.0;         ///< CDV [N/(m/s)^2]
    double mass = 0.0;                  ///< BMASS: dry mass [kg]
    double added_mass_horizontal = 0.0; ///< CMH [-]
    double added_mass_vertical = 0.0;   ///< CMV [-]

    /// Vertical force at depth z [N], positive down: constant for one point, otherwise linear
    /// between the table points and held at the end values outside them.
    [[nodiscard]] double force_at(double z) const;
    /// d(force)/dz at depth z [N/m] (zero for a constant force and outside the table).
    [[nodiscard]] double force_slope_at(double z) const;

    SourceLocation at;
};

/// How a line characteristic is obtained (LINPTY).
enum class CharacteristicSource {
    direct_table = 1,   ///< given in the file, used by interpolation
    catenary = 2,       ///< CAT method
    finite_element = 3, ///< FEM method
};

/// One row of a characteristic table, SI (LINPTY 1 rows, and computed tables).
struct CharacteristicPoint {
    double horizontal_distance = 0.0; ///< XLLC: between the line's ends [m]
    double tension = 0.0;             ///< TENSLC: at the fairlead [N]
    double horizontal = 0.0;          ///< TXLC: in-plane horizontal component at the fairlead [N]
    double transverse = 0.0;          ///< TYLC: out-of-plane horizontal component [N]
    double vertical = 0.0;            ///< TZLC: vertical component at the fairlead [N]
    double suspended_length = 0.0;    ///< SUSPLC [m]
    double anchor_tension = 0.0;      ///< TENALC [N]
};

/// A line characteristic: a direct table or a line make-up (LINE CHARACTERISTICS DATA).
struct LineCharacteristic {
    int number = 0;                                               ///< LICHAR
    CharacteristicSource source = CharacteristicSource::catenary; ///< LINPTY
    int points = 40;                                              ///< NPOCHA (3..40)
    int vertical_levels = 1;                                      ///< NVL (1 or 2)

    // LINPTY = 1
    std::vector<CharacteristicPoint> table; ///< NPOCHA rows
    bool five_column_table = false;         ///< the table was written in the older 5-column form

    // LINPTY = 2 or 3
    bool seabed_contact = true;    ///< IBOTCO = 1
    bool current_on_line = false;  ///< ICURLI = 1
    double seabed_slope = 0.0;     ///< ANBOT: positive = seabed slopes down towards anchor [rad]
    double fairlead_z = 0.0;       ///< TPX3: fairlead depth in vessel axes, down positive [m]
    double anchor_z = 0.0;         ///< X3GANC: anchor depth in global axes, down positive [m]
    double max_tension = 6.0e6;    ///< TMAX: largest tension of the table [N]
    double friction = 1.0;         ///< FRIC: seabed friction coefficient [-]
    std::vector<Segment> segments; ///< NSEG segments, anchor first

    SourceLocation at;
};

} // namespace hawser::line
