#pragma once
// The static equilibrium solver (theory.md 2.5.1, manual (2.44)): find the pose at which the
// total static force on the vessel vanishes, R(x) = 0, for the 3-DOF pose (X1, X2, heading) or
// the 6-DOF pose. The force model is a function of the pose that returns the force and its
// derivative, so the solver knows nothing of lines, thrusters or the environment
// (docs/theory/equilibrium.md).
//
// Method: Newton steps dx = -J^-1 R, limited in size and safeguarded by a backtracking line
// search on the scaled residual; when Newton cannot make progress (a singular or misleading
// Jacobian, a pose where a line cannot be solved) a Levenberg–Marquardt step with growing
// damping takes over. Converged when the Newton correction at the current pose is below the
// translation and rotation tolerances.

#include <functional>
#include <string>

#include "hawser/core/dof.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"

namespace hawser::mooring {

/// The total static force on the vessel at a pose, in vessel axes, and its derivative with
/// respect to the pose (global pose components). `ok` false when it cannot be evaluated there
/// (e.g. a line without a solution); `message` says why.
struct StaticEvaluation {
    Vec6 force = Vec6::Zero(); ///< [N, N m]
    Mat6 d_pose = Mat6::Zero();
    bool ok = true;
    std::string message;
};
using StaticForceModel = std::function<StaticEvaluation(const Vec6& pose)>;

struct EquilibriumOptions {
    double translation_tolerance = 1e-4; ///< Newton correction below this [m] (theory.md 2.5.1)
    double rotation_tolerance = 1e-6;    ///< and below this [rad]
    int max_iterations = 100;
    double max_translation_step = 25.0; ///< largest move of one iteration [m]
    double max_rotation_step = 0.1;     ///< largest turn of one iteration [rad]
    int max_backtracks = 30;            ///< halvings of a step in the line search
    /// Moments are divided by this length to compare them with forces in the merit function [m].
    double moment_arm = 100.0;
    double initial_damping = 1e-3; ///< first Levenberg–Marquardt damping, relative to diag(J^T J)
    double damping_growth = 10.0;  ///< factor between two Levenberg–Marquardt trials
    int max_damping_trials = 12;   ///< trials before the solver gives up at a pose
    double max_offset = 5000.0;    ///< no equilibrium is sought farther from the start [m]
    double sufficient_decrease = 1e-4; ///< Armijo constant of the line search [-]
};

struct EquilibriumResult {
    Vec6 pose = Vec6::Zero();     ///< the equilibrium, or the best pose found
    Vec6 residual = Vec6::Zero(); ///< the force there [N, N m] (vessel axes)
    Mat6 d_pose = Mat6::Zero();   ///< its derivative there
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;
    double residual_norm = 0.0; ///< sqrt(sum F^2 + sum (M / moment_arm)^2) [N]
    Vec6 last_step = Vec6::Zero();
    std::string message;
    [[nodiscard]] bool ok() const { return status == SolveStatus::converged; }
};

/// The equilibrium of `model` from `initial`. In 3-DOF only surge, sway and yaw are solved for
/// (the other pose components stay as given and their forces are ignored).
[[nodiscard]] EquilibriumResult solve_equilibrium(const StaticForceModel& model,
                                                  const Vec6& initial,
                                                  DofModel dof,
                                                  const EquilibriumOptions& options = {});

} // namespace hawser::mooring
