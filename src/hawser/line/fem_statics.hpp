#pragma once
// The finite-element static model of a mooring line (LINPTY 3; manual 2.6.1.1.2,
// docs/theory/fem-line.md): each segment is NEL straight bar elements between nodes in 3-D,
// with axial elasticity (linear or the stress-strain curve), its weight in water and the drag of
// a current lumped at the nodes, the buoys and clump weights of the joints as point forces, and
// the seabed as a stiff frictionless support (the manual uses no friction with LINPTY 3). Both
// ends are given (boundary-value problem 2). Newton on the node positions, with a line search,
// from the catenary's shape in the vertical plane, and continuation in the current.
//
// Axes: the anchor at the origin, x horizontal towards the fairlead, y horizontal to its left,
// z up. Pure physics: SI in, a result struct out.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::line {

/// Defaults of the finite-element statics.
namespace fem_defaults {
/// The seabed pushes a node up with a stiffness that lets the line's own weight sink it by this
/// much: 1 mm moves the shape a hundred times less than the 0.1 m the model is held to against
/// the catenary, and keeps the contact stiffness (w / 1 mm per metre) far below the axial one
/// (EA / element length) [m].
inline constexpr double seabed_penetration = 1.0e-3;
/// Newton stops when the largest out-of-balance node force is below this fraction of the
/// line's total weight in water (or of its largest point load, or of 1 N) [-].
inline constexpr double force_tolerance = 1.0e-9;
/// Newton iterations at each load level [-].
inline constexpr int max_iterations = 60;
/// Halvings of a Newton step before the line search gives up at a level [-].
inline constexpr int max_line_search_halvings = 30;
/// Load levels of the continuation in the current: the first tries the whole current; a level
/// that fails is split in two, down to this many levels in all [-].
inline constexpr int max_load_levels = 64;
/// Relative step of the central differences that give the current drag's tangent [-].
inline constexpr double drag_difference_step = 1.0e-7;
} // namespace fem_defaults

/// What the finite-element model needs of each segment beyond the catenary's model.
struct FemSegmentDrag {
    double diameter = 0.0;          ///< DIA [m]
    double drag_normal = 0.0;       ///< CDN [-]
    double drag_longitudinal = 0.0; ///< CDL [-]
};

/// The current velocity [m/s] (horizontal, in the line's axes) at a depth below still water
/// (global, positive down) [m].
using CurrentAt = std::function<Vec3(double depth)>;

struct FemOptions {
    double water_density = constants::sea_water_density;                   ///< rho [kg/m^3]
    double seabed_penetration = fem_defaults::seabed_penetration;          ///< [m]
    double force_tolerance = fem_defaults::force_tolerance;                ///< [-]
    int max_iterations = fem_defaults::max_iterations;                     ///< per level
    int max_line_search_halvings = fem_defaults::max_line_search_halvings; ///< per step
    int max_load_levels = fem_defaults::max_load_levels;                   ///< in all
    double drag_difference_step = fem_defaults::drag_difference_step;      ///< [-]
    CatenaryOptions catenary; ///< for the starting shape
};

struct FemStaticSolution;

/// The line's ends and its load for the finite-element statics.
struct FemLineInput {
    const LineModel* model = nullptr; ///< the make-up (segments, buoys, seabed)
    std::vector<FemSegmentDrag> drag; ///< one per segment; empty without current
    LineEnds ends;                    ///< the fairlead at (horizontal distance, 0, span)
    double transverse_offset = 0.0;   ///< fairlead's y [m]
    CurrentAt current;                ///< none: still water
    /// A converged solution of the same line (the same mesh) with its fairlead elsewhere, in the
    /// same axes: Newton starts from its nodes moved to first order by their sensitivity to the
    /// fairlead (FemStaticSolution::node_sensitivity), and the whole current at once. Null, or
    /// a solution of another mesh: the catenary's shape and the continuation in the current.
    /// The answer is the same to the force tolerance; the iterations are fewer when close.
    const FemStaticSolution* start = nullptr;
};

/// One node of the solution.
struct FemNode {
    double arc_length = 0.0; ///< unstretched, from the anchor [m]
    Vec3 position = Vec3::Zero();
    int segment = 0;        ///< 1-based, of the element above (the fairlead: the top segment)
    bool on_seabed = false; ///< a free node the seabed supports
    /// The seabed's vertical stiffness at the node in the tangent: the smoothed contact's slope
    /// (nearly the full support on the seabed, falling to none within a few penetrations above
    /// it) [N/m].
    double seabed_support = 0.0;
};

struct FemStaticSolution {
    std::vector<FemNode> nodes;           ///< anchor first
    std::vector<double> element_tensions; ///< one per element, anchor first [N]
    /// Force of the line on the vessel at the fairlead, and on the anchor [N].
    Vec3 fairlead_force = Vec3::Zero();
    Vec3 anchor_force = Vec3::Zero();
    /// -d(fairlead_force)/d(fairlead position), the free nodes kept in balance: the line's
    /// stiffness at the fairlead in the line's axes [N/m].
    Mat3 fairlead_stiffness = Mat3::Zero();
    double fairlead_tension = 0.0; ///< |fairlead_force| [N]
    double anchor_tension = 0.0;   ///< the tension of the first element [N]
    int nodes_on_seabed = 0;       ///< free nodes the seabed supports
    /// The seabed's support per metre of line on it, the lightest segment's weight in water
    /// over FemOptions::seabed_penetration: node i deep in the seabed is held by this times its
    /// share of the bars' lengths; the tangent's own value at each node is
    /// FemNode::seabed_support [N/m per m].
    double seabed_stiffness = 0.0;
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;    ///< Newton iterations over all load levels
    int load_levels = 0;   ///< levels of the current the continuation used
    double residual = 0.0; ///< largest out-of-balance node force at the end [N]
    std::string message;
    std::vector<std::string> warnings;
    /// d(node position)/d(fairlead position) with the free nodes kept in balance, one per node
    /// (anchor: zero, fairlead: identity) [-]: the first-order move of the shape with the
    /// fairlead, from which a solve at nearby ends starts (FemLineInput::start).
    std::vector<Mat3> node_sensitivity;

    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The static shape and tensions of a line with both ends given. A line that does not solve
/// gives a status naming the solver, the load level and the residual; InputError for an input
/// that cannot describe a line (no model, drag data of the wrong size, non-positive lengths).
[[nodiscard]] FemStaticSolution solve_fem_line(const FemLineInput& input,
                                               const FemOptions& options = {});

/// Defaults of the tension-given problem.
namespace fem_tension_defaults {
/// The outer iteration stops when the fairlead tension is within this fraction of the one
/// asked for: 1e-9, a thousand times the relative round-off the node balance leaves in the
/// tension (force_tolerance 1e-9 of the weight, some 1e-12 of the tension), far below any
/// physical effect [-].
inline constexpr double tension_tolerance = 1.0e-9;
/// Outer iterations (each a solve with both ends given) before the problem is given up [-].
inline constexpr int max_iterations = 50;
/// The bracket's top, as a multiple of the line's unstretched length: no line reaches twice its
/// length (a strain of 100 %) [-].
inline constexpr double reach_factor = 2.0;
/// The start, as a fraction of the line's length, when the catenary's distance does not solve
/// or lies outside (0, reach) [-].
inline constexpr double fallback_start_fraction = 0.5;
/// A failed inner solve halves the step back to the last distance that balanced, down to this
/// fraction of the line's length (a micrometre on a kilometre of line: the steps then no
/// longer change the shape) [-].
inline constexpr double smallest_step_fraction = 1.0e-9;
/// Until a distance above the tension is found, a step grows the distance by at most this
/// fraction of the line's length (the tension rises steeply as the line straightens) [-].
inline constexpr double max_growth_fraction = 0.1;
} // namespace fem_tension_defaults

/// Boundary-value problem 1 with the finite-element model: the fairlead tension and the depths
/// of both ends given, the fairlead moved along the x axis (the line's vertical plane, y =
/// input.transverse_offset kept) until |fairlead force| = `fairlead_tension` [N]. Newton on the
/// horizontal distance with the converged tangent (dT/dx = -(F/T) . K e_x), safeguarded by a
/// bracket (bisection when a step leaves it); it starts from the catenary's tension-given
/// distance, or input.ends.horizontal_distance when that does not solve, and each inner solve
/// from the last. input.ends.horizontal_distance is otherwise ignored. The solution's message
/// names the outer iteration; a failure names the solver, the outer iteration, the inner
/// level and the residual (tension error [N], or the inner solve's node imbalance). InputError
/// as solve_fem_line, and for a tension that is not positive and finite.
[[nodiscard]] FemStaticSolution solve_fem_line_tension(const FemLineInput& input,
                                                       double fairlead_tension,
                                                       const FemOptions& options = {});

/// The quantities of a catenary solution (tensions, their components, geometry, the 2x2
/// stiffness in the plane through the anchor and the fairlead, per-segment and joint
/// tensions, regime) from a finite-element solution of `model` between `ends`, with the
/// fairlead at transverse offset `transverse_offset` [m]: H is the horizontal force towards
/// the anchor in that plane, `fairlead_transverse` the horizontal force across it (to the
/// left, looking from the anchor), V the downward one. method = finite_element; residual = the
/// largest node imbalance [N].
[[nodiscard]] LineSolution fem_line_solution(const LineModel& model,
                                             const LineEnds& ends,
                                             double transverse_offset,
                                             const FemStaticSolution& fem);

} // namespace hawser::line
