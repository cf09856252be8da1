#pragma once
// Tension optimisation of the mooring system (manual 2.6.2, 3.7.8, 3.7.9; theory.md 2.6.1.5 and
// 2.6.2, eqs (2.76)-(2.78), (T.6); docs/theory/optimisation.md).
//
// At a fixed vessel position each line's horizontal direction e_i and fairlead r_i are fixed, so
// the planar force of the lines is linear in their horizontal tensions H: A H, with the columns
// a_i = [e_i; (r_i x e_i)_3] in vessel axes. The tensions are changed by the winches, modelled as
// moving the anchor along the line (theory.md 2.6.1.5): a line's state is a point X of its
// horizontal characteristic H_i(X), its distance L_i to the anchor plus the winch change.
//
//   minimax (2.76):       min max_i H_i(x + dx)  s.t.  A H = F_req,  l_i <= H_i <= u_i
//                         a linear programme in (H, t) solved by COIN-OR Clp; with a dynamic
//                         offset dx the tension there, g_i(H_i) = H_i(X_i(H_i) + delta_i), is
//                         re-linearised about each new iterate (sequential LP) inside a trust
//                         region until the step is below the tolerance; then a second LP takes
//                         the least sum |H_i - H_i0| among the optima (decisions D-204)
//   least squares (2.77): min sum W_i (H_i - H_i0)^2  s.t.  A H = F_now (T.6), lines and manual
//                         thrusters, W_i = 1/(c_i H_i,max)^2; bounds and each azimuth thruster's
//                         capacity polygon (D-203) by a primal active set
//   winching:             the winch change dl_i that realises H_i at L_i, found through the
//                         characteristic and refined on the real line until the line solved at
//                         L_i gives H_i
//
// Pure functions: lines and forces in, result structs with status and message out; nothing is
// printed and nothing throws for a problem that has no answer (infeasible, degenerate): the
// result says so with the numbers.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hawser/core/interp.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::mooring {

/// Parameters of the optimisation, each with its stopping rule or its role.
struct OptimisationOptions {
    /// The SLP stops when no tension changes by more than this fraction of the largest tension
    /// in a step (theory.md 2.6.2: "until dH < 0.1 %") [-].
    double step_tolerance = 1e-3;
    /// ... or when the LP predicts a reduction of the largest tension below this fraction of it
    /// (the iterate is stationary to this relative accuracy) [-].
    double reduction_tolerance = 1e-9;
    int max_iterations = 50; ///< SLP iterations (LP solves after the first)
    /// First trust radius as a fraction of the force scale (the largest tension limit): a box
    /// |H_i - H_i^k| <= radius around the iterate [-].
    double initial_trust_radius = 0.25;
    /// Below this radius (fraction of the force scale) the SLP stops: no step improves [-].
    double min_trust_radius = 1e-9;
    /// A step is accepted when the largest tension fell by at least this fraction of the
    /// reduction the LP predicted [-].
    double accept_ratio = 0.1;
    double expand_ratio = 0.75;  ///< above this ratio (and a step on the box) the radius grows
    double shrink_ratio = 0.25;  ///< below it the radius shrinks
    double expand_factor = 2.0;  ///< radius growth [-]
    double shrink_factor = 0.25; ///< radius reduction [-]
    /// Clp's primal and dual feasibility tolerance on the scaled LP (forces / force scale,
    /// moments / (force scale x length scale)) [-].
    double lp_tolerance = 1e-9;
    /// Singular values of the scaled equilibrium matrix below this fraction of the largest count
    /// as zero: the free lines then span fewer than three planar components (degenerate) [-].
    double rank_tolerance = 1e-9;
    /// The least squares fail when the resultant they keep misses the present one by more than
    /// this fraction of the force scale (moments over the length scale): the elements within
    /// their limits cannot give it. The square root of the default lp_tolerance [-].
    double least_squares_misfit = 3.1622776601683795e-5;
    /// Samples of each free line's horizontal characteristic (evenly spaced in fairlead tension
    /// from the lower to the upper limit; as many as MIMOSA's tables may have).
    int characteristic_points = line::characteristic_limits::max_points;
    /// The winch change is refined until the line at its distance gives the optimum horizontal
    /// tension to this fraction [-] ...
    double winch_tolerance = 1e-7;
    int winch_iterations = 50; ///< ... in at most this many line solves after the bracket
    /// Default lower limit of a free line: this fraction of its present fairlead tension, so that
    /// a leeward line keeps part of its pretension and the system its stiffness (manual 2.6.2.1
    /// "No tension must fall below a given limit"; decisions D-137) [-].
    double default_lower_fraction = 0.5;
    /// Upper limit of a line without a known breaking strength: this multiple of its present
    /// fairlead tension (decisions D-138) [-].
    double unknown_strength_factor = 3.0;
    /// Least-squares reference force of a line when none is given: its breaking strength over
    /// this (manual 2.6.2.2: one third) [-].
    double least_squares_strength_divisor = 3.0;
    /// After the minimax, a second LP takes, among the tension sets whose largest (offset)
    /// tension is the minimax optimum, the one of least change sum |H_i - H_i0| from the present
    /// tensions (decisions D-204); false: the SLP's own optimum is kept.
    bool least_change = true;
    /// The second LP keeps the largest tension within this fraction above the minimax optimum:
    /// ten times the LP's tolerance on the scaled problem, 0.1 N on 1000 kN [-].
    double least_change_tolerance = 1e-7;
};

/// An azimuth thruster's force in the least squares lies within the regular polygon of this
/// many sides inscribed in its capacity circle: never above the capacity and within
/// cos(pi / sides) of it (98.1 %) in every direction (decisions D-203).
inline constexpr int azimuth_polygon_sides = 16;

// The linear programme --------------------------------------------------------------------------

/// One SLP step's LP: min t s.t. offset_i + slope_i H_i <= t (every line, the linearised tension
/// at the offset), A H = required, lower <= H <= upper. SI: N, N m.
struct MinimaxLp {
    Eigen::Matrix<double, 3, Eigen::Dynamic> columns; ///< A: [e1; e2; r1 e2 - r2 e1] per line
    Vec3 required = Vec3::Zero();                     ///< F_req [N, N, N m]
    Eigen::VectorXd constant;                         ///< offset_i [N]
    Eigen::VectorXd slope;                            ///< slope_i [-]
    Eigen::VectorXd lower;                            ///< [N]
    Eigen::VectorXd upper;                            ///< [N]
    double force_scale = 1.0;                         ///< divides forces in the scaled LP [N]
    double length_scale = 1.0;                        ///< divides the moment row [m]
};

/// The LP's answer and its dual multipliers, in the units of the unscaled LP.
struct MinimaxLpResult {
    Eigen::VectorXd tension; ///< H [N]
    double largest = 0.0;    ///< t [N]
    /// lambda of A H = required: d t / d required [-, -, 1/m]; stationarity in H reads
    /// mu_i slope_i - (A^T lambda)_i - bound_i = 0.
    Vec3 equilibrium_multipliers = Vec3::Zero();
    /// mu_i >= 0 of offset_i + slope_i H_i <= t; they sum to 1 (stationarity in t) [-].
    Eigen::VectorXd max_multipliers;
    /// The reduced cost of H_i: >= 0 at its lower bound, <= 0 at its upper, 0 between [-].
    Eigen::VectorXd bound_multipliers;
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;    ///< simplex iterations
    double residual = 0.0; ///< |A H - required|, scaled (forces / force scale) [-]
    bool infeasible = false;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Solves one LP with Clp (dual simplex on the scaled problem). Status invalid_input for data of
/// wrong sizes or not finite; numerical_failure with `infeasible` when no H within the bounds
/// satisfies A H = required; numerical_failure for any other Clp stop.
[[nodiscard]] MinimaxLpResult solve_minimax_lp(const MinimaxLp& lp,
                                               const OptimisationOptions& options = {});

// The problem at a position ---------------------------------------------------------------------

/// The tension at the offset position as a function of the static horizontal tension:
/// g(H) and dg/dH (for the SLP). For lines without an offset g(H) = H.
struct OffsetTension {
    double value = 0.0; ///< [N]
    double slope = 1.0; ///< [-]
};

/// One line of the minimax problem.
struct MinimaxLine {
    int number = 0;
    bool free = true;           ///< may be winched; else its H stays `initial`
    Vec3 column = Vec3::Zero(); ///< [e1, e2, r1 e2 - r2 e1], vessel axes [-, -, m]
    double initial = 0.0;       ///< present H [N]
    double lower = 0.0;         ///< [N]
    double upper = 0.0;         ///< [N]
    /// g(H); empty = no offset (g(H) = H).
    std::function<OffsetTension(double)> at_offset;
};

/// The minimax problem: the lines and the force they must give.
struct MinimaxProblem {
    std::vector<MinimaxLine> lines;
    Vec3 required = Vec3::Zero(); ///< F_req: minus every other planar force [N, N, N m]
};

/// The minimax optimum (sequential LP).
struct MinimaxResult {
    std::vector<double> initial;        ///< H_i at the start [N]
    std::vector<double> optimum;        ///< H_i [N]
    std::vector<double> offset_initial; ///< g_i(H_i0): at the offset (= initial without) [N]
    std::vector<double> offset_optimum; ///< g_i(H_i) [N]
    double largest_before = 0.0;        ///< max g_i(H_i0) [N]
    double largest_after = 0.0;         ///< max g_i(H_i) [N]
    MinimaxLpResult last_lp;            ///< the final LP with its multipliers
    int rank = 3;                       ///< of the free lines' scaled columns
    std::vector<std::string> warnings;
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;    ///< LP solves
    double residual = 0.0; ///< the last step, largest |dH| / force scale [-]
    /// The SLP's optimum before the least-change step (= optimum without it) [N].
    std::vector<double> minimax_optimum;
    double change_before = 0.0; ///< sum |H_i - H_i0| of the SLP's optimum [N]
    double change_after = 0.0;  ///< ... and of the optimum [N]
    /// The least-change step: 0 not run, 1 its LP's answer taken, 2 a share of its step taken
    /// (the offset tensions' curvature), -1 its LP failed (a warning says why).
    int least_change_step = 0;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Minimises the largest (offset) horizontal tension keeping A H = required (2.76). The first LP
/// is linearised about the initial tensions without a trust region (its answer is the first
/// feasible point); later ones about the iterate within the trust region. Infeasible: status
/// numerical_failure, a message naming the required force and the lines' limits. With
/// OptimisationOptions::least_change a second LP, linearised about the SLP's optimum t*, takes
/// the least sum |H_i - H_i0| with every tension at most t* (1 + least_change_tolerance); where
/// the curvature of the offset tensions would lift the largest above that, the step from the
/// SLP's optimum is shortened until it does not.
[[nodiscard]] MinimaxResult optimise_minimax(const MinimaxProblem& problem,
                                             const OptimisationOptions& options = {});

/// One element of the least-squares problem: a line or a thruster's force component.
struct LeastSquaresElement {
    int number = 0;
    bool thruster = false;
    Vec3 column = Vec3::Zero(); ///< planar force per unit H (vessel axes) [-, -, m]
    double initial = 0.0;       ///< present value [N]
    double bias = 0.0;          ///< H_i0: the present H of a line, 0 for a thruster [N]
    double reference = 0.0;     ///< H_i,max > 0 [N]
    double weight_factor = 1.0; ///< c_i > 0 [-]
    double lower = 0.0;         ///< [N]
    double upper = 0.0;         ///< [N]
};

struct LeastSquaresResult {
    std::vector<double> optimum;   ///< per element [N]
    Vec3 resultant = Vec3::Zero(); ///< A H, = the present resultant [N, N, N m]
    double objective_before = 0.0; ///< J2 at the present values [-]
    double objective_after = 0.0;  ///< J2 at the optimum [-]
    /// Element indices held at a bound (or, for an azimuth thruster's components, on a side of
    /// its capacity polygon).
    std::vector<int> at_bound;
    int rank = 3;
    std::vector<std::string> warnings;
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;    ///< active-set passes
    double residual = 0.0; ///< |A H - F_now| / force scale [-]
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// An azimuth thruster of the least squares: its two components (element indices, vessel x1 and
/// x2) and its capacity, whose inscribed polygon (azimuth_polygon_sides) bounds their resultant.
struct AzimuthCapacity {
    int x_element = 0;
    int y_element = 0;
    double capacity = 0.0; ///< [N]
};

/// Minimises J2 = sum W_i (H_i - H_i0)^2 keeping the present resultant (2.77), (T.6), each element
/// within its bounds and each azimuth thruster's force within its capacity polygon: a convex QP
/// solved by a primal active set on the bounds and the polygons' sides (T.6 on the equality and
/// the active constraints; a blocking constraint joins, one with a multiplier of the wrong sign
/// leaves). It starts at the present values when they are within the limits, else at a point
/// Clp finds within them; none: status numerical_failure.
[[nodiscard]] LeastSquaresResult
optimise_least_squares(const std::vector<LeastSquaresElement>& elements,
                       const OptimisationOptions& options = {},
                       const std::vector<AzimuthCapacity>& azimuths = {});

// Lines, characteristics and winches --------------------------------------------------------------

/// A free line's horizontal characteristic at its fairlead depth: H against the distance X to
/// the anchor for the line as it is (its winch run), sampled between two fairlead tensions.
struct HorizontalCharacteristic {
    std::optional<MonotoneCubic> tension_of_distance; ///< H(X) [N]
    std::optional<MonotoneCubic> distance_of_tension; ///< X(H) [m]
    SolveStatus status = SolveStatus::invalid_input;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// `line` with `change` hauled in by its winch [m] (negative: paid out): the winch run grows by
/// it and a catenary line's top segment (the last) shortens by it; a table line keeps its table
/// (winching moves its anchor, theory.md 2.6.1.5). The caller keeps the top segment's length
/// positive. Shared by the winch moves (move_by_winches) and the winching to an optimum.
[[nodiscard]] LineState hauled_in(LineState line, double change);

/// Samples `points` line solves with fairlead tensions evenly spaced in [low, high].
[[nodiscard]] HorizontalCharacteristic
horizontal_characteristic(const LineState& line,
                          double low,
                          double high,
                          int points,
                          const PositioningOptions& options = {});

/// What the caller says about the lines: those that keep their tension, the limits.
struct TensionLimits {
    std::vector<int> fixed; ///< line numbers with unchanged tension (3.7.8)
    /// Lower limit of the fairlead tension of every free line [N]; absent: the default fraction
    /// of each line's present tension (OptimisationOptions::default_lower_fraction).
    std::optional<double> min_tension;
    /// Upper limit [N]; absent: each line's breaking strength.
    std::optional<double> max_tension;
};

/// One line of the optimisation as placed at the position.
struct OptimisedLine {
    int number = 0;
    bool intact = true;
    bool free = false;            ///< intact, winch operable and not fixed
    double distance = 0.0;        ///< L: horizontal, fairlead to anchor [m]
    double initial = 0.0;         ///< present H [N]
    double initial_tension = 0.0; ///< present fairlead tension [N]
    double lower = 0.0;           ///< H limits [N]
    double upper = 0.0;
    double offset_change = 0.0; ///< change of L at the offset position [m]
    double stiffness = 0.0;     ///< dH/dL of the line as it is [N/m]
    Vec3 column = Vec3::Zero();
    HorizontalCharacteristic characteristic; ///< free lines only
};

/// The lines of `lines` at `pose` (3-DOF) with their columns, limits and characteristics; the
/// offset `offset` (global north, east [m]) gives each line's change of distance. Throws
/// InputError at "--fixed" for a fixed number that is not a line.
[[nodiscard]] std::vector<OptimisedLine>
optimisation_lines(const std::vector<LineState>& lines,
                   const Vec6& pose,
                   const Vec2& offset,
                   const TensionLimits& limits,
                   const OptimisationOptions& options = {},
                   const PositioningOptions& positioning = {});

/// The minimax problem of those lines for the required force.
[[nodiscard]] MinimaxProblem minimax_problem(const std::vector<OptimisedLine>& lines,
                                             const Vec3& required);

/// The winch change of one line that realises its target tension.
struct WinchChange {
    int number = 0;
    double target = 0.0;   ///< H wanted [N]
    double achieved = 0.0; ///< H of the line solved at its distance after the change [N]
    double tension = 0.0;  ///< its fairlead tension [N]
    /// Line hauled in (negative: paid out): the characteristic's distance change first
    /// (anchor equivalence, 2.6.1.5), refined on the line [m].
    double change = 0.0;
    double characteristic_change = 0.0; ///< the first estimate X(H) - L [m]
    SolveStatus status = SolveStatus::converged;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

struct WinchResult {
    std::vector<LineState> lines;     ///< with the changes applied, placed at the pose
    std::vector<WinchChange> changes; ///< per free line
    SolveStatus status = SolveStatus::converged;
    int iterations = 0;
    double residual = 0.0; ///< largest |achieved - target| / target [-]
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Hauls in (or pays out) each free line of `opt` (targets per line of `lines`, in order) so that
/// it gives its target H at its distance (the lines stay placed where they were): a table line
/// through its anchor (exact), a catenary line by its top segment, refined by Newton on the line
/// solve. A change the top segment cannot give is refused (status invalid_input, the line named).
[[nodiscard]] WinchResult realise_tensions(const std::vector<LineState>& lines,
                                           const std::vector<OptimisedLine>& opt,
                                           const std::vector<double>& targets,
                                           const OptimisationOptions& options = {},
                                           const PositioningOptions& positioning = {});

} // namespace hawser::mooring
