#include "hawser/mooring/transient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "hawser/core/error.hpp"
#include "hawser/mooring/moves.hpp"

namespace hawser::mooring {

namespace {

constexpr Eigen::Index translations = 3;

/// Block rotation of a 6-vector between vessel and global axes (small-angle kinematics: the
/// Euler-angle rates are taken as the body rotation rates).
Mat6 frame(const Vec6& pose, DofModel dof) {
    const Mat3 t = dof.rotation(pose);
    Mat6 r = Mat6::Zero();
    r.block<3, 3>(0, 0) = t;
    r.block<3, 3>(translations, translations) = t;
    return r;
}

struct StepFailure {
    std::string message;
};

} // namespace

PointMotionSummary summarise_point_motion(std::span<const double> time,
                                          std::span<const Vec3> track,
                                          double direction,
                                          const std::optional<Vec3>& fixed_point) {
    if (time.size() != track.size() || track.empty())
        throw invalid_value(
            track.empty() ? "summarise_point_motion(track)" : "summarise_point_motion(time)",
            fmt::format("a point's track needs one position per time, and at least one ({} "
                        "times, {} positions)",
                        time.size(),
                        track.size()));
    PointMotionSummary m;
    m.direction = direction;
    m.fixed_point = fixed_point.value_or(track.front());
    const Vec2 along(std::cos(direction), std::sin(direction));
    m.min_distance.value = std::numeric_limits<double>::infinity();
    m.max_distance.value = -1.0;
    m.max_offset_along.value = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < track.size(); ++k) {
        const Vec3 moved = track[k] - track.front();
        const double t = time[k];
        const double offset_along = moved.head<2>().dot(along);
        if (offset_along > m.max_offset_along.value) m.max_offset_along = {offset_along, t, 0};
        const double offset = moved.head<2>().norm();
        if (offset > m.max_offset.value) m.max_offset = {offset, t, 0};
        const double distance = (track[k] - m.fixed_point).norm();
        if (distance > m.max_distance.value) m.max_distance = {distance, t, 0};
        if (distance < m.min_distance.value) m.min_distance = {distance, t, 0};
    }
    return m;
}

Mat6 virtual_mass(const vessel::Vessel& vessel) {
    if (!vessel.mass)
        throw invalid_value(
            "Vessel::mass",
            fmt::format("transient motion needs the vessel mass; vessel '{}' has none",
                        vessel.name));
    return *vessel.mass + vessel.added_mass.value_or(Mat6::Zero());
}

TransientResult simulate_transient(const PositioningSystem& intact,
                                   const SeaStateLoads& loads,
                                   const Mat6& mass,
                                   const Vec6& start,
                                   const TransientOptions& options) {
    // A private copy: its lines break and carry the warm starts of the line solves.
    PositioningSystem system = intact;
    // Each step's line solves start from the last step's (updated by the observer).
    system.positioning.start_from_last_solution = true;
    // The explicit integration needs the forces only, not their derivatives.
    system.positioning.stiffness = false;
    set_lines_intact(system.lines, options.broken_lines, false);
    const DofModel dof = system.dof;
    Mat6 m = mass;
    if (!dof.six()) {
        // Heave, roll and pitch are not degrees of freedom: keep them fixed by a unit diagonal
        // and zero forces there.
        dof.restrict(m);
        for (const Eigen::Index i : out_of_plane_components)
            m(i, i) = 1.0;
    }
    const Eigen::FullPivLU<Mat6> inverse(m);
    if (!inverse.isInvertible())
        throw invalid_value(
            "simulate_transient(mass)",
            fmt::format("the virtual mass matrix of the model's degrees of freedom is singular "
                        "(rank {} of 6)",
                        inverse.rank()));

    TransientResult r;
    for (const auto& line : system.lines)
        r.line_numbers.push_back(line.number);
    r.tensions.assign(system.lines.size(), {});
    r.min_safety_factor.value = std::numeric_limits<double>::infinity();

    // The forces at the last state evaluated: the observer's state after a step is where the
    // next step starts, so each step costs two evaluations of the forces, not three.
    struct {
        bool valid = false;
        MotionState state;
        StaticForces forces;
    } last;
    const auto forces_at = [&](const MotionState& s) -> const StaticForces& {
        if (!last.valid || s.pose != last.state.pose || s.rate != last.state.rate) {
            last.forces =
                static_forces(system, loads, s.pose, frame(s.pose, dof).transpose() * s.rate);
            last.state = s;
            last.valid = true;
        }
        return last.forces;
    };
    const AccelerationModel acceleration = [&](double, const MotionState& s) {
        const Mat6 to_global = frame(s.pose, dof);
        const StaticForces& f = forces_at(s);
        if (!f.ok) throw StepFailure{f.message};
        Vec6 force = f.total;
        dof.restrict(force);
        return Vec6(to_global * inverse.solve(force));
    };
    const StepObserver record = [&](double t, const MotionState& s) {
        const StaticForces& f = forces_at(s);
        r.time.push_back(t);
        r.pose.push_back(s.pose);
        r.point.push_back(dof.to_global(s.pose, options.point));
        for (std::size_t n = 0; n < f.mooring.lines.size(); ++n) {
            const auto& line = f.mooring.lines[n];
            // The next step's line solves start from here (a fraction of a metre away).
            if (line.intact && line.solution.ok()) system.lines[n].solution = line.solution;
            const double tension =
                line.intact && line.solution.ok() ? line.solution.fairlead_tension : 0.0;
            r.tensions[n].push_back(tension);
            if (tension > r.max_tension.value) r.max_tension = {tension, t, line.number};
            if (line.safety_factor && *line.safety_factor < r.min_safety_factor.value)
                r.min_safety_factor = {*line.safety_factor, t, line.number};
        }
        return f.ok;
    };
    MotionState s0;
    s0.pose = start;
    double reached = 0.0;
    try {
        reached = integrate(acceleration, s0, options.integration, record);
    } catch (const StepFailure& failure) {
        reached = r.time.empty() ? 0.0 : r.time.back();
        r.status = SolveStatus::numerical_failure;
        r.message = fmt::format("transient stopped after {:.1f} s: {}", reached, failure.message);
    }
    r.iterations = static_cast<int>(r.time.size()) - 1;
    if (!r.time.empty()) {
        r.point_motion =
            summarise_point_motion(r.time, r.point, options.offset_direction, options.fixed_point);
        r.max_offset = r.point_motion.max_offset;
        r.final_pose = r.pose.back();
    } else {
        r.final_pose = start;
    }
    r.lines = system.lines;
    if (r.ok() && reached < options.integration.duration) {
        r.status = SolveStatus::numerical_failure;
        r.message =
            fmt::format("transient stopped after {:.1f} s: a line could not be solved", reached);
    }
    if (r.ok())
        r.message = fmt::format("{} steps of {:.3g} s to {:.1f} s",
                                r.iterations,
                                options.integration.time_step,
                                reached);
    return r;
}

} // namespace hawser::mooring
