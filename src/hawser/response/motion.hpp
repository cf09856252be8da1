#pragma once
// The motion statistics of a moored vessel in one sea state (manual 3.5.1, 3.5.2; theory.md
// 2.5.3-2.5.6; docs/theory/response.md "Motion analysis"): WF, LF and combined statistics and
// extremes of the six motion components at the vessel origin, of the translations of a vessel
// point, of each fairlead along its line, and the specific force at the point.
//
// Each response is a linear combination of the motion: for the WF part a ResponseDefinition of
// the RAOs, for the LF part a vector c of the LF model's DOFs (a point r in 3 DOF:
// surge (1, 0, -r2), sway (0, 1, r1)). The LF extremes (2.61)-(2.63):
//   wave part: Stansberg-type (reconstructed) or Rayleigh, by the statistical parameters;
//   wind part: Rayleigh;   LF extreme sqrt(x_wave^2 + x_wind^2)   (2.63)
// and the total (2.64): max(2 sigma_LF + x_WF, 2 sigma_WF + x_LF), offsets from the mean
// position (the static offset is reported apart).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/extremes.hpp"
#include "hawser/response/lf_analysis.hpp"
#include "hawser/response/lf_extremes.hpp"
#include "hawser/response/wf_motion.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::response {

/// Which method gives the LF extremes (manual 3.4.3.7 item 2; MIMOSA's default non-Rayleigh).
enum class LfExtremeChoice {
    non_gaussian, ///< Stansberg-type (reconstructed) for the wave part (T.4)
    rayleigh,     ///< Rayleigh (2.53) for the wave part
};
/// "non-Gaussian" or "Rayleigh".
[[nodiscard]] std::string_view to_string(LfExtremeChoice choice) noexcept;

struct MotionOptions {
    bool wf = true; ///< compute the WF motion
    bool lf = true; ///< compute the LF motion (needs a vessel mass)
    StatisticalParameters statistics;
    LfExtremeChoice lf_extremes = LfExtremeChoice::non_gaussian;
    WfGridOptions wf_grid;
    LfAnalysisOptions lf_analysis; ///< the LF model, its iteration and grid
    /// The vessel point of the point statistics and of the specific force (vessel axes) [m];
    /// absent: no point results.
    std::optional<Vec3> point;
    /// With `point`: also the horizontal motion of the point along this vessel-axis direction
    /// (from x1 towards x2) [rad].
    std::optional<double> direction;
    bool fairleads = true; ///< statistics of every intact line's fairlead along its line
};

/// The LF statistics of one response.
struct LfResponseStatistics {
    SignalStatistics wave;                      ///< wave-induced part, Rayleigh extreme
    SignalStatistics wind;                      ///< wind-induced part, Rayleigh extreme
    double sigma = 0.0;                         ///< sqrt(sigma_wave^2 + sigma_wind^2) [m, rad]
    double significant = 0.0;                   ///< 2 sigma [m, rad]
    std::optional<double> zero_crossing_period; ///< of waves + wind [s]
    LfExtreme non_gaussian;                     ///< Stansberg-type extreme of the wave part (T.4)
    double force_bandwidth = 0.0;    ///< B_F of the wave force projected on the response [rad/s]
    double response_bandwidth = 0.0; ///< B_x of the wave-induced response [rad/s]
    double max_rayleigh = 0.0;       ///< (2.63) with the Rayleigh wave extreme [m, rad]
    double max_non_gaussian = 0.0;   ///< (2.63) with the Stansberg-type wave extreme [m, rad]
    double max = 0.0;                ///< the one the options choose [m, rad]
};

/// WF, LF and total statistics of one response. A part that was not computed (or does not
/// exist, as LF heave in 3 DOF) is absent.
struct ResponseStatistics {
    std::optional<WfResponseStatistics> wf;
    std::optional<LfResponseStatistics> lf;
    std::optional<double> total_max; ///< (2.64) when both parts exist [m, rad]
};

/// A fairlead's motion along its line.
struct FairleadMotion {
    int line = 0;
    Vec3 point = Vec3::Zero(); ///< the fairlead in vessel axes [m]
    double direction = 0.0;    ///< horizontal direction towards the anchor, vessel axes [rad]
    ResponseStatistics motion;
};

/// The specific force s = a - g (varying part, T.5) at the point along one vessel axis.
struct SpecificForceStatistics {
    double sigma = 0.0;                         ///< WF (+ LF angles in 6-DOF) [m/s^2]
    double sigma_wf = 0.0;                      ///< WF part [m/s^2]
    double sigma_lf = 0.0;                      ///< g sigma_angle,LF (6-DOF surge, sway) [m/s^2]
    std::optional<double> zero_crossing_period; ///< [s]
    ExtremeValue extreme;                       ///< Rayleigh (2.53) [m/s^2]
};

/// Everything the motion analysis found.
struct MotionResult {
    DofModel dof;
    Vec6 mean_pose = Vec6::Zero(); ///< the equilibrium the motion is about
    MotionOptions options;
    std::array<ResponseStatistics, vessel::dof> components; ///< surge ... yaw at the origin
    std::optional<WfGridSummary> wf_grid;
    std::optional<LfAnalysis> lf;
    std::array<ResponseStatistics, 3> point; ///< translations of options.point (when given)
    std::optional<ResponseStatistics> point_along_direction;
    std::vector<FairleadMotion> fairleads;
    /// At options.point, the origin when it is absent.
    std::optional<std::array<SpecificForceStatistics, 3>> specific_force;
    double gravity = 0.0;              ///< the g of the specific force [m/s^2]
    std::vector<std::string> warnings; ///< of the WF grid, the LF analysis, the loads
    /// The sea state's transfer functions and spectra on the WF grid (when WF was computed): what
    /// the statistics of any further WF response need (motion_response_statistics).
    std::optional<WfSpectralData> wf_data;
};

/// The statistics of a further response of the motion `motion` found: WF from the definition
/// `wf`, LF from the motion weights `weights` (the six components' weights of the response, the
/// LF model's DOFs taken from them), with the options the motion was computed with. Parts the
/// motion lacks are absent. E.g. a fairlead's motion along a line direction for the line tension.
[[nodiscard]] ResponseStatistics motion_response_statistics(const MotionResult& motion,
                                                            const ResponseDefinition& wf,
                                                            const Vec6& weights);

/// The LF statistics alone of the response with motion weights `weights` (as
/// motion_response_statistics, without computing its WF part); absent without an LF part.
[[nodiscard]] std::optional<LfResponseStatistics> motion_lf_statistics(const MotionResult& motion,
                                                                       const Vec6& weights);

/// The WF motion of vessel point `point` (vessel axes) along the unit vector `direction` (vessel
/// axes): sum_i direction_i H_P,i (wf_motion.hpp's point motion).
[[nodiscard]] ResponseDefinition directed_point_response(const Vec3& point, const Vec3& direction);

/// The motion of the vessel moored by `system` in the sea state of `loads` about its equilibrium
/// pose `mean_pose`. Throws InputError at the member of `options` that is out of range, at
/// "Vessel::motion" for a vessel without RAOs (WF) and at "Vessel::mass" for one without mass
/// (LF). A failed LF analysis is kept in `lf` with its status, and the LF parts are then absent.
[[nodiscard]] MotionResult motion_analysis(const mooring::PositioningSystem& system,
                                           const mooring::SeaStateLoads& loads,
                                           const vessel::Vessel& vessel,
                                           const Vec6& mean_pose,
                                           const MotionOptions& options = {});

} // namespace hawser::response
