#include "hawser/mooring/moves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/error.hpp"
#include "hawser/mooring/optimisation.hpp"

namespace hawser::mooring {

namespace {

using component::yaw;
using constants::full_circle;

/// Where the fairlead of `state` is with the vessel at `pose`; in 3-DOF it keeps the depth at
/// which the line was placed (as mooring_force does).
Vec3 fairlead_at(const LineState& state, const Vec6& pose, DofModel dof) {
    Vec3 f = dof.to_global(pose, state.fairlead_local);
    if (!dof.six()) f.z() = state.fairlead.z();
    return f;
}

double tension_of(const LineForce& lf) {
    return lf.intact && lf.solution.ok() ? lf.solution.fairlead_tension : 0.0;
}

/// A line placed anew: a finite-element line's axes turn to its new azimuth, and its next solve
/// starts from the catenary's shape (its last shape was in the old axes).
void replane(LineState& state) {
    if (!state.finite_element) return;
    state.plane = -Vec2(std::cos(state.azimuth), std::sin(state.azimuth));
    state.fem.reset();
}

double horizontal_distance(const LineState& state, const Vec3& fairlead) {
    return (state.anchor - fairlead.head<2>()).norm();
}

/// The line put at `pose` with its anchor and length as they are: fairlead, azimuth, solution.
LineState placed_at(const LineState& state, const Vec6& pose, const PositioningOptions& options) {
    LineState placed = state;
    placed.fairlead = fairlead_at(state, pose, options.dof);
    const Vec2 d = state.anchor - placed.fairlead.head<2>();
    const double L = d.norm();
    if (L > options.vertical_line_distance) placed.azimuth = std::atan2(d.y(), d.x());
    replane(placed);
    placed.solution = solve_with_distance(placed, L, line_solve_options(options));
    return placed;
}

/// The lines placed at `force.pose`: intact ones take their solution from `force` (solved there
/// already), broken ones are solved for their geometry.
std::vector<LineState> placed_from(const std::vector<LineState>& lines,
                                   const MooringForce& force,
                                   const PositioningOptions& options) {
    std::vector<LineState> placed;
    placed.reserve(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const LineForce& lf = force.lines[i];
        if (!lines[i].intact) {
            placed.push_back(placed_at(lines[i], force.pose, options));
            continue;
        }
        LineState& s = placed.emplace_back(lines[i]);
        s.fairlead = lf.fairlead;
        s.azimuth = lf.azimuth;
        s.solution = lf.solution;
    }
    return placed;
}

LineMove before_move(const LineState& state, const LineForce& lf) {
    LineMove m;
    m.number = state.number;
    m.intact = state.intact;
    m.winch_operable = state.winch_operable;
    m.tension_before = tension_of(lf);
    m.distance_before = horizontal_distance(state, lf.fairlead);
    m.azimuth_before = lf.azimuth;
    m.anchor_before = state.anchor;
    m.winch_run = state.winch_run;
    return m;
}

void after_move(LineMove& m, const LineState& state, const LineForce& lf) {
    m.tension_after = tension_of(lf);
    m.distance_after = horizontal_distance(state, lf.fairlead);
    m.azimuth_after = lf.azimuth;
    m.anchor_after = state.anchor;
    m.winch_run = state.winch_run;
    m.safety_factor = lf.intact ? lf.safety_factor : std::nullopt;
    if (lf.intact) {
        m.status = lf.solution.status;
        m.residual = lf.solution.residual;
        if (!lf.solution.ok()) m.message = lf.solution.message;
    }
}

void fail(MoveResult& r, SolveStatus status, const std::string& what) {
    if (r.ok()) {
        r.status = status;
        r.message.clear();
    } else {
        r.message += "; ";
    }
    r.message += what;
}

/// Solves the moved lines at `to`, fills the report after the move and the outcome.
void finish(MoveResult& r,
            const std::vector<LineState>& moved,
            const Vec6& to,
            const PositioningOptions& options) {
    r.pose_after = to;
    r.force_after = mooring_force(moved, to, options);
    r.lines = placed_from(moved, r.force_after, options);
    r.iterations = r.force_after.iterations;
    r.residual = r.force_after.residual;
    for (std::size_t i = 0; i < moved.size(); ++i) {
        LineMove& m = r.moves[i];
        after_move(m, r.lines[i], r.force_after.lines[i]);
        if (m.ok()) continue;
        const std::string closure = m.status == SolveStatus::invalid_input
                                        ? std::string()
                                        : fmt::format("closure error {:.3g} m, ", m.residual);
        fail(r,
             m.status,
             fmt::format("line {} has no solution after the move ({}horizontal distance {:.6g} m): "
                         "{}",
                         m.number,
                         closure,
                         m.distance_after,
                         m.message));
    }
    if (r.ok()) {
        int broken = 0;
        for (const auto& s : moved)
            if (!s.intact) ++broken;
        r.message =
            fmt::format("{} lines ({} broken), {}", moved.size(), broken, to_string(r.mode));
    }
}

MoveResult start(MoveMode mode,
                 const std::vector<LineState>& lines,
                 const Vec6& from,
                 const PositioningOptions& options) {
    MoveResult r;
    r.mode = mode;
    r.pose_before = from;
    r.force_before = mooring_force(lines, from, options);
    r.moves.reserve(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i)
        r.moves.push_back(before_move(lines[i], r.force_before.lines[i]));
    return r;
}

void add_failures_before(MoveResult& r) {
    if (r.force_before.ok()) return;
    fail(r, r.force_before.status, "before the move: " + r.force_before.message);
}

double bearing(double angle) {
    const double a = std::fmod(angle, full_circle);
    return a < 0.0 ? a + full_circle : a;
}

} // namespace

std::string_view to_string(MoveMode mode) noexcept {
    switch (mode) {
    case MoveMode::winches_locked:
        return "winches locked";
    case MoveMode::winches_running:
        return "winches running";
    case MoveMode::reset:
        return "reset";
    }
    return "?";
}

MoveResult move_with_winches_locked(const std::vector<LineState>& lines,
                                    const Vec6& from,
                                    const Vec6& to,
                                    const PositioningOptions& options) {
    MoveResult r = start(MoveMode::winches_locked, lines, from, options);
    for (auto& m : r.moves)
        m.projection = 0.0;
    finish(r, lines, to, options);
    // The fairleads' moves along the lines, for the report (nothing is winched).
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const Vec2 e(std::cos(r.moves[i].azimuth_before), std::sin(r.moves[i].azimuth_before));
        r.moves[i].projection =
            (r.force_after.lines[i].fairlead - r.force_before.lines[i].fairlead).head<2>().dot(e);
    }
    add_failures_before(r);
    return r;
}

MoveResult move_by_winches(const std::vector<LineState>& lines,
                           const Vec6& from,
                           const Vec3& by,
                           const PositioningOptions& options) {
    MoveResult r = start(MoveMode::winches_running, lines, from, options);
    Vec6 to = from;
    to(0) += by(0);
    to(1) += by(1);
    to(yaw) += by(2);
    if (options.dof.six()) {
        r.pose_after = to;
        r.lines = lines;
        r.status = SolveStatus::invalid_input;
        r.message = "moving the vessel by running the winches is a 3-DOF operation (manual 3.7.4): "
                    "use the 3-DOF model or move with the winches locked";
        return r;
    }
    std::vector<LineState> moved = lines;
    for (std::size_t i = 0; i < moved.size(); ++i) {
        LineState& state = moved[i];
        LineMove& m = r.moves[i];
        const Vec2 e(std::cos(m.azimuth_before), std::sin(m.azimuth_before));
        const Vec3 f_after = fairlead_at(state, to, DofModel::planar());
        m.projection = (f_after - r.force_before.lines[i].fairlead).head<2>().dot(e);
        if (!state.intact || !state.winch_operable) continue;
        // The fairlead came s closer to the anchor: hauling in s keeps the suspended part as it
        // was wherever pulling in a metre equals moving the anchor a metre away (2.6.1.5).
        const double hauled = m.projection;
        if (!state.is_table() && !state.model.segments.empty()) {
            const double top = state.model.segments.back().length;
            if (!(top - hauled > 0.0)) {
                m.status = SolveStatus::invalid_input;
                m.message = "the winch cannot haul in that much";
                fail(r,
                     SolveStatus::invalid_input,
                     fmt::format("line {}: the winch cannot haul in {:.6g} m, the top segment "
                                 "has {:.6g} m left",
                                 state.number,
                                 hauled,
                                 top));
                continue;
            }
        }
        state = hauled_in(std::move(state), hauled);
        m.winch_change = hauled;
    }
    if (!r.ok()) {
        r.pose_after = to;
        r.lines = lines;
        return r;
    }
    finish(r, moved, to, options);
    add_failures_before(r);
    return r;
}

MoveResult reset_vessel_position(const std::vector<LineState>& lines,
                                 const Vec6& from,
                                 const Vec6& to,
                                 const PositioningOptions& options) {
    MoveResult r = start(MoveMode::reset, lines, from, options);
    std::vector<LineState> moved;
    moved.reserve(lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const LineState& state = lines[i];
        const LineForce& before = r.force_before.lines[i];
        // The state at `from`: a broken line's solution is that of its last placement.
        const double tension =
            state.intact ? before.solution.fairlead_tension : state.solution.fairlead_tension;
        const double distance = r.moves[i].distance_before;
        const double angle = before.azimuth - from(yaw); // relative to the vessel
        LineState s = state;
        s.fairlead = fairlead_at(state, to, options.dof);
        const Vec2 f = s.fairlead.head<2>();
        switch (state.initialisation) {
        case LineInitialisation::fairlead_tension:
        case LineInitialisation::horizontal_distance: {
            s.azimuth = to(yaw) + angle;
            replane(s);
            double L = distance;
            if (state.initialisation == LineInitialisation::fairlead_tension) {
                s.solution = solve_with_tension(s, tension, line_solve_options(options));
                L = s.solution.horizontal_distance;
            } else {
                s.solution = solve_with_distance(s, L, line_solve_options(options));
            }
            if (s.solution.ok()) s.anchor = f + L * Vec2(std::cos(s.azimuth), std::sin(s.azimuth));
            break;
        }
        case LineInitialisation::anchor_position: {
            const Vec2 d = state.anchor - f;
            if (d.norm() > options.vertical_line_distance) s.azimuth = std::atan2(d.y(), d.x());
            replane(s);
            s.solution = solve_with_distance(s, d.norm(), line_solve_options(options));
            break;
        }
        }
        if (!s.solution.ok()) {
            r.moves[i].status = s.solution.status;
            r.moves[i].residual = s.solution.residual;
            r.moves[i].message = s.solution.message;
        }
        if (!s.solution.ok())
            fail(r,
                 s.solution.status,
                 fmt::format("line {} (INILIN {}) cannot be re-initialised at the new position "
                             "(closure error {:.3g} m): {}",
                             state.number,
                             static_cast<int>(state.initialisation),
                             s.solution.residual,
                             s.solution.message));
        moved.push_back(std::move(s));
    }
    if (!r.ok()) {
        r.pose_after = to;
        r.lines = std::move(moved);
        return r;
    }
    finish(r, moved, to, options);
    return r;
}

std::vector<LineState> place_lines(const std::vector<LineState>& lines,
                                   const Vec6& pose,
                                   const PositioningOptions& options) {
    std::vector<LineState> placed;
    placed.reserve(lines.size());
    for (const auto& s : lines)
        placed.push_back(placed_at(s, pose, options));
    return placed;
}

void set_lines_intact(std::vector<LineState>& lines, std::span<const int> numbers, bool intact) {
    for (const int number : numbers) {
        const auto it = std::find_if(
            lines.begin(), lines.end(), [&](const LineState& l) { return l.number == number; });
        if (it == lines.end())
            throw invalid_value(intact ? "restored lines" : "broken lines",
                                fmt::format("cannot {} line {}: there is no such line",
                                            intact ? "restore" : "break",
                                            number));
        it->intact = intact;
    }
}

MooringSystem mooring_system_at(const MooringSystem& system,
                                const std::vector<LineState>& lines,
                                const Vec6& pose) {
    MooringSystem out = system;
    VesselPosition vessel = system.vessel.value_or(VesselPosition{});
    vessel.x1 = pose(0);
    vessel.x2 = pose(1);
    vessel.x3 = pose(2);
    vessel.heading = bearing(pose(yaw));
    out.vessel = vessel;
    for (const LineState& state : lines) {
        const auto it = std::find_if(out.lines.begin(), out.lines.end(), [&](const LineData& d) {
            return d.number == state.number;
        });
        if (it == out.lines.end())
            throw invalid_value(
                "mooring_system_at(lines)",
                fmt::format("line {} is not a line of the mooring system", state.number));
        LineData& d = *it;
        d.initialisation = state.initialisation;
        // A line placed without a solution (a broken line whose ends no longer solve) has no
        // tension to write: its anchor places it.
        if (d.initialisation == LineInitialisation::fairlead_tension && !state.solution.ok())
            d.initialisation = LineInitialisation::anchor_position;
        d.intact = state.intact;
        d.winch_run = state.winch_run;
        d.angle = bearing(state.azimuth - pose(yaw));
        d.tension = state.solution.fairlead_tension;
        d.horizontal_distance = horizontal_distance(state, state.fairlead);
        d.anchor = state.anchor;
    }
    return out;
}

} // namespace hawser::mooring
