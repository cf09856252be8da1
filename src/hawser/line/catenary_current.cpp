#include "hawser/line/catenary_current.hpp"

#include <algorithm>
#include <cmath>

namespace hawser::line {

Vec3 catenary_current_force(const LineModel& model,
                            const LineEnds& ends,
                            const LineSolution& solution,
                            std::span<const FemSegmentDrag> drag,
                            const CurrentAt& current,
                            double water_density) {
    if (!current || !solution.ok() || drag.size() != model.segments.size()) return Vec3::Zero();
    const auto profile = line_profile(model, ends, solution);
    if (profile.size() < 2) return Vec3::Zero();
    const double X = profile.back().x;
    // The touchdown point: the last profile point resting on the seabed (none suspended).
    const double x_td = solution.regime == LineRegime::fully_suspended
                            ? 0.0
                            : std::clamp(X - solution.suspended_horizontal, 0.0, X);
    const double span = X - x_td;
    Vec3 top = Vec3::Zero();
    for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
        const ProfilePoint& a = profile[k];
        const ProfilePoint& b = profile[k + 1];
        const double x_mid = 0.5 * (a.x + b.x);
        if (!(span > 0.0) || x_mid <= x_td) continue; // on the seabed
        const auto segment = static_cast<std::size_t>(std::max(1, b.segment) - 1);
        const FemSegmentDrag& d = drag[std::min(segment, drag.size() - 1)];
        if (!(d.diameter > 0.0)) continue;
        // The chord in the line's axes (z up: depth falls along it towards the fairlead).
        const Vec3 chord(b.x - a.x, 0.0, a.depth - b.depth);
        const double l = chord.norm();
        if (!(l > 0.0)) continue;
        const Vec3 t = chord / l;
        const Vec3 U = current(0.5 * (a.depth + b.depth));
        const Vec3 Ut = U.dot(t) * t;
        const Vec3 Un = U - Ut;
        const Vec3 D = 0.5 * water_density * d.diameter * l *
                       (d.drag_normal * Un.norm() * Un + d.drag_longitudinal * Ut.norm() * Ut);
        top += ((x_mid - x_td) / span) * D;
    }
    return top;
}

} // namespace hawser::line
