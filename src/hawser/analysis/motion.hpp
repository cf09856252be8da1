#pragma once
// The vessel's motion in a sea state about its equilibrium (manual 2.5.3, 2.5.4, 3.5.1): WF, LF
// and total statistics, of a point and of the fairleads.

#include <optional>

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

} // namespace hawser::analysis
