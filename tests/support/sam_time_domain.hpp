#pragma once
// Time-domain simulation of the SAM equation with its quadratic drag (manual eq. 2.84 with
// T_D = kE (x_t - u)):
//   m* u'' + c_Q u'|u'| + (kG + kE) u = kE x_t(t),   T_D = kE (x_t - u),
// driven by an irregular fairlead motion x_t(t) = sum a_i cos(w_i t + theta_i), a_i =
// sqrt(2 S(w_i) dw), one frequency drawn uniformly in each of `components` equal bins (so that
// the record does not repeat) and random phases, from a fixed seed. Classical RK4 with x_t
// sampled at the half steps. For the validation of the frequency-domain SAM and its extremes.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "hawser/linedyn/sam.hpp"

namespace hawser::test {

struct SamSimulation {
    double duration = 10800.0; ///< recorded length [s]
    double ramp = 200.0;       ///< simulated first and dropped (the start from rest) [s]
    double step = 0.05;        ///< RK4 step: 60 steps per period at 2 rad/s [s]
    int components = 1000;     ///< harmonic components of x_t [-]
    double omega_low = 0.2;    ///< band of x_t [rad/s]
    double omega_high = 2.0;
    std::uint64_t seed = 1;
    /// The linearised model instead: damping c* u' in place of c_Q u'|u'| (checks the
    /// simulation itself against the frequency domain, with no linearisation error).
    bool linearised = false;
};

/// The fairlead motion's harmonic components: amplitude and phase as a phasor a_i e^(j theta_i),
/// and the frequency w_i [rad/s], drawn as SamSimulation says.
struct MotionComponents {
    std::vector<std::complex<double>> phasor;
    std::vector<double> omega;
};

template <typename Density>
MotionComponents motion_components(Density&& density, const SamSimulation& sim) {
    std::mt19937_64 rng(sim.seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const auto n = static_cast<std::size_t>(sim.components);
    const double dw = (sim.omega_high - sim.omega_low) / static_cast<double>(n);
    MotionComponents c;
    c.phasor.resize(n);
    c.omega.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        c.omega[i] = sim.omega_low + (static_cast<double>(i) + uniform(rng)) * dw;
        c.phasor[i] = std::polar(std::sqrt(2.0 * density(c.omega[i]) * dw),
                                 2.0 * std::numbers::pi * uniform(rng));
    }
    return c;
}

/// The tension record T_D(t) at the steps after the ramp [N].
template <typename Density>
std::vector<double> simulate_sam_tension(const linedyn::SamCoefficients& c,
                                         Density&& density,
                                         const SamSimulation& sim) {
    auto components = motion_components(density, sim);
    const double half = sim.step / 2.0;
    // Each component as a phasor turned by w h per half step: no cosine in the loop.
    std::vector<std::complex<double>> turn;
    for (const double w : components.omega)
        turn.push_back(std::polar(1.0, w * half));
    const auto steps = static_cast<std::size_t>((sim.duration + sim.ramp) / sim.step);
    const auto dropped = static_cast<std::size_t>(sim.ramp / sim.step);
    std::vector<double> x(2 * steps + 1);
    for (double& value : x) {
        double sum = 0.0;
        for (std::size_t i = 0; i < turn.size(); ++i) {
            sum += components.phasor[i].real();
            components.phasor[i] *= turn[i];
        }
        value = sum;
    }
    const auto acceleration = [&](double u, double v, double xt) {
        return (c.elastic_stiffness * xt - (c.geometric_stiffness + c.elastic_stiffness) * u -
                (sim.linearised ? c.damping * v : c.drag * v * std::abs(v))) /
               c.mass;
    };
    double u = 0.0;
    double v = 0.0;
    std::vector<double> tension;
    tension.reserve(steps - dropped);
    const double h = sim.step;
    for (std::size_t k = 0; k < steps; ++k) {
        const double x0 = x[2 * k], x1 = x[2 * k + 1], x2 = x[2 * k + 2];
        const double a1 = acceleration(u, v, x0);
        const double a2 = acceleration(u + half * v, v + half * a1, x1);
        const double a3 = acceleration(u + half * (v + half * a1), v + half * a2, x1);
        const double a4 = acceleration(u + h * (v + half * a2), v + h * a3, x2);
        u += h / 6.0 * (v + 2.0 * (v + half * a1) + 2.0 * (v + half * a2) + (v + h * a3));
        v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        if (k + 1 > dropped) tension.push_back(c.elastic_stiffness * (x2 - u));
    }
    return tension;
}

/// The SAM equation's limit kE -> infinity, a line that follows its fairlead (u = x_t): the
/// tension (2.84) T_D = m* x'' + c_Q x'|x'| + kG x of the motion itself, sampled every step
/// (no ramp: nothing starts from rest) [N]. The premise of the drag-based peak distribution
/// (2.88): a Gaussian u' and v = m* u'' + kG u.
template <typename Density>
std::vector<double> simulate_following_line_tension(const linedyn::SamCoefficients& c,
                                                    Density&& density,
                                                    const SamSimulation& sim) {
    auto components = motion_components(density, sim);
    std::vector<std::complex<double>> turn;
    for (const double w : components.omega)
        turn.push_back(std::polar(1.0, w * sim.step));
    const auto steps = static_cast<std::size_t>(sim.duration / sim.step);
    std::vector<double> tension(steps);
    for (double& value : tension) {
        // x = Re(p), x' = Re(j w p), x'' = Re(-w^2 p) for each component's phasor p.
        double x = 0.0, velocity = 0.0, acceleration = 0.0;
        for (std::size_t i = 0; i < turn.size(); ++i) {
            const double w = components.omega[i];
            const auto& p = components.phasor[i];
            x += p.real();
            velocity -= w * p.imag();
            acceleration -= w * w * p.real();
            components.phasor[i] *= turn[i];
        }
        value = c.mass * acceleration + c.drag * velocity * std::abs(velocity) +
                c.geometric_stiffness * x;
    }
    return tension;
}

inline double standard_deviation(const std::vector<double>& y) {
    double sum = 0.0;
    double squares = 0.0;
    for (const double value : y) {
        sum += value;
        squares += value * value;
    }
    const double n = static_cast<double>(y.size());
    const double mean = sum / n;
    return std::sqrt(squares / n - mean * mean);
}

/// The largest value between successive zero up-crossings: one peak per cycle, the peaks the
/// narrow-band distributions (and N = T / Tz) count.
inline std::vector<double> cycle_peaks(const std::vector<double>& y) {
    std::vector<double> peaks;
    bool started = false;
    double best = 0.0;
    for (std::size_t i = 1; i < y.size(); ++i) {
        if (y[i - 1] < 0.0 && y[i] >= 0.0) {
            if (started) peaks.push_back(best);
            started = true;
            best = y[i];
        } else if (started) {
            best = std::max(best, y[i]);
        }
    }
    return peaks;
}

/// Share of `peaks` above q · sigma.
inline double exceedance(const std::vector<double>& peaks, double q, double sigma) {
    const auto above =
        std::count_if(peaks.begin(), peaks.end(), [&](double p) { return p > q * sigma; });
    return static_cast<double>(above) / static_cast<double>(peaks.size());
}

} // namespace hawser::test
