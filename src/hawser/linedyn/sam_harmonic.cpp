#include "hawser/linedyn/sam_harmonic.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::linedyn {

namespace {
/// The bisection on |u| stops when its bracket is this narrow relative to its top [-].
constexpr double sam_harmonic_tolerance = 1.0e-12;
/// Halvings of the bracket: 2^-60 ~ 1e-18, below the tolerance [-].
constexpr int sam_harmonic_max_halvings = 60;
} // namespace

SamHarmonicResult sam_harmonic_tension(const SamCoefficients& c, double omega, double amplitude) {
    require_positive(omega, "sam_harmonic_tension(omega)");
    require_non_negative(amplitude, "sam_harmonic_tension(amplitude)");
    SamHarmonicResult r;
    const double z0 = c.geometric_stiffness + c.elastic_stiffness - omega * omega * c.mass;
    const double beta = 8.0 / (3.0 * std::numbers::pi) * c.drag * omega * omega;
    const double drive = c.elastic_stiffness * amplitude;
    if (drive == 0.0) {
        // No drive (no motion, or no elastic link to it): the line stays still, at any Z0
        // (at Z0 = 0 the solve below would divide 0 by 0).
        r.status = SolveStatus::converged;
        r.message = fmt::format("SAM (harmonic, omega {:.4g} rad/s): no drive, no motion", omega);
        return r;
    }
    const auto excess = [&](double a) { return a * std::hypot(z0, beta * a) - drive; };
    double lo = 0.0;
    double hi = 0.0;
    if (std::abs(z0) > 0.0) hi = drive / std::abs(z0);
    if (beta > 0.0) {
        const double by_drag = std::sqrt(drive / beta);
        hi = hi > 0.0 ? std::min(hi, by_drag) : by_drag;
    }
    if (drive > 0.0 && !(hi > 0.0)) {
        r.status = SolveStatus::numerical_failure;
        r.message = fmt::format("SAM (harmonic, omega {:.4g} rad/s): an undamped resonance", omega);
        return r;
    }
    for (int it = 0; it < sam_harmonic_max_halvings && hi - lo > sam_harmonic_tolerance * hi;
         ++it) {
        const double mid = 0.5 * (lo + hi);
        (excess(mid) > 0.0 ? hi : lo) = mid;
        r.iterations = it + 1;
    }
    const double a = 0.5 * (lo + hi);
    r.damping = 8.0 / (3.0 * std::numbers::pi) * c.drag * omega * a;
    const std::complex<double> z(z0, omega * r.damping);
    r.motion = drive / z;
    r.tension = c.elastic_stiffness * (amplitude - r.motion);
    r.residual = a > 0.0 ? (hi - lo) / a : 0.0;
    r.status = SolveStatus::converged;
    r.message = fmt::format(
        "SAM (harmonic, omega {:.4g} rad/s): |u| {:.4g} m, c* {:.4g} N s/m", omega, a, r.damping);
    return r;
}

} // namespace hawser::linedyn
