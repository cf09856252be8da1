// Time stepping against the closed-form motion of a damped oscillator.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"
#include "hawser/mooring/time_integration.hpp"

#include "support/input_error.hpp"

namespace hawser::mooring {
namespace {

using test::throws_input_error;

// Surge oscillator m x'' + c x' + k x = 0, x(0) = 1, x'(0) = 0, with the period of a moored
// semi (~120 s) and 5 % of critical damping.
constexpr double period = 120.0;
constexpr double omega_n = 2.0 * M_PI / period;
constexpr double zeta = 0.05;

Vec6 oscillator(double, const MotionState& s) {
    Vec6 a = Vec6::Zero();
    a[0] = -omega_n * omega_n * s.pose[0] - 2.0 * zeta * omega_n * s.rate[0];
    return a;
}

double exact(double t) {
    const double wd = omega_n * std::sqrt(1.0 - zeta * zeta);
    return std::exp(-zeta * omega_n * t) *
           (std::cos(wd * t) + zeta * omega_n / wd * std::sin(wd * t));
}

double final_error(Integrator integrator, double dt, double duration = 200.0) {
    MotionState s0;
    s0.pose[0] = 1.0;
    MotionState last;
    double t_end = 0.0;
    integrate(oscillator,
              s0,
              {.time_step = dt, .duration = duration, .integrator = integrator},
              [&](double t, const MotionState& s) {
                  last = s;
                  t_end = t;
                  return true;
              });
    EXPECT_DOUBLE_EQ(t_end, duration);
    return std::abs(last.pose[0] - exact(duration));
}

TEST(TimeIntegration, ModifiedEulerIsSecondOrder) {
    const double e1 = final_error(Integrator::modified_euler, 2.0);
    const double e2 = final_error(Integrator::modified_euler, 1.0);
    // Halving the step divides the error by 4 for a second-order method; 3.5..4.5 allows the
    // higher-order terms at omega dt = 0.1.
    EXPECT_GT(e1 / e2, 3.5);
    EXPECT_LT(e1 / e2, 4.5);
    // MIMOSA's 2 s step on a 120 s period after 200 s: about 1 % of the amplitude (phase error
    // (omega dt)^3 / 12 per step accumulated).
    EXPECT_LT(e1, 0.012);
}

TEST(TimeIntegration, RungeKuttaIsFourthOrder) {
    const double e1 = final_error(Integrator::runge_kutta_4, 4.0);
    const double e2 = final_error(Integrator::runge_kutta_4, 2.0);
    EXPECT_GT(e1 / e2, 14.0); // 16 for a fourth-order method
    EXPECT_LT(e1 / e2, 18.0);
}

TEST(TimeIntegration, BothMethodsConvergeToTheSameTrajectory) {
    // At 0.05 s the second-order error is 0.01 / 40^2 ~ 6e-6 of the amplitude and the
    // fourth-order one negligible: both trajectories end within 1e-5 of the exact motion.
    EXPECT_LT(final_error(Integrator::modified_euler, 0.05), 1e-5);
    EXPECT_LT(final_error(Integrator::runge_kutta_4, 0.05), 1e-10);
}

TEST(TimeIntegration, LastStepLandsOnTheDuration) {
    int steps = 0;
    double t_end = 0.0;
    integrate(
        oscillator, {}, {.time_step = 2.0, .duration = 5.0}, [&](double t, const MotionState&) {
            ++steps;
            t_end = t;
            return true;
        });
    EXPECT_EQ(steps, 4); // t = 0, 2, 4, 5
    EXPECT_DOUBLE_EQ(t_end, 5.0);
}

TEST(TimeIntegration, ObserverCanStopTheRun) {
    const double t =
        integrate(oscillator, {}, {}, [](double time, const MotionState&) { return time < 10.0; });
    EXPECT_DOUBLE_EQ(t, 10.0);
}

TEST(TimeIntegration, RefusesANonPositiveStep) {
    EXPECT_THROW(
        integrate(
            oscillator, {}, {.time_step = 0.0}, [](double, const MotionState&) { return true; }),
        InputError);
}

TEST(TimeIntegration, StepCountRoundsTheLastStepUp) {
    EXPECT_EQ(step_count({}), 100u); // MIMOSA's default: 200 s in 2 s steps
    EXPECT_EQ(step_count({.time_step = 2.0, .duration = 5.0}), 3u); // t = 2, 4, 5
    EXPECT_EQ(step_count({.time_step = 2.0, .duration = 1.0}), 1u);
}

TEST(TimeIntegration, RefusesMoreStepsThanTheLimitBeforeTheFirstStep) {
    const TimeIntegrationOptions at_limit{.time_step = 0.1, .duration = 10'000.0};
    EXPECT_EQ(step_count(at_limit), default_max_time_steps);
    // One step more, and a request no integer holds: refused, the observer never called.
    for (const TimeIntegrationOptions& o :
         {TimeIntegrationOptions{.time_step = 0.1, .duration = 10'000.1},
          TimeIntegrationOptions{.time_step = 1e-9, .duration = 1e300}}) {
        int calls = 0;
        try {
            (void)integrate(oscillator, {}, o, [&](double, const MotionState&) {
                ++calls;
                return true;
            });
            ADD_FAILURE() << "not refused: " << o.duration << " s in steps of " << o.time_step;
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().field, "TimeIntegrationOptions::max_steps");
            EXPECT_NE(std::string(e.what()).find("max_steps"), std::string::npos) << e.what();
        }
        EXPECT_EQ(calls, 0);
    }
    // A caller may allow more.
    TimeIntegrationOptions more = at_limit;
    more.duration = 20'000.0;
    more.max_steps = 2 * default_max_time_steps;
    EXPECT_EQ(step_count(more), 2 * default_max_time_steps);
}

TEST(TimeIntegration, RefusesAnUnknownIntegrator) {
    EXPECT_TRUE(
        throws_input_error([] { (void)step(oscillator, 0.0, {}, 1.0, static_cast<Integrator>(7)); },
                           "step(integrator)",
                           "unknown integrator 7"));
}

} // namespace
} // namespace hawser::mooring
