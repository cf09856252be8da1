#pragma once
// Wave number of a linear surface gravity wave: the root k of the finite-depth dispersion relation
// omega^2 = g k tanh(k h) (deep water: k = omega^2 / g). Used to de-normalise rotational motion
// transfer functions given per unit wave slope (MOSSI group 3, formats.md 3.6) and wherever a
// wave length is needed.

#include "hawser/core/constants.hpp"

namespace hawser::vessel {

/// Stopping rules of the dispersion-relation solve.
struct WaveNumberOptions {
    /// Converged when the last Newton step changes k by at most this fraction of k [-]
    /// (formats.md 3.6 asks for 1e-10; the default is close to machine precision).
    double relative_tolerance = 1e-14;
    /// Throw ConvergenceError after this many Newton steps. Newton from Eckart's approximation
    /// takes 2 to 4 steps for every depth; the cap only guards against a bug.
    int max_iterations = 50;
};

/// The wave number k [rad/m] of angular frequency `omega` [rad/s] in water of depth `depth` [m]
/// under gravity `g` [m/s^2]: the positive root of omega^2 = g k tanh(k depth), solved by
/// safeguarded Newton iteration from Eckart's approximation. `depth` <= 0 or infinite means
/// infinite depth (k = omega^2 / g). k(0) = 0; k(-omega) = k(omega).
/// Throws InputError at the parameter ("wave_number(omega)", "(depth)", "(g)") for a non-finite
/// omega, a NaN depth or a g that is not positive and finite, and ConvergenceError if the
/// iteration cap is reached.
[[nodiscard]] double wave_number(double omega,
                                 double depth,
                                 double g = constants::standard_gravity,
                                 const WaveNumberOptions& options = {});

} // namespace hawser::vessel
