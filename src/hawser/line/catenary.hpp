#pragma once
// Static multi-segment elastic catenary (the CAT method, manual 2.6.1.1.1;
// docs/theory/catenary.md).
//
// A line runs from its anchor (segment 1) to its fairlead. Each segment has its own length,
// submerged weight and elasticity (linear EA or a piecewise-linear stress–strain curve); buoys and
// clump weights act at segment lower ends. The seabed may slope and carries friction. The line
// lies in a vertical plane; x is the horizontal distance from the anchor towards the fairlead and
// the "vertical span" is how far the fairlead lies above the anchor.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::line {

/// One linear piece of a static strain law: strain = slope·T + offset for T ≥ tension_start.
struct ElasticPiece {
    double tension_start = 0.0; ///< [N]
    double slope = 0.0;         ///< [1/N]
    double offset = 0.0;        ///< [-]
};

/// Static strain as a function of effective tension: piecewise linear from T = 0, the last piece
/// extended beyond the last given point. A linear material (EA) is one piece.
class Elasticity {
public:
    /// strain = T / EA.
    static Elasticity linear(double EA);
    /// From stress–strain points (stress on the effective area `area`); a curve that does not start
    /// at zero stress is joined to the origin. Throws InputError at
    /// "Elasticity::from_stress_strain(points)" for fewer than two points or a curve whose stress
    /// or strain does not increase.
    static Elasticity from_stress_strain(const std::vector<StressStrainPoint>& points, double area);

    [[nodiscard]] double strain(double tension) const;            ///< [-]
    [[nodiscard]] double tangent_stiffness(double tension) const; ///< dT/dstrain [N]
    /// The tension at a strain, the inverse of strain(): below zero strain the first piece is
    /// extended (a compressed bar, which the finite-element model needs while it iterates) [N].
    [[nodiscard]] double tension(double strain) const;
    /// Integral of strain over tension from 0 to `tension` [N].
    [[nodiscard]] double strain_integral(double tension) const;
    [[nodiscard]] std::size_t piece_index(double tension) const;
    [[nodiscard]] std::span<const ElasticPiece> pieces() const { return pieces_; }
    [[nodiscard]] bool is_linear() const { return pieces_.size() == 1; }

private:
    std::vector<ElasticPiece> pieces_;
};

/// A segment as the solver sees it.
struct CatenarySegment {
    double length = 0.0; ///< unstretched [m]
    double w = 0.0;      ///< submerged weight per unit length [N/m]
    Elasticity elasticity = Elasticity::linear(1.0);
    double breaking_strength = 0.0; ///< [N]
    int elements = 1;               ///< profile points per segment
    std::optional<Buoy> load;       ///< buoy or clump weight at the lower end
};

/// A line's make-up and seabed, ready for the solver.
struct LineModel {
    std::vector<CatenarySegment> segments; ///< anchor first
    bool seabed_contact = true;            ///< IBOTCO = 1
    double seabed_slope = 0.0; ///< positive = seabed slopes down towards the anchor [rad]
    double friction = 0.0;     ///< longitudinal seabed friction coefficient [-]

    [[nodiscard]] double total_length() const; ///< unstretched [m]
};

/// Builds the solver's model of a LINPTY 2/3 characteristic. Throws InputError when a segment
/// names a buoy that `buoys` does not hold or a stress–strain curve is invalid.
[[nodiscard]] LineModel make_line_model(const LineCharacteristic& characteristic,
                                        std::span<const Buoy> buoys);

/// Where the line's ends are.
struct LineEnds {
    double horizontal_distance = 0.0; ///< anchor to fairlead, horizontal [m]
    double fairlead_depth = 0.0;      ///< global, positive down [m]
    double anchor_depth = 0.0;        ///< global, positive down [m]

    [[nodiscard]] double vertical_span() const { return anchor_depth - fairlead_depth; } ///< [m]
};

struct CatenaryOptions {
    /// Converged when the anchor closure error is at most this fraction of the line length,
    /// whichever method found the solution; must be > 0. 1e-10 (0.2 um on 2 km) is far below
    /// any physical effect and some thousand times the round-off of a shot [-].
    double closure_tolerance = 1e-10;
    /// Newton iterations before the bracketing fallback takes over.
    int max_newton_iterations = 60;
    /// Iterations of each bracketing solve of the fallback and of the tension-given problem.
    int max_bracket_iterations = 200;
    /// A bracketing solve stops when its bracket is this narrow relative to 1 + |unknown| (V in
    /// N, or ln H); at least machine epsilon. 1e-14, some 50 round-offs: the closure error it
    /// leaves is then the shot's round-off, not the stop's [-].
    double bracket_tolerance = 1e-14;
    /// Smallest horizontal tension the solver uses, relative to the line's total weight: the
    /// limit of a line hanging straight down [-].
    double min_horizontal_fraction = 1e-9;
    /// The bracketing fallback searches H up to this multiple of the line's weight (or its
    /// largest point load); > 1. A mooring line breaks at a few times (a long chain) to some
    /// thousands of times (a short light rope) its weight: 1e12 only keeps the search finite
    /// [-].
    double max_tension_over_weight = 1e12;
    /// Newton solves the continuation fallback may make from one hanging shape, each up to
    /// max_newton_iterations. A step that fails is halved and one that converges doubles the
    /// next: the random lines of the long sweep needed at most 13; 100 leaves room for a long
    /// way round before a shape of the line is given up [-].
    int max_continuation_steps = 100;
    /// The continuation gives up on a shape of the line when a step of this fraction of the
    /// line length fails: its landing point jumps there, as where a buoy lifts the line below
    /// it off the seabed. 1e-6 (2 mm on 2 km) is a thousand times below the smallest step the
    /// long sweep's lines needed (2e-3 of the length), and far above round-off [-].
    double min_continuation_step = 1e-6;
};

/// Shape of the solution.
enum class LineRegime {
    fully_suspended, ///< no seabed contact; the anchor may be lifted
    touchdown,       ///< part of the line rests on the seabed
    slack,           ///< the ends are closer than the line hanging straight down allows: it hangs
                     ///< vertically and the surplus lies folded on the seabed (H = 0)
};

/// How the solution was found (recorded because fallbacks exist, style.md 3.6).
enum class LineMethod {
    newton,         ///< Newton on both ends
    bracketing,     ///< a fallback after Newton stalled (the message says which: bracketing on
                    ///< H, or continuation in the distance from the hanging line), or the
                    ///< hanging line
    tension_given,  ///< boundary-value problem 1
    table,          ///< interpolated in a characteristic table (LINPTY = 1)
    finite_element, ///< the finite-element model (LINPTY = 3, line/fem_statics.hpp)
};

/// Values per segment or per joint of a solution, kept inline for lines of up to eight segments:
/// a mooring evaluation solves every line many times, and allocating these was a tenth of it.
using SegmentValues = boost::container::small_vector<double, 8>;

/// Everything the CAT analysis gives for one line at one position (manual 3.6.2), SI.
struct LineSolution {
    double fairlead_tension = 0.0;        ///< [N]
    double fairlead_horizontal = 0.0;     ///< H at the fairlead [N]
    double fairlead_vertical = 0.0;       ///< V at the fairlead, upwards pull on the line [N]
    double anchor_tension = 0.0;          ///< [N]
    double anchor_horizontal = 0.0;       ///< [N]
    double anchor_vertical = 0.0;         ///< upwards pull on the anchor [N]
    double horizontal_distance = 0.0;     ///< anchor to fairlead [m]
    double vertical_span = 0.0;           ///< fairlead above anchor [m]
    double length_on_seabed = 0.0;        ///< stretched length resting on the seabed [m]
    double suspended_length = 0.0;        ///< stretched length from fairlead to touchdown [m]
    double suspended_horizontal = 0.0;    ///< horizontal projection of the suspended part [m]
    double suspended_vertical = 0.0;      ///< vertical projection of the suspended part [m]
    double top_angle_from_vertical = 0.0; ///< [rad]
    /// Tension at the NSEG-1 joints, anchor side first, in the upper segment (just above a
    /// buoy or clump at the joint) [N].
    SegmentValues joint_tensions;
    /// The same just below the joint, in the lower segment [N].
    SegmentValues joint_tensions_below;
    SegmentValues segment_max_tensions; ///< largest tension in each segment [N]
    /// Line stiffness: rows (H, V) at the fairlead, columns (horizontal distance, vertical span):
    /// [[dH/dx, dH/dz], [dV/dx, dV/dz]] [N/m].
    Mat2 stiffness = Mat2::Zero();
    LineRegime regime = LineRegime::fully_suspended;
    int touchdown_segment = 0; ///< segment (1-based) holding the touchdown point, 0 = none
    LineMethod method = LineMethod::newton;
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;
    /// Anchor closure error [m]; with method finite_element the largest node imbalance [N].
    double residual = 0.0;
    std::string message; ///< what happened, with numbers
    /// Horizontal force at the fairlead across the line's vertical plane (to the left, looking
    /// from the anchor), pulling the vessel: a current on a finite-element line, or the
    /// approximate top force of the current on a catenary line (ICURLI = 1) [N].
    double fairlead_transverse = 0.0;

    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Boundary-value problem 2: both ends given -> fairlead tension and angle. `start` (H, V at the
/// fairlead [N], H > 0) is where Newton begins, e.g. the solution at nearby ends (a time step or
/// a Newton step of the vessel before); the built-in estimate when absent or unusable. The
/// answer does not depend on it beyond the closure tolerance; the number of iterations does.
[[nodiscard]] LineSolution solve_line_ends(const LineModel& line,
                                           const LineEnds& ends,
                                           const CatenaryOptions& options = {},
                                           const std::optional<Vec2>& start = std::nullopt);

/// Boundary-value problem 1: fairlead tension and the depths of both ends given -> horizontal
/// distance. Fails (status no_bracket) when the tension is below the least possible tension.
[[nodiscard]] LineSolution solve_line_tension(const LineModel& line,
                                              double fairlead_tension,
                                              double fairlead_depth,
                                              double anchor_depth,
                                              const CatenaryOptions& options = {});

/// The least fairlead tension with which the line reaches the anchor depth: the line hanging
/// straight down from the fairlead [N]. The solution is returned with its status.
[[nodiscard]] LineSolution solve_hanging_line(const LineModel& line,
                                              double fairlead_depth,
                                              double anchor_depth,
                                              const CatenaryOptions& options = {});

/// One node of a line profile.
struct ProfilePoint {
    double arc_length = 0.0; ///< unstretched, from the anchor [m]
    double x = 0.0;          ///< horizontal distance from the anchor [m]
    double depth = 0.0;      ///< global, positive down [m]
    double tension = 0.0;    ///< [N]
    int segment = 0;         ///< 1-based
};

/// The line profile of a solution: NEL elements per segment (plus the touchdown point), from the
/// anchor to the fairlead.
[[nodiscard]] std::vector<ProfilePoint>
line_profile(const LineModel& line, const LineEnds& ends, const LineSolution& solution);

/// Throws ConvergenceError naming the line when the solution did not converge.
const LineSolution& require_converged(const LineSolution& solution, int line_number);

} // namespace hawser::line
