#pragma once
// Domain model of the positioning system as the mooring system file describes it (Appendix A):
// vessel position, lines, characteristics, buoys, thrusters, automatic thruster assistance and
// curves. Plain data in SI (angles in rad); io/ converts the file units.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::mooring {

/// VESSEL POSITION: the vessel origin in global axes and the heading.
struct VesselPosition {
    std::string description; ///< CHMOOR
    double x1 = 0.0;         ///< XG1VES: north [m]
    double x2 = 0.0;         ///< XG2VES: east [m]
    double x3 = 0.0;         ///< XG3VES: down [m]
    double heading = 0.0;    ///< XG6VES: from north towards east [rad]
    SourceLocation at;
};

/// How a line is placed when it is initialised (INILIN).
enum class LineInitialisation {
    fairlead_tension = 1,    ///< horizontal angle + fairlead tension given
    horizontal_distance = 2, ///< horizontal angle + horizontal distance to the anchor given
    anchor_position = 3,     ///< anchor global coordinates given
};

/// LINE DATA: one mooring line.
struct LineData {
    int number = 0;                                                           ///< ILINE
    int characteristic = 0;                                                   ///< LICHAR
    LineInitialisation initialisation = LineInitialisation::fairlead_tension; ///< INILIN
    bool winch_operable = false;                                              ///< IWIRUN = 1
    bool intact = true;                                                       ///< INTACT = 1
    Vec2 fairlead{0.0, 0.0};                 ///< TPX1, TPX2: fairlead in vessel axes [m]
    std::optional<double> breaking_strength; ///< optional BRKSTR of LD-2 [N]
    double angle = 0.0; ///< ALFA: fairlead -> anchor, from vessel x1, clockwise [rad] (INILIN 1, 2)
    double tension = 0.0;             ///< TENS: fairlead tension [N] (INILIN 1)
    double horizontal_distance = 0.0; ///< XHOR [m] (INILIN 2)
    Vec2 anchor{0.0, 0.0};            ///< X1GANC, X2GANC: anchor in global axes [m] (INILIN 3)
    double winch_run = 0.0;           ///< XWINCH: winch run length [m]
    SourceLocation at;
};

/// How a thruster may point (ITHRTY).
enum class ThrusterKind { azimuth = 1, fixed = 2 };
/// Who sets a thruster's force (ITHRDP).
enum class ThrusterControl { manual = 1, automatic = 2 };

/// One thruster (TD-3).
struct Thruster {
    int number = 0;                                    ///< ITHRUS
    Vec2 position{0.0, 0.0};                           ///< TTPX1, TTPX2 in vessel axes [m]
    double force = 0.0;                                ///< TFORCE [N]
    double direction = 0.0;                            ///< TDIR: from vessel x1, clockwise [rad]
    ThrusterKind kind = ThrusterKind::fixed;           ///< ITHRTY
    double capacity = 0.0;                             ///< FTMAX [N]
    ThrusterControl control = ThrusterControl::manual; ///< ITHRDP
    SourceLocation at;
};

/// THRUSTER DATA.
struct ThrusterSystem {
    std::string description; ///< CHTRUS
    std::vector<Thruster> thrusters;
    SourceLocation at;
};

/// AUTOMATIC THRUSTER ASSISTANCE DATA. Matrices are ordered surge, sway, yaw; SI
/// (N/m, N/rad, N·m/m, N·m/rad, and the same per m/s or rad/s for the damping).
struct ThrusterAssistance {
    std::string description;                    ///< CHATA
    Mat3 position_gain = Mat3::Zero();          ///< ATASTIF, G_P
    Mat3 velocity_gain = Mat3::Zero();          ///< ATADAMP, G_V
    Vec2 target{0.0, 0.0};                      ///< TARGX1, TARGX2: global [m]
    double target_heading = 0.0;                ///< TARGX6 [rad]
    Vec2 reference_point{0.0, 0.0};             ///< VREFX1, VREFX2: vessel axes [m]
    Vec3 constant_force{0.0, 0.0, 0.0};         ///< ATACF1, ATACF2 [N], ATACF6 [N·m]
    std::array<bool, 3> mask{true, true, true}; ///< MASK1, MASK2, MASK6
    bool heading_priority = false;              ///< IHPRTY = 1
    bool mask_given = true;                     ///< AT-11/AT-12 were present in the file
    SourceLocation at;
};

/// CURVE DATA: a polyline in global or vessel axes.
struct Curve {
    std::string description; ///< CHCURV
    bool global = true;      ///< CHCOOR = GLOBAL (else LOCAL)
    std::vector<Vec3> nodes; ///< CURVX1..3 [m]
    SourceLocation at;
};

/// The whole mooring system file.
struct MooringSystem {
    std::optional<VesselPosition> vessel;
    std::vector<LineData> lines;
    std::vector<line::LineCharacteristic> characteristics;
    std::vector<line::Buoy> buoys;
    std::optional<ThrusterSystem> thrusters;
    std::optional<ThrusterAssistance> assistance;
    std::vector<Curve> curves;

    /// The characteristic with number `n`, or nullptr.
    [[nodiscard]] const line::LineCharacteristic* find_characteristic(int n) const;
    /// The buoy type with number `n`, or nullptr.
    [[nodiscard]] const line::Buoy* find_buoy(int n) const;
    /// The line with number `n`, or nullptr.
    [[nodiscard]] const LineData* find_line(int n) const;
};

} // namespace hawser::mooring
