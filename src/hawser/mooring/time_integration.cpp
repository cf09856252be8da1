#include "hawser/mooring/time_integration.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::mooring {

namespace {

/// A step shorter than this fraction of the time step is merged into the previous one.
constexpr double step_merge_fraction = 1e-9;

MotionState advanced(const MotionState& s, const Vec6& rate, const Vec6& acceleration, double dt) {
    return {s.pose + dt * rate, s.rate + dt * acceleration};
}

} // namespace

MotionState
step(const AccelerationModel& a, double t, const MotionState& s, double dt, Integrator integrator) {
    switch (integrator) {
    case Integrator::modified_euler: {
        // Predictor: Euler; corrector: trapezoidal with the predicted rate and acceleration.
        const Vec6 a0 = a(t, s);
        const MotionState predicted = advanced(s, s.rate, a0, dt);
        const Vec6 a1 = a(t + dt, predicted);
        return {s.pose + 0.5 * dt * (s.rate + predicted.rate), s.rate + 0.5 * dt * (a0 + a1)};
    }
    case Integrator::runge_kutta_4: {
        const double half = 0.5 * dt;
        const Vec6 a1 = a(t, s);
        const MotionState s2 = advanced(s, s.rate, a1, half);
        const Vec6 a2 = a(t + half, s2);
        const MotionState s3 = advanced(s, s2.rate, a2, half);
        const Vec6 a3 = a(t + half, s3);
        const MotionState s4 = advanced(s, s3.rate, a3, dt);
        const Vec6 a4 = a(t + dt, s4);
        return {s.pose + dt / 6.0 * (s.rate + 2.0 * s2.rate + 2.0 * s3.rate + s4.rate),
                s.rate + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)};
    }
    }
    throw invalid_value(
        "step(integrator)",
        fmt::format("unknown integrator {} (modified_euler or runge_kutta_4 expected)",
                    static_cast<int>(integrator)));
}

std::size_t step_count(const TimeIntegrationOptions& options) {
    if (!(options.time_step > 0.0) || !std::isfinite(options.time_step))
        throw invalid_value(
            "TimeIntegrationOptions::time_step",
            fmt::format("time step must be positive, found {} s", options.time_step));
    if (!(options.duration > 0.0) || !std::isfinite(options.duration))
        throw invalid_value("TimeIntegrationOptions::duration",
                            fmt::format("duration must be positive, found {} s", options.duration));
    // As the loop of integrate(): a last piece shorter than the merge fraction is no step. In
    // doubles first, so that a count beyond any integer is refused, not wrapped.
    const double steps =
        std::max(1.0, std::ceil(options.duration / options.time_step - step_merge_fraction));
    if (steps > static_cast<double>(options.max_steps))
        throw invalid_value(
            "TimeIntegrationOptions::max_steps",
            fmt::format("{:.4g} s in steps of {:.4g} s is {:.4g} steps, more than the limit of {} "
                        "(TimeIntegrationOptions::max_steps)",
                        options.duration,
                        options.time_step,
                        steps,
                        options.max_steps));
    return static_cast<std::size_t>(steps);
}

double integrate(const AccelerationModel& a,
                 const MotionState& initial,
                 const TimeIntegrationOptions& options,
                 const StepObserver& observer) {
    (void)step_count(options);
    MotionState s = initial;
    double t = 0.0;
    if (!observer(t, s)) return t;
    const double merge = step_merge_fraction * options.time_step;
    for (long k = 1; t < options.duration - merge; ++k) {
        // Times as k * dt, not sums, so that long runs do not drift off the grid.
        double next = static_cast<double>(k) * options.time_step;
        if (next > options.duration - merge) next = options.duration;
        s = step(a, t, s, next - t, options.integrator);
        t = next;
        if (!observer(t, s)) return t;
    }
    return t;
}

} // namespace hawser::mooring
