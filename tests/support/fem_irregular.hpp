#pragma once
// An irregular fairlead motion for the FEM line dynamics: the frequency-domain response
// (stochastic linearisation) and the time-domain integration with quadratic drag
// (integrate_fem_line) of the same sea, for the validation tests.

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "hawser/env/spectrum.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"

#include "support/fem_line.hpp"

namespace hawser::test {

/// The harmonics of the motion and the integration.
struct IrregularOptions {
    double omega_min = 0.25;      ///< lowest harmonic [rad/s]
    double omega_max = 1.6;       ///< highest harmonic [rad/s]
    double repeat_period = 600.0; ///< 2 pi / d_omega: the motion repeats after it [s]
    /// Half-cosine switch-on of the motion before the measured repetition; the line's own
    /// transient dies out in it (its slowest mode has a period under 20 s) [s].
    double ramp = 100.0;
    /// RK4 step: within the stability limit of the stiffest bar (15 ms) and 800 steps a
    /// period of the highest harmonic [s].
    double dt = 0.008;
    unsigned seed = 20261224; ///< of the random phases
};

/// The two answers for one sea.
struct IrregularRun {
    linedyn::FemSpectralExcitation excitation; ///< the motion as the frequency domain takes it
    linedyn::FemSpectralResponse frequency_domain;
    double spectral_motion_std = 0.0; ///< sqrt(sum S_k d_omega) [m]
    double motion_std = 0.0;          ///< of the time-domain motion over one repetition [m]
    double fairlead_std = 0.0;        ///< of the time-domain fairlead tension [N]
    double anchor_std = 0.0;          ///< of the time-domain anchor tension [N]
};

/// The fairlead moving along `direction` (line axes, unit) with the elevation of the waves of
/// `sea` (RAO 1), as sum_k a_k cos(omega_k t + phi_k), a_k = sqrt(2 S(omega_k) d_omega), on
/// the grid omega_k = k d_omega within [omega_min, omega_max]; the frequency domain on the
/// same grid. The time-domain standard deviations are over exactly one repetition after the
/// ramp.
inline IrregularRun irregular_fem_run(const linedyn::FemDynamicModel& m,
                                      const env::WaveSpectrum& sea,
                                      const Vec3& direction,
                                      const IrregularOptions& o) {
    const double d_omega = 2.0 * std::numbers::pi / o.repeat_period;
    std::mt19937 random(o.seed);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    IrregularRun run;
    linedyn::FemSpectralExcitation& excitation = run.excitation;
    std::vector<double> amplitude, phi;
    double variance = 0.0;
    for (int k = static_cast<int>(std::ceil(o.omega_min / d_omega)); k * d_omega <= o.omega_max;
         ++k) {
        const double omega = k * d_omega;
        const double s = env::density(sea, omega);
        excitation.omega.push_back(omega);
        excitation.wave_spectrum.push_back(s);
        excitation.fairlead_rao.push_back(direction.cast<std::complex<double>>());
        amplitude.push_back(std::sqrt(2.0 * s * d_omega));
        phi.push_back(phase(random));
        variance += s * d_omega;
    }
    run.spectral_motion_std = std::sqrt(variance);
    run.frequency_domain = linedyn::fem_spectral_response(m, excitation);

    const auto elevation = [&](double t) {
        double sum = 0.0;
        for (std::size_t k = 0; k < amplitude.size(); ++k)
            sum += amplitude[k] * std::cos(excitation.omega[k] * t + phi[k]);
        const double r = t / o.ramp;
        return (r >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * r))) * sum;
    };
    const auto fairlead = [&](double t) { return Vec3(elevation(t) * direction); };
    const int measured = static_cast<int>(std::lround(o.repeat_period / o.dt));
    const int ramp_steps = static_cast<int>(std::lround(o.ramp / o.dt));
    struct Moments {
        double sum = 0.0, squares = 0.0;
        void add(double x) {
            sum += x;
            squares += x * x;
        }
        [[nodiscard]] double std(int n) const {
            const double mean = sum / n;
            return std::sqrt(std::max(0.0, squares / n - mean * mean));
        }
    } motion, top, bottom;
    int step = 0;
    integrate_fem_line(
        m, fairlead, o.dt, ramp_steps + measured, [&](double t, double tf, double ta) {
            if (++step <= ramp_steps) return;
            motion.add(elevation(t));
            top.add(tf);
            bottom.add(ta);
        });
    run.motion_std = motion.std(measured);
    run.fairlead_std = top.std(measured);
    run.anchor_std = bottom.std(measured);
    return run;
}

} // namespace hawser::test
