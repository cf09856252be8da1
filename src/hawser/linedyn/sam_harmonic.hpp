#pragma once
// SAM (linedyn/sam.hpp) under a harmonic top motion: the drag c_Q u'|u'| harmonically
// linearised at the amplitude of u', c* = 8/(3 pi) c_Q omega |u|, solved for |u| (the
// comparison of `hawser line-dynamics --method sam` with the finite-element model).

#include <complex>
#include <string>

#include "hawser/core/solve_status.hpp"
#include "hawser/linedyn/sam.hpp"

namespace hawser::linedyn {

struct SamHarmonicResult {
    std::complex<double> tension; ///< T_D amplitude (phase against x_t) [N]
    std::complex<double> motion;  ///< u amplitude [m]
    double damping = 0.0;         ///< c* at the fixed point [N s/m]
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;
    double residual = 0.0; ///< relative, of |u| [-]
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// T_D for x_t(t) = Re(amplitude e^(j omega t)) along the top tangent (amplitude >= 0 [m],
/// omega > 0 [rad/s]), with the coefficients' m*, c_Q, kG, kE (their `damping` is not used).
/// |u| solves |u| |Z0 + j (8/(3 pi)) c_Q omega^2 |u|| = kE amplitude (Z0 = kG + kE - omega^2 m*),
/// whose left side increases with |u|: bisection to 1e-12. Throws InputError at
/// "sam_harmonic_tension(omega)" or "(amplitude)" for a value out of its domain.
[[nodiscard]] SamHarmonicResult
sam_harmonic_tension(const SamCoefficients& coefficients, double omega, double amplitude);

} // namespace hawser::linedyn
