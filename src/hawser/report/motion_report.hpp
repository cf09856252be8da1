#pragma once
// Tables of the vessel motion (dialogue.md 5.7 VESSEL MOTION and SPECIFIC FORCE, 8.7, 9.6;
// theory.md 2.5.3-2.5.6): the options that change the answer, the WF and LF statistics of the six
// motion components, the WF + LF total (2.64), the motion of a point, along a direction and of
// every fairlead along its line, the specific force, the LF model matrices with their parts, the
// eigensystem and the LF iteration history; and their JSON form in SI (m, rad, s). Translations
// are printed in m, angles in degrees. Nothing is printed here.
//
// Writers of `hawser motion`: motion_report (text), motion_json.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/loads/environment_forces.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/motion.hpp"

namespace hawser::report {

/// What the motion report shows beyond the motion tables, and what it cannot read from the result.
struct MotionReportOptions {
    bool velocity = false;     ///< the WF velocity table
    bool acceleration = false; ///< the WF acceleration table
    bool matrices = false;     ///< the LF model matrices, their parts and the eigenvectors
    /// The wave-drift damping model of the case (wave_drift_damping_label()); printed in the
    /// header, since it changes the LF answer. Empty: not printed.
    std::string wave_drift_damping;
};

/// "none", "vessel data" or "Aranha (L = 115.0 m)": the wave-drift damping the loads use.
[[nodiscard]] std::string wave_drift_damping_label(const loads::EnvironmentForceOptions& options);

/// " * MOTION ANALYSIS *": every option that changes the answer (parts computed, DOFs, duration,
/// statistic and q, LF extreme method, Gauss–Hermite points and coupling, wave-drift damping,
/// WF and LF grids, LF iteration limits, point, direction, g), the mean position and the
/// warnings.
[[nodiscard]] std::string motion_options_block(const response::MotionResult& result,
                                               const MotionReportOptions& options = {});

/// " * WF MOTION *": standard deviation, significant amplitude, maximum (named by its
/// statistic), mean zero up-crossing period Tz and spectral width of surge ... yaw. Empty
/// without WF results.
[[nodiscard]] std::string wf_motion_table(const response::MotionResult& result);
/// The same for the WF velocity (`derivative` 1) or acceleration (2).
[[nodiscard]] std::string wf_derivative_table(const response::MotionResult& result, int derivative);

/// " * LF MOTION *": standard deviation (total, wave-induced, wind-induced), significant
/// amplitude, Tz, the maximum with the Rayleigh and the non-Gaussian wave part and the one used,
/// for the 3 or 6 LF components; a failed LF analysis prints its status and message instead.
/// Empty when the LF motion was not asked for.
[[nodiscard]] std::string lf_motion_table(const response::MotionResult& result);

/// " * WF + LF MOTION *": WF, LF and total maximum (2.64) of the components that have both.
/// Empty when none has.
[[nodiscard]] std::string total_motion_table(const response::MotionResult& result);

/// The motion of the point (its three translations) and along the direction, WF, LF and total.
/// Empty without a point.
[[nodiscard]] std::string point_motion_table(const response::MotionResult& result);

/// Every fairlead's motion along its line, WF, LF and total. Empty without fairleads.
[[nodiscard]] std::string fairlead_motion_table(const response::MotionResult& result);

/// " * SPECIFIC FORCE *" at the point: standard deviation (WF, LF, total), mean period and
/// maximum along surge, sway and heave (varying part only). Empty without it.
[[nodiscard]] std::string specific_force_table(const response::MotionResult& result);

/// " * LF MODEL MATRICES *": M, C, K of the LF model and the parts they are the sum of, SI.
[[nodiscard]] std::string lf_matrices_block(const response::LfAnalysis& lf);

/// " *** Eigenvalues ***" as the manual prints them, (real, imaginary) in E12.5 without the
/// leading zero; the natural periods and damping ratios; with `eigenvectors` each eigenvector.
[[nodiscard]] std::string eigensystem_block(const response::LfEigensystem& eigensystem,
                                            bool eigenvectors);

/// " * LF MODES *": natural period and damping ratio (2.59) of every eigenvalue.
[[nodiscard]] std::string lf_modes_table(const response::LfEigensystem& eigensystem);

/// " * LF ITERATIONS *": the standard deviations of position and velocity and the relative
/// change at every fixed-point iteration, and how the iteration ended.
[[nodiscard]] std::string lf_iteration_table(const response::LfAnalysis& lf);

/// The whole report in order: options, WF (velocity, acceleration when asked), LF, total,
/// point, fairleads, specific force, the LF modes (with `matrices` the LF model matrices and the
/// whole eigensystem instead, as MIMOSA's "Print LF model matrices" and "Print eigensystem")
/// and the iterations.
[[nodiscard]] std::string motion_report(const response::MotionResult& result,
                                        const MotionReportOptions& options = {});

/// A number like the manual's eigenvalues: ".24118E-02", "-.28435E-01" (5-digit mantissa
/// without the leading zero, exponent sign and two digits), right-justified in `width`.
[[nodiscard]] std::string fortran_e(double value, int width, int digits = 5);

/// {"wf": {"surge": {"std", "std_velocity", "std_acceleration", "significant", "Tz", "max"},
/// ... all six} or null, "lf": {"surge": {"std", "std_wave", "std_wind", "significant", "Tz",
/// "max_rayleigh", "max_non_gaussian", "max"}, ... the 3 or 6 LF components} or null,
/// "lf_eigen": [{"real", "imag", "period", "damping_ratio"}], "total": {"surge": {"max"}, ...},
/// "options": {...}, "six_dof", "mean_pose", "wf_details", "lf_details", "wf_grid", "lf_status",
/// "lf_iterations", "point", "direction", "fairleads", "specific_force", "warnings"; with
/// `matrices` also "matrices": {"dofs", "M", "C", "K", "parts", "eigenvectors"}}, and
/// "equilibrium": {"converged", "iterations", "residual"} of the equilibrium the motion is about
/// (null when not given). SI: m, rad, s; an absent Tz or period is null.
[[nodiscard]] nlohmann::json motion_json(const response::MotionResult& result,
                                         const MotionReportOptions& options = {},
                                         const mooring::Equilibrium* equilibrium = nullptr);

/// "LF analysis did not converge (<status>): <message>" (for stderr); empty when the LF analysis
/// was not run or converged.
[[nodiscard]] std::string lf_not_converged(const response::MotionResult& result);

} // namespace hawser::report
