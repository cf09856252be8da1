#include "hawser/tension/quasi_static.hpp"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

namespace hawser::tension {

namespace {

/// The unit gradient of the fairlead tension T = sqrt(H^2 + V^2) in the plane:
/// dT/dr = (H dH/dr + V dV/dr) / T with the solution's stiffness d(H, V)/d(x, z). Horizontal when
/// the fairlead's height is held; (1, 0) where the gradient vanishes (a line hanging slack).
Vec2 tension_gradient(const line::LineSolution& s, bool vertical) {
    const double T = s.fairlead_tension;
    if (!(T > 0.0)) return {1.0, 0.0};
    Vec2 g = (s.fairlead_horizontal * s.stiffness.row(0) + s.fairlead_vertical * s.stiffness.row(1))
                 .transpose() /
             T;
    if (!vertical) g.y() = 0.0;
    const double norm = g.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return {1.0, 0.0};
    return g / norm;
}

/// Builds one side of (2.71)-(2.75); stops at the first position that does not solve.
class SideBuilder {
public:
    SideBuilder(const LinePlane& plane, const TensionSample& mean, QuasiStaticTension& result)
        : plane_(plane), mean_(mean), result_(result) {}

    QuasiStaticSide build(int sign, const FairleadOffsets& offsets) {
        QuasiStaticSide side;
        side.sign = sign;
        const Vec2& r0 = mean_.position;
        side.lf_direction = sign * mean_.gradient;
        const Vec2& u0 = side.lf_direction;
        side.lf = offsets.lf(u0);
        if (!at(side.lf_sdev, r0 + side.lf.sdev * u0, "LF standard deviation")) return side;
        if (!at(side.lf_significant, r0 + side.lf.significant * u0, "LF significant offset (r1)"))
            return side;
        if (!at(side.lf_extreme, r0 + side.lf.extreme * u0, "LF extreme offset")) return side;

        side.wf_direction = sign * side.lf_significant.gradient;
        const Vec2& u1 = side.wf_direction;
        side.wf = offsets.wf(u1);
        // (2.73), (2.74): the WF base is where the larger of the two combined offsets ends,
        // minus the WF extreme offset.
        const double xi_1 = (side.lf.significant * u0 + side.wf.extreme * u1).norm();
        const double xi_2 = (side.lf.extreme * u0 + side.wf.significant * u1).norm();
        side.base_after_lf_extreme = xi_1 < xi_2;
        const Vec2 r1 = side.lf_significant.position;
        const Vec2 rb =
            side.base_after_lf_extreme
                ? Vec2(r0 + side.lf.extreme * u0 + (side.wf.significant - side.wf.extreme) * u1)
                : r1;
        if (side.base_after_lf_extreme) {
            if (!at(side.wf_base, rb, "WF base point")) return side;
        } else {
            side.wf_base = side.lf_significant;
        }
        if (!at(side.wf_sdev, rb + side.wf.sdev * u1, "WF standard deviation")) return side;
        if (!at(side.wf_significant, rb + side.wf.significant * u1, "WF significant offset"))
            return side;
        at(side.wf_extreme, rb + side.wf.extreme * u1, "WF extreme offset");
        return side;
    }

private:
    bool at(TensionSample& sample, const Vec2& r, std::string_view what) {
        sample = plane_.sample(r);
        if (sample.solution.ok()) return true;
        if (result_.ok()) {
            result_.status = sample.solution.status;
            result_.message = fmt::format(
                "line {}: the line does not solve at the {} (horizontal distance {:.3f} m, "
                "height above the anchor {:.3f} m): {}",
                result_.line,
                what,
                r.x(),
                r.y(),
                sample.solution.message);
        }
        return false;
    }

    const LinePlane& plane_;
    const TensionSample& mean_;
    QuasiStaticTension& result_;
};

} // namespace

LinePlane::LinePlane(const mooring::LineState& state,
                     const line::LineSolution& mean,
                     bool vertical,
                     const mooring::PositioningOptions& options)
    : state_(state), options_(options),
      mean_position_(mean.horizontal_distance, mean.vertical_span), vertical_(vertical) {
    state_.solution = mean;
    options_.start_from_last_solution = true;
    // The anchor's depth fixes the fairlead's depth for a height above it; a table line has no
    // anchor depth and depends on the distance only.
    anchor_depth_ = state.anchor_depth.value_or(state.fairlead.z() + mean.vertical_span);
}

TensionSample LinePlane::sample(const Vec2& r) const {
    TensionSample s;
    s.position = r;
    if (!vertical_) s.position.y() = mean_position_.y();
    s.solution =
        mooring::solve_line_at(state_, s.position.x(), anchor_depth_ - s.position.y(), options_);
    if (s.solution.ok()) s.gradient = tension_gradient(s.solution, vertical_);
    return s;
}

TensionSample LinePlane::mean_sample() const {
    TensionSample s;
    s.position = mean_position_;
    s.solution = state_.solution;
    if (s.solution.ok()) s.gradient = tension_gradient(s.solution, vertical_);
    return s;
}

QuasiStaticTension quasi_static_tension(const LinePlane& plane, const FairleadOffsets& offsets) {
    QuasiStaticTension result;
    result.line = plane.state().number;
    result.mean = plane.mean_sample();
    if (!result.mean.solution.ok()) {
        result.status = result.mean.solution.status;
        result.message = fmt::format("line {}: the line does not solve at its mean position: {}",
                                     result.line,
                                     result.mean.solution.message);
        return result;
    }
    SideBuilder builder(plane, result.mean, result);
    result.max = builder.build(+1, offsets);
    if (result.ok()) result.min = builder.build(-1, offsets);
    return result;
}

} // namespace hawser::tension
