#include "hawser/mooring/optimisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <ClpSimplex.hpp>
#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/dof.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/roots.hpp"
#include "hawser/mooring/thrusters.hpp"

namespace hawser::mooring {

namespace {

constexpr double opt_infinity = std::numeric_limits<double>::infinity();
constexpr Eigen::Index opt_moment_row = 2;
/// Clp's own "infinite" bound (COIN_DBL_MAX).
constexpr double opt_clp_infinity = std::numeric_limits<double>::max();
/// The least length scale of the moment row: fairleads at the vessel origin give no moment
/// arm, and the row is then scaled as if by one metre [m].
constexpr double opt_min_length_scale = 1.0;
/// Simplex iterations Clp may take on one LP (these LPs have a few dozen rows).
constexpr int opt_max_simplex_iterations = 10000;
/// The winch change is first bracketed this far either side of the characteristic's estimate
/// [m], or this share of the estimate when larger [-]; expand_bracket widens it as needed.
constexpr double opt_winch_bracket_half_width = 1.0;
constexpr double opt_winch_bracket_share = 0.1;
/// The fewest points a characteristic is sampled at and may keep (MIMOSA's NPOCHA range).
constexpr int opt_min_characteristic_points = line::characteristic_limits::min_points;

/// A column-ordered LP for Clp: min obj x, row_lo <= M x <= row_up, col_lo <= x <= col_up.
struct OptClpLp {
    int rows = 0;
    std::vector<std::vector<std::pair<int, double>>> columns; ///< (row, value) per column
    std::vector<double> col_lo, col_up, obj, row_lo, row_up;
};

struct OptClpAnswer {
    int status = 4; ///< Clp: 0 optimal, 1 primal infeasible, 2 dual infeasible, 3 stopped, 4 errors
    std::vector<double> x, row_price, reduced_cost;
    int iterations = 0;
    double objective = 0.0;
};

OptClpAnswer opt_run_clp(const OptClpLp& lp, double tolerance) {
    std::vector<CoinBigIndex> start{0};
    std::vector<int> index;
    std::vector<double> value;
    for (const auto& column : lp.columns) {
        for (const auto& [row, v] : column) {
            index.push_back(row);
            value.push_back(v);
        }
        start.push_back(static_cast<CoinBigIndex>(index.size()));
    }
    const int cols = static_cast<int>(lp.columns.size());
    ClpSimplex model;
    model.setLogLevel(0);
    model.setPrimalTolerance(tolerance);
    model.setDualTolerance(tolerance);
    model.setMaximumIterations(opt_max_simplex_iterations);
    model.loadProblem(cols,
                      lp.rows,
                      start.data(),
                      index.data(),
                      value.data(),
                      lp.col_lo.data(),
                      lp.col_up.data(),
                      lp.obj.data(),
                      lp.row_lo.data(),
                      lp.row_up.data());
    model.dual();
    OptClpAnswer a;
    a.status = model.status();
    a.iterations = model.numberIterations();
    a.objective = model.objectiveValue();
    const double* x = model.getColSolution();
    const double* y = model.getRowPrice();
    const double* d = model.getReducedCost();
    a.x.assign(x, x + cols);
    a.row_price.assign(y, y + lp.rows);
    a.reduced_cost.assign(d, d + cols);
    return a;
}

double opt_clp_bound(double v) {
    return std::isfinite(v) ? v : (v > 0 ? opt_clp_infinity : -opt_clp_infinity);
}

std::string opt_force_text(const Vec3& f) {
    return fmt::format("surge {:.0f} N, sway {:.0f} N, yaw {:.0f} N m", f[0], f[1], f[2]);
}

/// The largest share s of `required` the lines can give within their bounds (max s with
/// A H = s required); infinity when unbounded, -1 when not even s = 0 is feasible, NaN when Clp
/// found no optimum (stopped or in numerical difficulties).
double opt_capacity_share(const MinimaxLp& lp, double tolerance) {
    const auto n = static_cast<int>(lp.columns.cols());
    const double S = lp.force_scale;
    const Vec3 R(1.0, 1.0, 1.0 / lp.length_scale);
    OptClpLp c;
    c.rows = 3;
    for (int j = 0; j < n; ++j) {
        std::vector<std::pair<int, double>> col;
        for (int r = 0; r < 3; ++r)
            col.emplace_back(r, lp.columns(r, j) * R[r]);
        c.columns.push_back(col);
        c.col_lo.push_back(opt_clp_bound(lp.lower[j] / S));
        c.col_up.push_back(opt_clp_bound(lp.upper[j] / S));
        c.obj.push_back(0.0);
    }
    std::vector<std::pair<int, double>> share;
    for (int r = 0; r < 3; ++r)
        share.emplace_back(r, -lp.required[r] * R[r] / S);
    c.columns.push_back(share);
    c.col_lo.push_back(0.0);
    c.col_up.push_back(opt_clp_infinity);
    c.obj.push_back(-1.0);
    c.row_lo.assign(3, 0.0);
    c.row_up.assign(3, 0.0);
    const OptClpAnswer a = opt_run_clp(c, tolerance);
    if (a.status == 1) return -1.0;
    if (a.status == 2) return opt_infinity;
    if (a.status != 0) return std::numeric_limits<double>::quiet_NaN();
    return a.x.back();
}

std::string opt_infeasible_message(const MinimaxLp& lp, double tolerance) {
    const double share = opt_capacity_share(lp, tolerance);
    std::string text = fmt::format("no set of line tensions within the lines' limits holds the "
                                   "vessel: the lines must give {} (vessel axes)",
                                   opt_force_text(lp.required));
    if (share < 0.0)
        text += "; not even a zero force is within reach of the free lines with the fixed "
                "lines' tensions (free more lines, or lower the lower limit)";
    else if (std::isfinite(share))
        text += fmt::format("; the lines can give at most {:.1f} % of it (raise the upper "
                            "limit, free fixed lines, or reduce the environment)",
                            100.0 * share);
    return text;
}

} // namespace

MinimaxLpResult solve_minimax_lp(const MinimaxLp& lp, const OptimisationOptions& options) {
    MinimaxLpResult r;
    const Eigen::Index n = lp.columns.cols();
    if (n == 0 || lp.constant.size() != n || lp.slope.size() != n || lp.lower.size() != n ||
        lp.upper.size() != n) {
        r.message = fmt::format("the LP needs one constant, slope and bound pair per line "
                                "({} lines)",
                                n);
        return r;
    }
    if (!lp.columns.allFinite() || !lp.required.allFinite() || !lp.constant.allFinite() ||
        !lp.slope.allFinite() || !(lp.force_scale > 0.0) || !std::isfinite(lp.force_scale) ||
        !(lp.length_scale > 0.0) || !std::isfinite(lp.length_scale)) {
        r.message = "the LP's data are not finite (or a scale is not positive)";
        return r;
    }
    for (Eigen::Index j = 0; j < n; ++j) {
        if (std::isnan(lp.lower[j]) || std::isnan(lp.upper[j]) || lp.lower[j] > lp.upper[j]) {
            r.status = SolveStatus::invalid_input;
            r.message =
                fmt::format("line index {}: lower limit {:.0f} N above upper limit {:.0f} N",
                            j,
                            lp.lower[j],
                            lp.upper[j]);
            return r;
        }
    }
    const double S = lp.force_scale;
    const Vec3 R(1.0, 1.0, 1.0 / lp.length_scale);
    // Columns 0..n-1: h = H / S; column n: t / S. Rows 0..2: R A h = R F / S; rows 3..3+n-1:
    // slope_j h_j - t <= -constant_j / S.
    OptClpLp c;
    c.rows = static_cast<int>(3 + n);
    for (Eigen::Index j = 0; j < n; ++j) {
        std::vector<std::pair<int, double>> col;
        for (int row = 0; row < 3; ++row)
            if (lp.columns(row, j) != 0.0) col.emplace_back(row, lp.columns(row, j) * R[row]);
        col.emplace_back(static_cast<int>(3 + j), lp.slope[j]);
        c.columns.push_back(col);
        c.col_lo.push_back(opt_clp_bound(lp.lower[j] / S));
        c.col_up.push_back(opt_clp_bound(lp.upper[j] / S));
        c.obj.push_back(0.0);
    }
    std::vector<std::pair<int, double>> t_col;
    for (Eigen::Index j = 0; j < n; ++j)
        t_col.emplace_back(static_cast<int>(3 + j), -1.0);
    c.columns.push_back(t_col);
    c.col_lo.push_back(-opt_clp_infinity);
    c.col_up.push_back(opt_clp_infinity);
    c.obj.push_back(1.0);
    for (int row = 0; row < 3; ++row) {
        c.row_lo.push_back(lp.required[row] * R[row] / S);
        c.row_up.push_back(lp.required[row] * R[row] / S);
    }
    for (Eigen::Index j = 0; j < n; ++j) {
        c.row_lo.push_back(-opt_clp_infinity);
        c.row_up.push_back(-lp.constant[j] / S);
    }
    const OptClpAnswer a = opt_run_clp(c, options.lp_tolerance);
    r.iterations = a.iterations;
    if (a.status == 1) {
        r.status = SolveStatus::numerical_failure;
        r.infeasible = true;
        r.message = opt_infeasible_message(lp, options.lp_tolerance);
        return r;
    }
    if (a.status != 0) {
        r.status = SolveStatus::numerical_failure;
        r.message = fmt::format("the LP solver (Clp) stopped with status {} ({}) after {} "
                                "iterations",
                                a.status,
                                a.status == 2   ? "unbounded"
                                : a.status == 3 ? "iteration limit"
                                                : "numerical difficulties",
                                a.iterations);
        return r;
    }
    r.tension.resize(n);
    r.max_multipliers.resize(n);
    r.bound_multipliers.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        r.tension[j] = a.x[static_cast<std::size_t>(j)] * S;
        // Clp's reduced cost d = c - M^T y: mu = -y of the max rows, d of H per unit H.
        r.max_multipliers[j] = -a.row_price[static_cast<std::size_t>(3 + j)];
        r.bound_multipliers[j] = a.reduced_cost[static_cast<std::size_t>(j)];
    }
    r.largest = a.x[static_cast<std::size_t>(n)] * S;
    for (int row = 0; row < 3; ++row)
        r.equilibrium_multipliers[row] = R[row] * a.row_price[static_cast<std::size_t>(row)];
    const Vec3 misfit = lp.columns * r.tension - lp.required;
    r.residual = (misfit.cwiseProduct(R)).cwiseAbs().maxCoeff() / S;
    r.status = SolveStatus::converged;
    r.message =
        fmt::format("LP optimum {:.1f} N in {} simplex iterations", r.largest, r.iterations);
    return r;
}

namespace {

OffsetTension opt_offset(const MinimaxLine& line, double h) {
    if (line.at_offset) return line.at_offset(h);
    return {h, 1.0};
}

double opt_largest(const std::vector<MinimaxLine>& lines, const Eigen::VectorXd& h) {
    double m = -opt_infinity;
    for (std::size_t i = 0; i < lines.size(); ++i)
        m = std::max(m, opt_offset(lines[i], h[static_cast<Eigen::Index>(i)]).value);
    return m;
}

/// The scaled columns' rank (singular values above tolerance x the largest).
int opt_rank(const Eigen::Matrix<double, 3, Eigen::Dynamic>& a, double tolerance) {
    if (a.cols() == 0) return 0;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
    const auto& s = svd.singularValues();
    if (s.size() == 0 || !(s[0] > 0.0)) return 0;
    int rank = 0;
    for (Eigen::Index i = 0; i < s.size(); ++i)
        if (s[i] > tolerance * s[0]) ++rank;
    return rank;
}

/// Bisections of the share of the least-change step that keeps the largest tension within its
/// cap: 2^-40 of the step.
constexpr int opt_least_change_bisections = 40;

struct OptLeastChange {
    bool ok = false;
    Eigen::VectorXd tension; ///< [N]
    std::string message;
};

/// The least-change LP (decisions D-204): min sum u_j s.t. A H = required, lower <= H <= upper,
/// constant_j + slope_j H_j <= cap, |H_j - present_j| <= u_j; scaled as solve_minimax_lp.
OptLeastChange opt_least_change_lp(const MinimaxLp& lp,
                                   const Eigen::VectorXd& present,
                                   double cap,
                                   double tolerance) {
    const Eigen::Index n = lp.columns.cols();
    const double S = lp.force_scale;
    const Vec3 R(1.0, 1.0, 1.0 / lp.length_scale);
    const int nn = static_cast<int>(n);
    // Columns 0..n-1: h = H / S; n..2n-1: u / S. Rows 0..2: equilibrium; 3..3+n-1: the cap;
    // then per line h_j - u_j <= present_j / S and -h_j - u_j <= -present_j / S.
    OptClpLp c;
    c.rows = 3 + 3 * nn;
    for (int j = 0; j < nn; ++j) {
        std::vector<std::pair<int, double>> col;
        for (int row = 0; row < 3; ++row)
            if (lp.columns(row, j) != 0.0) col.emplace_back(row, lp.columns(row, j) * R[row]);
        col.emplace_back(3 + j, lp.slope[j]);
        col.emplace_back(3 + nn + 2 * j, 1.0);
        col.emplace_back(3 + nn + 2 * j + 1, -1.0);
        c.columns.push_back(col);
        c.col_lo.push_back(opt_clp_bound(lp.lower[j] / S));
        c.col_up.push_back(opt_clp_bound(lp.upper[j] / S));
        c.obj.push_back(0.0);
    }
    for (int j = 0; j < nn; ++j) {
        c.columns.push_back({{3 + nn + 2 * j, -1.0}, {3 + nn + 2 * j + 1, -1.0}});
        c.col_lo.push_back(0.0);
        c.col_up.push_back(opt_clp_infinity);
        c.obj.push_back(1.0);
    }
    for (int row = 0; row < 3; ++row) {
        c.row_lo.push_back(lp.required[row] * R[row] / S);
        c.row_up.push_back(lp.required[row] * R[row] / S);
    }
    for (int j = 0; j < nn; ++j) {
        c.row_lo.push_back(-opt_clp_infinity);
        c.row_up.push_back((cap - lp.constant[j]) / S);
    }
    for (int j = 0; j < nn; ++j) {
        c.row_lo.push_back(-opt_clp_infinity);
        c.row_up.push_back(present[j] / S);
        c.row_lo.push_back(-opt_clp_infinity);
        c.row_up.push_back(-present[j] / S);
    }
    const OptClpAnswer a = opt_run_clp(c, tolerance);
    OptLeastChange out;
    if (a.status != 0) {
        out.message =
            fmt::format("Clp stopped with status {} after {} iterations", a.status, a.iterations);
        return out;
    }
    out.tension.resize(n);
    for (Eigen::Index j = 0; j < n; ++j)
        out.tension[j] = a.x[static_cast<std::size_t>(j)] * S;
    out.ok = out.tension.allFinite();
    if (!out.ok) out.message = "its answer is not finite";
    return out;
}

} // namespace

MinimaxResult optimise_minimax(const MinimaxProblem& problem, const OptimisationOptions& options) {
    MinimaxResult r;
    const auto n = static_cast<Eigen::Index>(problem.lines.size());
    if (n == 0) {
        r.message = "no line to optimise";
        return r;
    }
    MinimaxLp lp;
    lp.columns.resize(3, n);
    lp.constant.resize(n);
    lp.slope.resize(n);
    lp.lower.resize(n);
    lp.upper.resize(n);
    lp.required = problem.required;
    Eigen::VectorXd h(n);
    double scale = problem.required.head<2>().cwiseAbs().maxCoeff();
    double arm = opt_min_length_scale;
    Eigen::Index free_count = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
        const MinimaxLine& line = problem.lines[static_cast<std::size_t>(j)];
        lp.columns.col(j) = line.column;
        h[j] = line.initial;
        if (line.free) {
            lp.lower[j] = line.lower;
            lp.upper[j] = line.upper;
            ++free_count;
        } else {
            lp.lower[j] = lp.upper[j] = line.initial;
        }
        scale = std::max(scale, std::abs(line.initial));
        if (std::isfinite(line.upper)) scale = std::max(scale, std::abs(line.upper));
        arm = std::max(arm, std::abs(line.column[opt_moment_row]));
    }
    if (free_count == 0) {
        r.message = "no line may be winched (every line is fixed, broken or without a winch)";
        return r;
    }
    if (!(scale > 0.0) || !std::isfinite(scale)) {
        r.message = "the tensions and the required force are all zero or not finite";
        return r;
    }
    lp.force_scale = scale;
    lp.length_scale = arm;
    {
        Eigen::Matrix<double, 3, Eigen::Dynamic> scaled(3, free_count);
        Eigen::Index k = 0;
        for (Eigen::Index j = 0; j < n; ++j)
            if (problem.lines[static_cast<std::size_t>(j)].free) {
                scaled.col(k) = lp.columns.col(j);
                scaled(opt_moment_row, k) /= arm;
                ++k;
            }
        r.rank = opt_rank(scaled, options.rank_tolerance);
        if (r.rank < 3)
            r.warnings.push_back(fmt::format(
                "degenerate: the {} free line(s) span only {} of the 3 planar components "
                "(surge, sway, yaw); the tensions along the missing one are not free",
                free_count,
                r.rank));
    }
    for (Eigen::Index j = 0; j < n; ++j) {
        const double g = opt_offset(problem.lines[static_cast<std::size_t>(j)], h[j]).value;
        r.initial.push_back(h[j]);
        r.offset_initial.push_back(g);
    }
    r.largest_before = *std::max_element(r.offset_initial.begin(), r.offset_initial.end());

    const auto linearise = [&](const Eigen::VectorXd& about) {
        for (Eigen::Index j = 0; j < n; ++j) {
            const OffsetTension g =
                opt_offset(problem.lines[static_cast<std::size_t>(j)], about[j]);
            lp.slope[j] = g.slope;
            lp.constant[j] = g.value - g.slope * about[j];
        }
    };
    const Eigen::VectorXd lower = lp.lower;
    const Eigen::VectorXd upper = lp.upper;
    // The first LP, about the initial tensions and without a trust region: its answer is the
    // first point that satisfies the equilibrium (the constraints are exact in H).
    linearise(h);
    MinimaxLpResult step = solve_minimax_lp(lp, options);
    r.iterations = 1;
    if (!step.ok()) {
        r.status = step.status;
        r.message = step.message;
        if (r.rank < 3) r.message += "; " + r.warnings.back();
        r.last_lp = step;
        return r;
    }
    h = step.tension;
    double largest = opt_largest(problem.lines, h);
    r.last_lp = step;
    double radius = options.initial_trust_radius * scale;
    bool converged = false;
    bool step_failed = false; // an SLP step's LP failed: its status and message are kept
    std::string why;
    while (r.iterations < options.max_iterations + 1) {
        linearise(h);
        for (Eigen::Index j = 0; j < n; ++j) {
            lp.lower[j] = std::max(lower[j], h[j] - radius);
            lp.upper[j] = std::min(upper[j], h[j] + radius);
            // The iterate is feasible: keep it inside its own box against rounding.
            lp.lower[j] = std::min(lp.lower[j], h[j]);
            lp.upper[j] = std::max(lp.upper[j], h[j]);
        }
        step = solve_minimax_lp(lp, options);
        ++r.iterations;
        if (!step.ok()) {
            r.status = step.status;
            r.message = "SLP step: " + step.message;
            r.last_lp = step;
            step_failed = true;
            break;
        }
        const double predicted = largest - step.largest;
        if (predicted <= options.reduction_tolerance * std::abs(largest)) {
            converged = true;
            r.last_lp = step;
            why = fmt::format("the LP predicts no further reduction ({:.3g} N)", predicted);
            break;
        }
        const double next = opt_largest(problem.lines, step.tension);
        const double ratio = (largest - next) / predicted;
        const double moved = (step.tension - h).cwiseAbs().maxCoeff();
        if (ratio >= options.accept_ratio) {
            h = step.tension;
            largest = next;
            r.last_lp = step;
            r.residual = moved / scale;
            if (moved <= options.step_tolerance * std::abs(largest)) {
                converged = true;
                why = fmt::format("the last step changed no tension by more than {:.3g} %",
                                  100.0 * options.step_tolerance);
                break;
            }
        }
        if (ratio < options.shrink_ratio)
            radius *= options.shrink_factor;
        else if (ratio > options.expand_ratio && moved >= (1.0 - options.step_tolerance) * radius)
            radius *= options.expand_factor;
        if (radius < options.min_trust_radius * scale) {
            converged = true;
            why = "the trust region shrank to nothing: no step improves";
            break;
        }
    }
    r.minimax_optimum.assign(h.data(), h.data() + n);
    const Eigen::VectorXd h_initial = Eigen::Map<const Eigen::VectorXd>(r.initial.data(), n);
    r.change_before = (h - h_initial).cwiseAbs().sum();
    r.change_after = r.change_before;
    if (converged && options.least_change) {
        // The least change among the optima (decisions D-204): linearised about the optimum,
        // the largest tension capped at the optimum's plus the tolerance.
        const double cap = largest + options.least_change_tolerance * std::abs(largest);
        linearise(h);
        lp.lower = lower;
        lp.upper = upper;
        const OptLeastChange lc = opt_least_change_lp(lp, h_initial, cap, options.lp_tolerance);
        if (!lc.ok) {
            r.least_change_step = -1;
            r.warnings.push_back("the least-change step after the minimax was not taken: " +
                                 lc.message);
        } else {
            // The offset tensions are not linear: along the step from the optimum take the
            // longest share that keeps every tension within the cap (bisection).
            const Eigen::VectorXd dh = lc.tension - h;
            double share = 1.0;
            if (opt_largest(problem.lines, lc.tension) > cap) {
                double good = 0.0;
                double bad = 1.0;
                for (int k = 0; k < opt_least_change_bisections; ++k) {
                    const double mid = 0.5 * (good + bad);
                    (opt_largest(problem.lines, h + mid * dh) <= cap ? good : bad) = mid;
                }
                share = good;
            }
            r.least_change_step = share == 1.0 ? 1 : 2;
            h += share * dh;
            r.change_after = (h - h_initial).cwiseAbs().sum();
        }
    }
    r.optimum.assign(h.data(), h.data() + n);
    for (Eigen::Index j = 0; j < n; ++j)
        r.offset_optimum.push_back(
            opt_offset(problem.lines[static_cast<std::size_t>(j)], h[j]).value);
    r.largest_after = *std::max_element(r.offset_optimum.begin(), r.offset_optimum.end());
    if (converged) {
        r.status = SolveStatus::converged;
        r.message = fmt::format("largest horizontal tension {:.0f} N -> {:.0f} N in {} LP "
                                "solves; {}",
                                r.largest_before,
                                r.largest_after,
                                r.iterations,
                                why);
    } else if (!step_failed) {
        r.status = SolveStatus::max_iterations;
        r.message = fmt::format("the sequential LP did not converge in {} iterations (last step "
                                "{:.3g} of the force scale)",
                                options.max_iterations,
                                r.residual);
    }
    return r;
}

namespace {

/// One inequality of the least-squares QP in the scaled variables z: row . z <= value.
struct OptQpConstraint {
    Eigen::VectorXd row;
    double value = 0.0;
    int first = -1;  ///< the element it bounds ...
    int second = -1; ///< ... and the other component of an azimuth thruster's polygon side
};

/// A point with E z = e and every constraint within `tolerance`, found by Clp (zero objective);
/// empty when there is none.
Eigen::VectorXd opt_qp_feasible_point(const Eigen::MatrixXd& e_rows,
                                      const Eigen::VectorXd& e_values,
                                      const std::vector<OptQpConstraint>& constraints,
                                      double tolerance) {
    const auto n = static_cast<int>(e_rows.cols());
    const auto m = static_cast<int>(e_rows.rows());
    OptClpLp c;
    c.rows = m + static_cast<int>(constraints.size());
    for (int j = 0; j < n; ++j) {
        std::vector<std::pair<int, double>> col;
        for (int i = 0; i < m; ++i)
            if (e_rows(i, j) != 0.0) col.emplace_back(i, e_rows(i, j));
        for (std::size_t k = 0; k < constraints.size(); ++k)
            if (constraints[k].row[j] != 0.0)
                col.emplace_back(m + static_cast<int>(k), constraints[k].row[j]);
        c.columns.push_back(col);
        c.col_lo.push_back(-opt_clp_infinity);
        c.col_up.push_back(opt_clp_infinity);
        c.obj.push_back(0.0);
    }
    for (int i = 0; i < m; ++i) {
        c.row_lo.push_back(e_values[i]);
        c.row_up.push_back(e_values[i]);
    }
    for (const auto& k : constraints) {
        c.row_lo.push_back(-opt_clp_infinity);
        c.row_up.push_back(k.value);
    }
    const OptClpAnswer a = opt_run_clp(c, tolerance);
    if (a.status != 0) return {};
    return Eigen::Map<const Eigen::VectorXd>(a.x.data(), n);
}

} // namespace

LeastSquaresResult optimise_least_squares(const std::vector<LeastSquaresElement>& elements,
                                          const OptimisationOptions& options,
                                          const std::vector<AzimuthCapacity>& azimuths) {
    LeastSquaresResult r;
    const auto n = static_cast<Eigen::Index>(elements.size());
    if (n == 0) {
        r.message = "no line or thruster to optimise";
        return r;
    }
    Eigen::Matrix<double, 3, Eigen::Dynamic> a(3, n);
    Eigen::VectorXd h0(n), bias(n), winv(n), lo(n), up(n);
    double scale = 0.0;
    double arm = opt_min_length_scale;
    for (Eigen::Index j = 0; j < n; ++j) {
        const LeastSquaresElement& e = elements[static_cast<std::size_t>(j)];
        if (!(e.reference > 0.0) || !(e.weight_factor > 0.0) || !std::isfinite(e.reference) ||
            !std::isfinite(e.weight_factor) || !e.column.allFinite() || !std::isfinite(e.initial) ||
            std::isnan(e.lower) || std::isnan(e.upper) || e.lower > e.upper) {
            r.message = fmt::format("{} {}: the reference force and the weight parameter must be "
                                    "positive and finite, the lower limit not above the upper",
                                    e.thruster ? "thruster" : "line",
                                    e.number);
            return r;
        }
        a.col(j) = e.column;
        h0[j] = e.initial;
        bias[j] = e.bias;
        const double ch = e.weight_factor * e.reference;
        winv[j] = ch * ch; // W^-1 = (c H_max)^2
        lo[j] = e.lower;
        up[j] = e.upper;
        scale = std::max({scale, std::abs(e.initial), e.reference});
        arm = std::max(arm, std::abs(e.column[opt_moment_row]));
    }
    for (const AzimuthCapacity& t : azimuths)
        if (t.x_element < 0 || t.x_element >= n || t.y_element < 0 || t.y_element >= n ||
            t.x_element == t.y_element || !(t.capacity > 0.0) || !std::isfinite(t.capacity)) {
            r.message = fmt::format("an azimuth thruster needs two elements (of {}) and a "
                                    "positive capacity",
                                    n);
            return r;
        }
    const Vec3 target = a * h0;
    r.resultant = target;
    const auto objective = [&](const Eigen::VectorXd& h) {
        return ((h - bias).array().square() / winv.array()).sum();
    };
    r.objective_before = objective(h0);
    Eigen::Matrix<double, 3, Eigen::Dynamic> scaled = a;
    scaled.row(opt_moment_row) /= arm;
    r.rank = opt_rank(scaled, options.rank_tolerance);
    if (r.rank < 3)
        r.warnings.push_back(fmt::format("degenerate: the elements span only {} of the 3 planar "
                                         "components; the least-norm answer is taken",
                                         r.rank));
    // The QP in z = H / (c H_max): J2 = |z - beta|^2. The equality is taken on its r independent
    // rows (the SVD of the scaled columns), the forces over the force scale.
    const Eigen::VectorXd s = winv.cwiseSqrt();
    const double force_scale = std::max(scale, 1.0);
    const Eigen::MatrixXd e_full = scaled * s.asDiagonal() / force_scale;
    Vec3 e_target = target;
    e_target[opt_moment_row] /= arm;
    e_target /= force_scale;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(e_full, Eigen::ComputeFullU);
    const Eigen::MatrixXd u_rows = svd.matrixU().leftCols(r.rank).transpose();
    const Eigen::MatrixXd e_rows = u_rows * e_full;
    const Eigen::VectorXd e_values = u_rows * e_target;
    const Eigen::VectorXd beta = bias.cwiseQuotient(s);
    std::vector<OptQpConstraint> constraints;
    for (Eigen::Index j = 0; j < n; ++j) {
        const auto add_bound = [&](double sign, double value) {
            OptQpConstraint k;
            k.row = Eigen::VectorXd::Zero(n);
            k.row[j] = sign;
            k.value = sign * value / s[j];
            k.first = static_cast<int>(j);
            constraints.push_back(std::move(k));
        };
        if (std::isfinite(up[j])) add_bound(1.0, up[j]);
        if (std::isfinite(lo[j])) add_bound(-1.0, lo[j]);
    }
    const double side_distance = std::cos(std::numbers::pi / azimuth_polygon_sides);
    for (const AzimuthCapacity& t : azimuths)
        for (int k = 0; k < azimuth_polygon_sides; ++k) {
            // Side k's outward normal at 2 pi k / sides: n . F <= capacity cos(pi / sides).
            const double angle = constants::two_pi * k / azimuth_polygon_sides;
            OptQpConstraint c;
            c.row = Eigen::VectorXd::Zero(n);
            c.row[t.x_element] = std::cos(angle) * s[t.x_element] / t.capacity;
            c.row[t.y_element] = std::sin(angle) * s[t.y_element] / t.capacity;
            c.value = side_distance;
            c.first = t.x_element;
            c.second = t.y_element;
            constraints.push_back(std::move(c));
        }
    const double tolerance = options.lp_tolerance;
    const auto violation = [&](const Eigen::VectorXd& z) {
        double worst = 0.0;
        for (const auto& c : constraints)
            worst = std::max(worst, c.row.dot(z) - c.value);
        return worst;
    };
    Eigen::VectorXd z = h0.cwiseQuotient(s);
    if (violation(z) > tolerance) {
        z = opt_qp_feasible_point(e_rows, e_values, constraints, tolerance);
        if (z.size() != n) {
            r.status = SolveStatus::numerical_failure;
            r.message = fmt::format("the present resultant ({}) cannot be kept with the elements "
                                    "within their limits (no point within them gives it)",
                                    opt_force_text(target));
            return r;
        }
    }
    // Primal active set: `working` holds the constraints kept active.
    std::vector<std::size_t> working;
    const auto m = static_cast<Eigen::Index>(e_rows.rows());
    const int max_passes =
        10 * static_cast<int>(n + static_cast<Eigen::Index>(constraints.size())) + 10;
    bool done = false;
    for (int pass = 0; pass < max_passes && !done; ++pass) {
        r.iterations = pass + 1;
        const auto k = static_cast<Eigen::Index>(working.size());
        Eigen::MatrixXd ct(n, m + k);
        ct.leftCols(m) = e_rows.transpose();
        for (Eigen::Index i = 0; i < k; ++i)
            ct.col(m + i) = constraints[working[static_cast<std::size_t>(i)]].row;
        // The step p to the minimum of |z + p - beta|^2 with C p = 0: p = d - C^T y, y the least
        // squares solution of C^T y = d; the multipliers are 2 y.
        const Eigen::VectorXd d = beta - z;
        const Eigen::VectorXd y = ct.completeOrthogonalDecomposition().solve(d);
        const Eigen::VectorXd p = d - ct * y;
        if (p.cwiseAbs().maxCoeff() <= tolerance) {
            Eigen::Index worst = -1;
            double worst_multiplier = -tolerance;
            for (Eigen::Index i = 0; i < k; ++i)
                if (y[m + i] < worst_multiplier) {
                    worst_multiplier = y[m + i];
                    worst = i;
                }
            if (worst < 0) {
                done = true;
                break;
            }
            working.erase(working.begin() + worst);
            continue;
        }
        // A constraint blocks when the step leaves it; one (nearly) parallel to the step's
        // subspace, within `tolerance` of a right angle, cannot: it depends on the working set.
        double step = 1.0;
        std::size_t blocking = constraints.size();
        const double p_norm = p.norm();
        for (std::size_t i = 0; i < constraints.size(); ++i) {
            if (std::find(working.begin(), working.end(), i) != working.end()) continue;
            const double rate = constraints[i].row.dot(p);
            if (rate <= tolerance * p_norm * constraints[i].row.norm()) continue;
            const double room = std::max(0.0, constraints[i].value - constraints[i].row.dot(z));
            if (room / rate < step) {
                step = room / rate;
                blocking = i;
            }
        }
        z += step * p;
        if (blocking < constraints.size()) working.push_back(blocking);
    }
    const Eigen::VectorXd h = z.cwiseProduct(s);
    r.optimum.assign(h.data(), h.data() + n);
    std::vector<bool> held(static_cast<std::size_t>(n), false);
    for (const std::size_t i : working) {
        held[static_cast<std::size_t>(constraints[i].first)] = true;
        if (constraints[i].second >= 0)
            held[static_cast<std::size_t>(constraints[i].second)] = true;
    }
    for (Eigen::Index j = 0; j < n; ++j)
        if (held[static_cast<std::size_t>(j)]) r.at_bound.push_back(static_cast<int>(j));
    Vec3 misfit = a * h - target;
    misfit[opt_moment_row] /= arm;
    r.residual = misfit.cwiseAbs().maxCoeff() / force_scale;
    r.objective_after = objective(h);
    if (!done) {
        r.status = SolveStatus::max_iterations;
        r.message = fmt::format("the active set did not settle in {} passes", r.iterations);
    } else if (r.residual > options.least_squares_misfit) {
        r.status = SolveStatus::numerical_failure;
        r.message = fmt::format("the present resultant ({}) cannot be kept with the elements "
                                "within their limits (misfit {:.3g} of the force scale)",
                                opt_force_text(target),
                                r.residual);
    } else {
        r.status = SolveStatus::converged;
        r.message = fmt::format("J2 {:.4g} -> {:.4g}, {} element(s) at a limit",
                                r.objective_before,
                                r.objective_after,
                                r.at_bound.size());
    }
    return r;
}

LineState hauled_in(LineState line, double change) {
    if (!line.is_table() && !line.model.segments.empty())
        line.model.segments.back().length -= change;
    line.winch_run += change;
    return line;
}

HorizontalCharacteristic horizontal_characteristic(
    const LineState& line, double low, double high, int points, const PositioningOptions& options) {
    HorizontalCharacteristic c;
    if (points < opt_min_characteristic_points || !(low > 0.0) || !(high > low) ||
        !std::isfinite(high)) {
        c.message = fmt::format(
            "line {}: no characteristic between {:.0f} N and {:.0f} N", line.number, low, high);
        return c;
    }
    std::vector<double> x, h;
    std::string last_error;
    for (int k = 0; k < points; ++k) {
        const double t = low + (high - low) * k / (points - 1);
        line::LineSolution s;
        try {
            s = solve_with_tension(line, t, options.catenary);
        } catch (const InputError& e) {
            last_error = e.what();
            continue;
        }
        if (!s.ok()) {
            last_error = s.message;
            continue;
        }
        if (!x.empty() && (s.horizontal_distance <= x.back() || s.fairlead_horizontal <= h.back()))
            continue;
        x.push_back(s.horizontal_distance);
        h.push_back(s.fairlead_horizontal);
    }
    if (x.size() < static_cast<std::size_t>(opt_min_characteristic_points)) {
        c.status = SolveStatus::numerical_failure;
        c.message = fmt::format("line {}: only {} of {} characteristic points between {:.0f} N "
                                "and {:.0f} N solved{}",
                                line.number,
                                x.size(),
                                points,
                                low,
                                high,
                                last_error.empty() ? "" : ": " + last_error);
        return c;
    }
    c.tension_of_distance.emplace(x, h, Extrapolation::linear);
    c.distance_of_tension.emplace(h, x, Extrapolation::linear);
    c.status = SolveStatus::converged;
    c.message = fmt::format("{} points", x.size());
    return c;
}

std::vector<OptimisedLine> optimisation_lines(const std::vector<LineState>& lines,
                                              const Vec6& pose,
                                              const Vec2& offset,
                                              const TensionLimits& limits,
                                              const OptimisationOptions& options,
                                              const PositioningOptions& positioning) {
    for (const int f : limits.fixed)
        if (std::none_of(
                lines.begin(), lines.end(), [f](const LineState& l) { return l.number == f; }))
            throw InputError({"--fixed", 0, 0, "line"}, fmt::format("{} is not a line", f));
    const MooringForce force = mooring_force(lines, pose, positioning);
    const double heading = pose[component::yaw];
    std::vector<OptimisedLine> out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const LineState& state = lines[i];
        const LineForce& lf = force.lines[i];
        OptimisedLine o;
        o.number = state.number;
        o.intact = state.intact && lf.solution.ok();
        if (!o.intact) {
            out.push_back(o);
            continue;
        }
        const bool fixed =
            std::find(limits.fixed.begin(), limits.fixed.end(), state.number) != limits.fixed.end();
        o.free = state.winch_operable && !fixed;
        o.distance = lf.solution.horizontal_distance;
        o.initial = lf.solution.fairlead_horizontal;
        o.initial_tension = lf.solution.fairlead_tension;
        o.stiffness = lf.solution.stiffness(0, 0);
        const Vec2 e = unit_vector(lf.azimuth - heading);
        const Vec2 arm = to_vessel_axes(lf.fairlead.head<2>() - pose.head<2>(), heading);
        o.column = planar_of(arm, e);
        const Vec2 fair = lf.fairlead.head<2>();
        o.offset_change = (state.anchor - (fair + offset)).norm() - (state.anchor - fair).norm();
        if (!o.free) {
            o.lower = o.upper = o.initial;
            out.push_back(o);
            continue;
        }
        const double t_low =
            limits.min_tension.value_or(options.default_lower_fraction * o.initial_tension);
        double t_high = 0.0;
        if (limits.max_tension)
            t_high = *limits.max_tension;
        else if (state.breaking_strength > 0.0)
            t_high = state.breaking_strength;
        else
            t_high = options.unknown_strength_factor * o.initial_tension;
        o.characteristic = horizontal_characteristic(
            state, t_low, t_high, options.characteristic_points, positioning);
        if (o.characteristic.ok()) {
            o.lower = o.characteristic.tension_of_distance->y().front();
            o.upper = o.characteristic.tension_of_distance->y().back();
        }
        out.push_back(o);
    }
    return out;
}

MinimaxProblem minimax_problem(const std::vector<OptimisedLine>& lines, const Vec3& required) {
    MinimaxProblem p;
    p.required = required;
    for (const OptimisedLine& o : lines) {
        if (!o.intact) continue;
        MinimaxLine m;
        m.number = o.number;
        m.free = o.free;
        m.column = o.column;
        m.initial = o.initial;
        m.lower = o.lower;
        m.upper = o.upper;
        if (o.offset_change != 0.0 && o.characteristic.ok()) {
            const MonotoneCubic* hx = &*o.characteristic.tension_of_distance;
            const MonotoneCubic* xh = &*o.characteristic.distance_of_tension;
            const double delta = o.offset_change;
            m.at_offset = [hx, xh, delta](double h) {
                const double x = xh->value(h);
                return OffsetTension{hx->value(x + delta),
                                     hx->derivative(x + delta) * xh->derivative(h)};
            };
        } else if (o.offset_change != 0.0 && !o.free) {
            // A line that keeps its length: its tension at the offset to first order.
            const double change = o.stiffness * o.offset_change;
            m.at_offset = [change](double h) { return OffsetTension{h + change, 1.0}; };
        }
        p.lines.push_back(std::move(m));
    }
    return p;
}

WinchResult realise_tensions(const std::vector<LineState>& lines,
                             const std::vector<OptimisedLine>& opt,
                             const std::vector<double>& targets,
                             const OptimisationOptions& options,
                             const PositioningOptions& positioning) {
    WinchResult r;
    r.lines = lines;
    if (opt.size() != lines.size() || targets.size() != lines.size()) {
        r.status = SolveStatus::invalid_input;
        r.message = "one target tension per line is needed";
        return r;
    }
    int changed = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const OptimisedLine& o = opt[i];
        if (!o.free || !o.characteristic.ok()) continue;
        ++changed;
        WinchChange w;
        w.number = o.number;
        w.target = targets[i];
        w.characteristic_change =
            o.characteristic.distance_of_tension->value(w.target) - o.distance;
        const LineState& base = lines[i];
        // The line with `change` hauled in (hauled_in, as move_by_winches): NaN where it does not
        // solve.
        const bool has_top = !base.is_table() && !base.model.segments.empty();
        const double top_length = has_top ? base.model.segments.back().length : opt_infinity;
        const auto misfit = [&](double change) {
            ++r.iterations;
            const line::LineSolution s =
                solve_line_at(hauled_in(base, change), o.distance, base.fairlead.z(), positioning);
            return s.ok() ? s.fairlead_horizontal - w.target
                          : std::numeric_limits<double>::quiet_NaN();
        };
        // The top segment keeps at least this share of its length [-].
        constexpr double min_top_share = 1e-6;
        BracketOptions bo;
        bo.upper_limit = has_top ? top_length * (1.0 - min_top_share) : opt_infinity;
        const double c0 =
            std::min(w.characteristic_change, 0.5 * (bo.upper_limit + w.characteristic_change));
        const double half =
            std::max(opt_winch_bracket_half_width, opt_winch_bracket_share * std::abs(c0));
        Bracket start{c0 - half, std::min(c0 + half, bo.upper_limit)};
        if (!(start.upper > start.lower)) start.lower = start.upper - half;
        const BracketResult b = expand_bracket(misfit, start, bo);
        RootOptions ro;
        ro.f_tolerance = options.winch_tolerance * w.target;
        ro.max_iterations = options.winch_iterations;
        RootResult root;
        if (b.ok()) root = toms748(misfit, b.bracket, b.f_lower, b.f_upper, ro);
        if (!b.ok() || !root.ok()) {
            const bool too_short = has_top && w.characteristic_change >= bo.upper_limit;
            w.status = too_short ? SolveStatus::invalid_input : (b.ok() ? root.status : b.status);
            w.message = too_short
                            ? fmt::format("line {}: the optimum tension needs {:.3f} m hauled in; "
                                          "the top segment has {:.3f} m",
                                          o.number,
                                          w.characteristic_change,
                                          top_length)
                            : fmt::format("line {}: no winch change gives {:.0f} N at {:.1f} m: "
                                          "{}",
                                          o.number,
                                          w.target,
                                          o.distance,
                                          b.ok() ? root.message : b.message);
        } else {
            w.change = root.x;
            LineState trial = hauled_in(base, root.x);
            trial.solution = solve_line_at(trial, o.distance, base.fairlead.z(), positioning);
            w.achieved = trial.solution.fairlead_horizontal;
            w.tension = trial.solution.fairlead_tension;
            r.lines[i] = trial;
        }
        if (w.target > 0.0)
            r.residual = std::max(r.residual, std::abs(w.achieved - w.target) / w.target);
        if (w.ok()) {
        } else if (r.ok()) {
            r.status = w.status;
            r.message = w.message;
        } else {
            r.message += "; " + w.message;
        }
        r.changes.push_back(w);
    }
    if (r.ok())
        r.message = fmt::format(
            "{} line(s) winched, largest tension misfit {:.3g} %", changed, 100.0 * r.residual);
    return r;
}

} // namespace hawser::mooring
