#include "hawser/mooring/equilibrium_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace hawser::mooring {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

using component::heave;
constexpr Index first_rotation = 3;
constexpr double infinite = std::numeric_limits<double>::infinity();

std::vector<Index> active_components(DofModel dof) {
    const auto c = dof.components();
    return {c.begin(), c.end()};
}

bool is_rotation(Index component) {
    return component >= first_rotation;
}

/// The solver's view of one pose: the active force, scaled, and the Jacobian.
struct State {
    Vec6 pose = Vec6::Zero();
    StaticEvaluation evaluation;
    VectorXd r;              ///< active force components, moments divided by the moment arm
    MatrixXd j;              ///< d r / d (active pose components)
    double merit = infinite; ///< |r|
};

class Solver {
public:
    Solver(const StaticForceModel& model,
           const Vec6& initial,
           DofModel dof,
           const EquilibriumOptions& o)
        : model_(model), initial_(initial), dof_(dof), active_(active_components(dof)),
          options_(o) {}

    EquilibriumResult run();

private:
    State evaluate(const Vec6& pose) const;
    VectorXd newton_step(const State& s) const;
    VectorXd limited(VectorXd step) const;
    Vec6 moved(const Vec6& pose, const VectorXd& step, double t) const;
    bool line_search(const State& s, const VectorXd& step, State& next) const;
    bool damped_step(const State& s, State& next) const;
    bool small(const VectorXd& step) const;
    EquilibriumResult
    result(const State& s, SolveStatus status, int iterations, std::string message) const;

    const StaticForceModel& model_;
    Vec6 initial_;
    DofModel dof_;
    std::vector<Index> active_;
    EquilibriumOptions options_;
    VectorXd last_step_;
};

State Solver::evaluate(const Vec6& pose) const {
    State s;
    s.pose = pose;
    s.evaluation = model_(pose);
    const auto n = static_cast<Index>(active_.size());
    s.r.resize(n);
    s.j.resize(n, n);
    for (Index a = 0; a < n; ++a) {
        const double scale = is_rotation(active_[a]) ? 1.0 / options_.moment_arm : 1.0;
        s.r[a] = s.evaluation.force[active_[a]] * scale;
        for (Index b = 0; b < n; ++b)
            s.j(a, b) = s.evaluation.d_pose(active_[a], active_[b]) * scale;
    }
    const bool finite = s.r.allFinite() && s.j.allFinite();
    s.merit = s.evaluation.ok && finite ? s.r.norm() : infinite;
    return s;
}

VectorXd Solver::newton_step(const State& s) const {
    const Eigen::FullPivLU<MatrixXd> lu(s.j);
    if (!lu.isInvertible()) return {};
    VectorXd step = lu.solve(-s.r);
    if (!step.allFinite()) return {};
    return step;
}

VectorXd Solver::limited(VectorXd step) const {
    double translation = 0.0;
    double rotation = 0.0;
    for (Index a = 0; a < step.size(); ++a)
        (is_rotation(active_[a]) ? rotation : translation) =
            std::max(is_rotation(active_[a]) ? rotation : translation, std::abs(step[a]));
    double factor = 1.0;
    if (translation > options_.max_translation_step)
        factor = std::min(factor, options_.max_translation_step / translation);
    if (rotation > options_.max_rotation_step)
        factor = std::min(factor, options_.max_rotation_step / rotation);
    return step * factor;
}

Vec6 Solver::moved(const Vec6& pose, const VectorXd& step, double t) const {
    Vec6 p = pose;
    for (Index a = 0; a < step.size(); ++a)
        p[active_[a]] += t * step[a];
    return p;
}

bool Solver::line_search(const State& s, const VectorXd& step, State& next) const {
    double t = 1.0;
    for (int k = 0; k <= options_.max_backtracks; ++k, t *= 0.5) {
        next = evaluate(moved(s.pose, step, t));
        if (next.merit <= (1.0 - options_.sufficient_decrease * t) * s.merit) return true;
    }
    return false;
}

bool Solver::damped_step(const State& s, State& next) const {
    const MatrixXd jtj = s.j.transpose() * s.j;
    const VectorXd gradient = s.j.transpose() * s.r;
    VectorXd diagonal = jtj.diagonal();
    const double floor =
        std::max(diagonal.maxCoeff(), 1.0) * std::numeric_limits<double>::epsilon();
    diagonal = diagonal.cwiseMax(floor);
    double lambda = options_.initial_damping;
    for (int k = 0; k < options_.max_damping_trials; ++k, lambda *= options_.damping_growth) {
        MatrixXd a = jtj;
        a.diagonal() += lambda * diagonal;
        const VectorXd step = limited(a.ldlt().solve(-gradient));
        if (!step.allFinite()) continue;
        next = evaluate(moved(s.pose, step, 1.0));
        if (next.merit < s.merit) return true;
    }
    return false;
}

bool Solver::small(const VectorXd& step) const {
    for (Index a = 0; a < step.size(); ++a) {
        const double tolerance =
            is_rotation(active_[a]) ? options_.rotation_tolerance : options_.translation_tolerance;
        if (!(std::abs(step[a]) < tolerance)) return false;
    }
    return true;
}

EquilibriumResult
Solver::result(const State& s, SolveStatus status, int iterations, std::string message) const {
    EquilibriumResult r;
    r.pose = s.pose;
    r.residual = s.evaluation.force;
    r.d_pose = s.evaluation.d_pose;
    r.status = status;
    r.iterations = iterations;
    r.residual_norm = s.merit;
    if (last_step_.size() > 0) r.last_step = moved(Vec6::Zero(), last_step_, 1.0);
    r.message = std::move(message);
    return r;
}

std::string describe(const Vec6& pose, DofModel dof) {
    const std::string plane =
        fmt::format("X1 {:.3f} m, X2 {:.3f} m, heading {:.4f} rad", pose[0], pose[1], pose[5]);
    if (!dof.six()) return plane;
    return fmt::format(
        "{}, X3 {:.3f} m, roll {:.4f} rad, pitch {:.4f} rad", plane, pose[heave], pose[3], pose[4]);
}

EquilibriumResult Solver::run() {
    State s = evaluate(initial_);
    if (!std::isfinite(s.merit))
        return result(
            s,
            SolveStatus::invalid_input,
            0,
            fmt::format("the forces cannot be evaluated at the initial pose ({}): {}",
                        describe(initial_, dof_),
                        s.evaluation.ok ? "non-finite force or derivative" : s.evaluation.message));
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
        const VectorXd newton = newton_step(s);
        if (newton.size() > 0 && small(newton)) {
            State next = evaluate(moved(s.pose, newton, 1.0));
            if (std::isfinite(next.merit)) s = std::move(next);
            last_step_ = newton;
            return result(s,
                          SolveStatus::converged,
                          iteration,
                          fmt::format("equilibrium after {} iterations; residual {:.3e} N",
                                      iteration,
                                      s.merit));
        }
        State next;
        bool moved_on = newton.size() > 0 && line_search(s, limited(newton), next);
        if (!moved_on) moved_on = damped_step(s, next);
        if (!moved_on)
            return result(
                s,
                SolveStatus::numerical_failure,
                iteration,
                fmt::format("no equilibrium found: neither Newton nor damped steps reduce the "
                            "residual {:.3e} N at {}; the environment may exceed what the "
                            "positioning system can hold",
                            s.merit,
                            describe(s.pose, dof_)));
        last_step_.resize(0);
        for (Index a = 0; a < static_cast<Index>(active_.size()); ++a) {
            last_step_.conservativeResize(a + 1);
            last_step_[a] = next.pose[active_[a]] - s.pose[active_[a]];
        }
        s = std::move(next);
        const double offset = std::hypot(s.pose[0] - initial_[0], s.pose[1] - initial_[1]);
        if (offset > options_.max_offset)
            return result(
                s,
                SolveStatus::numerical_failure,
                iteration,
                fmt::format("no equilibrium within {:.0f} m of the start: the vessel drifted to {} "
                            "with residual {:.3e} N",
                            options_.max_offset,
                            describe(s.pose, dof_),
                            s.merit));
    }
    return result(s,
                  SolveStatus::max_iterations,
                  options_.max_iterations,
                  fmt::format("no equilibrium after {} iterations: residual {:.3e} N at {}",
                              options_.max_iterations,
                              s.merit,
                              describe(s.pose, dof_)));
}

} // namespace

EquilibriumResult solve_equilibrium(const StaticForceModel& model,
                                    const Vec6& initial,
                                    DofModel dof,
                                    const EquilibriumOptions& options) {
    return Solver(model, initial, dof, options).run();
}

} // namespace hawser::mooring
