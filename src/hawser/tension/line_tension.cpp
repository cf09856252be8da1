#include "hawser/tension/line_tension.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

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

std::optional<double> ratio(double strength, double tension) {
    if (!(strength > 0.0) || !(tension > 0.0)) return std::nullopt;
    return strength / tension;
}

/// Safety factors, least segment and slack flag from the rows.
void fill_safety_factors(LineTension& t) {
    t.safety_factor = ratio(t.breaking_strength, t.max.total);
    if (t.segments.empty()) {
        t.least_segment_safety_factor = t.safety_factor;
        t.least_segment = 1;
        t.min_safety_factor = ratio(t.breaking_strength, t.min.static_tension);
        t.min_safety_segment = 1;
    }
    for (SegmentTension& s : t.segments) {
        s.safety_factor = ratio(s.breaking_strength, s.max.total);
        if (s.safety_factor &&
            (!t.least_segment_safety_factor || *s.safety_factor < *t.least_segment_safety_factor)) {
            t.least_segment_safety_factor = s.safety_factor;
            t.least_segment = s.segment;
        }
        const auto min_factor = ratio(s.breaking_strength, s.min.static_tension);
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

LineTension quasi_static_line(const mooring::LineState& state,
                              const mooring::LineForce& force,
                              const response::MotionResult& motion,
                              const mooring::PositioningOptions& positioning,
                              TensionMethod method) {
    LineTension t;
    t.line = state.number;
    t.method = method;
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
    const QuasiStaticTension& q = t.quasi_static;
    t.max = quasi_static_row(q.mean, q.max, fairlead_tension, 0);
    t.min = quasi_static_row(q.mean, q.min, fairlead_tension, 0);
    t.anchor.max = quasi_static_row(q.mean, q.max, anchor_tension, 0);
    t.anchor.min = quasi_static_row(q.mean, q.min, anchor_tension, 0);
    fill_anchor_load(t.anchor, q.max.wf_extreme.solution);
    if (!state.is_table()) {
        for (std::size_t k = 0; k < state.model.segments.size(); ++k) {
            SegmentTension& s = t.segments.emplace_back();
            s.segment = static_cast<int>(k) + 1;
            s.breaking_strength = state.model.segments[k].breaking_strength;
            s.max = quasi_static_row(q.mean, q.max, segment_tension, k);
            s.min = quasi_static_row(q.mean, q.min, segment_tension, k);
        }
    }
    t.slack = t.min.total <= 0.0 || q.min.wf_extreme.solution.regime == line::LineRegime::slack;
    fill_safety_factors(t);
    t.message = "quasi-static";
    return t;
}

} // namespace

std::string_view to_string(TensionMethod method) noexcept {
    switch (method) {
    case TensionMethod::quasi_static:
        return "quasi-static";
    case TensionMethod::sam:
        return "sam";
    case TensionMethod::external:
        return "external";
    }
    return "unknown";
}

std::optional<TensionMethod> tension_method(std::string_view name) noexcept {
    for (const TensionMethod m :
         {TensionMethod::quasi_static, TensionMethod::sam, TensionMethod::external})
        if (name == to_string(m)) return m;
    return std::nullopt;
}

TensionResult line_tensions(const mooring::PositioningSystem& system,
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
    for (std::size_t i = 0; i < system.lines.size(); ++i) {
        const mooring::LineState& state = system.lines[i];
        if (!state.intact) continue;
        const auto own = options.line_methods.find(state.number);
        const TensionMethod method =
            own == options.line_methods.end() ? options.method : own->second;
        const mooring::LineForce& force = mean.lines[i];
        if (!force.solution.ok()) {
            LineTension& t = result.lines.emplace_back();
            t.line = state.number;
            t.method = method;
            t.status = force.solution.status;
            t.message = fmt::format("line {}: the line does not solve at the mean position: {}",
                                    state.number,
                                    force.solution.message);
            ++result.failed_lines;
            continue;
        }
        LineTension t = quasi_static_line(state, force, motion, system.positioning, method);
        if (!t.ok()) ++result.failed_lines;
        result.lines.push_back(std::move(t));
    }
    return result;
}

} // namespace hawser::tension
