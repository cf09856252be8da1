#pragma once
// The wave-frequency dynamics of one line of a case at its initial position (manual 2.6.3;
// docs/user/line-dynamics.md): the finite-element model of linedyn/fem_dynamics (any line with
// a make-up, whatever its LINPTY), or SAM for comparison where it applies. Either the response
// to a harmonic fairlead motion in one component, or the tension transfer functions per unit
// fairlead motion over a grid of frequencies.

#include <array>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"
#include "hawser/linedyn/transfer_table.hpp"

namespace hawser::analysis {

enum class LineDynamicsMethod { fem, sam };

/// "fem", "sam".
[[nodiscard]] const char* to_string(LineDynamicsMethod method) noexcept;

struct LineDynamicsRequest {
    int line = 0; ///< ILINE (InputError, field "line", when the case has none)
    LineDynamicsMethod method = LineDynamicsMethod::fem;
    /// The harmonic motion's component and amplitude [m]; with `omega` empty, its period [s].
    linedyn::MotionComponent component = linedyn::MotionComponent::inline_motion;
    double amplitude = 1.0;
    double period = 0.0;
    /// When not empty: the transfer functions at these frequencies [rad/s], each component
    /// linearised at `amplitude`.
    std::vector<double> omega;
    /// The solver's parameters; its water density and gravity are replaced by the case's
    /// [constants].
    linedyn::FemDynamicsOptions options;
};

/// One node of the answer, in the line's axes (anchor at the origin, x towards the fairlead, z
/// up).
struct LineDynamicsNode {
    double arc_length = 0.0; ///< unstretched, from the anchor [m]
    Vec3 position = Vec3::Zero();
    double mean_tension = 0.0;      ///< [N]
    double tension_amplitude = 0.0; ///< [N]
};

struct LineDynamicsAnswer : AnalysisStatus {
    int line = 0;
    LineDynamicsMethod method = LineDynamicsMethod::fem;
    double mean_fairlead_tension = 0.0; ///< [N]
    // Harmonic motion:
    double fairlead_tension_amplitude = 0.0; ///< [N]
    double anchor_tension_amplitude = 0.0;   ///< [N]
    std::vector<LineDynamicsNode> nodes;
    int iterations = 0; ///< of the drag linearisation
    // Transfer functions (|dT| per unit motion of each component, N/m):
    std::vector<double> omega;
    std::array<std::vector<double>, 3> fairlead;
    std::array<std::vector<double>, 3> anchor;
    /// FEM transfer functions at 1 to 8 frequencies: the Appendix C table along the top tangent.
    bool has_table = false;
    linedyn::LineTransferTable table;
};

/// The line's dynamics as asked, about the line as the case places it (line_solve_options: the
/// FEM statics with the segments' drag in the case's current profile where ICURLI = 1, the
/// case's water density). InputError for a line the case does not hold, a period or
/// amplitude <= 0, frequencies <= 0; NotApplicable for a direct-table line (no make-up), and for
/// SAM on a line with buoys or clump weights. A line or linearisation that does not solve gives
/// its status and message.
[[nodiscard]] LineDynamicsAnswer line_dynamics(const Case& c, const LineDynamicsRequest& request);

} // namespace hawser::analysis
