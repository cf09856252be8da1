#include "hawser/analysis/worst_environment.hpp"

#include <cmath>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/assess/headings.hpp"
#include "hawser/core/error.hpp"

namespace hawser::analysis {

namespace {

constexpr double worst_full_turn = 2.0 * std::numbers::pi;

std::vector<double> worst_sweep_headings(const WorstEnvironmentRequest& request) {
    if (!request.headings.empty()) return request.headings;
    std::vector<double> headings;
    const auto count = static_cast<int>(std::lround(worst_full_turn / worst_environment_step));
    for (int k = 0; k < count; ++k)
        headings.push_back(k * worst_environment_step);
    return headings;
}

void require_intact_line(const Case& c, int line) {
    for (const auto& l : c.mooring().lines)
        if (l.number == line && l.intact) return;
    throw invalid_value("line", fmt::format("no intact line {} in the case", line));
}

HeadingEnvironment worst_at_heading(const Case& c,
                                    const mooring::SeaStateLoads& loads,
                                    double heading,
                                    std::optional<int> line) {
    HeadingEnvironment h;
    h.heading = heading;
    const auto e = equilibrium(c, loads);
    h.status = e.status;
    h.message = e.message;
    h.warnings = e.warnings;
    if (!e.ok()) return h;
    // The environment's force in vessel axes, turned into global axes by the vessel's heading.
    const Vec6 f = e.equilibrium.forces.environment.total();
    const double psi = e.equilibrium.solution.pose[5];
    const double north = f[0] * std::cos(psi) - f[1] * std::sin(psi);
    const double east = f[0] * std::sin(psi) + f[1] * std::cos(psi);
    h.force = std::hypot(north, east);
    const double bearing = std::atan2(east, north);
    h.force_direction = bearing < 0.0 ? bearing + worst_full_turn : bearing;
    h.offset = e.equilibrium.offset_distance;
    if (!line) return h;
    const auto t = tension(c, loads);
    for (const auto& l : t.tension.lines)
        if (l.line == *line && l.ok()) h.line_tension = l.max.total;
    if (!h.line_tension) {
        h.status = t.ok() ? SolveStatus::numerical_failure : t.status;
        h.message = t.ok() ? fmt::format("no tension for line {}", *line) : t.message;
    }
    return h;
}

/// The index of the largest `value` of the headings that have it.
template <class Value>
std::optional<std::size_t> worst_index(const std::vector<HeadingEnvironment>& headings,
                                       Value value) {
    std::optional<std::size_t> worst;
    for (std::size_t i = 0; i < headings.size(); ++i) {
        const std::optional<double> v = value(headings[i]);
        if (v && (!worst || *v > *value(headings[*worst]))) worst = i;
    }
    return worst;
}

} // namespace

WorstEnvironmentAnalysis worst_environment(const Case& c, const WorstEnvironmentRequest& request) {
    WorstEnvironmentAnalysis r;
    r.line = request.line;
    if (request.line) require_intact_line(c, *request.line);
    const auto headings = worst_sweep_headings(request);
    if (headings.size() > assess::max_headings)
        throw invalid_value("headings",
                            fmt::format("{} headings; at most {} (max_headings)",
                                        headings.size(),
                                        assess::max_headings));
    r.headings.resize(headings.size());
    const int threads = request.threads > 0 ? request.threads : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(std::size_t{0}, headings.size(), [&](std::size_t i) {
            const auto loads = c.loads_for(assess::at_heading(c.sea_state(), headings[i]));
            r.headings[i] = worst_at_heading(c, loads, headings[i], request.line);
        });
    });
    r.worst_force = worst_index(r.headings, [](const HeadingEnvironment& h) {
        return h.ok() ? std::optional<double>(h.force) : std::nullopt;
    });
    r.worst_offset = worst_index(r.headings, [](const HeadingEnvironment& h) { return h.offset; });
    r.worst_line_tension =
        worst_index(r.headings, [](const HeadingEnvironment& h) { return h.line_tension; });
    std::size_t failed = 0;
    for (const auto& h : r.headings)
        failed += h.ok() ? 0 : 1;
    if (failed > 0) {
        r.status = SolveStatus::numerical_failure;
        r.message = fmt::format("no answer at {} of {} headings: see each heading's message",
                                failed,
                                r.headings.size());
    } else {
        r.message = fmt::format("worst environment over {} headings", r.headings.size());
    }
    return r;
}

} // namespace hawser::analysis
