#pragma once
// Line tensions in a sea state (manual 2.6.1.4, 2.6.3, 3.7.6, 3.7.7; docs/theory/tension.md): for
// every intact line the static, LF and WF tension at the fairlead, at the anchor and in every
// segment, their maximum and minimum totals, safety factors against the breaking strength, and
// the anchor load. The LF part is always quasi-static (2.71). The WF part is quasi-static about
// the WF base point (2.75), or dynamic: the simplified analytic model (SAM, 2.79-2.91) or an
// external motion-to-tension transfer function (Appendix C), both at the WF base point, their
// dynamic tension the same along the line; or the finite-element model (2.92) linearised about
// the static shape at the WF base point, its dynamic tension node by node.

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/dof.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/line/line_type.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"
#include "hawser/linedyn/sam.hpp"
#include "hawser/linedyn/transfer_table.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/motion.hpp"
#include "hawser/tension/fem_extreme.hpp"
#include "hawser/tension/quasi_static.hpp"
#include "hawser/tension/sam_extreme.hpp"
#include "hawser/tension/tension_spectrum.hpp"

namespace hawser::tension {

/// How the WF tension of a line is computed (manual 2.6.3).
enum class TensionMethod {
    quasi_static, ///< (2.75): the line's static tension at the WF offsets
    sam,          ///< simplified analytic model (2.79)-(2.91)
    external,     ///< an external transfer function file (Appendix C)
    fem,          ///< the finite-element model (2.92) in the frequency domain (2.6.3.2)
};
/// "quasi-static", "sam", "external", "fem".
[[nodiscard]] std::string_view to_string(TensionMethod method) noexcept;
/// The method of a name as to_string writes it; nullopt for another name.
[[nodiscard]] std::optional<TensionMethod> tension_method(std::string_view name) noexcept;

struct TensionOptions {
    TensionMethod method = TensionMethod::quasi_static; ///< every line without its own below
    std::map<int, TensionMethod> line_methods;          ///< by line number
    /// The extremes of a dynamic WF tension (manual 3.4.3.7 item 3, MIMOSA's default
    /// non-Rayleigh); the quasi-static WF tension is always Rayleigh's.
    WfTensionExtremes wf_extremes = WfTensionExtremes::non_rayleigh;
    linedyn::SamOptions sam; ///< water density, gravity, added mass, the fixed point
    /// The finite-element dynamics (method fem): water density, gravity, added mass, the drag
    /// linearisation's fixed point.
    linedyn::FemDynamicsOptions fem;
    /// Method fem: the drag of the waves' particle velocity on the line (the sea state's wave
    /// components, long-crested each) besides the line's own motion and the current.
    bool fem_wave_kinematics = true;
    /// The external motion-to-tension transfer functions (Appendix C) by line number: what the
    /// method external uses.
    std::map<int, linedyn::LineTransferTable> external_tables;
    /// Also the LF and WF tension spectra of every line (LineTension::spectra): their moments at
    /// the fairlead and at every segment's top, what a spectral fatigue analysis needs. Off by
    /// default: it costs one more WF and LF response spectrum per line.
    bool spectra = false;
    /// With `spectra`: keep the spectral densities on the motion's grids, not only the moments.
    bool keep_spectral_densities = false;
    /// The method of line `number`.
    [[nodiscard]] TensionMethod method_of(int number) const;
};

/// One place's tension as the tables print it (dialogue.md 8.2-8.5). On the minimum side the
/// increments are negative.
struct TensionRow {
    double static_tension = 0.0; ///< at the mean position [N]
    double lf_sdev = 0.0;        ///< T(r0 + sigma u0) - T(r0) [N]
    double lf_significant = 0.0; ///< T(r1) - T(r0) [N]
    double lf_extreme = 0.0;     ///< T(r0 + xi_extr u0) - T(r0) [N]
    double wf_base = 0.0;        ///< T(r_b) [N]
    double wf_sdev = 0.0;        ///< quasi-static increment or dynamic standard deviation [N]
    double wf_significant = 0.0; ///< [N]
    double wf_extreme = 0.0;     ///< [N]
    double total = 0.0;          ///< static + LF + WF maximum (or minimum, at least 0) [N]
};

struct SegmentTension {
    int segment = 0;                ///< 1-based, from the anchor
    double breaking_strength = 0.0; ///< [N]
    TensionRow max;
    TensionRow min;
    std::optional<double> safety_factor; ///< breaking strength / max.total [-]
};

struct AnchorLoad {
    TensionRow max; ///< the anchor tension's row (no safety factor, manual 8.4)
    TensionRow min;
    double max_horizontal = 0.0; ///< at the maximum [N]
    double max_vertical = 0.0;   ///< upward pull at the maximum [N]
    /// The anchor is lifted at the maximum: no line length rests on the seabed and the line
    /// pulls the anchor upwards.
    bool uplift = false;
};

/// The finite-element model's dynamic tension on one side of a line (method fem).
struct FemLineDynamics {
    /// The extremes at every node, with the linearised model's statistics (FemExtremeResult::
    /// first: sigma_T and sigma_T' at every node, anchor first).
    FemExtremeResult extremes;
    std::vector<double> arc;              ///< unstretched arc length of each node [m]
    std::vector<std::size_t> segment_top; ///< the node at each segment's top, anchor first
    int wave_components = 0;              ///< the sea's components that excite the line
};

/// One line's tensions.
struct LineTension {
    int line = 0;
    TensionMethod method = TensionMethod::quasi_static; ///< the method asked for
    /// Why the method does not apply (the WF values are then quasi-static); absent when it does.
    std::optional<std::string> not_applicable;
    TensionRow max; ///< at the fairlead
    TensionRow min;
    std::vector<SegmentTension> segments; ///< empty for a direct-table line
    AnchorLoad anchor;
    double breaking_strength = 0.0;      ///< weakest segment, or the table line's [N]
    std::optional<double> safety_factor; ///< breaking strength / max.total [-]
    /// The least of the segments' safety factors and its segment (segment 1 with the line's
    /// strength for a direct-table line).
    std::optional<double> least_segment_safety_factor;
    int least_segment = 0;
    /// Against the minimum (dialogue.md 8.5, D-09): the least over the segments of breaking
    /// strength / static segment tension [-].
    std::optional<double> min_safety_factor;
    int min_safety_segment = 0;
    bool slack = false; ///< the minimum total reaches zero or the line hangs slack there
    QuasiStaticTension quasi_static; ///< the positions and solutions of (2.70)-(2.75)
    /// The dynamic model at the maximum side's and at the minimum side's WF base (method sam,
    /// where it applies).
    std::optional<linedyn::SamResult> sam_max;
    std::optional<linedyn::SamResult> sam_min;
    /// The external transfer function's statistics at each side's WF base (method external).
    std::optional<linedyn::WfTensionStatistics> external_max;
    std::optional<linedyn::WfTensionStatistics> external_min;
    /// The finite-element model at each side's WF base (method fem, where it applies).
    std::optional<FemLineDynamics> fem_max;
    std::optional<FemLineDynamics> fem_min;
    /// The largest dynamic tension of each side (its method, statistic, cycles, drag parameter;
    /// Rayleigh for an external transfer function, which gives no drag; at the fairlead for the
    /// finite-element model, whose other places have their own in the rows).
    std::optional<SamExtreme> dynamic_max;
    std::optional<SamExtreme> dynamic_min;
    /// The LF and WF tension spectra on the maximum side (TensionOptions::spectra), consistent
    /// with the standard deviations of `max` and of every segment's `max` row; absent when not
    /// asked for or when the line failed.
    std::optional<TensionSpectra> spectra;
    SolveStatus status = SolveStatus::converged;
    std::string message;
    std::vector<std::string> warnings;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// Every intact line's tensions, in the order of the mooring file.
struct TensionResult {
    DofModel dof;
    bool lf = false; ///< the motion had an LF part (else the LF columns are 0)
    bool wf = false; ///< the motion had a WF part
    TensionOptions options;
    response::StatisticalParameters statistics;
    response::LfExtremeChoice lf_extremes = response::LfExtremeChoice::non_gaussian;
    std::vector<LineTension> lines;
    int failed_lines = 0;
    std::vector<std::string> warnings;
};

/// The tensions of every intact line of `system` in the motion `motion` about its mean pose (the
/// equilibrium); `characteristics` are the mooring system's (their make-up: drag, diameter, mass
/// for the dynamic models). A line that does not solve at one of its positions, or whose dynamic
/// model fails, is kept with its status; the others are still computed.
[[nodiscard]] TensionResult line_tensions(const mooring::PositioningSystem& system,
                                          std::span<const line::LineCharacteristic> characteristics,
                                          const response::MotionResult& motion,
                                          const TensionOptions& options = {});

} // namespace hawser::tension
