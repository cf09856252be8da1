#include "hawser/analysis/assess.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/assess/headings.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/units.hpp"

namespace hawser::analysis {

namespace {

using AssessCondition = assess::Condition;

/// One (heading, condition) of the loop, in the order of the result.
struct AssessTask {
    std::size_t heading = 0;
    AssessCondition condition = AssessCondition::intact;
    std::optional<int> line;
};

// How many failed conditions the result's message names before "and N more".
constexpr std::size_t assess_named_failed_conditions = 5;

std::vector<int> assess_line_numbers(const Case& c) {
    std::vector<int> lines;
    for (const auto& line : c.mooring().lines)
        if (line.intact) lines.push_back(line.number);
    return lines;
}

std::vector<AssessTask>
assess_tasks(std::size_t headings, const std::vector<int>& lines, const AssessRequest& request) {
    std::vector<AssessTask> tasks;
    for (std::size_t h = 0; h < headings; ++h) {
        tasks.push_back({h, AssessCondition::intact, std::nullopt});
        if (request.damaged)
            for (const int line : lines)
                tasks.push_back({h, AssessCondition::damaged, line});
        if (request.transient)
            for (const int line : lines)
                tasks.push_back({h, AssessCondition::transient, line});
    }
    return tasks;
}

assess::AnalysisType assess_analysis_type(const tension::LineTension& t) {
    // A line its method does not apply to keeps quasi-static WF values (D-77).
    return t.method == tension::TensionMethod::quasi_static || t.not_applicable
               ? assess::AnalysisType::quasi_static
               : assess::AnalysisType::dynamic;
}

InputError assess_no_strength(int line) {
    return invalid_value(fmt::format("line {} breaking strength", line),
                         "the assessment needs every line's breaking strength (BRKSTR or the "
                         "segments' strengths in the mooring file)");
}

/// The check of the segment (or the line, for a direct-table line) of the largest utilisation.
LineAssessment assess_line(const tension::LineTension& t,
                           AssessCondition condition,
                           const assess::AssessmentOptions& options) {
    LineAssessment a;
    a.line = t.line;
    a.method = t.method;
    a.analysis_type = assess_analysis_type(t);
    bool found = false;
    auto consider = [&](int segment, const tension::TensionRow& max, double strength) {
        if (!(strength > 0.0)) return;
        const assess::CharacteristicTension c{max.static_tension, max.total, strength};
        const auto check = assess::check_tension(c, condition, a.analysis_type, options);
        if (!found || check.utilisation > a.check.utilisation) {
            a.segment = segment;
            a.tension = c;
            a.check = check;
            found = true;
        }
    };
    for (const auto& s : t.segments)
        consider(s.segment, s.max, s.breaking_strength);
    if (t.segments.empty()) consider(0, t.max, t.breaking_strength);
    if (!found) throw assess_no_strength(t.line);
    a.min_tension = t.min.total;
    a.uplift = t.anchor.uplift;
    a.uplift_allowed = options.uplift_allowed_for(t.line);
    a.slack = t.slack;
    a.pass =
        a.check.pass() && (!a.uplift || a.uplift_allowed) && (!a.slack || options.slack_allowed);
    return a;
}

/// The largest value of a motion component: total, else the part there is [m].
double assess_motion_extreme(const response::ResponseStatistics& r) {
    if (r.total_max) return *r.total_max;
    if (r.lf) return r.lf->max;
    if (r.wf) return r.wf->position.extreme.value;
    return 0.0;
}

/// Surge and sway at their extremes at once: an upper bound of the horizontal motion whatever
/// its direction [m].
double assess_horizontal_motion(const response::MotionResult& m) {
    return std::hypot(assess_motion_extreme(m.components[0]),
                      assess_motion_extreme(m.components[1]));
}

void assess_close_condition(ConditionAssessment& r, const assess::AssessmentOptions& options) {
    r.allowed_offset = options.allowed_offset(r.condition);
    r.offset_pass = !r.allowed_offset || (r.offset && *r.offset <= *r.allowed_offset);
    for (const auto& line : r.lines)
        r.utilisation = std::max(r.utilisation, line.check.utilisation);
    r.pass = r.ok() && !r.lines.empty() && r.offset_pass &&
             std::all_of(r.lines.begin(), r.lines.end(), [](const auto& l) { return l.pass; });
}

ConditionAssessment assess_static_condition(const Case& c,
                                            const mooring::SeaStateLoads& loads,
                                            const AssessTask& task,
                                            const tension::TensionOptions& tension_options,
                                            const assess::AssessmentOptions& options) {
    ConditionAssessment r;
    r.condition = task.condition;
    r.broken_line = task.line;
    TensionRequest request;
    if (task.line) request.system.broken = {*task.line};
    request.tension = tension_options;
    const auto t = tension(c, loads, request);
    r.status = t.status;
    r.message = t.message;
    r.warnings = t.warnings;
    if (!t.tension.lines.empty())
        r.offset = t.equilibrium.offset_distance + assess_horizontal_motion(t.motion);
    for (const auto& line : t.tension.lines)
        if (line.ok()) r.lines.push_back(assess_line(line, task.condition, options));
    assess_close_condition(r, options);
    return r;
}

/// The largest horizontal distance of the vessel from the mooring file's position in the run [m].
double assess_transient_offset(const TransientAnalysis& t) {
    const Vec2 start = t.intact.solution.pose.head<2>();
    const Vec2 file_position = start - t.intact.offset;
    double largest = t.intact.offset_distance;
    for (const auto& pose : t.transient.pose)
        largest = std::max(largest, (pose.head<2>() - file_position).norm());
    return largest;
}

/// The line's fairlead tension at the intact equilibrium: T_c,mean of the transient (D-91).
std::optional<double> assess_intact_tension(const mooring::Equilibrium& e, int line) {
    for (const auto& f : e.forces.mooring.lines)
        if (f.number == line && f.intact) return f.solution.fairlead_tension;
    return std::nullopt;
}

ConditionAssessment assess_transient_condition(const Case& c,
                                               const mooring::SeaStateLoads& loads,
                                               const AssessTask& task,
                                               const assess::AssessmentOptions& options) {
    ConditionAssessment r;
    r.condition = AssessCondition::transient;
    r.broken_line = task.line;
    TransientRequest request;
    request.transient.broken_lines = {*task.line};
    request.tension_with_motion = true;
    const auto t = transient(c, loads, request);
    r.status = t.status;
    r.message = t.message;
    r.warnings = t.warnings;
    if (!t.intact.ok()) {
        assess_close_condition(r, options);
        return r;
    }
    r.offset = assess_transient_offset(t);
    if (!t.tension_maximum) {
        if (r.ok()) {
            r.status = SolveStatus::numerical_failure;
            r.message = "the transient has no maximum tension";
        }
    } else if (!t.tension_maximum->ok()) {
        r.status = t.tension_maximum->status;
        r.message = t.tension_maximum->message;
    } else {
        const auto& m = *t.tension_maximum;
        if (!(m.breaking_strength > 0.0)) throw assess_no_strength(m.line);
        LineAssessment a;
        a.line = m.line;
        // The motions 3.7.10 adds are quasi-static offsets of the line's characteristic.
        a.analysis_type = assess::AnalysisType::quasi_static;
        a.tension = {assess_intact_tension(t.intact, m.line).value_or(0.0),
                     m.with_lf_and_wf.tension,
                     m.breaking_strength};
        a.check =
            assess::check_tension(a.tension, AssessCondition::transient, a.analysis_type, options);
        a.uplift_allowed = options.uplift_allowed_for(m.line);
        a.pass = a.check.pass();
        r.lines.push_back(a);
    }
    assess_close_condition(r, options);
    return r;
}

assess::AssessmentOptions assess_applied_options(const Case& c, const AssessRequest& request) {
    auto options = c.file().assessment;
    if (request.code) options.code = *request.code;
    if (request.consequence_class) options.consequence_class = *request.consequence_class;
    if (options.consequence_class < assess::least_consequence_class ||
        options.consequence_class > assess::largest_consequence_class)
        throw invalid_value("consequence class", "expects 1 or 2");
    return options;
}

std::string assess_condition_name(const ConditionAssessment& r) {
    std::string name = fmt::format(
        "heading {:g} deg {}", units::to_degrees(r.heading), assess::to_string(r.condition));
    if (r.broken_line) name += fmt::format(" line {}", *r.broken_line);
    return name;
}

void assess_find_governing(AssessAnalysis& r, const std::vector<int>& lines) {
    for (const int number : lines) {
        std::optional<GoverningCondition> g;
        for (std::size_t i = 0; i < r.conditions.size(); ++i)
            for (const auto& line : r.conditions[i].lines)
                if (line.line == number && (!g || line.check.utilisation > g->utilisation))
                    g = GoverningCondition{i, number, line.check.utilisation};
        if (g) {
            r.governing_lines.push_back(*g);
            if (!r.governing || g->utilisation > r.governing->utilisation) r.governing = g;
        }
    }
}

void assess_summarise_status(AssessAnalysis& r) {
    std::vector<std::string> failed;
    for (const auto& condition : r.conditions)
        if (!condition.ok()) failed.push_back(assess_condition_name(condition));
    r.pass =
        std::all_of(r.conditions.begin(), r.conditions.end(), [](const auto& k) { return k.pass; });
    if (failed.empty()) {
        r.message = fmt::format("assessment of {} conditions", r.conditions.size());
        return;
    }
    r.status = SolveStatus::numerical_failure;
    std::string names;
    for (std::size_t i = 0; i < failed.size() && i < assess_named_failed_conditions; ++i)
        names += (i ? "; " : "") + failed[i];
    if (failed.size() > assess_named_failed_conditions)
        names += fmt::format("; and {} more", failed.size() - assess_named_failed_conditions);
    r.message = fmt::format("no answer for {} of {} conditions ({}): see each condition's message",
                            failed.size(),
                            r.conditions.size(),
                            names);
}

} // namespace

AssessAnalysis assess(const Case& c, const AssessRequest& request) {
    AssessAnalysis r;
    r.options = assess_applied_options(c, request);
    r.tension = request.tension.value_or(c.file().tension_options);
    r.headings = request.headings;
    if (r.headings.empty()) r.headings = {assess::reference_direction(c.sea_state()).value_or(0.0)};
    if (r.headings.size() > assess::max_headings)
        throw invalid_value("headings",
                            fmt::format("{} headings; at most {} (max_headings)",
                                        r.headings.size(),
                                        assess::max_headings));
    const auto lines = assess_line_numbers(c);
    const auto tasks = assess_tasks(r.headings.size(), lines, request);

    std::vector<std::optional<mooring::SeaStateLoads>> loads(r.headings.size());
    r.conditions.resize(tasks.size());
    const int threads = request.threads > 0 ? request.threads : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(std::size_t{0}, r.headings.size(), [&](std::size_t h) {
            loads[h].emplace(c.loads_for(assess::at_heading(c.sea_state(), r.headings[h])));
        });
        // One task per condition: each is a whole analysis, far larger than the scheduling.
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, tasks.size(), 1), [&](const auto& range) {
                for (std::size_t i = range.begin(); i != range.end(); ++i) {
                    const auto& task = tasks[i];
                    const auto& sea = *loads[task.heading];
                    auto& out = r.conditions[i];
                    out = task.condition == AssessCondition::transient
                              ? assess_transient_condition(c, sea, task, r.options)
                              : assess_static_condition(c, sea, task, r.tension, r.options);
                    out.heading = r.headings[task.heading];
                }
            });
    });
    assess_find_governing(r, lines);
    assess_summarise_status(r);
    return r;
}

} // namespace hawser::analysis
