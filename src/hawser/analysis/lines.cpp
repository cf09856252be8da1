#include "hawser/analysis/lines.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace hawser::analysis {

namespace {

/// The lines `number` selects (all when absent); InputError when the case has no such line.
std::vector<const mooring::LineData*> select_lines(const mooring::MooringSystem& system,
                                                   std::optional<int> number) {
    std::vector<const mooring::LineData*> lines;
    for (const auto& l : system.lines)
        if (!number || l.number == *number) lines.push_back(&l);
    if (number && lines.empty())
        throw invalid_value("line", fmt::format("the mooring system has no line {}", *number));
    return lines;
}

/// The profile of a finite-element line from its nodes: the horizontal distance from the
/// anchor, the depth, the tension of the element above (the fairlead: the top element's).
std::vector<line::ProfilePoint> fem_profile(const mooring::LineState& state,
                                            const line::LineEnds& ends,
                                            const mooring::LineSolveOptions& options) {
    const auto fem = mooring::solve_fem_at(
        state, Vec3(ends.horizontal_distance, 0.0, ends.vertical_span()), options);
    std::vector<line::ProfilePoint> profile;
    if (!fem.ok()) return profile;
    for (std::size_t i = 0; i < fem.nodes.size(); ++i) {
        const auto& n = fem.nodes[i];
        const std::size_t e = std::min(i, fem.element_tensions.size() - 1);
        profile.push_back(
            {n.arc_length,
             std::hypot(n.position.x(), n.position.y()),
             ends.anchor_depth - n.position.z(),
             i + 1 == fem.nodes.size() ? fem.fairlead_tension : fem.element_tensions[e],
             n.segment});
    }
    return profile;
}

LineAnswer answer(const mooring::MooringSystem& system,
                  const mooring::LineData& data,
                  const LineRequest& request,
                  const mooring::LineSolveOptions& options) {
    LineAnswer a;
    a.number = data.number;
    mooring::LineState state;
    try {
        state = mooring::initialise_line(system, data, options);
    } catch (const ConvergenceError& e) {
        a.status = SolveStatus::numerical_failure;
        a.message = e.what();
        return a;
    }
    a.table = state.is_table();
    a.solution = state.solution;
    if (request.tension) a.solution = mooring::solve_with_tension(state, *request.tension, options);
    if (request.distance)
        a.solution = mooring::solve_with_distance(state, *request.distance, options);
    a.ends = line::LineEnds{
        a.solution.horizontal_distance, state.fairlead.z(), state.anchor_depth_or_fairlead()};
    try {
        (void)line::require_converged(a.solution, data.number);
    } catch (const ConvergenceError& e) {
        a.status = a.solution.status;
        a.message = e.what();
        return a;
    }
    if (request.profile) {
        if (a.table)
            throw NotApplicable(
                fmt::format("line {} has a direct characteristic: no profile", data.number));
        a.profile = state.finite_element ? fem_profile(state, a.ends, options)
                                         : line::line_profile(state.model, a.ends, a.solution);
    }
    return a;
}

} // namespace

LineDataAnalysis line_data(const Case& c, const LineRequest& request) {
    LineDataAnalysis r;
    const mooring::LineSolveOptions options = line_solve_options(c);
    for (const auto* data : select_lines(c.mooring(), request.line)) {
        r.lines.push_back(answer(c.mooring(), *data, request, options));
        if (!r.lines.back().ok()) {
            ++r.failures;
            if (r.ok()) r.status = r.lines.back().status;
            if (!r.message.empty()) r.message += "; ";
            r.message += r.lines.back().message;
        }
    }
    if (r.ok()) r.message = fmt::format("{} lines solved", r.lines.size());
    return r;
}

CharacteristicAnalysis characteristics(const Case& c, int number) {
    const mooring::MooringSystem& system = c.mooring();
    const auto* data = select_lines(system, number).front();
    CharacteristicAnalysis r;
    r.line = number;
    const auto state = mooring::initialise_line(system, *data);
    const auto* characteristic = system.find_characteristic(data->characteristic);
    HAWSER_ASSERT(characteristic != nullptr, "an initialised line has its characteristic");
    r.characteristic = characteristic->number;
    if (state.is_table()) {
        r.given = state.table->rows();
        r.table.levels.push_back({state.fairlead.z(), state.fairlead.z(), r.given});
        r.table.status = SolveStatus::converged;
        r.table.model = line::CharacteristicModel::given_table;
        r.message = "the given table";
        return r;
    }
    if (state.finite_element) {
        // Still water: a characteristic is the line's own property (decisions D-216).
        const mooring::LineSolveOptions options = line_solve_options(c);
        line::FemOptions fem = options.fem;
        fem.catenary = options.catenary;
        line::CharacteristicOptions table_options;
        table_options.catenary = options.catenary;
        r.table = line::compute_fem_characteristic(state.model,
                                                   state.fairlead.z(),
                                                   *state.anchor_depth,
                                                   characteristic->points,
                                                   characteristic->max_tension,
                                                   characteristic->vertical_levels,
                                                   table_options,
                                                   fem);
    } else {
        r.table = line::compute_characteristic(state.model,
                                               state.fairlead.z(),
                                               *state.anchor_depth,
                                               characteristic->points,
                                               characteristic->max_tension,
                                               characteristic->vertical_levels);
    }
    r.status = r.table.status;
    r.message = r.table.ok() ? fmt::format("{} levels", r.table.levels.size())
                             : fmt::format("line {}: {}", number, r.table.message);
    return r;
}

LineAnswer solve_line(const line::LineModel& model, const SingleLineRequest& request) {
    if (model.segments.empty())
        throw invalid_value("solve_line(model)", "a line needs at least one segment");
    LineAnswer a;
    a.solution = request.tension ? line::solve_line_tension(model,
                                                            *request.tension,
                                                            request.ends.fairlead_depth,
                                                            request.ends.anchor_depth,
                                                            request.options)
                                 : line::solve_line_ends(model, request.ends, request.options);
    a.ends = request.ends;
    a.ends.horizontal_distance = a.solution.horizontal_distance;
    a.status = a.solution.status;
    a.message = a.solution.message;
    if (a.ok() && request.profile) a.profile = line::line_profile(model, a.ends, a.solution);
    return a;
}

} // namespace hawser::analysis
