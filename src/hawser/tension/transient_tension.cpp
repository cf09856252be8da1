#include "hawser/tension/transient_tension.hpp"

#include <cmath>

#include <fmt/format.h>

#include "hawser/tension/fairlead_motion.hpp"
#include "hawser/tension/quasi_static.hpp"

namespace hawser::tension {

namespace {

TransientTensionValue value(double tension, double strength) {
    TransientTensionValue v;
    v.tension = tension;
    v.safety_factor = mooring::safety_factor(strength, tension);
    return v;
}

} // namespace

TransientTensionMaximum transient_tension_maximum(const mooring::LineState& state,
                                                  const mooring::LineForce& force,
                                                  double time,
                                                  const response::MotionResult& motion,
                                                  const mooring::PositioningOptions& positioning) {
    TransientTensionMaximum r;
    r.line = state.number;
    r.time = time;
    r.breaking_strength = state.breaking_strength;
    // Along the line's horizontal projection, away from the anchor (dialogue.md 8.6), in either
    // DOF model.
    const Vec2 away(1.0, 0.0);
    const Vec2 towards_anchor(std::cos(force.azimuth), std::sin(force.azimuth));
    const FairleadMotion fairlead(motion, state.fairlead_local, towards_anchor);
    r.wf_offset = fairlead.wf(away).significant;
    r.lf_offset = fairlead.lf(away).significant;
    const LinePlane plane(state, force.solution, false, positioning);
    const Vec2 r0 = plane.mean_position();
    const auto at = [&](double offset, std::string_view what) -> std::optional<double> {
        const TensionSample s = plane.sample(r0 + offset * away);
        if (s.solution.ok()) return s.solution.fairlead_tension;
        if (r.ok()) {
            r.status = s.solution.status;
            r.message =
                fmt::format("line {}: the line does not solve with the {} offset ({:.3f} m): {}",
                            r.line,
                            what,
                            offset,
                            s.solution.message);
        }
        return std::nullopt;
    };
    r.quasi_static = value(force.solution.fairlead_tension, r.breaking_strength);
    const auto wf = at(r.wf_offset, "significant WF");
    const auto lf = at(r.lf_offset, "significant LF");
    const auto both = at(std::hypot(r.wf_offset, r.lf_offset), "significant LF and WF");
    if (!r.ok()) return r;
    r.with_wf = value(*wf, r.breaking_strength);
    r.with_lf = value(*lf, r.breaking_strength);
    r.with_lf_and_wf = value(*both, r.breaking_strength);
    r.message = "maximum transient tension with the significant motions";
    return r;
}

} // namespace hawser::tension
