#include "hawser/line/characteristic.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::line {

namespace {
using characteristic_limits::max_points;
using characteristic_limits::min_points;

/// The hanging line of one level (its least tension) and the table's lowest tension: false,
/// with `failure`, when the hanging line is not found or TMAX is not above the lowest tension.
bool level_bounds(const LineModel& line,
                  double fairlead_depth,
                  double anchor_depth,
                  double max_tension,
                  const CharacteristicOptions& options,
                  LineSolution& hanging,
                  double& lowest,
                  std::string& failure) {
    hanging = solve_hanging_line(line, fairlead_depth, anchor_depth, options.catenary);
    if (!hanging.ok()) {
        failure = fmt::format("least possible tension not found: {}", hanging.message);
        return false;
    }
    lowest = std::max(hanging.fairlead_tension, options.min_tension);
    if (!(max_tension > lowest)) {
        failure = fmt::format("TMAX {:.6g} N is not above the lowest tension of the table {:.6g} N",
                              max_tension,
                              lowest);
        return false;
    }
    return true;
}

CharacteristicLevel tabulate_level(const LineModel& line,
                                   double fairlead_depth,
                                   double anchor_depth,
                                   int points,
                                   double max_tension,
                                   const CharacteristicOptions& options,
                                   double& least_tension,
                                   std::string& failure) {
    CharacteristicLevel level{fairlead_depth, anchor_depth, {}};
    LineSolution hanging;
    double lowest = 0.0;
    if (!level_bounds(
            line, fairlead_depth, anchor_depth, max_tension, options, hanging, lowest, failure))
        return level;
    least_tension = hanging.fairlead_tension;
    for (int k = 0; k < points; ++k) {
        const double tension = lowest + (max_tension - lowest) * k / (points - 1);
        if (k == 0 && lowest == least_tension) {
            level.rows.push_back(characteristic_point(hanging));
            continue;
        }
        const auto s =
            solve_line_tension(line, tension, fairlead_depth, anchor_depth, options.catenary);
        if (!s.ok()) {
            failure = fmt::format("row {} (tension {:.6g} N): {}", k + 1, tension, s.message);
            return level;
        }
        level.rows.push_back(characteristic_point(s));
    }
    return level;
}
} // namespace

namespace {
/// The parameter a bad table is reported at.
constexpr std::string_view rows_field = "TableCharacteristic(rows)";

/// `rows` after the checks the interpolation needs: at least min_points rows, every number
/// finite, distance and tension strictly increasing.
std::vector<CharacteristicPoint> checked(std::vector<CharacteristicPoint> rows) {
    if (rows.size() < static_cast<std::size_t>(min_points)) {
        throw invalid_value(rows_field,
                            fmt::format("a characteristic table needs at least {} rows, found {}",
                                        min_points,
                                        rows.size()));
    }
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const CharacteristicPoint& r = rows[k];
        for (const double v : {r.horizontal_distance,
                               r.tension,
                               r.horizontal,
                               r.transverse,
                               r.vertical,
                               r.suspended_length,
                               r.anchor_tension}) {
            if (!std::isfinite(v))
                throw invalid_value(
                    rows_field,
                    fmt::format("characteristic table row {} holds a value that is not finite ({})",
                                k + 1,
                                v));
        }
        if (k == 0) continue;
        // Interpolated against the distance and inverted for the tension: both must increase.
        const auto require_increasing = [&](double CharacteristicPoint::*column,
                                            std::string_view what,
                                            std::string_view unit) {
            const double value = r.*column;
            const double before = rows[k - 1].*column;
            if (!(value > before)) {
                throw invalid_value(rows_field,
                                    fmt::format("characteristic {} must increase from row to row "
                                                "(row {}: {} {} after {} {})",
                                                what,
                                                k + 1,
                                                value,
                                                unit,
                                                before,
                                                unit));
            }
        };
        require_increasing(&CharacteristicPoint::horizontal_distance, "distance", "m");
        require_increasing(&CharacteristicPoint::tension, "tension", "N");
    }
    return rows;
}

std::vector<double> column(const std::vector<CharacteristicPoint>& rows,
                           double CharacteristicPoint::*field) {
    std::vector<double> values;
    values.reserve(rows.size());
    for (const auto& r : rows)
        values.push_back(r.*field);
    return values;
}

MonotoneCubic against_distance(const std::vector<CharacteristicPoint>& rows,
                               double CharacteristicPoint::*field) {
    return MonotoneCubic(column(rows, &CharacteristicPoint::horizontal_distance),
                         column(rows, field),
                         Extrapolation::linear);
}
} // namespace

TableCharacteristic::TableCharacteristic(std::vector<CharacteristicPoint> rows)
    : rows_(checked(std::move(rows))),
      tension_(against_distance(rows_, &CharacteristicPoint::tension)),
      horizontal_(against_distance(rows_, &CharacteristicPoint::horizontal)),
      transverse_(against_distance(rows_, &CharacteristicPoint::transverse)),
      vertical_(against_distance(rows_, &CharacteristicPoint::vertical)),
      suspended_(against_distance(rows_, &CharacteristicPoint::suspended_length)),
      anchor_(against_distance(rows_, &CharacteristicPoint::anchor_tension)) {}

CharacteristicPoint TableCharacteristic::at(double x) const {
    return {x,
            tension_.value(x),
            horizontal_.value(x),
            transverse_.value(x),
            vertical_.value(x),
            suspended_.value(x),
            anchor_.value(x)};
}

double TableCharacteristic::tension_slope(double x) const {
    return tension_.derivative(x);
}
double TableCharacteristic::horizontal_slope(double x) const {
    return horizontal_.derivative(x);
}

double TableCharacteristic::distance_for_tension(double tension) const {
    try {
        return tension_.inverse(tension);
    } catch (const InputError& e) { // beyond the table, where its end slope is zero
        throw invalid_value("TableCharacteristic::distance_for_tension(tension)",
                            fmt::format("fairlead tension {} N: {}", tension, e.what()));
    }
}

bool TableCharacteristic::in_range(double x) const {
    return x >= rows_.front().horizontal_distance && x <= rows_.back().horizontal_distance;
}

LineSolution TableCharacteristic::solution_at(double x) const {
    const auto p = at(x);
    LineSolution s;
    s.fairlead_tension = p.tension;
    s.fairlead_horizontal = p.horizontal;
    s.fairlead_vertical = p.vertical;
    s.anchor_tension = p.anchor_tension;
    s.anchor_horizontal = p.anchor_tension;
    s.horizontal_distance = x;
    s.suspended_length = p.suspended_length;
    s.top_angle_from_vertical = std::atan2(p.horizontal, p.vertical);
    s.stiffness(0, 0) = horizontal_slope(x);
    s.stiffness(1, 0) = vertical_.derivative(x);
    s.method = LineMethod::table;
    s.status = SolveStatus::converged;
    s.message = in_range(x) ? "interpolated in the characteristic table"
                            : fmt::format("extrapolated beyond the characteristic table "
                                          "({:.6g} m to {:.6g} m)",
                                          rows_.front().horizontal_distance,
                                          rows_.back().horizontal_distance);
    return s;
}

CharacteristicPoint characteristic_point(const LineSolution& s) {
    return {s.horizontal_distance,
            s.fairlead_tension,
            s.fairlead_horizontal,
            0.0,
            s.fairlead_vertical,
            s.suspended_length,
            s.anchor_tension};
}

namespace {
/// The message of a characteristic that cannot have `points` rows and `levels` levels; empty
/// when it can.
std::string characteristic_size_error(int points, int levels) {
    if (points >= min_points && points <= max_points && levels >= 1 && levels <= 2) return {};
    return fmt::format("a characteristic has {}..{} points "
                       "(characteristic_limits) and 1 or 2 vertical levels (asked "
                       "for {} points, {} levels)",
                       min_points,
                       max_points,
                       points,
                       levels);
}

/// One level by the finite-element statics, as tabulate_level by the catenary: the rows solved
/// until one fails (`failure` then says where and why).
CharacteristicLevel tabulate_fem_level(const LineModel& line,
                                       double fairlead_depth,
                                       double anchor_depth,
                                       int points,
                                       double max_tension,
                                       const CharacteristicOptions& options,
                                       const FemOptions& fem,
                                       double& least_tension,
                                       std::string& failure) {
    CharacteristicLevel level{fairlead_depth, anchor_depth, {}};
    LineSolution hanging;
    double lowest = 0.0;
    if (!level_bounds(
            line, fairlead_depth, anchor_depth, max_tension, options, hanging, lowest, failure))
        return level;
    least_tension = hanging.fairlead_tension;
    FemLineInput input;
    input.model = &line;
    input.ends = {hanging.horizontal_distance, fairlead_depth, anchor_depth};
    const auto fem_row = [&](const FemStaticSolution& s) {
        const double x = s.nodes.back().position.x();
        return characteristic_point(
            fem_line_solution(line, {x, fairlead_depth, anchor_depth}, 0.0, s));
    };
    const auto row_failure = [&](int k, double tension, const FemStaticSolution& s) {
        const double tried =
            s.nodes.empty() ? input.ends.horizontal_distance : s.nodes.back().position.x();
        return fmt::format("row {} (tension {:.6g} N) not solved by the finite-element "
                           "statics, last horizontal distance {:.6g} m, residual {:.3g} N: {}",
                           k + 1,
                           tension,
                           tried,
                           s.residual,
                           s.message);
    };
    // Newton from the catenary's shape balances a taut line but not one with much of it on the
    // seabed: the rows are solved downwards in tension from TMAX, each from the row above. The
    // hanging line (no horizontal force: the grounded part slack, a mechanism the bars cannot
    // balance) is the first row as solve_hanging_line gives it, a vertical line and the rest
    // straight on the seabed, whose statics no model changes (decisions D-216). A failure keeps
    // the rows above it.
    const bool hanging_row = lowest == least_tension;
    const int first = hanging_row ? 1 : 0;
    std::vector<CharacteristicPoint> rows; // from the top
    FemStaticSolution previous;
    const auto finish = [&] {
        level.rows.assign(rows.rbegin(), rows.rend());
        return level;
    };
    for (int k = points - 1; k >= first; --k) {
        const double tension = lowest + (max_tension - lowest) * k / (points - 1);
        input.start = previous.ok() ? &previous : nullptr;
        FemStaticSolution s = solve_fem_line_tension(input, tension, fem);
        if (!s.ok()) {
            failure = row_failure(k, tension, s);
            return finish();
        }
        rows.push_back(fem_row(s));
        input.ends.horizontal_distance = s.nodes.back().position.x();
        previous = std::move(s);
    }
    if (hanging_row) rows.push_back(characteristic_point(hanging));
    return finish();
}
} // namespace

const char* characteristic_model_name(CharacteristicModel model) {
    switch (model) {
    case CharacteristicModel::given_table:
        return "given_table";
    case CharacteristicModel::catenary:
        return "catenary";
    case CharacteristicModel::finite_element:
        return "finite_element";
    }
    return "catenary";
}

const char* characteristic_model_text(CharacteristicModel model) {
    switch (model) {
    case CharacteristicModel::given_table:
        return "given table (LINPTY 1)";
    case CharacteristicModel::catenary:
        return "catenary (LINPTY 2), still water";
    case CharacteristicModel::finite_element:
        return "finite-element statics (LINPTY 3), still water";
    }
    return "catenary (LINPTY 2), still water";
}

namespace {
/// The levels of a characteristic, each tabulated by `tabulate(fairlead_depth, least, failure)`,
/// into `result`: the first failure stops it (`keep_partial`: the rows its level solved are
/// kept, as a finite-element table's are; else the level is left out, as a catenary's is).
template <class Tabulate>
void tabulate_levels(ComputedCharacteristic& result,
                     double fairlead_depth,
                     int levels,
                     const CharacteristicOptions& options,
                     bool keep_partial,
                     Tabulate tabulate) {
    for (int level = 0; level < levels; ++level) {
        const double depth = fairlead_depth + level * options.second_level_offset;
        std::string failure;
        double least = 0.0;
        auto table = tabulate(depth, least, failure);
        if (level == 0) result.least_tension = least;
        if (!failure.empty()) {
            if (keep_partial && !table.rows.empty()) result.levels.push_back(std::move(table));
            result.status = SolveStatus::numerical_failure;
            result.message = fmt::format("vertical level {}: {}", level + 1, failure);
            return;
        }
        result.levels.push_back(std::move(table));
    }
    result.status = SolveStatus::converged;
}
} // namespace

ComputedCharacteristic compute_characteristic(const LineModel& line,
                                              double fairlead_depth,
                                              double anchor_depth,
                                              int points,
                                              double max_tension,
                                              int levels,
                                              const CharacteristicOptions& options) {
    ComputedCharacteristic result;
    result.message = characteristic_size_error(points, levels);
    if (!result.message.empty()) return result;
    tabulate_levels(
        result, fairlead_depth, levels, options, false, [&](double depth, double& least, auto& f) {
            return tabulate_level(
                line, depth, anchor_depth, points, max_tension, options, least, f);
        });
    if (result.ok())
        result.message = fmt::format(
            "{} points from {:.6g} N to {:.6g} N", points, result.least_tension, max_tension);
    return result;
}

ComputedCharacteristic compute_fem_characteristic(const LineModel& model,
                                                  double fairlead_depth,
                                                  double anchor_depth,
                                                  int points,
                                                  double max_tension,
                                                  int levels,
                                                  const CharacteristicOptions& options,
                                                  const FemOptions& fem) {
    ComputedCharacteristic result;
    result.model = CharacteristicModel::finite_element;
    result.message = characteristic_size_error(points, levels);
    if (!result.message.empty()) return result;
    tabulate_levels(
        result, fairlead_depth, levels, options, true, [&](double depth, double& least, auto& f) {
            return tabulate_fem_level(
                model, depth, anchor_depth, points, max_tension, options, fem, least, f);
        });
    if (result.ok())
        result.message = fmt::format("{} points from {:.6g} N to {:.6g} N by the finite-element "
                                     "statics in still water",
                                     points,
                                     result.least_tension,
                                     max_tension);
    return result;
}

} // namespace hawser::line
