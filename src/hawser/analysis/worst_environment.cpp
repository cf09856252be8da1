#include "hawser/analysis/worst_environment.hpp"

#include <cmath>
#include <optional>
#include <vector>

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

// One environment of the sweep: a heading and, when searched, the wind's and current's offsets.
struct SweepPoint {
    double heading = 0.0;
    std::optional<double> wind_offset;
    std::optional<double> current_offset;
};

// Every heading with every wind offset with every current offset (none searched: the case's).
std::vector<SweepPoint> worst_sweep_points(const WorstEnvironmentRequest& request) {
    const auto headings = worst_sweep_headings(request);
    if (headings.size() > assess::max_headings)
        throw invalid_value("headings",
                            fmt::format("{} headings; at most {} (max_headings)",
                                        headings.size(),
                                        assess::max_headings));
    const auto offsets = [](const std::vector<double>& given) {
        std::vector<std::optional<double>> o(given.begin(), given.end());
        if (o.empty()) o.emplace_back();
        return o;
    };
    const auto wind = offsets(request.wind_offsets);
    const auto current = offsets(request.current_offsets);
    const std::size_t count = headings.size() * wind.size() * current.size();
    if (count > worst_environment_max_combinations)
        throw invalid_value(request.current_offsets.empty() ? "wind_offsets" : "current_offsets",
                            fmt::format("{} environments (headings x wind offsets x current "
                                        "offsets); at most {} (worst_environment_max_combinations)",
                                        count,
                                        worst_environment_max_combinations));
    std::vector<SweepPoint> points;
    points.reserve(count);
    for (const double heading : headings)
        for (const auto& w : wind)
            for (const auto& k : current)
                points.push_back({heading, w, k});
    return points;
}

HeadingEnvironment worst_at_heading(const Case& c,
                                    const mooring::SeaStateLoads& loads,
                                    const SweepPoint& point,
                                    std::optional<int> line) {
    HeadingEnvironment h;
    h.heading = point.heading;
    h.wind_offset = point.wind_offset;
    h.current_offset = point.current_offset;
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
    const auto points = worst_sweep_points(request);
    r.headings.resize(points.size());
    const int threads = request.threads > 0 ? request.threads : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
            const auto& p = points[i];
            const auto loads = c.loads_for(assess::misaligned(
                assess::at_heading(c.sea_state(), p.heading), p.wind_offset, p.current_offset));
            r.headings[i] = worst_at_heading(c, loads, p, request.line);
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
        r.message = fmt::format("no answer in {} of {} environments: see each one's message",
                                failed,
                                r.headings.size());
    } else {
        r.message = fmt::format("worst environment over {} environments", r.headings.size());
    }
    return r;
}

} // namespace hawser::analysis
