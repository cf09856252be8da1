#pragma once
// The vessel's motion in a sea state about its equilibrium (manual 2.5.3, 2.5.4, 3.5.1): WF, LF
// and total statistics, of a point and of the fairleads.

#include <optional>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/motion.hpp"

namespace hawser::analysis {

struct MotionRequest {
    SystemVariant system;
    /// The motion options; absent = the case file's ([statistics], [motion]).
    std::optional<response::MotionOptions> options;
};

struct MotionAnalysis : AnalysisStatus {
    DofModel dof;
    mooring::Equilibrium equilibrium; ///< the mean position the motion is about
    response::MotionResult motion;    ///< empty when the equilibrium failed
    bool lf_failed = false;           ///< the LF analysis was asked for and did not converge
};

/// The motion of the case's vessel in the sea state of `loads`. InputError when the case has no
/// vessel or the vessel lacks what the options need (RAOs for WF, mass for LF). Status of the
/// equilibrium when it fails, of the LF analysis when it does not converge.
[[nodiscard]] MotionAnalysis
motion(const Case& c, const mooring::SeaStateLoads& loads, const MotionRequest& request = {});
[[nodiscard]] MotionAnalysis motion(const Case& c, const MotionRequest& request = {});

/// The spectra behind a motion's statistics, for plots: the WF spectrum of each motion component
/// at the origin on the WF grid, and the LF spectra of the LF model's DOFs (wave drift and wind
/// gusts apart) on the LF grid. A part the motion lacks is empty.
struct MotionSpectra {
    std::vector<double> wf_omega; ///< [rad/s]
    /// [component][omega], surge ... yaw [m^2 s/rad, rad^2 s/rad].
    std::vector<std::vector<double>> wf;
    std::vector<double> lf_omega;             ///< [rad/s]
    std::vector<int> lf_dofs;                 ///< the LF model's components (3-DOF: 0, 1, 5)
    std::vector<std::vector<double>> lf_wave; ///< [dof][omega], driven by wave drift
    std::vector<std::vector<double>> lf_wind; ///< [dof][omega], driven by wind gusts
};

[[nodiscard]] MotionSpectra motion_spectra(const response::MotionResult& motion);

} // namespace hawser::analysis
