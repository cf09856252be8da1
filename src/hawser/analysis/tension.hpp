#pragma once
// Line tensions in a sea state (manual 2.6.1.4, 2.6.3, 3.7.6, 3.7.7): the equilibrium, the vessel
// motion about it, and every intact line's maximum and minimum tension, segment tensions and
// anchor load (tension/line_tension.hpp).

#include <optional>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/tension/line_tension.hpp"

namespace hawser::analysis {

struct TensionRequest {
    SystemVariant system;
    /// The motion options; absent = the case file's ([statistics], [motion]).
    std::optional<response::MotionOptions> motion;
    /// The tension options; absent = the case file's ([tension]).
    std::optional<tension::TensionOptions> tension;
};

struct TensionAnalysis : AnalysisStatus {
    DofModel dof;
    mooring::Equilibrium equilibrium; ///< the mean position
    response::MotionResult motion;    ///< the motion about it
    tension::TensionResult tension;   ///< empty when the equilibrium or the LF motion failed
};

/// The line tensions of the case in the sea state of `loads` (the case's own by the overload).
/// InputError as `motion` for a case without the vessel data the motion needs. Status of the
/// equilibrium or of the LF analysis when either fails (no tensions then: without its LF part a
/// tension would be too low); status numerical_failure, naming the lines, when some line does not
/// solve at one of its positions (the other lines' tensions are kept).
[[nodiscard]] TensionAnalysis
tension(const Case& c, const mooring::SeaStateLoads& loads, const TensionRequest& request = {});
[[nodiscard]] TensionAnalysis tension(const Case& c, const TensionRequest& request = {});

} // namespace hawser::analysis
