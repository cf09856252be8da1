#include "hawser/line/fem_statics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::line {

namespace {

/// One bar element: its nodes are element and element + 1.
struct Bar {
    double length = 0.0; ///< unstretched [m]
    double w = 0.0;      ///< weight in water per unstretched metre [N/m]
    std::size_t segment = 0;
};

/// The discretised line: bars anchor first, and the point load at each node.
struct Mesh {
    std::vector<Bar> bars;
    std::vector<const Buoy*> node_loads; ///< a buoy or clump at the node, or none
    std::vector<double> arc_length;      ///< unstretched, of each node [m]
    double load_scale = 1.0;             ///< the line's weight or largest point load [N]
};

Mesh make_mesh(const LineModel& model) {
    Mesh mesh;
    mesh.arc_length.push_back(0.0);
    mesh.node_loads.push_back(nullptr);
    double weight = 0.0;
    double largest_point = 0.0;
    for (std::size_t k = 0; k < model.segments.size(); ++k) {
        const CatenarySegment& s = model.segments[k];
        const int n = std::max(1, s.elements);
        const double element = s.length / n;
        // The segment's buoy or clump hangs at its lower end: the node already in the mesh.
        if (s.load) {
            mesh.node_loads.back() = &*s.load;
            for (const auto& p : s.load->force)
                largest_point = std::max(largest_point, std::abs(p.force));
        }
        for (int e = 0; e < n; ++e) {
            mesh.bars.push_back({element, s.w, k});
            mesh.arc_length.push_back(mesh.arc_length.back() + element);
            mesh.node_loads.push_back(nullptr);
        }
        weight += std::abs(s.w) * s.length;
    }
    mesh.load_scale = std::max({weight, largest_point, 1.0});
    return mesh;
}

/// How far above the seabed, in penetrations d, the smoothed contact still pushes. Its force,
/// less its value here (k d / 4000, some 1/4000 of a node's weight), goes to zero at this height,
/// so that it is continuous: a step of that size would exceed the solver's tolerance and could
/// make Newton cycle about a node settled there.
constexpr double contact_reach = 1000.0;

/// The seabed's height above the anchor at horizontal distance x (it slopes down towards the
/// anchor for a positive slope) [m].
double seabed_height(const LineModel& model, double x) {
    return x * std::tan(model.seabed_slope);
}

/// Out-of-balance forces and their tangent, block tridiagonal over the free nodes 1..n-1:
/// lower[i] couples node i to i - 1, upper[i] to i + 1.
struct System {
    std::vector<Vec3> residual;
    std::vector<Mat3> lower, diagonal, upper;
    std::vector<double> tensions;
    int on_seabed = 0;

    explicit System(std::size_t nodes)
        : residual(nodes, Vec3::Zero()), lower(nodes, Mat3::Zero()), diagonal(nodes, Mat3::Zero()),
          upper(nodes, Mat3::Zero()), tensions(nodes - 1, 0.0) {}
};

/// The seabed's vertical force on a node [N] and its slope against the node's depth below the
/// seabed [N/m].
struct SeabedContact {
    double force = 0.0;
    double slope = 0.0;
};

/// The problem at one load level of the current.
class FemProblem {
public:
    FemProblem(const FemLineInput& input, const Mesh& mesh, const FemOptions& options)
        : input_(input), mesh_(mesh), options_(options) {
        const double w_min = min_weight();
        seabed_stiffness_ = w_min / options.seabed_penetration;
    }

    double current_factor = 1.0;

    /// The seabed's support per metre of line on it [N/m per m].
    [[nodiscard]] double seabed_stiffness() const { return seabed_stiffness_; }

    /// The seabed's push on free node i and its slope against the node's depth below the
    /// seabed b: a penalty smoothed over the penetration d, k (b + sqrt(b^2 + d^2)) / 2 with k
    /// the node's share of the support. Smooth, so that Newton does not cycle as nodes near
    /// the touchdown come on and off the seabed (a kinked penalty stalled it with coarse bars);
    /// it is k b less k d^2 / (4 b) deep in the seabed, and k d^2 / (4 |b|) above it, each less
    /// its value at contact_reach penetrations above the seabed, where it ends.
    [[nodiscard]] SeabedContact seabed_contact(const std::vector<Vec3>& r, std::size_t i) const {
        const double below = seabed_height(*input_.model, r[i].x()) - r[i].z();
        const double width = options_.seabed_penetration;
        const double reach = -contact_reach * width;
        if (below <= reach) return {};
        const double k =
            seabed_stiffness_ * 0.5 * (mesh_.bars[i - 1].length + mesh_.bars[i].length);
        const auto push = [&](double b) { return 0.5 * k * (b + std::hypot(b, width)); };
        const double root = std::hypot(below, width);
        return {push(below) - push(reach), 0.5 * k * (1.0 + below / root)};
    }

    /// Residual (and, when `tangent`, its Jacobian) at node positions r.
    System evaluate(const std::vector<Vec3>& r, bool tangent) const {
        const std::size_t n = r.size();
        System sys(n);
        for (std::size_t e = 0; e + 1 < n; ++e)
            add_bar(sys, r, e, tangent);
        for (std::size_t i = 1; i + 1 < n; ++i)
            add_node_loads(sys, r, i, tangent);
        return sys;
    }

    /// The out-of-balance norm over the free nodes [N].
    static double imbalance(const System& sys) {
        double worst = 0.0;
        for (std::size_t i = 1; i + 1 < sys.residual.size(); ++i)
            worst = std::max(worst, sys.residual[i].cwiseAbs().maxCoeff());
        return worst;
    }

    /// The line search's measure: the sum of the squared node imbalances [N^2]. Smooth, unlike
    /// the largest, so that a step that balances most nodes better is taken.
    static double merit(const System& sys) {
        double sum = 0.0;
        for (std::size_t i = 1; i + 1 < sys.residual.size(); ++i)
            sum += sys.residual[i].squaredNorm();
        return sum;
    }

    /// The force of the line on the support at end node i (0 or n - 1): the bar's pull and the
    /// node's share of the bar's weight and drag.
    Vec3 end_force(const std::vector<Vec3>& r, std::size_t i) const {
        System sys(r.size());
        const std::size_t e = i == 0 ? 0 : r.size() - 2;
        add_bar(sys, r, e, false);
        return sys.residual[i];
    }

private:
    double min_weight() const {
        double w = 0.0;
        for (const Bar& b : mesh_.bars)
            if (b.w > 0.0) w = w == 0.0 ? b.w : std::min(w, b.w);
        return w > 0.0 ? w : mesh_.load_scale / input_.model->total_length();
    }

    /// Axial force, weight and drag of bar e on its two nodes.
    void add_bar(System& sys, const std::vector<Vec3>& r, std::size_t e, bool tangent) const {
        const Bar& bar = mesh_.bars[e];
        const CatenarySegment& segment = input_.model->segments[bar.segment];
        const Vec3 d = r[e + 1] - r[e];
        const double l = d.norm();
        const Vec3 t = d / l;
        const double strain = l / bar.length - 1.0;
        const double T = segment.elasticity.tension(strain);
        sys.tensions[e] = T;
        sys.residual[e] += T * t;
        sys.residual[e + 1] -= T * t;
        const Vec3 weight(0.0, 0.0, -0.5 * bar.w * bar.length);
        sys.residual[e] += weight;
        sys.residual[e + 1] += weight;
        const bool drag = has_drag(bar);
        if (drag) {
            const Vec3 f = 0.5 * drag_force(bar, r[e], r[e + 1]);
            sys.residual[e] += f;
            sys.residual[e + 1] += f;
        }
        if (!tangent) return;
        const double axial = segment.elasticity.tangent_stiffness(T) / bar.length; // dT/dl
        const Mat3 tt = t * t.transpose();
        const Mat3 K = axial * tt + (T / l) * (Mat3::Identity() - tt);
        // d(T t)/d r[e+1] = K, d(T t)/d r[e] = -K.
        sys.diagonal[e] -= K;
        sys.upper[e] += K;
        sys.diagonal[e + 1] -= K;
        sys.lower[e + 1] += K;
        if (drag) add_drag_tangent(sys, r, e);
    }

    bool has_drag(const Bar& bar) const {
        if (!input_.current || current_factor == 0.0 || input_.drag.empty()) return false;
        const FemSegmentDrag& d = input_.drag[bar.segment];
        return d.diameter > 0.0 && (d.drag_normal > 0.0 || d.drag_longitudinal > 0.0);
    }

    /// The current's drag on the whole bar between a and b, at its mid-depth [N]: normal and
    /// longitudinal parts 1/2 rho DIA C |U| U over the stretched length.
    Vec3 drag_force(const Bar& bar, const Vec3& a, const Vec3& b) const {
        const FemSegmentDrag& d = input_.drag[bar.segment];
        const Vec3 mid = 0.5 * (a + b);
        const double depth = input_.ends.anchor_depth - mid.z();
        const Vec3 U = current_factor * input_.current(depth);
        const Vec3 chord = b - a;
        const double l = chord.norm();
        const Vec3 t = chord / l;
        const Vec3 Ut = U.dot(t) * t;
        const Vec3 Un = U - Ut;
        const double q = 0.5 * options_.water_density * d.diameter * l;
        return q * (d.drag_normal * Un.norm() * Un + d.drag_longitudinal * Ut.norm() * Ut);
    }

    /// The drag's tangent by central differences on the bar's six coordinates.
    void add_drag_tangent(System& sys, const std::vector<Vec3>& r, std::size_t e) const {
        const Bar& bar = mesh_.bars[e];
        const double h = options_.drag_difference_step * std::max(1.0, bar.length);
        for (int end = 0; end < 2; ++end) {
            for (int c = 0; c < 3; ++c) {
                Vec3 a = r[e], b = r[e + 1];
                Vec3& moved = end == 0 ? a : b;
                moved[c] += h;
                const Vec3 plus = drag_force(bar, a, b);
                moved[c] -= 2.0 * h;
                const Vec3 minus = drag_force(bar, a, b);
                const Vec3 column = 0.25 * (plus - minus) / h; // half the bar's drag per node
                // Both nodes carry half the drag; column is d(half drag)/d(coordinate c).
                if (end == 0) {
                    sys.diagonal[e].col(c) += column;
                    sys.lower[e + 1].col(c) += column;
                } else {
                    sys.upper[e].col(c) += column;
                    sys.diagonal[e + 1].col(c) += column;
                }
            }
        }
    }

    /// The buoy or clump at node i and the seabed's support.
    void
    add_node_loads(System& sys, const std::vector<Vec3>& r, std::size_t i, bool tangent) const {
        if (const Buoy* buoy = mesh_.node_loads[i]) {
            const double depth = input_.ends.anchor_depth - r[i].z();
            sys.residual[i].z() -= buoy->force_at(depth); // positive down
            // d(-F(depth))/dz = F'(depth) since depth falls as z rises.
            if (tangent) sys.diagonal[i](2, 2) += buoy->force_slope_at(depth);
        }
        if (!input_.model->seabed_contact) return;
        const double below = seabed_height(*input_.model, r[i].x()) - r[i].z();
        if (below > 0.0) ++sys.on_seabed;
        const SeabedContact contact = seabed_contact(r, i);
        sys.residual[i].z() += contact.force;
        if (tangent) {
            sys.diagonal[i](2, 2) -= contact.slope;
            sys.diagonal[i](2, 0) += contact.slope * std::tan(input_.model->seabed_slope);
        }
    }

    const FemLineInput& input_;
    const Mesh& mesh_;
    const FemOptions& options_;
    double seabed_stiffness_ = 0.0;
};

/// Solves the block-tridiagonal system J x = rhs over the free nodes 1..n-2 (block Thomas
/// algorithm; the tangent of a line in tension is close to symmetric negative definite). The
/// end nodes' entries of x are zero. False when a pivot block is singular.
bool solve_tridiagonal(const System& sys, const std::vector<Vec3>& rhs, std::vector<Vec3>& x) {
    const std::size_t n = sys.residual.size();
    x.assign(n, Vec3::Zero());
    if (n < 3) return true;
    std::vector<Mat3> c(n, Mat3::Zero());
    std::vector<Vec3> d(n, Vec3::Zero());
    for (std::size_t i = 1; i + 1 < n; ++i) {
        Mat3 pivot = sys.diagonal[i];
        Vec3 b = rhs[i];
        if (i > 1) {
            pivot -= sys.lower[i] * c[i - 1];
            b -= sys.lower[i] * d[i - 1];
        }
        const Eigen::FullPivLU<Mat3> lu(pivot);
        if (!lu.isInvertible()) return false;
        c[i] = i + 2 < n ? Mat3(lu.solve(sys.upper[i])) : Mat3::Zero();
        d[i] = lu.solve(b);
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        x[i] = d[i] - (i + 2 < n ? Vec3(c[i] * x[i + 1]) : Vec3::Zero());
        if (i == 1) break;
    }
    return true;
}

/// The Newton step J dx = -R.
bool solve_step(const System& sys, std::vector<Vec3>& step) {
    std::vector<Vec3> rhs(sys.residual.size());
    for (std::size_t i = 0; i < rhs.size(); ++i)
        rhs[i] = -sys.residual[i];
    return solve_tridiagonal(sys, rhs, step);
}

/// The line's stiffness at the fairlead, -dF/dr_f with the free nodes kept in balance:
/// J_ii dr_i = -J_if dr_f, where only the node below the fairlead couples to it. The columns
/// of dr_i/dr_f of every node go to `sensitivity` (anchor zero, fairlead identity).
bool fairlead_stiffness(const System& sys, Mat3& stiffness, std::vector<Mat3>& sensitivity) {
    const std::size_t n = sys.residual.size();
    Mat3 dF = sys.diagonal[n - 1];
    sensitivity.assign(n, Mat3::Zero());
    sensitivity[n - 1] = Mat3::Identity();
    if (n >= 3) {
        std::vector<Vec3> rhs(n, Vec3::Zero()), x;
        for (int c = 0; c < 3; ++c) {
            rhs[n - 2] = -sys.upper[n - 2].col(c);
            if (!solve_tridiagonal(sys, rhs, x)) return false;
            for (std::size_t i = 1; i + 1 < n; ++i)
                sensitivity[i].col(c) = x[i];
            dF.col(c) += sys.lower[n - 1] * x[n - 2];
        }
    }
    stiffness = -dF;
    return true;
}

/// Newton with a backtracking line search on the squared imbalances. True when converged:
/// the imbalance is below `tolerance` [N] or force_tolerance times the largest tension.
bool newton(const FemProblem& problem,
            std::vector<Vec3>& r,
            double tolerance,
            const FemOptions& options,
            int& iterations,
            double& residual) {
    std::vector<Vec3> step;
    System sys = problem.evaluate(r, true);
    residual = FemProblem::imbalance(sys);
    double merit = FemProblem::merit(sys);
    // Relative to the largest tension too: node positions carry round-off of some 1e-16 of the
    // line's length, which the axial stiffness turns into forces of that order of the tension.
    const auto tolerance_at = [&](const System& s) {
        double largest = 0.0;
        for (const double t : s.tensions)
            largest = std::max(largest, std::abs(t));
        return std::max(tolerance, options.force_tolerance * largest);
    };
    for (int it = 0; it < options.max_iterations; ++it) {
        if (residual <= tolerance_at(sys)) return true;
        if (!solve_step(sys, step)) return false;
        double alpha = 1.0;
        std::vector<Vec3> trial = r;
        bool improved = false;
        for (int h = 0; h <= options.max_line_search_halvings; ++h, alpha *= 0.5) {
            for (std::size_t i = 1; i + 1 < r.size(); ++i)
                trial[i] = r[i] + alpha * step[i];
            const double trial_merit = FemProblem::merit(problem.evaluate(trial, false));
            if (std::isfinite(trial_merit) && trial_merit < merit) {
                improved = true;
                break;
            }
        }
        ++iterations;
        if (!improved) return false;
        r = trial;
        sys = problem.evaluate(r, true);
        residual = FemProblem::imbalance(sys);
        merit = FemProblem::merit(sys);
    }
    return residual <= tolerance_at(sys);
}

/// The catenary's shape in the vertical plane at the mesh's nodes (linear between the points of
/// its profile), turned towards a transverse fairlead offset; a straight chord when the
/// catenary does not solve. `slack` tells whether the catenary is in its slack regime.
std::vector<Vec3> starting_shape(const FemLineInput& input,
                                 const Mesh& mesh,
                                 const FemOptions& options,
                                 bool& slack) {
    const double y_end = input.transverse_offset;
    const double reach = std::hypot(input.ends.horizontal_distance, y_end);
    LineEnds plane = input.ends;
    plane.horizontal_distance = reach;
    const LineSolution cat = solve_line_ends(*input.model, plane, options.catenary);
    slack = cat.ok() && cat.regime == LineRegime::slack;
    const Vec3 fairlead(input.ends.horizontal_distance, y_end, input.ends.vertical_span());
    std::vector<Vec3> r(mesh.arc_length.size());
    const double total = mesh.arc_length.back();
    if (!cat.ok()) {
        for (std::size_t i = 0; i < r.size(); ++i)
            r[i] = (mesh.arc_length[i] / total) * fairlead;
        return r;
    }
    const auto profile = line_profile(*input.model, plane, cat);
    const double cos_a = reach > 0.0 ? input.ends.horizontal_distance / reach : 1.0;
    const double sin_a = reach > 0.0 ? y_end / reach : 0.0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double s = mesh.arc_length[i];
        while (j + 2 < profile.size() && profile[j + 1].arc_length < s)
            ++j;
        const ProfilePoint& p0 = profile[j];
        const ProfilePoint& p1 = profile[std::min(j + 1, profile.size() - 1)];
        const double span = p1.arc_length - p0.arc_length;
        const double u = span > 0.0 ? std::clamp((s - p0.arc_length) / span, 0.0, 1.0) : 0.0;
        const double x = p0.x + u * (p1.x - p0.x);
        const double depth = p0.depth + u * (p1.depth - p0.depth);
        r[i] = Vec3(x * cos_a, x * sin_a, input.ends.anchor_depth - depth);
    }
    r.front() = Vec3::Zero();
    r.back() = fairlead;
    return r;
}

void check_input(const FemLineInput& input) {
    if (!input.model || input.model->segments.empty())
        throw invalid_value("solve_fem_line(model)", "a line needs at least one segment");
    if (!input.drag.empty() && input.drag.size() != input.model->segments.size())
        throw invalid_value("solve_fem_line(drag)",
                            fmt::format("drag data for {} segments, the line has {}",
                                        input.drag.size(),
                                        input.model->segments.size()));
    for (const auto& s : input.model->segments)
        if (!(s.length > 0.0))
            throw invalid_value(
                "solve_fem_line(model)",
                fmt::format("a segment length must be positive, found {} m", s.length));
}

} // namespace

namespace {

/// The start of a solve from a converged solution of the same mesh: its nodes moved to first
/// order with the fairlead; false when `start` does not fit the mesh.
bool predicted_shape(const FemLineInput& input, const Mesh& mesh, std::vector<Vec3>& r) {
    const FemStaticSolution* start = input.start;
    const std::size_t n = mesh.arc_length.size();
    if (!start || !start->ok() || start->nodes.size() != n || start->node_sensitivity.size() != n)
        return false;
    const Vec3 fairlead(
        input.ends.horizontal_distance, input.transverse_offset, input.ends.vertical_span());
    const Vec3 move = fairlead - start->nodes.back().position;
    r.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        r[i] = start->nodes[i].position + start->node_sensitivity[i] * move;
    r.front() = Vec3::Zero();
    r.back() = fairlead;
    return true;
}

/// Still water first, then the current in levels: a level that fails is split in two. True
/// when the whole current balances; `problem.current_factor` is the level reached or tried.
bool continuation(FemProblem& problem,
                  std::vector<Vec3>& r,
                  bool has_current,
                  double tolerance,
                  const FemOptions& options,
                  FemStaticSolution& out) {
    double reached = 0.0;
    const double target = has_current ? 1.0 : 0.0;
    problem.current_factor = 0.0;
    bool ok = newton(problem, r, tolerance, options, out.iterations, out.residual);
    out.load_levels += 1;
    while (ok && reached < target) {
        double next = target;
        while (true) {
            problem.current_factor = next;
            std::vector<Vec3> trial = r;
            if (newton(problem, trial, tolerance, options, out.iterations, out.residual)) {
                r = std::move(trial);
                reached = next;
                break;
            }
            if (++out.load_levels > options.max_load_levels) {
                ok = false;
                break;
            }
            next = 0.5 * (reached + next);
        }
        ++out.load_levels;
    }
    return ok;
}

} // namespace

FemStaticSolution solve_fem_line(const FemLineInput& input, const FemOptions& options) {
    check_input(input);
    const Mesh mesh = make_mesh(*input.model);
    FemProblem problem(input, mesh, options);
    FemStaticSolution out;
    out.seabed_stiffness = problem.seabed_stiffness();
    const double tolerance = options.force_tolerance * mesh.load_scale;
    const bool has_current = static_cast<bool>(input.current);

    std::vector<Vec3> r;
    bool ok = false;
    if (predicted_shape(input, mesh, r)) {
        // From a nearby solution the whole current at once; the continuation when that fails.
        problem.current_factor = has_current ? 1.0 : 0.0;
        out.load_levels = 1;
        ok = newton(problem, r, tolerance, options, out.iterations, out.residual);
    }
    if (!ok) {
        bool slack = false;
        r = starting_shape(input, mesh, options, slack);
        if (slack) {
            // On a frictionless seabed a run of bars at no tension is a mechanism: nothing
            // places the fold, and Newton has no tangent to solve with.
            out.status = SolveStatus::invalid_input;
            out.message = fmt::format(
                "finite-element line statics: the line is slack (its ends, {:.1f} m apart "
                "horizontally, are closer than the line hanging straight down allows: the "
                "catenary's slack regime, H = 0), and bars on a frictionless seabed cannot "
                "hold the surplus folded on it; the catenary (LINPTY 2) solves it",
                std::hypot(input.ends.horizontal_distance, input.transverse_offset));
            return out;
        }
        out.load_levels = 0;
        ok = continuation(problem, r, has_current, tolerance, options, out);
    }
    if (!ok) {
        out.status = SolveStatus::max_iterations;
        out.message = fmt::format("finite-element line statics: Newton did not balance the "
                                  "nodes at {:.3g} of the current (load level {}, largest "
                                  "out-of-balance force {:.3g} N, tolerance {:.3g} N) after {} "
                                  "iterations",
                                  problem.current_factor,
                                  out.load_levels,
                                  out.residual,
                                  tolerance,
                                  out.iterations);
        return out;
    }
    const System sys = problem.evaluate(r, true);
    if (!fairlead_stiffness(sys, out.fairlead_stiffness, out.node_sensitivity)) {
        out.fairlead_stiffness = Mat3::Zero();
        out.node_sensitivity.clear();
        out.warnings.emplace_back("the tangent at the solution is singular: no fairlead "
                                  "stiffness");
    }
    out.element_tensions = sys.tensions;
    out.nodes_on_seabed = sys.on_seabed;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const std::size_t bar = std::min(i, mesh.bars.size() - 1);
        const bool free = i > 0 && i + 1 < r.size();
        const bool supported = free && input.model->seabed_contact &&
                               seabed_height(*input.model, r[i].x()) - r[i].z() > 0.0;
        const double support =
            free && input.model->seabed_contact ? problem.seabed_contact(r, i).slope : 0.0;
        out.nodes.push_back({mesh.arc_length[i],
                             r[i],
                             static_cast<int>(mesh.bars[bar].segment) + 1,
                             supported,
                             support});
    }
    // The force of the line on its supports is minus the supports' reaction.
    out.fairlead_force = problem.end_force(r, r.size() - 1);
    out.anchor_force = problem.end_force(r, 0);
    out.fairlead_tension = out.fairlead_force.norm();
    out.anchor_tension = out.element_tensions.front();
    if (*std::min_element(out.element_tensions.begin(), out.element_tensions.end()) < 0.0)
        out.warnings.emplace_back("an element of the line is in compression: the line is slack "
                                  "there and the bar model does not describe it");
    out.status = SolveStatus::converged;
    out.message = fmt::format("finite-element line statics: {} elements, {} Newton iterations, "
                              "{} load levels, largest out-of-balance force {:.3g} N",
                              mesh.bars.size(),
                              out.iterations,
                              out.load_levels,
                              out.residual);
    return out;
}

namespace {

/// dT/dx of a solution: the fairlead moving along x with the free nodes in balance [N/m].
double tension_slope_x(const FemStaticSolution& s) {
    const Vec3 dF = -s.fairlead_stiffness.col(0);
    return s.fairlead_tension > 0.0 ? s.fairlead_force.dot(dF) / s.fairlead_tension : 0.0;
}

} // namespace

FemStaticSolution solve_fem_line_tension(const FemLineInput& input,
                                         double fairlead_tension,
                                         const FemOptions& options) {
    check_input(input);
    if (!(fairlead_tension > 0.0) || !std::isfinite(fairlead_tension))
        throw invalid_value("solve_fem_line_tension(fairlead_tension)",
                            fmt::format("the fairlead tension must be positive and finite, "
                                        "found {} N",
                                        fairlead_tension));
    using fem_tension_defaults::max_iterations;
    const double tolerance = fem_tension_defaults::tension_tolerance * fairlead_tension;
    FemLineInput at = input;
    // The catenary's answer to the same problem is close (it differs by the current and the
    // lumping of the weight): Newton's first distance.
    const LineSolution cat = solve_line_tension(*input.model,
                                                fairlead_tension,
                                                input.ends.fairlead_depth,
                                                input.ends.anchor_depth,
                                                options.catenary);
    double x = cat.ok() ? cat.horizontal_distance : input.ends.horizontal_distance;
    const double length = input.model->total_length();
    const double reach = fem_tension_defaults::reach_factor * length;
    if (!(x > 0.0) || !(x < reach)) x = fem_tension_defaults::fallback_start_fraction * length;
    // The bracket [low, high] of the distance: T(low) < T < T(high) once both are found.
    double low = 0.0;
    double high = reach;
    bool high_found = false;
    FemStaticSolution last;
    FemStaticSolution best;
    double error = 0.0;
    int total_iterations = 0;
    for (int k = 1; k <= max_iterations; ++k) {
        at.ends.horizontal_distance = x;
        at.start = last.ok() ? &last : input.start;
        FemStaticSolution s = solve_fem_line(at, options);
        total_iterations += s.iterations;
        if (!s.ok()) {
            // A shape that does not balance: halfway back to the last distance that did.
            const double smallest_step =
                fem_tension_defaults::smallest_step_fraction * length; // [m]
            if (last.ok() && std::abs(x - last.nodes.back().position.x()) > smallest_step) {
                x = 0.5 * (x + last.nodes.back().position.x());
                continue;
            }
            s.message = fmt::format("finite-element line statics, tension given: outer "
                                    "iteration {} at horizontal distance {:.6g} m: {}",
                                    k,
                                    x,
                                    s.message);
            return s;
        }
        error = s.fairlead_tension - fairlead_tension;
        if (error < 0.0) {
            low = std::max(low, x);
        } else {
            high = x;
            high_found = true;
        }
        if (std::abs(error) <= tolerance) {
            s.iterations = total_iterations;
            s.message = fmt::format("finite-element line statics, tension given: horizontal "
                                    "distance {:.6g} m after {} outer iterations ({} Newton "
                                    "iterations), tension error {:.3g} N",
                                    x,
                                    k,
                                    total_iterations,
                                    error);
            return s;
        }
        const double slope = tension_slope_x(s);
        double next = slope > 0.0 ? x - error / slope : std::numeric_limits<double>::quiet_NaN();
        // A step outside the bracket (or without a slope) bisects it; without an upper end
        // yet, the distance grows by at most a tenth of the line's length.
        const double grow = fem_tension_defaults::max_growth_fraction * length;
        if (!std::isfinite(next) || next <= low || next >= high) {
            next = high_found ? 0.5 * (low + high) : std::min(x + grow, 0.5 * (x + high));
        }
        if (!high_found) next = std::min(next, x + grow);
        x = next;
        last = std::move(s);
    }
    FemStaticSolution failed = std::move(last);
    failed.status = SolveStatus::max_iterations;
    failed.iterations = total_iterations;
    failed.message = fmt::format("finite-element line statics, tension given: no horizontal "
                                 "distance gives the fairlead tension {:.6g} N after {} outer "
                                 "iterations (last distance {:.6g} m, tension error {:.3g} N)",
                                 fairlead_tension,
                                 max_iterations,
                                 x,
                                 error);
    return failed;
}

LineSolution fem_line_solution(const LineModel& model,
                               const LineEnds& ends,
                               double transverse_offset,
                               const FemStaticSolution& fem) {
    LineSolution s;
    s.method = LineMethod::finite_element;
    s.status = fem.status;
    s.iterations = fem.iterations;
    s.residual = fem.residual;
    s.message = fem.message;
    s.horizontal_distance = std::hypot(ends.horizontal_distance, transverse_offset);
    s.vertical_span = ends.vertical_span();
    if (!fem.ok() || fem.nodes.size() < 2) return s;
    // The plane through the anchor and the fairlead: u along it, v across (to the left).
    const double reach = s.horizontal_distance;
    const Vec3 u = reach > 0.0
                       ? Vec3(ends.horizontal_distance / reach, transverse_offset / reach, 0.0)
                       : Vec3::UnitX();
    const Vec3 v(-u.y(), u.x(), 0.0);
    const Vec3& F = fem.fairlead_force; // the line's pull on the vessel
    s.fairlead_tension = fem.fairlead_tension;
    s.fairlead_horizontal = -F.dot(u);
    s.fairlead_transverse = F.dot(v);
    s.fairlead_vertical = -F.z();
    const Vec3& A = fem.anchor_force; // the line's pull on the anchor
    s.anchor_tension = fem.anchor_tension;
    s.anchor_horizontal = std::hypot(A.x(), A.y());
    s.anchor_vertical = A.z();
    s.top_angle_from_vertical = std::atan2(std::hypot(F.x(), F.y()), -F.z());
    // The stiffness in the plane: rows (H, V), columns (distance along u, vertical span).
    const Mat3& K = fem.fairlead_stiffness;
    s.stiffness(0, 0) = u.dot(K * u);
    s.stiffness(0, 1) = u.dot(K.col(2));
    s.stiffness(1, 0) = K.row(2).dot(u);
    s.stiffness(1, 1) = K(2, 2);
    // Lengths: stretched bars, on the seabed when both of their nodes rest on it (the anchor
    // counts as resting when the seabed is there).
    const auto& nodes = fem.nodes;
    const std::size_t bars = nodes.size() - 1;
    s.segment_max_tensions.assign(model.segments.size(), 0.0);
    const auto resting = [&](std::size_t i) {
        return nodes[i].on_seabed || (i == 0 && model.seabed_contact);
    };
    double total = 0.0;
    for (std::size_t e = 0; e < bars; ++e) {
        const double l = (nodes[e + 1].position - nodes[e].position).norm();
        total += l;
        if (resting(e) && resting(e + 1)) {
            s.length_on_seabed += l;
            s.touchdown_segment = nodes[e].segment;
        }
        const auto k = static_cast<std::size_t>(nodes[e].segment - 1);
        const double T = e < fem.element_tensions.size() ? fem.element_tensions[e] : 0.0;
        if (k < s.segment_max_tensions.size())
            s.segment_max_tensions[k] = std::max(s.segment_max_tensions[k], T);
    }
    // The top segment's largest tension is at the fairlead, with the node's share of the weight.
    if (!s.segment_max_tensions.empty())
        s.segment_max_tensions.back() = std::max(s.segment_max_tensions.back(), s.fairlead_tension);
    s.suspended_length = total - s.length_on_seabed;
    s.regime = s.length_on_seabed > 0.0 ? LineRegime::touchdown : LineRegime::fully_suspended;
    if (s.regime == LineRegime::fully_suspended) s.touchdown_segment = 0;
    // The suspended part's projections: from the last resting node to the fairlead.
    std::size_t td = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (resting(i)) td = i;
    const Vec3 span = nodes.back().position - nodes[td].position;
    s.suspended_horizontal = std::hypot(span.x(), span.y());
    s.suspended_vertical = span.z();
    // The joints: the elements on either side of each segment boundary.
    for (std::size_t e = 0; e + 1 < bars; ++e) {
        if (nodes[e + 1].segment == nodes[e].segment) continue;
        s.joint_tensions_below.push_back(fem.element_tensions[e]);
        s.joint_tensions.push_back(fem.element_tensions[e + 1]);
    }
    return s;
}

} // namespace hawser::line
