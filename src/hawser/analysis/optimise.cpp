#include "hawser/analysis/optimise.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/core/dof.hpp"
#include "hawser/core/error.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/thrusters.hpp"

namespace hawser::analysis {

namespace {

/// The planar triple (surge, sway, yaw) of a 6-vector.
Vec3 optimise_planar(const Vec6& v) {
    return {v[component::surge], v[component::sway], v[component::yaw]};
}

void optimise_fail(OptimiseAnalysis& r, SolveStatus status, const std::string& message) {
    r.status = status;
    r.message = message;
}

/// The weighting given for line (or thruster) `number`; null when none is.
const LeastSquaresWeighting*
optimise_weighting_of(const OptimiseRequest& request, int number, bool thruster) {
    for (const auto& w : request.weighting)
        if (w.number == number && w.thruster == thruster) return &w;
    return nullptr;
}

/// The least-squares elements: the free lines, then the manual thrusters (a fixed one along its
/// direction within +-capacity, an azimuth one as two components within +-capacity each and,
/// in `azimuths`, the capacity polygon of their resultant, decisions D-203); `thruster_of` maps
/// elements to thrusters.
std::vector<mooring::LeastSquaresElement>
least_squares_elements(const std::vector<mooring::OptimisedLine>& lines,
                       const mooring::PositioningSystem& system,
                       const OptimiseRequest& request,
                       std::vector<int>& thruster_of,
                       std::vector<mooring::AzimuthCapacity>& azimuths,
                       std::vector<std::string>& warnings) {
    std::vector<mooring::LeastSquaresElement> out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const mooring::OptimisedLine& o = lines[i];
        if (!o.free || !o.characteristic.ok()) continue;
        mooring::LeastSquaresElement e;
        e.number = o.number;
        e.column = o.column;
        e.initial = o.initial;
        e.bias = o.initial;
        const double strength = system.lines[i].breaking_strength;
        e.reference = strength > 0.0 ? strength / request.solver.least_squares_strength_divisor
                                     : o.upper / request.solver.least_squares_strength_divisor;
        e.weight_factor = request.weight_factor;
        if (const auto* w = optimise_weighting_of(request, o.number, false)) {
            if (w->bias) e.bias = *w->bias;
            if (w->reference) e.reference = *w->reference;
            e.weight_factor = w->weight_factor;
        }
        e.lower = o.lower;
        e.upper = o.upper;
        out.push_back(e);
        thruster_of.push_back(-1);
    }
    if (!request.include_thrusters || !system.thrusters) return out;
    const mooring::ManualThrust manual = mooring::manual_thrust(*system.thrusters);
    for (std::size_t k = 0; k < manual.thrusters.size(); ++k) {
        const mooring::ThrusterOutput& t = manual.thrusters[k];
        const auto& data =
            *std::find_if(system.thrusters->thrusters.begin(),
                          system.thrusters->thrusters.end(),
                          [&](const mooring::Thruster& x) { return x.number == t.number; });
        if (!(data.capacity > 0.0)) {
            warnings.push_back(fmt::format("thruster {}: no capacity, left out", t.number));
            continue;
        }
        const auto add = [&](const Vec2& u, double limit) {
            mooring::LeastSquaresElement e;
            e.number = t.number;
            e.thruster = true;
            e.column = mooring::planar_of(t.position, u);
            e.initial = t.force_vector.dot(u);
            e.bias = 0.0; // thrusters have no bias (2.6.2.2)
            e.reference = data.capacity;
            e.weight_factor = request.weight_factor;
            if (const auto* w = optimise_weighting_of(request, t.number, true))
                e.weight_factor = w->weight_factor;
            e.lower = -limit;
            e.upper = limit;
            out.push_back(e);
            thruster_of.push_back(static_cast<int>(k));
        };
        if (data.kind == mooring::ThrusterKind::azimuth) {
            mooring::AzimuthCapacity circle;
            circle.x_element = static_cast<int>(out.size());
            circle.y_element = circle.x_element + 1;
            circle.capacity = data.capacity;
            add(Vec2::UnitX(), data.capacity);
            add(Vec2::UnitY(), data.capacity);
            azimuths.push_back(circle);
        } else {
            add(mooring::unit_vector(data.direction), data.capacity);
        }
    }
    return out;
}

} // namespace

std::string_view to_string(OptimiseMethod method) noexcept {
    return method == OptimiseMethod::minimax ? "minimax" : "least-squares";
}

OptimiseAnalysis
optimise(const Case& c, const mooring::SeaStateLoads& loads, const OptimiseRequest& request) {
    const SystemRef system(c, request.system);
    OptimiseAnalysis r;
    r.dof = system->dof;
    r.method = request.method;
    r.offset = request.offset;
    if (system->dof.six()) {
        optimise_fail(r,
                      SolveStatus::invalid_input,
                      "the tension optimisation is a 3-DOF operation (winching as moving the "
                      "anchor, manual 2.6.1.5): use the case with dof = 3");
        return r;
    }
    if (!request.offset.allFinite()) {
        optimise_fail(r, SolveStatus::invalid_input, "the dynamic offset is not finite");
        return r;
    }
    if (request.method == OptimiseMethod::least_squares && request.offset != Vec2::Zero()) {
        optimise_fail(r,
                      SolveStatus::invalid_input,
                      "a dynamic offset applies to the minimax method only (manual 2.6.2.1)");
        return r;
    }
    if (!(request.weight_factor > 0.0) || !std::isfinite(request.weight_factor)) {
        optimise_fail(r, SolveStatus::invalid_input, "the weight parameter c must be positive");
        return r;
    }
    // The lines in the sea state's current, as the equilibrium solves them (static_forces).
    const mooring::PositioningOptions positioning = mooring::positioning_in(*system, loads);
    Vec6 pose = system->initial_pose;
    std::vector<mooring::LineState> placed = system->lines;
    if (request.at_equilibrium) {
        r.start = mooring::find_equilibrium(*system, loads);
        if (!r.start->ok()) {
            take_equilibrium_failure(r, *r.start);
            return r;
        }
        pose = r.start->solution.pose;
        placed = mooring::place_lines(system->lines, pose, positioning);
    }
    r.pose = pose;
    mooring::PositioningSystem at_pose = *system;
    at_pose.lines = placed;
    const mooring::StaticForces forces = mooring::static_forces(at_pose, loads, pose);
    r.warnings = forces.environment.warnings;
    if (!forces.ok) {
        optimise_fail(r, SolveStatus::numerical_failure, forces.message);
        return r;
    }
    // The least squares winch only the lines that take part: the others keep their tension.
    mooring::TensionLimits limits = request.limits;
    if (request.method == OptimiseMethod::least_squares) {
        const auto is_line = [&](int number) {
            return std::any_of(placed.begin(), placed.end(), [number](const auto& l) {
                return l.number == number;
            });
        };
        for (const int n : request.least_squares_lines)
            if (!is_line(n))
                throw InputError({"least-squares lines", 0, 0, "line"},
                                 fmt::format("{} is not a line", n));
        for (const auto& w : request.weighting) {
            const bool known =
                w.thruster ? system->thrusters &&
                                 std::any_of(system->thrusters->thrusters.begin(),
                                             system->thrusters->thrusters.end(),
                                             [&w](const auto& t) { return t.number == w.number; })
                           : is_line(w.number);
            if (!known)
                throw InputError(
                    {"weighting", 0, 0, w.thruster ? "thruster" : "line"},
                    fmt::format("{} is not a {}", w.number, w.thruster ? "thruster" : "line"));
            if (!(w.weight_factor > 0.0) || !std::isfinite(w.weight_factor) ||
                (w.bias && !std::isfinite(*w.bias)) ||
                (w.reference && (!(*w.reference > 0.0) || !std::isfinite(*w.reference))))
                throw InputError({"weighting", 0, 0, w.thruster ? "thruster" : "line"},
                                 fmt::format("{}: the weight parameter and the reference force "
                                             "must be positive, the bias finite",
                                             w.number));
        }
        for (const auto& l : placed) {
            const bool taking_part =
                request.include_lines && (request.least_squares_lines.empty() ||
                                          std::find(request.least_squares_lines.begin(),
                                                    request.least_squares_lines.end(),
                                                    l.number) != request.least_squares_lines.end());
            if (!taking_part) limits.fixed.push_back(l.number);
        }
    }
    const std::vector<mooring::OptimisedLine> lines = mooring::optimisation_lines(
        placed, pose, request.offset, limits, request.solver, positioning);
    for (const auto& o : lines)
        if (o.free && !o.characteristic.ok()) {
            optimise_fail(r, SolveStatus::numerical_failure, o.characteristic.message);
            return r;
        }
    if (request.method == OptimiseMethod::minimax &&
        std::none_of(lines.begin(), lines.end(), [](const auto& o) { return o.free; })) {
        optimise_fail(r,
                      SolveStatus::invalid_input,
                      "no line may be winched: every line is broken, fixed (--fixed) or has "
                      "IWIRUN = 0 in the mooring file");
        return r;
    }
    // A dynamic offset as long as a line is no small motion about the position: refused.
    const double offset_length = request.offset.norm();
    for (const auto& o : lines)
        if (o.intact && offset_length >= o.distance) {
            optimise_fail(r,
                          SolveStatus::invalid_input,
                          fmt::format("--offset: a dynamic offset of {:.1f} m reaches line {}'s "
                                      "anchor ({:.1f} m away horizontally)",
                                      offset_length,
                                      o.number,
                                      o.distance));
            return r;
        }
    // What the lines must give: minus every other planar force at the position.
    r.required = optimise_planar(forces.mooring.force - forces.total);

    std::vector<double> targets(lines.size(), 0.0);
    for (std::size_t i = 0; i < lines.size(); ++i)
        targets[i] = lines[i].initial;
    mooring::PositioningSystem winched = at_pose;
    std::vector<int> thruster_of;
    std::vector<mooring::LeastSquaresElement> elements;
    if (request.method == OptimiseMethod::minimax) {
        const mooring::MinimaxProblem problem = mooring::minimax_problem(lines, r.required);
        r.minimax = mooring::optimise_minimax(problem, request.solver);
        for (const auto& w : r.minimax->warnings)
            r.warnings.push_back(w);
        if (!r.minimax->ok()) {
            optimise_fail(r, r.minimax->status, r.minimax->message);
            return r;
        }
        std::size_t k = 0;
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (lines[i].intact) targets[i] = r.minimax->optimum[k++];
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const auto& o = lines[i];
            if (!o.free || o.offset_change == 0.0 || !o.characteristic.ok()) continue;
            const auto& hx = *o.characteristic.tension_of_distance;
            const double x =
                o.characteristic.distance_of_tension->value(targets[i]) + o.offset_change;
            if (x > hx.x().back() || x < hx.x().front())
                r.warnings.push_back(fmt::format(
                    "line {}: at the dynamic offset its tension is extrapolated beyond its "
                    "characteristic (at {:.1f} m; the table covers {:.1f} to {:.1f} m)",
                    o.number,
                    x,
                    hx.x().front(),
                    hx.x().back()));
        }
        r.largest_before = r.minimax->largest_before;
        r.largest_after = r.minimax->largest_after;
    } else {
        std::vector<mooring::AzimuthCapacity> azimuths;
        elements =
            least_squares_elements(lines, at_pose, request, thruster_of, azimuths, r.warnings);
        r.least_squares = mooring::optimise_least_squares(elements, request.solver, azimuths);
        for (const auto& w : r.least_squares->warnings)
            r.warnings.push_back(w);
        if (!r.least_squares->ok()) {
            optimise_fail(r, r.least_squares->status, r.least_squares->message);
            return r;
        }
        std::size_t k = 0;
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (lines[i].free && lines[i].characteristic.ok())
                targets[i] = r.least_squares->optimum[k++];
        // The thrusters: the new force vectors, written back into the system's manual thrusters.
        if (at_pose.thrusters) {
            const mooring::ManualThrust manual = mooring::manual_thrust(*at_pose.thrusters);
            std::vector<Vec2> vectors;
            for (const auto& t : manual.thrusters)
                vectors.push_back(t.force_vector);
            std::vector<Vec2> optimum(vectors.size(), Vec2::Zero());
            std::vector<bool> seen(vectors.size(), false);
            for (std::size_t j = 0; j < elements.size(); ++j) {
                if (thruster_of[j] < 0) continue;
                const auto t = static_cast<std::size_t>(thruster_of[j]);
                const Vec2 u(elements[j].column.x(), elements[j].column.y());
                optimum[t] += r.least_squares->optimum[j] * u;
                seen[t] = true;
            }
            for (std::size_t t = 0; t < vectors.size(); ++t) {
                if (!seen[t]) continue;
                const mooring::ThrusterOutput& out = manual.thrusters[t];
                auto& data = *std::find_if(
                    winched.thrusters->thrusters.begin(),
                    winched.thrusters->thrusters.end(),
                    [&](const mooring::Thruster& x) { return x.number == out.number; });
                OptimisedThrusterRow row;
                row.number = out.number;
                row.azimuth = data.kind == mooring::ThrusterKind::azimuth;
                row.initial = vectors[t];
                row.optimum = optimum[t];
                row.capacity = data.capacity;
                if (row.azimuth) {
                    data.force = optimum[t].norm();
                    if (data.force > 0.0)
                        data.direction = std::atan2(optimum[t].y(), optimum[t].x());
                } else {
                    data.force = optimum[t].dot(mooring::unit_vector(data.direction));
                }
                r.thrusters.push_back(row);
            }
        }
    }

    r.winches = mooring::realise_tensions(placed, lines, targets, request.solver, positioning);
    if (!r.winches->ok()) {
        optimise_fail(r, r.winches->status, r.winches->message);
        return r;
    }
    winched.lines = r.winches->lines;
    // The winched system as the next analysis sees it: its lines as placed at the position.
    r.equilibrium = mooring::find_equilibrium(winched, loads, pose);
    if (!r.equilibrium->ok()) {
        take_equilibrium_failure(r, *r.equilibrium);
        r.message = "after winching: " + r.message;
    }
    const Vec6& final_pose = r.equilibrium->solution.pose;
    r.equilibrium_shift = (final_pose.head<2>() - pose.head<2>()).norm();
    if (r.equilibrium->ok()) {
        r.optimised_system = mooring::mooring_system_at(
            c.mooring(), mooring::place_lines(winched.lines, final_pose, positioning), final_pose);
        if (winched.thrusters) {
            r.optimised_system->thrusters = winched.thrusters;
            // A fixed thruster may push either way; the file holds 0 <= TFORCE <= FTMAX, so a
            // reversed thrust is written as its size along the opposite direction.
            for (auto& t : r.optimised_system->thrusters->thrusters)
                if (t.force < 0.0) {
                    t.force = -t.force;
                    t.direction = wrapped_angle(t.direction + std::numbers::pi);
                }
        }
    }

    const mooring::MooringForce& final_force = r.equilibrium->forces.mooring;
    std::size_t w = 0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const mooring::OptimisedLine& o = lines[i];
        OptimisedLineRow row;
        row.number = o.number;
        row.intact = o.intact;
        row.free = o.free;
        row.initial_tension = o.initial_tension;
        row.initial = o.initial;
        row.optimum = targets[i];
        row.lower = o.lower;
        row.upper = o.upper;
        row.winch_run = winched.lines[i].winch_run;
        row.offset_initial = row.initial;
        row.offset_optimum = row.optimum;
        row.achieved = row.initial;
        if (o.intact && r.minimax) {
            row.offset_initial = r.minimax->offset_initial[k];
            row.offset_optimum = r.minimax->offset_optimum[k];
            ++k;
        }
        if (o.free && w < r.winches->changes.size() && r.winches->changes[w].number == o.number) {
            row.winch_change = r.winches->changes[w].change;
            row.achieved = r.winches->changes[w].achieved;
            ++w;
        }
        if (i < final_force.lines.size() && final_force.lines[i].intact) {
            row.final_horizontal = final_force.lines[i].solution.fairlead_horizontal;
            row.final_tension = final_force.lines[i].solution.fairlead_tension;
        }
        if (!r.minimax && o.intact) {
            r.largest_before = std::max(r.largest_before, row.initial);
            r.largest_after = std::max(r.largest_after, row.optimum);
        }
        if (o.intact) r.largest_final = std::max(r.largest_final, row.final_horizontal);
        r.lines.push_back(row);
    }
    if (r.ok())
        r.message = fmt::format(
            "{}: largest horizontal tension {:.0f} N -> {:.0f} N (at the new equilibrium "
            "{:.0f} N, {:.3f} m from the optimised position)",
            to_string(request.method),
            r.largest_before,
            r.largest_after,
            r.largest_final,
            r.equilibrium_shift);
    return r;
}

OptimiseAnalysis optimise(const Case& c, const OptimiseRequest& request) {
    return optimise(c, c.loads(), request);
}

} // namespace hawser::analysis
