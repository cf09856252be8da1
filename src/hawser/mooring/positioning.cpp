#include "hawser/mooring/positioning.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/line/catenary_current.hpp"

namespace hawser::mooring {

namespace {

using Mat36 = Eigen::Matrix<double, 3, 6>;
using component::heave;
using component::yaw;

// [v]x: the matrix of the cross product, [v]x u = v x u.
Mat3 cross_matrix(const Vec3& v) {
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

void fill_safety_factors(LineForce& lf, const LineState& state) {
    lf.safety_factor = safety_factor(lf.breaking_strength, lf.solution.fairlead_tension);
    const auto& maxima = lf.solution.segment_max_tensions;
    const std::size_t n = std::min(maxima.size(), state.model.segments.size());
    lf.segment_safety_factors.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        lf.segment_safety_factors[k] =
            safety_factor(state.model.segments[k].breaking_strength, maxima[k]);
}

// G = d(force on the vessel, global)/d(fairlead position, global) of a line pulling with
// (H e, V), e the unit horizontal vector fairlead -> anchor, L the horizontal distance and
// K2 = d(H, V)/d(L, Z) (docs/theory/positioning.md, eq. P.4).
Mat3 force_gradient(const Vec2& e, double H, double L, const Mat2& K2, bool vertical_line) {
    const Mat2 eeT = e * e.transpose();
    Mat3 G;
    G.topLeftCorner<2, 2>() = -K2(0, 0) * eeT;
    if (!vertical_line) G.topLeftCorner<2, 2>() -= (H / L) * (Mat2::Identity() - eeT);
    G.topRightCorner<2, 1>() = -K2(0, 1) * e;
    G.bottomLeftCorner<1, 2>() = -K2(1, 0) * e.transpose();
    G(2, 2) = -K2(1, 1);
    return G;
}

// The sums over the lines, in global axes: force, moment about the vessel origin and their
// derivatives with respect to the spatial perturbation (dp, dtheta): a global translation and a
// small rotation about the global axes through the vessel origin, T -> (I + [dtheta]x) T.
struct Sums {
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    Mat36 dF = Mat36::Zero(), dM = Mat36::Zero();
};

// Adds one line whose fairlead is at p + a (a = T r, the lever arm in global axes). The fairlead
// moves by dp + dtheta x a (P.5); in the 3-DOF model it keeps its depth and turns about X3 only.
void add_force(Sums& sums, const Vec3& a, const Vec3& F) {
    sums.F += F;
    sums.M += a.cross(F);
}

void add_line(Sums& sums, const Vec3& a, const Vec3& F, const Mat3& G, DofModel dof) {
    Mat36 J = Mat36::Zero(); // d fairlead / d(dp, dtheta)
    J.leftCols<3>().setIdentity();
    J.rightCols<3>() = -cross_matrix(a);
    if (!dof.six()) {
        J.row(2).setZero();
        J.col(heave).setZero();
        J.middleCols<2>(component::roll).setZero();
    }
    const Mat36 dF = G * J;
    Mat36 dM = cross_matrix(a) * dF; // a x dF
    // The lever arm turns too: (dtheta x a) x F = [F]x [a]x dtheta (P.6).
    if (dof.six()) {
        dM.rightCols<3>() += cross_matrix(F) * cross_matrix(a);
    } else {
        dM.col(yaw) += (cross_matrix(F) * cross_matrix(a)).col(2);
    }
    add_force(sums, a, F);
    sums.dF += dF;
    sums.dM += dM;
}

// Columns of the spatial angular velocity per Euler-angle rate of T = Rz Ry Rx:
// omega = E (x4', x5', x6'), E = [T e1, Rz e2, e3].
Mat3 euler_rates(const Mat3& T, double heading) {
    Mat3 E;
    E.col(0) = T.col(0);
    E.col(1) = Vec3(-std::sin(heading), std::cos(heading), 0.0);
    E.col(2) = Vec3::UnitZ();
    return E;
}

void record_failure(MooringForce& result, const LineForce& lf) {
    if (result.failed_lines == 0) {
        result.status = lf.solution.status;
        result.message.clear();
    } else {
        result.message += "; ";
    }
    ++result.failed_lines;
    result.message += fmt::format("line {}: {}", lf.number, lf.solution.message);
}

} // namespace

LineSolveOptions line_solve_options(const PositioningOptions& options) {
    LineSolveOptions lines;
    lines.catenary = options.catenary;
    lines.fem = options.fem;
    lines.current = options.line_current;
    return lines;
}

line::LineSolution solve_line_at(const LineState& state,
                                 double distance,
                                 double fairlead_depth,
                                 const PositioningOptions& options) {
    if (state.finite_element) {
        const double anchor_depth = state.anchor_depth_or_fairlead();
        const Vec3 fairlead(distance, 0.0, anchor_depth - fairlead_depth);
        const auto fem = solve_fem_at(state, fairlead, line_solve_options(options));
        return line::fem_line_solution(
            state.model, {distance, fairlead_depth, anchor_depth}, 0.0, fem);
    }
    if (state.table) {
        // The winch moves a table line's anchor away (decisions.md D-2).
        auto s = state.table->solution_at(distance + state.winch_run);
        s.horizontal_distance = distance;
        return s;
    }
    const line::LineEnds ends{distance, fairlead_depth, state.anchor_depth_or_fairlead()};
    const auto& last = state.solution;
    std::optional<Vec2> start;
    if (options.start_from_last_solution && last.ok() && last.regime != line::LineRegime::slack) {
        // First-order prediction from the last solution and its stiffness: the Newton iteration
        // then starts a step closer (its error is second order in the move).
        const Vec2 move(distance - last.horizontal_distance,
                        ends.vertical_span() - last.vertical_span);
        start = Vec2(last.fairlead_horizontal, last.fairlead_vertical) + last.stiffness * move;
        if (!(start->x() > 0.0)) start = Vec2(last.fairlead_horizontal, last.fairlead_vertical);
    }
    return line::solve_line_ends(state.model, ends, options.catenary, start);
}

std::optional<double> safety_factor(double breaking_strength, double tension) {
    if (!(breaking_strength > 0.0) || !(tension > 0.0)) return std::nullopt;
    return breaking_strength / tension;
}

Vec6 initial_pose(const MooringSystem& system) {
    Vec6 pose = Vec6::Zero();
    if (system.vessel) {
        pose << system.vessel->x1, system.vessel->x2, system.vessel->x3, 0.0, 0.0,
            system.vessel->heading;
    }
    return pose;
}

Mat6 body_rates(const Vec6& pose, DofModel dof) {
    // The body perturbation per pose rate is (T^T, T^T E) (P.9).
    const Mat3 T = dof.rotation(pose);
    Mat6 rates = Mat6::Zero();
    rates.topLeftCorner<3, 3>() = T.transpose();
    rates.bottomRightCorner<3, 3>() = T.transpose() * euler_rates(T, pose(yaw));
    return rates;
}

Mat3 MooringForce::planar_stiffness() const {
    Mat3 K;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            K(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
                stiffness(planar_components[i], planar_components[j]);
    return K;
}

MooringForce mooring_force(const std::vector<LineState>& lines,
                           const Vec6& pose,
                           const PositioningOptions& options) {
    return mooring_force(lines, pose, options, nullptr);
}

namespace {

/// A finite-element line at its fairlead `lf.fairlead` (global): solved in its fixed axes,
/// its 3-D force and the gradient G = d(force, global)/d(fairlead, global) = -R K R^T.
bool solve_fem_line_force(LineForce& lf,
                          const LineState& state,
                          const LineSolveOptions& options,
                          const line::FemStaticSolution* start,
                          Mat3& G) {
    const double anchor_depth = state.anchor_depth_or_fairlead();
    const Vec2 d = lf.fairlead.head<2>() - state.anchor; // anchor -> fairlead
    const Vec2 left(state.plane.y(), -state.plane.x());
    const Vec3 f(d.dot(state.plane), d.dot(left), anchor_depth - lf.fairlead.z());
    auto fem =
        std::make_shared<const line::FemStaticSolution>(solve_fem_at(state, f, options, start));
    lf.solution =
        line::fem_line_solution(state.model, {f.x(), lf.fairlead.z(), anchor_depth}, f.y(), *fem);
    const double L = d.norm();
    const Vec2 e = L > 0.0 ? Vec2(-d / L) : Vec2(std::cos(state.azimuth), std::sin(state.azimuth));
    lf.azimuth = std::atan2(e.y(), e.x());
    if (!fem->ok()) return false;
    const Mat3 R = state.line_to_global();
    lf.force_global = R * fem->fairlead_force;
    G = -R * fem->fairlead_stiffness * R.transpose();
    lf.fem = std::move(fem);
    return true;
}

} // namespace

MooringForce mooring_force(const std::vector<LineState>& lines,
                           const Vec6& pose,
                           const PositioningOptions& options,
                           FemStarts* starts) {
    const DofModel dof = options.dof;
    const LineSolveOptions solve_options = line_solve_options(options);
    MooringForce result;
    result.dof = dof;
    result.pose = pose;
    result.lines.reserve(lines.size());
    const Mat3 T = dof.rotation(pose);
    const Vec3 p = pose.head<3>();
    Sums sums;
    int broken = 0;
    std::vector<int> table_lines_6dof;
    std::vector<int> extrapolated;

    if (starts) starts->lines.resize(lines.size());
    for (std::size_t index = 0; index < lines.size(); ++index) {
        const LineState& state = lines[index];
        LineForce& lf = result.lines.emplace_back();
        lf.number = state.number;
        lf.intact = state.intact;
        lf.breaking_strength = state.breaking_strength;
        const Vec3 a = T * state.fairlead_local;
        lf.fairlead = p + a;
        if (!dof.six())
            lf.fairlead.z() = state.fairlead.z(); // 3-DOF: depth of the initial position
        if (!state.intact) {
            ++broken;
            lf.azimuth = state.azimuth;
            lf.solution.message = "line broken (INTACT = 0): no force";
            continue;
        }
        if (state.finite_element) {
            const line::FemStaticSolution* start = starts ? starts->lines[index].get() : nullptr;
            Mat3 G = Mat3::Zero();
            const bool solved = solve_fem_line_force(lf, state, solve_options, start, G);
            result.iterations += lf.solution.iterations;
            if (!solved) {
                record_failure(result, lf);
                continue;
            }
            if (starts) starts->lines[index] = lf.fem;
            fill_safety_factors(lf, state);
            lf.force_local = T.transpose() * lf.force_global;
            if (options.stiffness) {
                add_line(sums, a, lf.force_global, G, dof);
            } else {
                add_force(sums, a, lf.force_global);
            }
            continue;
        }
        const Vec2 d = state.anchor - lf.fairlead.head<2>();
        const double L = d.norm();
        const bool vertical_line = !(L > options.vertical_line_distance);
        const Vec2 e =
            vertical_line ? Vec2(std::cos(state.azimuth), std::sin(state.azimuth)) : Vec2(d / L);
        lf.azimuth = std::atan2(e.y(), e.x());
        lf.solution = solve_line_at(state, L, lf.fairlead.z(), options);
        result.iterations += lf.solution.iterations;
        result.residual = std::max(result.residual, lf.solution.residual);
        if (!lf.solution.ok()) {
            record_failure(result, lf);
            continue;
        }
        if (state.table) {
            if (dof.six()) table_lines_6dof.push_back(state.number);
            if (!state.table->in_range(L + state.winch_run)) extrapolated.push_back(state.number);
        }
        fill_safety_factors(lf, state);
        const double H = lf.solution.fairlead_horizontal;
        const double V = lf.solution.fairlead_vertical;
        lf.force_global = Vec3(H * e.x(), H * e.y(), V); // V pulls the vessel down (X3)
        if (state.current_on_line && options.line_current && !state.table) {
            // ICURLI = 1 on a catenary line: the current's approximate top force, on the
            // shape in the vertical plane (D-165); it adds no stiffness.
            const Vec2 plane = -e; // anchor -> fairlead
            const line::LineEnds ends{L, lf.fairlead.z(), state.anchor_depth_or_fairlead()};
            const Vec3 top =
                line::catenary_current_force(state.model,
                                             ends,
                                             lf.solution,
                                             state.drag,
                                             current_in_line_axes(options.line_current, plane),
                                             options.fem.water_density);
            lf.current_force = line_axes_to_global(plane) * top;
            lf.solution.fairlead_transverse = top.y();
            lf.force_global += lf.current_force;
        }
        lf.force_local = T.transpose() * lf.force_global;
        if (options.stiffness) {
            const Mat3 G = force_gradient(e, H, L, lf.solution.stiffness, vertical_line);
            add_line(sums, a, lf.force_global, G, dof);
        } else {
            add_force(sums, a, lf.force_global);
        }
    }

    // Global axes (P.7), then vessel axes: F_l = T^T F, M_l = T^T M; a body perturbation
    // (T^T dp, T^T dtheta) turns the frame as well, which adds [F_l]x and [M_l]x (P.8).
    result.force_global << sums.F, sums.M;
    result.stiffness_global << -sums.dF, -sums.dM;
    Mat6 Ad = Mat6::Zero();
    Ad.topLeftCorner<3, 3>() = T;
    Ad.bottomRightCorner<3, 3>() = T;
    result.force = Ad.transpose() * result.force_global;
    if (options.stiffness) {
        result.stiffness = Ad.transpose() * result.stiffness_global * Ad;
        result.stiffness.topRightCorner<3, 3>() -= cross_matrix(result.force.head<3>());
        result.stiffness.bottomRightCorner<3, 3>() -= cross_matrix(result.force.tail<3>());
        result.d_pose = -result.stiffness * body_rates(pose, dof);
    }
    dof.restrict(result.force);
    dof.restrict(result.force_global);
    dof.restrict(result.d_pose);
    dof.restrict(result.stiffness);
    dof.restrict(result.stiffness_global);

    if (!table_lines_6dof.empty())
        result.warnings.push_back(fmt::format(
            "lines {}: a direct characteristic (LINPTY = 1) has one vertical level; the 6-DOF "
            "model uses it at the horizontal distance only (no dependence on the fairlead depth)",
            fmt::join(table_lines_6dof, ", ")));
    if (!extrapolated.empty())
        result.warnings.push_back(
            fmt::format("lines {}: horizontal distance outside the characteristic table "
                        "(extrapolated with the end slopes)",
                        fmt::join(extrapolated, ", ")));
    if (result.failed_lines == 0)
        result.message = fmt::format("{} lines, {} broken", lines.size(), broken);
    return result;
}

const MooringForce& require_converged(const MooringForce& force) {
    return hawser::require_converged(force, "mooring force");
}

ReferencePointForce
reference_point_force(const MooringForce& force, const Vec3& point, const Vec6& initial_pose) {
    ReferencePointForce result;
    result.point = point;
    // 3-DOF: heave, roll and pitch are those of the initial pose (the pose's are ignored).
    Vec6 pose = force.pose;
    if (!force.dof.six()) pose.segment<3>(heave) = initial_pose.segment<3>(heave);
    const Mat3 T = force.dof.rotation(pose);
    const Mat3 T0 = force.dof.rotation(initial_pose);
    result.position = pose.head<3>() + T * point;
    result.offset = result.position - (initial_pose.head<3>() + T0 * point);
    // M_P = M_O - r_P x F (P.10).
    const Vec3 F_l = force.force.head<3>();
    const Vec3 F_g = force.force_global.head<3>();
    result.force << F_l, force.force.tail<3>() - point.cross(F_l);
    result.force_global << F_g, force.force_global.tail<3>() - (T * point).cross(F_g);
    force.dof.restrict(result.force);
    force.dof.restrict(result.force_global);
    return result;
}

namespace {

RestoringPoint restoring_point(const std::vector<LineState>& lines,
                               const Vec6& pose,
                               double offset,
                               double direction,
                               const PositioningOptions& options) {
    const MooringForce f = mooring_force(lines, pose, options);
    RestoringPoint point;
    point.offset = offset;
    point.pose = pose;
    point.force = f.force_global.head<2>();
    const Vec2 along(std::cos(direction), std::sin(direction));
    const Vec2 across(-along.y(), along.x()); // 90 deg clockwise, seen from above (X3 down)
    point.force_along = point.force.dot(along);
    point.force_across = point.force.dot(across);
    point.yaw_moment = f.force_global(yaw);
    point.tensions.reserve(f.lines.size());
    for (const auto& lf : f.lines)
        point.tensions.push_back(lf.intact && lf.solution.ok() ? lf.solution.fairlead_tension
                                                               : 0.0);
    point.status = f.status;
    point.message = f.message;
    return point;
}

RestoringCurve curve_for(const std::vector<LineState>& lines, double direction) {
    RestoringCurve curve;
    curve.direction = direction;
    curve.line_numbers.reserve(lines.size());
    for (const auto& s : lines)
        curve.line_numbers.push_back(s.number);
    return curve;
}

} // namespace

RestoringCurve restoring_curve(const std::vector<LineState>& lines,
                               const Vec6& initial_pose,
                               double direction,
                               std::span<const double> offsets,
                               const PositioningOptions& options) {
    RestoringCurve curve = curve_for(lines, direction);
    curve.points.reserve(offsets.size());
    for (const double offset : offsets) {
        Vec6 pose = initial_pose;
        pose(0) += offset * std::cos(direction);
        pose(1) += offset * std::sin(direction);
        curve.points.push_back(restoring_point(lines, pose, offset, direction, options));
        if (!curve.points.back().ok()) ++curve.failed_points;
    }
    return curve;
}

RestoringCurve yaw_restoring_curve(const std::vector<LineState>& lines,
                                   const Vec6& initial_pose,
                                   std::span<const double> rotations,
                                   const PositioningOptions& options) {
    RestoringCurve curve = curve_for(lines, 0.0);
    curve.points.reserve(rotations.size());
    for (const double rotation : rotations) {
        Vec6 pose = initial_pose;
        pose(yaw) += rotation;
        curve.points.push_back(restoring_point(lines, pose, rotation, 0.0, options));
        if (!curve.points.back().ok()) ++curve.failed_points;
    }
    return curve;
}

} // namespace hawser::mooring
