#pragma once
// Lines for the tests of the finite-element line dynamics (linedyn/fem_dynamics.hpp): the
// example's chain-wire-chain line solved by the FEM statics and linearised, and a time-domain
// integration of the same bar model with the drag kept quadratic, against which the
// frequency-domain linearisation is checked.

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <vector>

#include "hawser/line/fem_statics.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/sam_line.hpp"

namespace hawser::test {

/// A line solved by the FEM statics and its dynamic model; the model and input stay alive.
struct FemLine {
    line::LineCharacteristic characteristic;
    std::unique_ptr<line::LineModel> model;
    line::FemLineInput input;
    line::FemStaticSolution statics;
    linedyn::FemDynamicModel dynamics;
};

/// The example's line (examples/semi-400m, characteristic 1) without seabed friction, at the
/// example's 1250 kN pretension, meshed with `elements` bars per segment (19, 27, 4 = 50 bars
/// by length when empty), optionally in a uniform current `current` (line axes) [m/s].
inline FemLine example_fem_line(std::vector<int> elements = {},
                                Vec3 current = Vec3::Zero(),
                                const linedyn::FemDynamicsOptions& options = {}) {
    FemLine f;
    f.characteristic = example_sam_characteristic();
    f.characteristic.friction = 0.0;
    if (elements.empty()) elements = {19, 27, 4};
    for (std::size_t k = 0; k < f.characteristic.segments.size(); ++k)
        f.characteristic.segments[k].elements = elements[k];
    f.model = std::make_unique<line::LineModel>(line::make_line_model(f.characteristic, {}));
    f.input.model = f.model.get();
    f.input.ends = ends_at_tension(*f.model, 1.25e6);
    if (current.norm() > 0.0) {
        for (const auto& s : f.characteristic.segments)
            f.input.drag.push_back({s.diameter, s.drag_normal, s.drag_longitudinal});
        f.input.current = [current](double) { return current; };
    }
    f.statics = line::solve_fem_line(f.input);
    if (f.statics.ok()) {
        const auto props = linedyn::fem_segment_properties(f.characteristic, options);
        f.dynamics = linedyn::build_fem_dynamic_model(f.input, f.statics, props, options);
    }
    return f;
}

/// Integrates M x'' + C(x') + K x = K0 x_f(t) (the model's lumped mass, its static tangent K,
/// and each node's share of each adjacent bar's drag kept quadratic, q |V| V per component of
/// the bar's frame on the relative velocity V = current - x', less its static value) from rest,
/// the fairlead at `fairlead(t)` (line axes, from its static place) [m], by classical RK4 with
/// the step `dt` [s] for `steps` steps. After each step it calls `sample(t, T_fairlead,
/// T_anchor)` with the dynamic tensions [N] (the frequency domain's tension definitions).
template <class Fairlead, class Sample>
void integrate_fem_line(const linedyn::FemDynamicModel& m,
                        const Fairlead& fairlead,
                        double dt,
                        int steps,
                        const Sample& sample) {
    const std::size_t n = m.nodes();
    std::vector<Mat3> inverse_mass(n, Mat3::Zero());
    for (std::size_t i = 1; i + 1 < n; ++i)
        inverse_mass[i] = m.mass[i].inverse();
    const auto quadratic = [](const Vec3& q, const Vec3& v) {
        return Vec3(q.x() * std::abs(v.x()) * v.x(),
                    q.y() * std::abs(v.y()) * v.y(),
                    q.z() * std::abs(v.z()) * v.z());
    };
    // The drag force at node i for node velocity xd (relative to its static value).
    const auto drag = [&](std::size_t i, const Vec3& xd) {
        const Vec3 U = m.node_mean_velocity[i];
        Vec3 f = Vec3::Zero();
        for (const std::size_t e : {i - 1, i}) {
            const Mat3& R = m.frame[e];
            const Vec3 half = 0.5 * m.drag[e];
            f += R *
                 (quadratic(half, R.transpose() * (U - xd)) - quadratic(half, R.transpose() * U));
        }
        f += quadratic(m.point_drag[i], U - xd) - quadratic(m.point_drag[i], U);
        return f;
    };
    using State = std::vector<Vec3>; // x then v, 2n entries
    const auto rate = [&](double t, const State& s) {
        State d(2 * n, Vec3::Zero());
        std::vector<Vec3> x(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
        x.back() = fairlead(t);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const Vec3& v = s[n + i];
            Vec3 f = -(m.stiffness[i - 1] + m.stiffness[i] + m.support[i]) * x[i] +
                     m.stiffness[i - 1] * x[i - 1] + m.stiffness[i] * x[i + 1] + drag(i, v);
            d[i] = v;
            d[n + i] = inverse_mass[i] * f;
        }
        return d;
    };
    State s(2 * n, Vec3::Zero());
    const auto axpy = [](const State& a, double h, const State& b) {
        State r = a;
        for (std::size_t i = 0; i < r.size(); ++i)
            r[i] += h * b[i];
        return r;
    };
    const Vec3 unit = m.fairlead_force / m.fairlead_tension;
    for (int k = 0; k < steps; ++k) {
        const double t = k * dt;
        const State k1 = rate(t, s);
        const State k2 = rate(t + 0.5 * dt, axpy(s, 0.5 * dt, k1));
        const State k3 = rate(t + 0.5 * dt, axpy(s, 0.5 * dt, k2));
        const State k4 = rate(t + dt, axpy(s, dt, k3));
        for (std::size_t i = 0; i < s.size(); ++i)
            s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        const double tn = t + dt;
        const double top = unit.dot(-(m.stiffness.back() * (fairlead(tn) - s[n - 2])));
        const double bottom = m.axial_stiffness.front() * m.frame.front().col(0).dot(s[1]);
        sample(tn, top, bottom);
    }
}

/// The first harmonic of the fairlead and anchor tensions of the time-domain integration.
struct TimeDomainHarmonic {
    std::complex<double> fairlead;
    std::complex<double> anchor;
};

/// integrate_fem_line with the fairlead moving as x_f(t) = Re(amplitude e^(j omega t)) switched
/// on by a half-cosine ramp over `ramp_periods`, `steps_per_period` RK4 steps. Returns the
/// first harmonic of the tensions over the last `measured_periods` of `periods`.
inline TimeDomainHarmonic integrate_time_domain(const linedyn::FemDynamicModel& m,
                                                double omega,
                                                const Vec3& amplitude,
                                                int periods,
                                                int measured_periods,
                                                int ramp_periods,
                                                int steps_per_period) {
    const double period = 2.0 * std::numbers::pi / omega;
    const auto ramp = [&](double t) {
        const double r = t / (ramp_periods * period);
        return r >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * r));
    };
    const auto fairlead = [&](double t) { return Vec3(ramp(t) * std::cos(omega * t) * amplitude); };
    const double first_measured = (periods - measured_periods) * period;
    std::complex<double> top = 0.0, bottom = 0.0;
    int samples = 0;
    integrate_fem_line(m,
                       fairlead,
                       period / steps_per_period,
                       periods * steps_per_period,
                       [&](double t, double tf, double ta) {
                           // Half a step's margin: the first measured sample is at that time.
                           if (t < first_measured + 0.5 * period / steps_per_period) return;
                           const auto e = std::exp(std::complex<double>(0.0, -omega * t));
                           top += tf * e;
                           bottom += ta * e;
                           ++samples;
                       });
    return {2.0 * top / static_cast<double>(samples), 2.0 * bottom / static_cast<double>(samples)};
}

} // namespace hawser::test
