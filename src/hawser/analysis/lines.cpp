#include "hawser/analysis/lines.hpp"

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

LineAnswer answer(const mooring::MooringSystem& system,
                  const mooring::LineData& data,
                  const LineRequest& request) {
    LineAnswer a;
    a.number = data.number;
    mooring::LineState state;
    try {
        state = mooring::initialise_line(system, data);
    } catch (const ConvergenceError& e) {
        a.status = SolveStatus::numerical_failure;
        a.message = e.what();
        return a;
    }
    a.table = state.is_table();
    a.solution = state.solution;
    if (request.tension) a.solution = mooring::solve_with_tension(state, *request.tension);
    if (request.distance) a.solution = mooring::solve_with_distance(state, *request.distance);
    a.ends = line::LineEnds{a.solution.horizontal_distance,
                            state.fairlead.z(),
                            state.anchor_depth.value_or(state.fairlead.z())};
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
        a.profile = line::line_profile(state.model, a.ends, a.solution);
    }
    return a;
}

} // namespace

LineDataAnalysis line_data(const Case& c, const LineRequest& request) {
    LineDataAnalysis r;
    for (const auto* data : select_lines(c.mooring(), request.line)) {
        r.lines.push_back(answer(c.mooring(), *data, request));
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
        r.message = "the given table";
        return r;
    }
    r.table = line::compute_characteristic(state.model,
                                           state.fairlead.z(),
                                           *state.anchor_depth,
                                           characteristic->points,
                                           characteristic->max_tension,
                                           characteristic->vertical_levels);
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
