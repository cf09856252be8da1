#include "hawser/vessel/interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/error.hpp"

namespace hawser::vessel {

namespace {

using constants::two_pi;

double normalised(double radians) {
    double r = std::fmod(radians, two_pi);
    if (r < 0.0) r += two_pi;
    if (r >= two_pi) r = 0.0;
    return r + 0.0;
}

/// Distance of two directions on the circle [rad].
double circle_distance(double a, double b) {
    const double d = std::abs(normalised(a) - normalised(b));
    return std::min(d, two_pi - d);
}

double image(double beta, Mirror mirror) {
    switch (mirror) {
    case Mirror::none:
        return beta;
    case Mirror::port_starboard:
        return -beta;
    case Mirror::fore_aft:
        return std::numbers::pi - beta;
    case Mirror::both:
        return std::numbers::pi + beta;
    }
    return beta;
}

std::vector<Mirror> images_of(Symmetry symmetry) {
    switch (symmetry) {
    case Symmetry::none:
        return {Mirror::none};
    case Symmetry::port_starboard:
        return {Mirror::none, Mirror::port_starboard};
    case Symmetry::quadrant:
        return {Mirror::none, Mirror::port_starboard, Mirror::fore_aft, Mirror::both};
    }
    return {Mirror::none};
}

/// A table that does not hold together. `table` names the struct ("MotionTransferFunctions"),
/// `member` the member at fault ("frequencies"), `what` the data in the message.
struct TableCheck {
    std::string_view table;
    std::string_view what;

    [[noreturn]] void fail(std::string_view member, const std::string& detail) const {
        throw invalid_value(fmt::format("{}::{}", table, member),
                            fmt::format("{}: {}", what, detail));
    }
};

void check_frequencies(const TableCheck& check, const std::vector<double>& frequencies) {
    if (frequencies.empty()) check.fail("frequencies", "no frequencies");
    for (std::size_t i = 0; i < frequencies.size(); ++i) {
        if (!std::isfinite(frequencies[i])) check.fail("frequencies", "a frequency is not finite");
        if (i > 0 && !(frequencies[i] > frequencies[i - 1])) {
            check.fail("frequencies",
                       fmt::format("frequencies must increase strictly, found {} after {} rad/s",
                                   frequencies[i],
                                   frequencies[i - 1]));
        }
    }
}

void check_directions(const TableCheck& check, const std::vector<double>& directions) {
    if (directions.empty()) check.fail("directions", "no directions");
    for (const double d : directions) {
        if (!std::isfinite(d)) check.fail("directions", "a direction is not finite");
    }
}

constexpr TableCheck rao_check{"MotionTransferFunctions", "motion transfer functions"};
constexpr TableCheck drift_check{"DriftCoefficients", "drift coefficients"};
constexpr TableCheck coefficients_check{"DirectionalCoefficients", "directional coefficients"};

void check_rao(const MotionTransferFunctions& rao) {
    const TableCheck& check = rao_check;
    check_directions(check, rao.directions);
    if (rao.values.size() != rao.directions.size()) {
        check.fail("values",
                   fmt::format("{} directions but values for {}",
                               rao.directions.size(),
                               rao.values.size()));
    }
    for (const auto& direction : rao.values) {
        if (direction.size() != static_cast<std::size_t>(dof)) {
            check.fail("values", fmt::format("{} components instead of {}", direction.size(), dof));
        }
        for (const auto& component : direction) {
            if (component.size() != rao.frequencies.size()) {
                check.fail("values",
                           fmt::format("{} frequencies but {} values",
                                       rao.frequencies.size(),
                                       component.size()));
            }
        }
    }
}

template <typename Table>
void check_per_direction(const TableCheck& check,
                         std::string_view member,
                         const std::vector<std::vector<Table>>& table,
                         std::size_t directions,
                         std::size_t frequencies) {
    if (table.size() != directions) {
        check.fail(member,
                   fmt::format("{} directions but values for {}", directions, table.size()));
    }
    for (const auto& row : table) {
        if (row.size() != frequencies) {
            check.fail(member,
                       fmt::format("{} frequencies but {} values", frequencies, row.size()));
        }
    }
}

void check_drift(const DriftCoefficients& drift) {
    const TableCheck& check = drift_check;
    check_directions(check, drift.directions);
    check_per_direction(
        check, "values", drift.values, drift.directions.size(), drift.frequencies.size());
    if (!drift.damping.empty()) {
        check_per_direction(TableCheck{"DriftCoefficients", "drift damping"},
                            "damping",
                            drift.damping,
                            drift.directions.size(),
                            drift.frequencies.size());
    }
}

void check_coefficients(const DirectionalCoefficients& c) {
    const TableCheck& check = coefficients_check;
    check_directions(check, c.directions);
    if (c.values.size() != c.directions.size()) {
        check.fail(
            "values",
            fmt::format("{} directions but {} values", c.directions.size(), c.values.size()));
    }
}

Vec6 mirrored(const Vec6& v, Mirror mirror) {
    Vec6 out = v;
    for (int c = 0; c < dof; ++c)
        out(c) *= mirror_sign(mirror, c);
    return out;
}

Mat3 mirrored(const Mat3& m, Mirror mirror) {
    Mat3 out = m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            out(i, j) *= damping_mirror_sign(mirror, i, j);
    }
    return out;
}

std::vector<double> directions_of(const std::vector<CircleDirection>& circle) {
    std::vector<double> out;
    out.reserve(circle.size());
    for (const auto& d : circle)
        out.push_back(d.direction);
    return out;
}

template <typename T> T blend(const T& a, const T& b, double weight) {
    if (weight == 0.0) return a;
    return (1.0 - weight) * a + weight * b;
}

} // namespace

int mirror_sign(Mirror mirror, int component) {
    HAWSER_ASSERT(component >= 0 && component < dof, "a rigid-body component is 0..5");
    const auto c = static_cast<std::size_t>(component);
    switch (mirror) {
    case Mirror::none:
        return 1;
    case Mirror::port_starboard:
        return port_starboard_signs[c];
    case Mirror::fore_aft:
        return fore_aft_signs[c];
    case Mirror::both:
        return port_starboard_signs[c] * fore_aft_signs[c];
    }
    return 1;
}

int damping_mirror_sign(Mirror mirror, int row, int column) {
    const auto planar = static_cast<int>(damping_components.size());
    HAWSER_ASSERT(row >= 0 && row < planar && column >= 0 && column < planar,
                  "a drift damping row or column is 0..2 (surge, sway, yaw)");
    return mirror_sign(mirror, damping_components[static_cast<std::size_t>(row)]) *
           mirror_sign(mirror, damping_components[static_cast<std::size_t>(column)]);
}

std::vector<CircleDirection> expand_directions(std::span<const double> directions,
                                               Symmetry symmetry) {
    std::vector<CircleDirection> circle;
    for (const Mirror mirror : images_of(symmetry)) {
        for (std::size_t i = 0; i < directions.size(); ++i) {
            const double beta = normalised(image(directions[i], mirror));
            const bool present = std::any_of(circle.begin(), circle.end(), [&](const auto& d) {
                return circle_distance(d.direction, beta) <= direction_tolerance;
            });
            if (!present) circle.push_back({beta, i, mirror});
        }
    }
    std::stable_sort(circle.begin(), circle.end(), [](const auto& a, const auto& b) {
        return a.direction < b.direction;
    });
    return circle;
}

MotionTransferFunctions expand(const MotionTransferFunctions& rao) {
    check_rao(rao);
    const auto circle = expand_directions(rao.directions, rao.symmetry);
    MotionTransferFunctions out;
    out.frequencies = rao.frequencies;
    out.directions = directions_of(circle);
    out.symmetry = Symmetry::none;
    out.water_depth = rao.water_depth;
    out.values.reserve(circle.size());
    for (const auto& d : circle) {
        auto values = rao.values[d.source];
        for (int c = 0; c < dof; ++c) {
            const double sign = mirror_sign(d.mirror, c);
            for (auto& h : values[static_cast<std::size_t>(c)])
                h *= sign;
        }
        out.values.push_back(std::move(values));
    }
    return out;
}

DriftCoefficients expand(const DriftCoefficients& drift) {
    check_drift(drift);
    const auto circle = expand_directions(drift.directions, drift.symmetry);
    DriftCoefficients out;
    out.frequencies = drift.frequencies;
    out.directions = directions_of(circle);
    out.symmetry = Symmetry::none;
    out.six_dof = drift.six_dof;
    for (const auto& d : circle) {
        std::vector<Vec6> values;
        values.reserve(drift.frequencies.size());
        for (const auto& v : drift.values[d.source])
            values.push_back(mirrored(v, d.mirror));
        out.values.push_back(std::move(values));
        if (drift.damping.empty()) continue;
        std::vector<Mat3> damping;
        damping.reserve(drift.frequencies.size());
        for (const auto& m : drift.damping[d.source])
            damping.push_back(mirrored(m, d.mirror));
        out.damping.push_back(std::move(damping));
    }
    return out;
}

DirectionalCoefficients expand(const DirectionalCoefficients& coefficients) {
    check_coefficients(coefficients);
    const auto circle = expand_directions(coefficients.directions, coefficients.symmetry);
    DirectionalCoefficients out;
    out.directions = directions_of(circle);
    out.six_dof = coefficients.six_dof;
    out.symmetry = Symmetry::none;
    for (const auto& d : circle)
        out.values.push_back(mirrored(coefficients.values[d.source], d.mirror));
    return out;
}

Bracket1D frequency_bracket(std::span<const double> grid, double omega) {
    const std::size_t n = grid.size();
    HAWSER_ASSERT(n > 0, "frequency_bracket needs a grid of at least one frequency");
    if (n == 1 || !(omega > grid.front())) return {0, 0, 0.0};
    if (!(omega < grid.back())) return {n - 1, n - 1, 0.0};
    const auto upper =
        static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), omega) - grid.begin());
    const std::size_t lower = upper - 1;
    return {lower, upper, (omega - grid[lower]) / (grid[upper] - grid[lower])};
}

Bracket1D direction_bracket(std::span<const double> directions, double beta) {
    const std::size_t n = directions.size();
    HAWSER_ASSERT(n > 0, "direction_bracket needs at least one direction");
    if (n == 1) return {0, 0, 0.0};
    const double b = normalised(beta);
    const auto upper = static_cast<std::size_t>(
        std::upper_bound(directions.begin(), directions.end(), b) - directions.begin());
    if (upper > 0 && upper < n) {
        const std::size_t lower = upper - 1;
        const double span = directions[upper] - directions[lower];
        return {lower, upper, span > 0.0 ? (b - directions[lower]) / span : 0.0};
    }
    // Across 2 pi -> 0: from the last direction to the first one plus a full circle.
    const double last = directions[n - 1];
    const double span = directions[0] + two_pi - last;
    const double offset = upper == n ? b - last : b + two_pi - last;
    return {n - 1, 0, span > 0.0 ? std::clamp(offset / span, 0.0, 1.0) : 0.0};
}

MotionInterpolator::MotionInterpolator(const MotionTransferFunctions& rao) : table_(expand(rao)) {
    check_frequencies(rao_check, table_.frequencies);
}

std::complex<double> MotionInterpolator::value(int component, double omega, double beta) const {
    HAWSER_ASSERT(component >= 0 && component < dof, "an RAO component is 0..5");
    const Bracket1D f = frequency_bracket(table_.frequencies, omega);
    const Bracket1D d = direction_bracket(table_.directions, beta);
    const auto at = [&](std::size_t direction) {
        const auto& h = table_.values[direction][static_cast<std::size_t>(component)];
        return blend(h[f.lower], h[f.upper], f.weight);
    };
    return blend(at(d.lower), at(d.upper), d.weight);
}

std::array<std::complex<double>, dof> MotionInterpolator::values(double omega, double beta) const {
    std::array<std::complex<double>, dof> out;
    for (int c = 0; c < dof; ++c)
        out[static_cast<std::size_t>(c)] = value(c, omega, beta);
    return out;
}

DriftInterpolator::DriftInterpolator(const DriftCoefficients& drift) : table_(expand(drift)) {
    check_frequencies(drift_check, table_.frequencies);
}

Vec6 DriftInterpolator::coefficients(double omega, double beta) const {
    const Bracket1D f = frequency_bracket(table_.frequencies, omega);
    const Bracket1D d = direction_bracket(table_.directions, beta);
    const auto at = [&](std::size_t direction) -> Vec6 {
        const auto& c = table_.values[direction];
        return blend<Vec6>(c[f.lower], c[f.upper], f.weight);
    };
    return blend<Vec6>(at(d.lower), at(d.upper), d.weight);
}

Mat3 DriftInterpolator::damping(double omega, double beta) const {
    if (table_.damping.empty()) return Mat3::Zero();
    const Bracket1D f = frequency_bracket(table_.frequencies, omega);
    const Bracket1D d = direction_bracket(table_.directions, beta);
    const auto at = [&](std::size_t direction) -> Mat3 {
        const auto& b = table_.damping[direction];
        return blend<Mat3>(b[f.lower], b[f.upper], f.weight);
    };
    return blend<Mat3>(at(d.lower), at(d.upper), d.weight);
}

DirectionalInterpolator::DirectionalInterpolator(const DirectionalCoefficients& coefficients)
    : table_(expand(coefficients)) {}

Vec6 DirectionalInterpolator::value(double beta) const {
    const Bracket1D d = direction_bracket(table_.directions, beta);
    return blend<Vec6>(table_.values[d.lower], table_.values[d.upper], d.weight);
}

} // namespace hawser::vessel
