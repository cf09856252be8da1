#include "hawser/loads/frames.hpp"

#include <cmath>
#include <numbers>

#include "hawser/core/constants.hpp"

namespace hawser::loads {

namespace {
using constants::two_pi;
} // namespace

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

} // namespace hawser::loads
