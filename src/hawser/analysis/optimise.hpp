#pragma once
// The tension optimisation of a case (manual 3.7.8 OPTIMUM LINE TENSIONS, 3.7.9 OPTIMUM FORCES
// IN POSITIONING SYSTEM; docs/user/optimise.md): the optimum horizontal tensions at the vessel's
// position, the winch runs that realise them, and the equilibrium of the system so winched with
// its tensions there.

#include <optional>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/mooring/optimisation.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::analysis {

enum class OptimiseMethod {
    minimax,       ///< 3.7.8: minimise the largest horizontal tension, the position an equilibrium
    least_squares, ///< 3.7.9: weighted spread about the present tensions, the resultant kept
};

/// "minimax" or "least-squares".
[[nodiscard]] std::string_view to_string(OptimiseMethod method) noexcept;

/// Least squares: what is given for one line or manual thruster (dialogue.md 5.9 item 9); an
/// element without one takes the defaults (bias: a line's present H; reference: a line's
/// breaking strength / 3, a thruster's capacity; c: OptimiseRequest::weight_factor).
struct LeastSquaresWeighting {
    int number = 0;
    bool thruster = false;
    std::optional<double> bias;      ///< H_i0 of a line [N]
    std::optional<double> reference; ///< H_i,max of a line [N]
    double weight_factor = 1.0;      ///< c_i [-]
};

struct OptimiseRequest {
    SystemVariant system;
    OptimiseMethod method = OptimiseMethod::minimax;
    /// Optimise at the case's equilibrium in its sea state (the vessel where it rests, decisions
    /// D-136); false: at the mooring file's position, which the minimax makes an equilibrium.
    bool at_equilibrium = true;
    /// The assumed dynamic offset (global north, east) [m] (2.6.2.1; minimax only).
    Vec2 offset = Vec2::Zero();
    mooring::TensionLimits limits;
    /// Least squares: the weight parameter c of every line and thruster (manual 2.78) [-].
    double weight_factor = 1.0;
    bool include_thrusters = true; ///< least squares: the manual thrusters take part
    /// Least squares: the lines take part (false: the thrusters alone, no line is winched).
    bool include_lines = true;
    /// Least squares: the free lines that take part (empty: every free line); the others keep
    /// their tension.
    std::vector<int> least_squares_lines;
    /// Least squares: per line or thruster, its bias, reference and weight parameter.
    std::vector<LeastSquaresWeighting> weighting;
    mooring::OptimisationOptions solver;
};

/// One line in the optimisation's table.
struct OptimisedLineRow {
    int number = 0;
    bool intact = true;
    bool free = false;            ///< winched by the optimisation
    double initial_tension = 0.0; ///< fairlead tension at the position [N]
    double initial = 0.0;         ///< H at the position [N]
    double optimum = 0.0;         ///< H wanted [N]
    double offset_initial = 0.0;  ///< H at the offset position before (= initial without) [N]
    double offset_optimum = 0.0;  ///< ... and with the optimum [N]
    double lower = 0.0;           ///< H limits [N]
    double upper = 0.0;
    double winch_change = 0.0;     ///< hauled in (negative: paid out) [m]
    double winch_run = 0.0;        ///< hauled in in all, after the change [m]
    double achieved = 0.0;         ///< H of the winched line at the position [N]
    double final_horizontal = 0.0; ///< H at the new equilibrium [N]
    double final_tension = 0.0;    ///< fairlead tension there [N]
};

/// One manual thruster in the least-squares table.
struct OptimisedThrusterRow {
    int number = 0;
    bool azimuth = false;
    Vec2 initial = Vec2::Zero(); ///< force vector, vessel axes [N]
    Vec2 optimum = Vec2::Zero(); ///< [N]
    double capacity = 0.0;       ///< [N]
};

struct OptimiseAnalysis : AnalysisStatus {
    DofModel dof;
    OptimiseMethod method = OptimiseMethod::minimax;
    Vec6 pose = Vec6::Zero();     ///< where the tensions were optimised
    Vec2 offset = Vec2::Zero();   ///< the dynamic offset [m]
    Vec3 required = Vec3::Zero(); ///< the planar force the positioning system gives there [N, N m]
    std::vector<OptimisedLineRow> lines;
    std::vector<OptimisedThrusterRow> thrusters;
    /// The largest horizontal tension before and with the optimum (at the offset position when
    /// one is given) [N] ...
    double largest_before = 0.0;
    double largest_after = 0.0;
    /// ... and at the equilibrium of the winched system [N].
    double largest_final = 0.0;
    /// The equilibrium the optimisation started from (at_equilibrium).
    std::optional<mooring::Equilibrium> start;
    std::optional<mooring::MinimaxResult> minimax;
    std::optional<mooring::LeastSquaresResult> least_squares;
    std::optional<mooring::WinchResult> winches;
    /// The equilibrium of the winched system, from the optimised position.
    std::optional<mooring::Equilibrium> equilibrium;
    /// Distance of that equilibrium from the optimised position [m].
    double equilibrium_shift = 0.0;
    /// The mooring file that reproduces the winched system at its new equilibrium (the lines'
    /// winch runs and the manual thrusters' forces of the optimum): what the next analysis
    /// starts from when the optimum is accepted. Set when that equilibrium was found.
    std::optional<mooring::MooringSystem> optimised_system;
};

/// The tension optimisation. Status invalid_input for a 6-DOF case, a case without a line that
/// may be winched, a winch run longer than the top segment; numerical_failure with the located
/// reason when no set of tensions holds the vessel (infeasible), the start or final equilibrium
/// or a line fails. InputError for a fixed line number that is not a line, and for a least-squares
/// line or weighting of a number that is no line (no manual thruster).
[[nodiscard]] OptimiseAnalysis
optimise(const Case& c, const mooring::SeaStateLoads& loads, const OptimiseRequest& request);
[[nodiscard]] OptimiseAnalysis optimise(const Case& c, const OptimiseRequest& request = {});

} // namespace hawser::analysis
