#include "hawser/tension/line_tension.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "hawser/core/error.hpp"
#include "hawser/mooring/line_state.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/tension/fairlead_motion.hpp"

namespace hawser::tension {

namespace {

/// One quantity of a line solution: the fairlead tension, the anchor tension, a segment's
/// largest tension.
using Quantity = double (*)(const line::LineSolution&, std::size_t);

double fairlead_tension(const line::LineSolution& s, std::size_t) {
    return s.fairlead_tension;
}
double anchor_tension(const line::LineSolution& s, std::size_t) {
    return s.anchor_tension;
}
double segment_tension(const line::LineSolution& s, std::size_t k) {
    return k < s.segment_max_tensions.size() ? s.segment_max_tensions[k] : 0.0;
}

/// The quasi-static row of one quantity on one side (2.71), (2.75).
TensionRow quasi_static_row(const TensionSample& mean,
                            const QuasiStaticSide& side,
                            Quantity quantity,
                            std::size_t k) {
    const auto at = [&](const TensionSample& s) { return quantity(s.solution, k); };
    TensionRow row;
    row.static_tension = at(mean);
    row.lf_sdev = at(side.lf_sdev) - row.static_tension;
    row.lf_significant = at(side.lf_significant) - row.static_tension;
    row.lf_extreme = at(side.lf_extreme) - row.static_tension;
    row.wf_base = at(side.wf_base);
    row.wf_sdev = at(side.wf_sdev) - row.wf_base;
    row.wf_significant = at(side.wf_significant) - row.wf_base;
    row.wf_extreme = at(side.wf_extreme) - row.wf_base;
    row.total = std::max(0.0, at(side.wf_extreme));
    return row;
}

/// Safety factors and the least segment from the rows.
void fill_safety_factors(LineTension& t) {
    t.safety_factor = mooring::safety_factor(t.breaking_strength, t.max.total);
    if (t.segments.empty()) {
        t.least_segment_safety_factor = t.safety_factor;
        t.least_segment = 1;
        t.min_safety_factor = mooring::safety_factor(t.breaking_strength, t.min.static_tension);
        t.min_safety_segment = 1;
    }
    for (SegmentTension& s : t.segments) {
        s.safety_factor = mooring::safety_factor(s.breaking_strength, s.max.total);
        if (s.safety_factor &&
            (!t.least_segment_safety_factor || *s.safety_factor < *t.least_segment_safety_factor)) {
            t.least_segment_safety_factor = s.safety_factor;
            t.least_segment = s.segment;
        }
        const auto min_factor = mooring::safety_factor(s.breaking_strength, s.min.static_tension);
        if (min_factor && (!t.min_safety_factor || *min_factor < *t.min_safety_factor)) {
            t.min_safety_factor = min_factor;
            t.min_safety_segment = s.segment;
        }
    }
}

/// The anchor's load at the maximum: its components and whether it lifts the anchor.
void fill_anchor_load(AnchorLoad& a, const line::LineSolution& at_max) {
    a.max_horizontal = at_max.anchor_horizontal;
    a.max_vertical = at_max.anchor_vertical;
    a.uplift = at_max.length_on_seabed <= 0.0 && at_max.anchor_vertical > 0.0;
}

/// The WF part of a row replaced by a dynamic tension about the same base: standard deviation
/// sigma_TD, significant 2 sigma_TD, extreme T_Dmax, the same along the line (2.6.3.1.1); `sign`
/// -1 on the minimum side.
void add_dynamic(TensionRow& row, double sigma, double extreme, int sign) {
    row.wf_sdev = sign * sigma;
    row.wf_significant = sign * 2.0 * sigma;
    row.wf_extreme = sign * extreme;
    row.total = std::max(0.0, row.wf_base + row.wf_extreme);
}

/// The rows of one side with the dynamic tension of standard deviation `sigma` and largest value
/// `extreme` in place of the quasi-static WF part: at the fairlead, the anchor and every segment.
void apply_dynamic(LineTension& t, int sign, double sigma, SamExtreme extreme) {
    const double value = extreme.value;
    const bool max_side = sign > 0;
    add_dynamic(max_side ? t.max : t.min, sigma, value, sign);
    add_dynamic(max_side ? t.anchor.max : t.anchor.min, sigma, value, sign);
    for (auto& s : t.segments)
        add_dynamic(max_side ? s.max : s.min, sigma, value, sign);
    (max_side ? t.dynamic_max : t.dynamic_min) = std::move(extreme);
}

/// The dynamic tension of one side of line `t` by SAM about that side's WF base: the fairlead's
/// WF motion along the line's top tangent there. False (the line's status set) when the model
/// fails.
bool sam_side(LineTension& t,
              const QuasiStaticSide& side,
              const line::LineCharacteristic& characteristic,
              const mooring::LineState& state,
              const FairleadMotion& fairlead,
              const TensionOptions& options,
              const response::StatisticalParameters& statistics,
              const mooring::PositioningOptions& positioning) {
    const line::LineSolution& base = side.wf_base.solution;
    const Vec2 tangent = Vec2(base.fairlead_horizontal, base.fairlead_vertical).normalized();
    const std::vector<double> spectrum = fairlead.wf_spectrum(tangent);
    const double anchor_depth =
        state.anchor_depth.value_or(state.fairlead.z() + base.vertical_span);
    const line::LineEnds ends{
        side.wf_base.position.x(), anchor_depth - side.wf_base.position.y(), anchor_depth};
    linedyn::SamResult sam = linedyn::sam_dynamic_tension(characteristic,
                                                          state.model,
                                                          ends,
                                                          fairlead.wf_omega(),
                                                          spectrum,
                                                          options.sam,
                                                          positioning.catenary);
    const bool max_side = side.sign > 0;
    if (!sam.ok()) {
        t.status = sam.status;
        t.message =
            fmt::format("line {}: the simplified dynamic model at the {} side's WF base: {}",
                        t.line,
                        max_side ? "maximum" : "minimum",
                        sam.message);
        (max_side ? t.sam_max : t.sam_min) = std::move(sam);
        return false;
    }
    SamExtreme extreme = sam_extreme_tension(sam, options.wf_extremes, statistics);
    if (!extreme.message.empty()) t.warnings.push_back(extreme.message);
    if (extreme.pure_drag && extreme.method == WfTensionExtremes::non_rayleigh && max_side)
        t.warnings.push_back(fmt::format(
            "the drag-based WF tension extreme is at its pure-drag limit ((2.87) leaves no "
            "variance to the inertia and stiffness part): {:.2f} standard deviations, which "
            "time-domain simulations of (2.84) find conservative (docs/theory/line-dynamics.md); "
            "[statistics] wf_tension_extremes = \"rayleigh\" gives the Rayleigh extreme",
            extreme.value / sam.sigma_td));
    if (sam.coefficients.stiffness_limited)
        t.warnings.push_back(fmt::format(
            "the line's quasi-static stiffness along its top reaches its elastic stiffness: kG "
            "held at {:g} kE",
            options.sam.max_stiffness_ratio));
    apply_dynamic(t, side.sign, sam.sigma_td, extreme);
    (max_side ? t.sam_max : t.sam_min) = std::move(sam);
    return true;
}

/// The dynamic tension of one side of line `t` from its external transfer function (Appendix C)
/// about that side's WF base: the table entered at the base's tension, the motion's standard
/// deviation and the water depth at the anchor; Rayleigh extremes (the table gives no drag).
void external_side(LineTension& t,
                   const QuasiStaticSide& side,
                   const linedyn::LineTransferTable& table,
                   const mooring::LineState& state,
                   const FairleadMotion& fairlead,
                   const response::StatisticalParameters& statistics) {
    const line::LineSolution& base = side.wf_base.solution;
    const Vec2 tangent = Vec2(base.fairlead_horizontal, base.fairlead_vertical).normalized();
    const double depth = state.anchor_depth.value_or(state.fairlead.z() + base.vertical_span);
    linedyn::WfTensionStatistics stats = linedyn::wf_tension_statistics(
        table, fairlead.wf_omega(), fairlead.wf_spectrum(tangent), base.fairlead_tension, depth);
    for (const auto& w : stats.warnings)
        t.warnings.push_back(w);
    SamExtreme extreme = sam_extreme_tension(stats.sigma_tension,
                                             stats.sigma_tension_rate,
                                             0.0,
                                             0.0,
                                             WfTensionExtremes::rayleigh,
                                             statistics);
    if (!extreme.message.empty()) t.warnings.push_back(extreme.message);
    apply_dynamic(t, side.sign, stats.sigma_tension, extreme);
    (side.sign > 0 ? t.external_max : t.external_min) = std::move(stats);
}

/// The anchor's load at the maximum with a dynamic tension T_D on top of the base: T_D acts
/// along the line at the anchor (along the seabed where the anchor carries no static tension).
void fill_dynamic_anchor_load(AnchorLoad& a, const line::LineSolution& base, double dynamic) {
    const double T = base.anchor_tension;
    const double cos_a = T > 0.0 ? base.anchor_horizontal / T : 1.0;
    const double sin_a = T > 0.0 ? base.anchor_vertical / T : 0.0;
    a.max_horizontal = base.anchor_horizontal + dynamic * cos_a;
    a.max_vertical = base.anchor_vertical + dynamic * sin_a;
    a.uplift = base.length_on_seabed <= 0.0 && a.max_vertical > 0.0;
}

/// What one line's dynamic WF tension needs besides its rows.
struct LineContext {
    const mooring::LineState& state;
    const line::LineCharacteristic* characteristic;
    const FairleadMotion& fairlead;
    const response::MotionResult& motion;
    const mooring::PositioningOptions& positioning;
    const TensionOptions& options;
};

/// SAM on both sides where it applies; false when the model failed (the line's status set).
bool sam_line(LineTension& t, const LineContext& x) {
    if (!x.characteristic || x.state.is_table())
        t.not_applicable = "the simplified dynamic model needs the line's make-up; line " +
                           std::to_string(t.line) + " has a direct characteristic table";
    else
        t.not_applicable = linedyn::sam_not_applicable(*x.characteristic);
    if (t.not_applicable) return true;
    const QuasiStaticTension& q = t.quasi_static;
    const auto& statistics = x.motion.options.statistics;
    for (const QuasiStaticSide* side : {&q.max, &q.min})
        if (!sam_side(t,
                      *side,
                      *x.characteristic,
                      x.state,
                      x.fairlead,
                      x.options,
                      statistics,
                      x.positioning))
            return false;
    fill_dynamic_anchor_load(t.anchor, q.max.wf_base.solution, t.dynamic_max->value);
    t.message =
        fmt::format("simplified dynamic model ({} extremes)", to_string(x.options.wf_extremes));
    return true;
}

/// The external transfer function of the line on both sides, when it has one.
void external_line(LineTension& t, const LineContext& x) {
    const auto table = x.options.external_tables.find(t.line);
    if (table == x.options.external_tables.end()) {
        t.not_applicable =
            "no external transfer function is given for line " + std::to_string(t.line);
        return;
    }
    const QuasiStaticTension& q = t.quasi_static;
    const auto& statistics = x.motion.options.statistics;
    external_side(t, q.max, table->second, x.state, x.fairlead, statistics);
    external_side(t, q.min, table->second, x.state, x.fairlead, statistics);
    fill_dynamic_anchor_load(t.anchor, q.max.wf_base.solution, t.dynamic_max->value);
    t.message = "external transfer function (" + table->second.file + ")";
}

/// The sea's wave components as the finite-element model of line `state` takes them: the
/// fairlead's WF motion per unit wave amplitude in the line's axes (x from the anchor towards
/// the fairlead, y to its left, z up), from the vessel's motion transfer functions at the mean
/// pose; with `waves`, each component's long-crested kinematics (heading in the line's axes,
/// phase 0 at the vessel's origin, where the transfer functions' phase is 0). Components of no
/// energy on the grid are left out.
std::vector<linedyn::FemSpectralExcitation> fem_wave_components(
    const response::MotionResult& motion, const mooring::LineState& state, bool waves) {
    std::vector<linedyn::FemSpectralExcitation> out;
    if (!motion.wf_data) return out;
    const response::WfSpectralData& data = *motion.wf_data;
    const Mat3 line_to_global = state.line_to_global();
    const Mat3 global_to_vessel = motion.dof.rotation(motion.mean_pose).transpose();
    // The fairlead's displacement along each line axis as a combination of the six motions.
    std::array<Vec6, 3> weights;
    for (int c = 0; c < 3; ++c)
        weights[static_cast<std::size_t>(c)] =
            response::directed_point_response(state.fairlead_local,
                                              global_to_vessel * line_to_global.col(c))
                .displacement;
    const double heading = motion.mean_pose(component::yaw);
    const double anchor_depth = state.anchor_depth_or_fairlead();
    const Vec3 origin(motion.mean_pose(component::surge) - state.anchor.x(),
                      motion.mean_pose(component::sway) - state.anchor.y(),
                      0.0);
    const Vec2 reference = (line_to_global.transpose() * origin).head<2>();
    for (std::size_t k = 0; k < data.density.size(); ++k) {
        const std::vector<double>& S = data.density[k];
        if (std::none_of(S.begin(), S.end(), [](double v) { return v > 0.0; })) continue;
        linedyn::FemSpectralExcitation e;
        e.omega = data.omega;
        e.wave_spectrum = S;
        e.fairlead_rao.assign(data.omega.size(), linedyn::Vec3c::Zero());
        for (std::size_t i = 0; i < data.omega.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                linedyn::Complex h = 0.0;
                for (int j = 0; j < vessel::dof; ++j)
                    h += weights[static_cast<std::size_t>(c)](j) *
                         data.rao[k][i][static_cast<std::size_t>(j)];
                e.fairlead_rao[i](c) = h;
            }
        if (waves) {
            const double going = heading + data.relative_directions[k];
            const Vec3 along =
                line_to_global.transpose() * Vec3(std::cos(going), std::sin(going), 0.0);
            e.waves.enabled = true;
            e.waves.heading = std::atan2(along.y(), along.x());
            e.waves.reference = reference;
            e.waves.water_depth = anchor_depth;
        }
        out.push_back(std::move(e));
    }
    return out;
}

/// The node at the top of each segment of `model` (the upper end of its last element), anchor
/// first; the fairlead for a segment the model has no element of.
std::vector<std::size_t> fem_segment_tops(const linedyn::FemDynamicModel& model,
                                          std::size_t segments) {
    std::vector<std::size_t> top(segments, model.nodes() - 1);
    for (std::size_t e = 0; e < model.elements() && e < model.node_segment.size(); ++e) {
        const int s = model.node_segment[e];
        if (s < 1 || static_cast<std::size_t>(s) > segments) continue;
        top[static_cast<std::size_t>(s - 1)] = e + 1;
    }
    return top;
}

/// Why the finite-element model does not apply to line `t`, or nothing.
std::optional<std::string> fem_not_applicable(const LineTension& t,
                                              const line::LineCharacteristic* characteristic,
                                              const mooring::LineState& state,
                                              const linedyn::FemDynamicsOptions& options) {
    if (!characteristic || state.is_table())
        return "the finite-element dynamic model needs the line's make-up; line " +
               std::to_string(t.line) + " has a direct characteristic table";
    try {
        (void)linedyn::fem_segment_properties(*characteristic, options);
    } catch (const InputError& e) {
        return std::string("the finite-element dynamic model does not apply: ") + e.what();
    }
    return std::nullopt;
}

/// The place `row` with the finite-element model's standard deviation and extreme at one node.
void add_fem_place(TensionRow& row, const FemExtremeResult& r, std::size_t node, int sign) {
    add_dynamic(row, r.first.tension_std[node], r.extreme[node], sign);
}

/// The dynamic tension of one side of line `t` by the finite-element model about that side's WF
/// base: the line solved by the FEM statics with its fairlead there, linearised, excited by the
/// fairlead's WF motion in three components. False (the line's status set) when the statics or
/// the linearisation fail.
bool fem_side(LineTension& t,
              const QuasiStaticSide& side,
              const line::LineCharacteristic& characteristic,
              const mooring::LineState& state,
              const response::MotionResult& motion,
              const TensionOptions& options,
              const mooring::PositioningOptions& positioning,
              const line::FemStaticSolution* start) {
    const bool max_side = side.sign > 0;
    const std::string_view which = max_side ? "maximum" : "minimum";
    const auto fail = [&](SolveStatus status, const std::string& what) {
        t.status = status;
        t.message =
            fmt::format("line {}: the finite-element dynamic model at the {} side's WF base: {}",
                        t.line,
                        which,
                        what);
        return false;
    };
    // The fairlead at the WF base in the line's axes, in its vertical plane (as solve_line_at
    // places a finite-element line).
    const Vec2 rb = side.wf_base.position;
    const Vec3 fairlead(rb.x(), 0.0, rb.y());
    const mooring::LineSolveOptions lines = mooring::line_solve_options(positioning);
    const line::FemLineInput input = mooring::fem_line_input(state, fairlead, lines, start);
    const line::FemStaticSolution statics = mooring::solve_fem_at(state, fairlead, lines, start);
    if (!statics.ok()) return fail(statics.status, "the static shape: " + statics.message);
    linedyn::FemDynamicsOptions dynamics = options.fem;
    dynamics.tension_density = options.spectra && max_side;
    const auto properties = linedyn::fem_segment_properties(characteristic, dynamics);
    const linedyn::FemDynamicModel model =
        linedyn::build_fem_dynamic_model(input, statics, properties, dynamics);
    const auto components = fem_wave_components(motion, state, options.fem_wave_kinematics);
    FemLineDynamics d;
    d.arc = model.arc;
    d.segment_top = fem_segment_tops(model, t.segments.size());
    d.wave_components = static_cast<int>(components.size());
    if (components.empty()) {
        // No wave energy on the grid: no dynamic tension.
        d.extremes.status = SolveStatus::converged;
        d.extremes.method = options.wf_extremes;
        d.extremes.first.status = SolveStatus::converged;
        d.extremes.first.tension_std.assign(model.nodes(), 0.0);
        d.extremes.first.tension_rate_std.assign(model.nodes(), 0.0);
        d.extremes.extreme.assign(model.nodes(), 0.0);
        d.extremes.message = "no wave energy on the WF grid";
    } else {
        d.extremes = fem_extreme_tension(
            model, components, motion.options.statistics, options.wf_extremes, dynamics);
    }
    if (!d.extremes.ok()) {
        const FemExtremeResult& r = d.extremes;
        (max_side ? t.fem_max : t.fem_min) = std::move(d);
        return fail(r.status, r.message);
    }
    const FemExtremeResult& r = d.extremes;
    const std::size_t fairlead_node = model.nodes() - 1;
    SamExtreme extreme = sam_extreme_tension(r.first.fairlead_std(),
                                             r.first.fairlead_rate_std(),
                                             0.0,
                                             0.0,
                                             WfTensionExtremes::rayleigh,
                                             motion.options.statistics);
    if (!extreme.message.empty() && max_side) t.warnings.push_back(extreme.message);
    extreme.method = options.wf_extremes;
    extreme.value = r.extreme[fairlead_node];
    TensionRow& top = max_side ? t.max : t.min;
    add_fem_place(top, r, fairlead_node, side.sign);
    add_fem_place(max_side ? t.anchor.max : t.anchor.min, r, 0, side.sign);
    for (std::size_t k = 0; k < t.segments.size(); ++k)
        add_fem_place(
            max_side ? t.segments[k].max : t.segments[k].min, r, d.segment_top[k], side.sign);
    (max_side ? t.dynamic_max : t.dynamic_min) = std::move(extreme);
    (max_side ? t.fem_max : t.fem_min) = std::move(d);
    return true;
}

/// The finite-element model on both sides where it applies; false when it failed (the line's
/// status set).
bool fem_line(LineTension& t, const LineContext& x) {
    t.not_applicable = fem_not_applicable(t, x.characteristic, x.state, x.options.fem);
    if (t.not_applicable) return true;
    const QuasiStaticTension& q = t.quasi_static;
    // A line the catenary solves has no finite-element shape yet: its shape at the mean
    // position is where the solves at the WF bases start.
    const line::FemStaticSolution* start = x.state.fem.get();
    line::FemStaticSolution at_mean;
    if (!start) {
        const Vec2 r0 = q.mean.position;
        const Vec3 mean_fairlead(r0.x(), 0.0, r0.y());
        const mooring::LineSolveOptions lines = mooring::line_solve_options(x.positioning);
        at_mean = mooring::solve_fem_at(x.state, mean_fairlead, lines);
        if (!at_mean.ok()) {
            // From the shape where the line was placed, which the built-in start reaches
            // (the shapes of a line with buoys at an offset may need the way there).
            const line::LineEnds ends = x.state.ends();
            const line::FemStaticSolution placed = mooring::solve_fem_at(
                x.state, Vec3(ends.horizontal_distance, 0.0, ends.vertical_span()), lines);
            if (placed.ok())
                at_mean = mooring::solve_fem_at(x.state, mean_fairlead, lines, &placed);
        }
        if (!at_mean.ok()) {
            t.status = at_mean.status;
            t.message = fmt::format("line {}: the finite-element dynamic model: the static shape "
                                    "at the mean position: {}",
                                    t.line,
                                    at_mean.message);
            return false;
        }
        start = &at_mean;
    }
    for (const QuasiStaticSide* side : {&q.max, &q.min})
        if (!fem_side(
                t, *side, *x.characteristic, x.state, x.motion, x.options, x.positioning, start))
            return false;
    fill_dynamic_anchor_load(t.anchor, q.max.wf_base.solution, t.fem_max->extremes.extreme.front());
    t.message = fmt::format("finite-element dynamic model ({} extremes; {})",
                            to_string(x.options.wf_extremes),
                            t.fem_max->extremes.message);
    return true;
}

/// The WF tension spectrum of a dynamic method (SAM, external) on the maximum side, the same
/// along the line: |H_TD|^2 S_xt with S_xt the fairlead motion along the line's top tangent at
/// the WF base, as sam_side and external_side take it. Empty for a quasi-static WF tension.
std::vector<double> dynamic_wf_spectrum(const LineTension& t, const LineContext& x) {
    const bool sam = t.sam_max && t.sam_max->ok();
    const auto table = x.options.external_tables.find(t.line);
    const bool external = t.external_max && table != x.options.external_tables.end();
    if (!sam && !external) return {};
    const line::LineSolution& base = t.quasi_static.max.wf_base.solution;
    const Vec2 tangent = Vec2(base.fairlead_horizontal, base.fairlead_vertical).normalized();
    std::vector<double> density = x.fairlead.wf_spectrum(tangent);
    const std::vector<double>& omega = x.fairlead.wf_omega();
    if (sam) {
        const std::vector<double>& rao = t.sam_max->tension_rao;
        for (std::size_t i = 0; i < density.size() && i < rao.size(); ++i)
            density[i] *= rao[i] * rao[i];
        return density;
    }
    const double depth = x.state.anchor_depth.value_or(x.state.fairlead.z() + base.vertical_span);
    const double sigma_motion = t.external_max->sigma_motion;
    for (std::size_t i = 0; i < density.size(); ++i) {
        const double h =
            table->second.modulus(omega[i], base.fairlead_tension, sigma_motion, depth);
        density[i] *= h * h;
    }
    return density;
}

/// One node's WF tension spectrum on the motion's grid of `frequencies` points from the
/// finite-element model's, whose wave components follow one another on that grid: their sum.
/// Empty when the sizes do not fit.
std::vector<double> fem_wave_density(const std::vector<double>& node, std::size_t frequencies) {
    if (frequencies == 0 || node.size() % frequencies != 0) return {};
    std::vector<double> total(frequencies, 0.0);
    for (std::size_t k = 0; k < node.size(); ++k)
        total[k % frequencies] += node[k];
    return total;
}

/// The motion spectrum `motion` scaled by gain^2 into the tension spectrum of one place: its
/// moments from the unit moments, its density when it is kept.
void scaled_part(TensionMoments& moments,
                 std::vector<double>& density,
                 const TensionMoments& unit,
                 const std::vector<double>& motion,
                 double gain,
                 bool keep) {
    moments = unit.scaled(gain);
    if (!keep) return;
    density.reserve(motion.size());
    for (const double v : motion)
        density.push_back(gain * gain * v);
}

/// The LF and WF tension spectra of the line on the maximum side (TensionOptions::spectra): the
/// fairlead motion's spectra along u0 (LF) and u1 (WF) with the secant gains T_sdev / xi_sdev of
/// each place's row, or the dynamic method's spectrum for the WF part.
void fill_spectra(LineTension& t, const LineContext& x) {
    const QuasiStaticSide& side = t.quasi_static.max;
    const bool keep = x.options.keep_spectral_densities;
    TensionSpectra s;
    const std::vector<double>& lf_omega = x.fairlead.lf_omega();
    const std::vector<double>& wf_omega = x.fairlead.wf_omega();
    std::vector<double> lf_motion;
    if (side.lf.sdev > 0.0) lf_motion = x.fairlead.lf_spectrum(side.lf_direction);
    const bool has_lf = !lf_motion.empty() && lf_motion.size() == lf_omega.size();
    if (side.lf.sdev > 0.0 && !has_lf)
        t.warnings.emplace_back("the LF motion analysis kept no response spectra "
                                "(LfGridOptions::keep_spectra): the LF tension spectrum is left "
                                "out");
    const TensionMoments lf_unit = has_lf ? tension_moments(lf_omega, lf_motion) : TensionMoments{};
    std::vector<double> dynamic = dynamic_wf_spectrum(t, x);
    std::vector<double> wf_motion;
    if (dynamic.empty() && side.wf.sdev > 0.0)
        wf_motion = x.fairlead.wf_spectrum(side.wf_direction);
    const std::vector<double>& wf_shape = dynamic.empty() ? wf_motion : dynamic;
    const bool has_wf = !wf_shape.empty() && wf_shape.size() == wf_omega.size();
    const TensionMoments wf_unit = has_wf ? tension_moments(wf_omega, wf_shape) : TensionMoments{};
    if (keep) {
        if (has_lf) s.lf_omega = lf_omega;
        if (has_wf) s.wf_omega = wf_omega;
    }
    // The finite-element model's own spectrum at each place (its node's).
    const FemLineDynamics* fem = t.fem_max ? &*t.fem_max : nullptr;
    static const std::vector<std::vector<double>> no_fem_density;
    const std::vector<std::vector<double>>& fem_density =
        fem ? fem->extremes.first.tension_density : no_fem_density;
    const auto place = [&](const TensionRow& row, std::size_t node) {
        PointTensionSpectrum p;
        if (has_lf)
            scaled_part(p.lf, p.lf_density, lf_unit, lf_motion, row.lf_sdev / side.lf.sdev, keep);
        if (fem && node < fem_density.size()) {
            std::vector<double> density = fem_wave_density(fem_density[node], wf_omega.size());
            if (density.size() == wf_omega.size() && !density.empty()) {
                p.wf = tension_moments(wf_omega, density);
                if (keep) p.wf_density = std::move(density);
            }
        } else if (has_wf) {
            const double gain = dynamic.empty() ? row.wf_sdev / side.wf.sdev : 1.0;
            scaled_part(p.wf, p.wf_density, wf_unit, wf_shape, gain, keep);
        }
        return p;
    };
    const std::size_t no_node = fem_density.size();
    s.fairlead = place(t.max, fem_density.empty() ? no_node : fem_density.size() - 1);
    const line::LineCharacteristic* c = x.characteristic;
    for (const SegmentTension& segment : t.segments) {
        SegmentTensionSpectrum& out = s.segments.emplace_back();
        out.segment = segment.segment;
        const auto k = static_cast<std::size_t>(segment.segment - 1);
        if (c && k < c->segments.size()) {
            out.diameter = c->segments[k].diameter;
            out.elasticity_factor = c->segments[k].elasticity_factor;
        }
        out.tension =
            place(segment.max, fem && k < fem->segment_top.size() ? fem->segment_top[k] : no_node);
    }
    t.spectra = std::move(s);
}

/// The quasi-static rows of the fairlead, the anchor and every segment.
void fill_quasi_static_rows(LineTension& t, const mooring::LineState& state) {
    const QuasiStaticTension& q = t.quasi_static;
    t.max = quasi_static_row(q.mean, q.max, fairlead_tension, 0);
    t.min = quasi_static_row(q.mean, q.min, fairlead_tension, 0);
    t.anchor.max = quasi_static_row(q.mean, q.max, anchor_tension, 0);
    t.anchor.min = quasi_static_row(q.mean, q.min, anchor_tension, 0);
    fill_anchor_load(t.anchor, q.max.wf_extreme.solution);
    if (state.is_table()) return;
    for (std::size_t k = 0; k < state.model.segments.size(); ++k) {
        SegmentTension& s = t.segments.emplace_back();
        s.segment = static_cast<int>(k) + 1;
        s.breaking_strength = state.model.segments[k].breaking_strength;
        s.max = quasi_static_row(q.mean, q.max, segment_tension, k);
        s.min = quasi_static_row(q.mean, q.min, segment_tension, k);
    }
}

LineTension line_tension(const mooring::LineState& state,
                         const line::LineCharacteristic* characteristic,
                         const mooring::LineForce& force,
                         const response::MotionResult& motion,
                         const mooring::PositioningOptions& positioning,
                         const TensionOptions& options) {
    LineTension t;
    t.line = state.number;
    t.method = options.method_of(state.number);
    t.breaking_strength = state.breaking_strength;
    const Vec2 towards_anchor(std::cos(force.azimuth), std::sin(force.azimuth));
    const FairleadMotion fairlead(motion, state.fairlead_local, towards_anchor);
    const LinePlane plane(state, force.solution, positioning.dof.six(), positioning);
    t.quasi_static = quasi_static_tension(plane, fairlead.offsets());
    if (!t.quasi_static.ok()) {
        t.status = t.quasi_static.status;
        t.message = t.quasi_static.message;
        return t;
    }
    fill_quasi_static_rows(t, state);
    t.message = "quasi-static";
    const LineContext context{state, characteristic, fairlead, motion, positioning, options};
    if (motion.wf_data && t.method == TensionMethod::sam && !sam_line(t, context)) return t;
    if (motion.wf_data && t.method == TensionMethod::external) external_line(t, context);
    if (motion.wf_data && t.method == TensionMethod::fem && !fem_line(t, context)) return t;
    if (options.spectra) fill_spectra(t, context);
    const QuasiStaticTension& q = t.quasi_static;
    t.slack = t.min.total <= 0.0 || q.min.wf_extreme.solution.regime == line::LineRegime::slack;
    fill_safety_factors(t);
    return t;
}

const line::LineCharacteristic*
find_characteristic(std::span<const line::LineCharacteristic> characteristics, int number) {
    for (const auto& c : characteristics)
        if (c.number == number) return &c;
    return nullptr;
}

/// The tensions of one intact line about the mean position `force`, or why there are none.
LineTension one_line_tension(const mooring::LineState& state,
                             const mooring::LineForce& force,
                             std::span<const line::LineCharacteristic> characteristics,
                             const response::MotionResult& motion,
                             const mooring::PositioningOptions& positioning,
                             const TensionOptions& options) {
    if (force.solution.ok())
        return line_tension(state,
                            find_characteristic(characteristics, state.characteristic),
                            force,
                            motion,
                            positioning,
                            options);
    LineTension t;
    t.line = state.number;
    t.method = options.method_of(state.number);
    t.status = force.solution.status;
    t.message = fmt::format("line {}: the line does not solve at the mean position: {}",
                            state.number,
                            force.solution.message);
    return t;
}

} // namespace

TensionMethod TensionOptions::method_of(int number) const {
    const auto own = line_methods.find(number);
    return own == line_methods.end() ? method : own->second;
}

std::string_view to_string(TensionMethod method) noexcept {
    switch (method) {
    case TensionMethod::quasi_static:
        return "quasi-static";
    case TensionMethod::sam:
        return "sam";
    case TensionMethod::external:
        return "external";
    case TensionMethod::fem:
        return "fem";
    }
    return "unknown";
}

std::optional<TensionMethod> tension_method(std::string_view name) noexcept {
    for (const TensionMethod m : {TensionMethod::quasi_static,
                                  TensionMethod::sam,
                                  TensionMethod::external,
                                  TensionMethod::fem})
        if (name == to_string(m)) return m;
    return std::nullopt;
}

TensionResult line_tensions(const mooring::PositioningSystem& system,
                            std::span<const line::LineCharacteristic> characteristics,
                            const response::MotionResult& motion,
                            const TensionOptions& options) {
    TensionResult result;
    result.dof = system.dof;
    result.lf = motion.lf && motion.lf->ok();
    result.wf = motion.wf_data.has_value();
    result.options = options;
    result.statistics = motion.options.statistics;
    result.lf_extremes = motion.options.lf_extremes;
    const mooring::MooringForce mean =
        mooring::mooring_force(system.lines, motion.mean_pose, system.positioning);
    std::vector<std::size_t> intact;
    for (std::size_t i = 0; i < system.lines.size(); ++i)
        if (system.lines[i].intact) intact.push_back(i);
    // The lines are independent (each reads the shared motion and writes its own result); the
    // results are kept in the system's order.
    std::vector<LineTension> lines(intact.size());
    // One task per line, stolen one at a time: SAM lines cost twice the quasi-static ones.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, intact.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t k = range.begin(); k != range.end(); ++k) {
                const std::size_t i = intact[k];
                lines[k] = one_line_tension(system.lines[i],
                                            mean.lines[i],
                                            characteristics,
                                            motion,
                                            system.positioning,
                                            options);
            }
        },
        tbb::simple_partitioner());
    for (LineTension& t : lines) {
        if (!t.ok()) ++result.failed_lines;
        result.lines.push_back(std::move(t));
    }
    return result;
}

} // namespace hawser::tension
