#pragma once
// Time stepping of the vessel's transient motion (theory.md 2.5.2): the state is the global
// pose x and its rate u = dx/dt; the model gives the acceleration a(t, x, u). MIMOSA's method is
// the modified Euler (Heun predictor-corrector, second order); the classical fourth-order
// Runge–Kutta is offered to check that a time step is small enough.

#include <cstddef>
#include <functional>
#include <vector>

#include "hawser/core/vec.hpp"

namespace hawser::mooring {

enum class Integrator {
    modified_euler, ///< Heun predictor-corrector, MIMOSA's method (2nd order)
    runge_kutta_4,  ///< classical RK4 (4th order)
};

/// Pose and its time derivative, global.
struct MotionState {
    Vec6 pose = Vec6::Zero(); ///< (X1, X2, X3 [m], roll, pitch, heading [rad])
    Vec6 rate = Vec6::Zero(); ///< d pose / dt [m/s, rad/s]
};

/// Acceleration d rate / dt at time t and state s.
using AccelerationModel = std::function<Vec6(double t, const MotionState& s)>;
/// Called after every step (and once at t = 0) with the time and the new state; returns false
/// to stop the integration (e.g. when a force can no longer be evaluated).
using StepObserver = std::function<bool(double t, const MotionState& s)>;

/// Default of TimeIntegrationOptions::max_steps: 10 000 s at 0.1 s steps, some 50 LF natural
/// periods (100-200 s) after a line break where MIMOSA's default run is 100 steps. Time and memory
/// grow with the count (every step is kept: about 2 s and 20 MB for the 12-line example), so a
/// run beyond it is a mistake in --dt or --duration more likely than a wish.
inline constexpr std::size_t default_max_time_steps = 100'000;

struct TimeIntegrationOptions {
    double time_step = 2.0;  ///< [s], MIMOSA's default
    double duration = 200.0; ///< [s], MIMOSA's default
    Integrator integrator = Integrator::modified_euler;
    /// Largest number of steps of a run, duration / time_step rounded up: more are refused
    /// before the first step.
    std::size_t max_steps = default_max_time_steps;
};

/// The number of steps integrate() takes for `options` (the last one shortened to land on the
/// duration). Throws InputError (invalid_value) for a step or a duration that is not positive
/// and finite (field "TimeIntegrationOptions::time_step" or "...::duration"), or for more than
/// options.max_steps steps (field "TimeIntegrationOptions::max_steps").
[[nodiscard]] std::size_t step_count(const TimeIntegrationOptions& options);

/// One step of `integrator` from (t, s) over dt.
[[nodiscard]] MotionState
step(const AccelerationModel& a, double t, const MotionState& s, double dt, Integrator integrator);

/// Integrates from `initial` at t = 0 to `duration` in steps of `time_step` (the last step is
/// shortened to land on `duration`), calling `observer` at t = 0 and after each step. Returns
/// the time reached. Throws InputError as step_count() before the first step.
double integrate(const AccelerationModel& a,
                 const MotionState& initial,
                 const TimeIntegrationOptions& options,
                 const StepObserver& observer);

} // namespace hawser::mooring
