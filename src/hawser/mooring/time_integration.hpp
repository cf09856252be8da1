#pragma once
// Time stepping of the vessel's transient motion (theory.md 2.5.2): the state is the global
// pose x and its rate u = dx/dt; the model gives the acceleration a(t, x, u). MIMOSA's method is
// the modified Euler (Heun predictor-corrector, second order); the classical fourth-order
// Runge–Kutta is offered to check that a time step is small enough.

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

struct TimeIntegrationOptions {
    double time_step = 2.0;  ///< [s], MIMOSA's default
    double duration = 200.0; ///< [s], MIMOSA's default
    Integrator integrator = Integrator::modified_euler;
};

/// One step of `integrator` from (t, s) over dt. Throws InputError at "step(integrator)" for a
/// value that is not one of Integrator's.
[[nodiscard]] MotionState
step(const AccelerationModel& a, double t, const MotionState& s, double dt, Integrator integrator);

/// Integrates from `initial` at t = 0 to `duration` in steps of `time_step` (the last step is
/// shortened to land on `duration`), calling `observer` at t = 0 and after each step. Returns
/// the time reached. Throws InputError at "TimeIntegrationOptions::time_step" or
/// "TimeIntegrationOptions::duration" for a value that is not finite and positive.
double integrate(const AccelerationModel& a,
                 const MotionState& initial,
                 const TimeIntegrationOptions& options,
                 const StepObserver& observer);

} // namespace hawser::mooring
