#include "hawser/loads/frames.hpp"

#include <cmath>
#include <numbers>

namespace hawser::loads {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr std::array<Eigen::Index, 3> out_of_plane = {
    component::heave, component::roll, component::pitch};
} // namespace

Vec2 to_vessel_axes(const Vec2& global, double heading) {
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    return {c * global.x() + s * global.y(), -s * global.x() + c * global.y()};
}

Vec2 to_vessel_axes_rate(const Vec2& local) {
    return {local.y(), -local.x()};
}

double wrapped_angle(double angle) {
    double a = std::remainder(angle, two_pi); // in [-pi, pi]
    if (a <= -std::numbers::pi) a += two_pi;
    return a;
}

double relative_direction(double global_direction, double heading) {
    return wrapped_angle(global_direction - heading);
}

DirectionBracket bracket_on_circle(std::span<const double> directions, double beta) {
    DirectionBracket result;
    result.bracket = vessel::direction_bracket(directions, beta);
    if (directions.size() < 2) return result;
    double span = directions[result.bracket.upper] - directions[result.bracket.lower];
    if (span <= 0.0) span += two_pi;
    result.span = span;
    return result;
}

DirectionalSample sample(const vessel::DirectionalInterpolator& coefficients, double beta) {
    const auto& table = coefficients.table();
    const DirectionBracket b = bracket_on_circle(table.directions, beta);
    const Vec6& lower = table.values[b.bracket.lower];
    const Vec6& upper = table.values[b.bracket.upper];
    DirectionalSample result;
    result.value = (1.0 - b.bracket.weight) * lower + b.bracket.weight * upper;
    if (b.span > 0.0) result.slope = (upper - lower) / b.span;
    return result;
}

void restrict_to_plane(Vec6& vector) {
    for (const Eigen::Index i : out_of_plane)
        vector(i) = 0.0;
}

void restrict_to_plane(Mat6& matrix) {
    for (const Eigen::Index i : out_of_plane) {
        matrix.row(i).setZero();
        matrix.col(i).setZero();
    }
}

} // namespace hawser::loads
