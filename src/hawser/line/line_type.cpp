#include "hawser/line/line_type.hpp"

#include <algorithm>
#include <numbers>

namespace hawser::line {

double Segment::effective_area() const {
    return elasticity_factor * std::numbers::pi * diameter * diameter / 4.0;
}

double Segment::axial_stiffness() const {
    return modulus * effective_area();
}

double Buoy::force_at(double z) const {
    if (force.empty()) return 0.0;
    if (force.size() == 1 || z <= force.front().z) return force.front().force;
    if (z >= force.back().z) return force.back().force;
    const auto upper =
        std::upper_bound(force.begin(), force.end(), z, [](double value, const BuoyForcePoint& p) {
            return value < p.z;
        });
    const auto lower = upper - 1;
    const double t = (z - lower->z) / (upper->z - lower->z);
    return lower->force + t * (upper->force - lower->force);
}

double Buoy::force_slope_at(double z) const {
    if (force.size() < 2 || z <= force.front().z || z >= force.back().z) return 0.0;
    const auto upper =
        std::upper_bound(force.begin(), force.end(), z, [](double value, const BuoyForcePoint& p) {
            return value < p.z;
        });
    const auto lower = upper - 1;
    return (upper->force - lower->force) / (upper->z - lower->z);
}

} // namespace hawser::line
