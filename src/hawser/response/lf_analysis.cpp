#include "hawser/response/lf_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/core/error.hpp"
#include "hawser/env/spectrum.hpp"
#include "hawser/loads/wind_load.hpp"
#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/thrusters.hpp"

namespace hawser::response {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The model's DOFs as ints: surge, sway, yaw in 3 DOF; all six in 6 DOF.
std::vector<int> model_dofs(DofModel dof) {
    std::vector<int> dofs;
    for (const Eigen::Index i : dof.components())
        dofs.push_back(static_cast<int>(i));
    return dofs;
}

/// The rows and columns `dofs` of a 6x6 matrix.
MatrixXd restrict(const Mat6& m, const std::vector<int>& dofs) {
    const auto n = static_cast<Eigen::Index>(dofs.size());
    MatrixXd r(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            r(i, j) = m(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)]);
    return r;
}

VectorXd restrict(const Vec6& v, const std::vector<int>& dofs) {
    VectorXd r(static_cast<Eigen::Index>(dofs.size()));
    for (std::size_t i = 0; i < dofs.size(); ++i)
        r(static_cast<Eigen::Index>(i)) = v(dofs[i]);
    return r;
}

/// The 6-vector with `v` at `dofs` and zeros elsewhere.
Vec6 expand(const VectorXd& v, const std::vector<int>& dofs) {
    Vec6 r = Vec6::Zero();
    for (std::size_t i = 0; i < dofs.size(); ++i)
        r(dofs[i]) = v(static_cast<Eigen::Index>(i));
    return r;
}

/// The sea state without waves and wind: what the velocity-dependent forces see (the drift
/// damping is linear and enters apart, the wind force does not depend on the velocity).
env::SeaState current_only(const env::SeaState& sea_state) {
    env::SeaState s;
    s.current = sea_state.current;
    return s;
}

/// The LF wave-drift force spectrum at any frequency: linear between the difference frequencies
/// of `spectra`, zero above the last.
class DriftForceSpectrum {
public:
    DriftForceSpectrum(loads::SlowDriftSpectra spectra, std::vector<int> dofs)
        : spectra_(std::move(spectra)), dofs_(std::move(dofs)) {}

    [[nodiscard]] MatrixXd operator()(double omega) const {
        const auto& mu = spectra_.mu;
        const auto n = static_cast<Eigen::Index>(dofs_.size());
        if (mu.empty() || omega > mu.back() || omega < mu.front()) return MatrixXd::Zero(n, n);
        const auto upper = std::upper_bound(mu.begin(), mu.end(), omega);
        if (upper == mu.end()) return restrict(spectra_.density.back(), dofs_);
        const auto j = static_cast<std::size_t>(upper - mu.begin());
        const double t = (omega - mu[j - 1]) / (mu[j] - mu[j - 1]);
        return restrict(Mat6((1.0 - t) * spectra_.density[j - 1] + t * spectra_.density[j]), dofs_);
    }

private:
    loads::SlowDriftSpectra spectra_;
    std::vector<int> dofs_;
};

/// The parts of K and C that do not depend on the LF motion's statistics.
struct FixedParts {
    MatrixXd environment, hydrostatic, ata_stiffness, wave_drift_damping, ata_damping;
    MatrixXd lines_tangent, damping_tangent;
    [[nodiscard]] MatrixXd stiffness() const { return environment + hydrostatic + ata_stiffness; }
    [[nodiscard]] MatrixXd damping() const { return wave_drift_damping + ata_damping; }
};

FixedParts fixed_parts(const mooring::PositioningSystem& system,
                       const mooring::StaticForces& f,
                       const Mat6& to_pose,
                       const std::vector<int>& dofs,
                       std::vector<std::string>& warnings) {
    HAWSER_ASSERT(f.ok, "the fixed parts of the LF model are taken where every line solves");
    FixedParts p;
    const Mat6 environment_d_pose = f.environment.total_d_pose();
    // Everything but the lines, the thrusters and the environment is the hydrostatics.
    const Mat6 hydrostatic_d_pose =
        f.d_pose - f.mooring.d_pose - f.thrust.d_pose - environment_d_pose;
    p.environment = restrict(Mat6(-environment_d_pose * to_pose), dofs);
    p.hydrostatic = restrict(Mat6(-hydrostatic_d_pose * to_pose), dofs);
    p.lines_tangent = restrict(f.mooring.stiffness, dofs);
    p.wave_drift_damping = restrict(Mat6(-f.environment.wave_drift.d_velocity), dofs);
    p.damping_tangent = restrict(
        Mat6(-(f.environment.total_d_velocity() - f.environment.wave_drift.d_velocity)), dofs);
    const auto n = static_cast<Eigen::Index>(dofs.size());
    p.ata_stiffness = MatrixXd::Zero(n, n);
    p.ata_damping = MatrixXd::Zero(n, n);
    if (system.assistance && system.thrust.ata_on) {
        // Unsaturated gains: the ATA delivered without allocation (theory.md 2.6.4).
        const mooring::ThrustForces ata = mooring::thrust_forces(
            nullptr, &*system.assistance, f.pose, Vec6::Zero(), system.thrust);
        p.ata_stiffness = restrict(Mat6(-ata.d_pose * to_pose), dofs);
        p.ata_damping = restrict(Mat6(-ata.d_velocity), dofs);
    }
    for (const auto& w : f.environment.warnings)
        warnings.push_back(w);
    for (const auto& w : f.mooring.warnings)
        warnings.push_back(w);
    return p;
}

/// A DOF without damping in the tangent model gets start_damping_ratio of its critical damping.
MatrixXd start_damping(MatrixXd C, const MatrixXd& K, const MatrixXd& M, double ratio) {
    for (Eigen::Index i = 0; i < C.rows(); ++i) {
        const double critical = 2.0 * std::sqrt(std::max(K(i, i), 0.0) * std::max(M(i, i), 0.0));
        C(i, i) = std::max(C(i, i), ratio * critical);
    }
    return C;
}

/// Largest relative change of the standard deviations, leaving out negligible ones.
double relative_change(const VectorXd& now, const VectorXd& before) {
    const double largest = now.cwiseAbs().maxCoeff();
    double change = 0.0;
    for (Eigen::Index i = 0; i < now.size(); ++i) {
        if (!(now(i) > lf_analysis_defaults::negligible_share * largest)) continue;
        change = std::max(change, std::abs(now(i) - before(i)) / now(i));
    }
    return change;
}

constexpr std::array<const char*, 6> dof_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// The message for the first undamped oscillatory mode of `eigensystem`, empty when none is.
std::string undamped_mode(const LfEigensystem& eigensystem,
                          const std::vector<int>& dofs,
                          const MatrixXd& mass) {
    for (const LfMode& mode : eigensystem.modes) {
        if (!mode.natural_period || mode.damping_ratio >= lf_analysis_defaults::least_damping_ratio)
            continue;
        const auto n = static_cast<Eigen::Index>(dofs.size());
        Eigen::Index dominant = 0;
        // The DOF with the largest share of the mode's kinetic energy, |v_i|^2 M_ii: the
        // displacements alone mix metres and radians.
        (mode.eigenvector.head(n).cwiseAbs2().cwiseProduct(mass.diagonal())).maxCoeff(&dominant);
        return fmt::format(
            "the LF mode of period {:.1f} s, mostly {}, has no damping (ratio "
            "{:.1e}): its response has no bound; give the vessel damping in {} "
            "(MOSSI 2350x/2360x)",
            *mode.natural_period,
            dof_names[static_cast<std::size_t>(dofs[static_cast<std::size_t>(dominant)])],
            mode.damping_ratio,
            dof_names[static_cast<std::size_t>(dofs[static_cast<std::size_t>(dominant)])]);
    }
    return {};
}

/// The grid of the fixed-point iteration: options.grid with fewer base points and a coarser
/// refinement, no spectra kept.
LfGridOptions iteration_grid(const LfAnalysisOptions& options) {
    LfGridOptions g = options.grid;
    g.base_points = std::max(1, static_cast<int>(g.base_points * options.iteration_base_share));
    g.relative_spacing = std::max(g.relative_spacing, options.iteration_relative_spacing);
    g.keep_spectra = false;
    return g;
}

void validate(const LfAnalysisOptions& o) {
    const auto refuse = [](std::string_view member, double value, std::string_view expected) {
        throw invalid_value(fmt::format("LfAnalysisOptions::{}", member),
                            fmt::format("{} must be {}, found {}", member, expected, value));
    };
    if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) refuse("tolerance", o.tolerance, "in (0, 1)");
    if (o.max_iterations < 1) refuse("max_iterations", o.max_iterations, "at least 1");
    if (o.max_iterations > lf_analysis_defaults::max_iterations_limit)
        refuse("max_iterations",
               o.max_iterations,
               fmt::format("at most lf_analysis_defaults::max_iterations_limit ({})",
                           lf_analysis_defaults::max_iterations_limit));
    if (!(o.relaxation > 0.0 && o.relaxation <= 1.0))
        refuse("relaxation", o.relaxation, "in (0, 1]");
    if (!(o.iteration_base_share > 0.0 && o.iteration_base_share <= 1.0))
        refuse("iteration_base_share", o.iteration_base_share, "in (0, 1]");
    if (!(o.iteration_relative_spacing > 0.0 && o.iteration_relative_spacing <= 1.0))
        refuse("iteration_relative_spacing", o.iteration_relative_spacing, "in (0, 1]");
    if (!(o.grid_change_limit > 0.0)) refuse("grid_change_limit", o.grid_change_limit, "> 0");
    if (!(o.start_damping_ratio >= 0.0))
        refuse("start_damping_ratio", o.start_damping_ratio, ">= 0");
}

} // namespace

int LfAnalysis::index_of(int component) const {
    const auto it = std::find(dofs.begin(), dofs.end(), component);
    return it == dofs.end() ? -1 : static_cast<int>(it - dofs.begin());
}

LfAnalysis lf_analysis(const mooring::PositioningSystem& system,
                       const mooring::SeaStateLoads& loads,
                       const vessel::Vessel& vessel,
                       const Vec6& mean_pose,
                       const LfAnalysisOptions& options) {
    validate(options);
    if (!vessel.mass)
        throw invalid_value(
            "Vessel::mass",
            fmt::format("the LF analysis needs the vessel mass; vessel '{}' has none",
                        vessel.name));
    LfAnalysis a;
    a.dof = system.dof;
    a.dofs = model_dofs(system.dof);
    a.mean_pose = mean_pose;
    a.gauss_hermite_points = options.linearisation.quadrature.points;
    const auto& dofs = a.dofs;
    const auto n = static_cast<Eigen::Index>(dofs.size());
    const Mat6 to_pose = mooring::body_rates(mean_pose, system.dof).inverse();

    a.parts.mass = restrict(*vessel.mass, dofs);
    a.parts.added_mass = restrict(vessel.added_mass.value_or(Mat6::Zero()), dofs);
    a.model.M = a.parts.mass + a.parts.added_mass;
    const mooring::StaticForces at_mean = mooring::static_forces(system, loads, mean_pose);
    if (!at_mean.ok) {
        a.status = SolveStatus::numerical_failure;
        a.message = fmt::format("the lines fail at the mean pose: {}", at_mean.message);
        return a;
    }
    const FixedParts fixed = fixed_parts(system, at_mean, to_pose, dofs, a.warnings);
    a.parts.environment = fixed.environment;
    a.parts.hydrostatic = fixed.hydrostatic;
    a.parts.ata_stiffness = fixed.ata_stiffness;
    a.parts.wave_drift_damping = fixed.wave_drift_damping;
    a.parts.ata_damping = fixed.ata_damping;
    a.parts.lines = fixed.lines_tangent;
    a.parts.damping = fixed.damping_tangent;

    // Force spectra.
    const auto components =
        env::directional_components(loads.sea_state(), system.load_options.spectrum_quadrature);
    std::vector<ForceSpectrum> spectra;
    if (!components.empty() && system.loads.drift) {
        loads::SlowDriftOptions drift = options.drift;
        drift.interaction = system.load_options.interaction;
        DriftForceSpectrum wave(
            loads::slow_drift_spectra(components,
                                      *system.loads.drift,
                                      env::vessel_current(loads.sea_state().current),
                                      mean_pose,
                                      drift),
            dofs);
        spectra.emplace_back(
            [wave](double w) -> Eigen::MatrixXcd { return wave(w).cast<std::complex<double>>(); });
    } else {
        if (!components.empty())
            a.warnings.emplace_back("waves given, but the vessel has no wave-drift coefficients: "
                                    "no LF wave force");
        spectra.emplace_back([n](double) { return Eigen::MatrixXcd::Zero(n, n).eval(); });
    }
    const env::SeaState& sea_state = loads.sea_state();
    if (sea_state.wind && sea_state.wind->speed > 0.0 && system.loads.wind) {
        const env::Wind wind = *sea_state.wind;
        const loads::WindForce mean =
            loads::wind_force(*system.loads.wind, wind, mean_pose, system.load_options.wind);
        spectra.emplace_back([mean, wind, dofs](double w) {
            return restrict(loads::wind_gust_density(mean.coefficients, mean.speed, wind, w), dofs)
                .cast<std::complex<double>>()
                .eval();
        });
    } else {
        spectra.emplace_back([n](double) { return Eigen::MatrixXcd::Zero(n, n).eval(); });
    }

    // The restoring and damping force G(q, v) the linear model replaces; the lines at the mean
    // pose and the damping at rest are kept, so that the separate expectations over q and over v
    // each solve only what varies.
    const env::SeaState calm = current_only(sea_state);
    // The quadrature poses lie within a few sigma of the mean: each line's Newton iteration
    // starts from its solution there.
    std::vector<mooring::LineState> lines = system.lines;
    for (std::size_t i = 0; i < lines.size(); ++i)
        lines[i].solution = at_mean.mooring.lines[i].solution;
    mooring::PositioningOptions positioning = system.positioning;
    positioning.start_from_last_solution = true;
    std::string line_failure; // the first pose where a line failed, for the message
    const auto line_force = [&](const VectorXd& q) {
        const Vec6 pose = mean_pose + to_pose * expand(q, dofs);
        const mooring::MooringForce m = mooring::mooring_force(lines, pose, positioning);
        ++a.force_evaluations;
        if (!m.ok()) {
            if (line_failure.empty())
                line_failure = fmt::format("lines failed at pose [{}]: {}",
                                           fmt::join(pose.begin(), pose.end(), ", "),
                                           m.message);
            return VectorXd::Constant(n, std::nan("")).eval();
        }
        return (-restrict(m.force, dofs)).eval();
    };
    const auto damping_force = [&](const VectorXd& v) {
        const loads::EnvironmentForces e = loads::environment_forces(
            system.loads, calm, mean_pose, expand(v, dofs), system.load_options);
        ++a.force_evaluations;
        return (-restrict(e.total(), dofs)).eval();
    };
    const VectorXd lines_at_mean = line_force(VectorXd::Zero(n));
    const VectorXd damping_at_rest = damping_force(VectorXd::Zero(n));
    const auto G = [&](const VectorXd& q, const VectorXd& v) -> VectorXd {
        const VectorXd restoring = q.isZero(0.0) ? lines_at_mean : line_force(q);
        const VectorXd damping = v.isZero(0.0) ? damping_at_rest : damping_force(v);
        return restoring + damping;
    };

    a.model.K = fixed.lines_tangent + fixed.stiffness();
    a.model.C = start_damping(
        fixed.damping_tangent + fixed.damping(), a.model.K, a.model.M, options.start_damping_ratio);
    double previous_change = 0.0;
    bool relaxed = false; // the matrices of the coming response were under-relaxed
    // Iterate on a coarser grid, then answer on options.grid (D-56).
    const LfGridOptions coarse = iteration_grid(options);
    const auto respond = [&](const LfGridOptions& grid, int step, bool fine) {
        a.response = lf_response(a.model, spectra, grid);
        if (!a.response.ok()) {
            a.status = a.response.status;
            a.message = fmt::format("LF response at iteration {}: {}", step, a.response.message);
            return false;
        }
        if (const std::string undamped = undamped_mode(a.response.eigensystem, dofs, a.model.M);
            !undamped.empty()) {
            a.status = SolveStatus::numerical_failure;
            a.message = fmt::format("LF model at iteration {}: {}", step, undamped);
            return false;
        }
        a.covariance_x =
            a.response.responses[0].covariance_x + a.response.responses[1].covariance_x;
        a.covariance_v =
            a.response.responses[0].covariance_v + a.response.responses[1].covariance_v;
        LfIteration it;
        it.relaxed = relaxed;
        it.final_grid = fine;
        it.sigma_x = a.covariance_x.diagonal().cwiseMax(0.0).cwiseSqrt();
        it.sigma_v = a.covariance_v.diagonal().cwiseMax(0.0).cwiseSqrt();
        if (!a.history.empty()) {
            it.change = std::max(relative_change(it.sigma_x, a.history.back().sigma_x),
                                 relative_change(it.sigma_v, a.history.back().sigma_v));
        }
        a.history.push_back(it);
        return true;
    };
    bool fine = !options.coarse_iterations;
    for (int step = 0;; ++step) {
        if (!respond(fine ? options.grid : coarse, step, fine)) return a;
        double change = a.history.back().change;
        a.iterations = step;
        a.residual = change;
        if (step > 0 && change < options.tolerance) {
            if (fine) {
                a.status = SolveStatus::converged;
                a.message = fmt::format(
                    "converged in {} iterations (relative change {:.2e})", step, change);
                break;
            }
            // The same model on the answer's grid: the change is the coarse grid's error.
            fine = true;
            if (!respond(options.grid, step, fine)) return a;
            const double grid_change = a.history.back().change;
            if (grid_change < options.grid_change_limit) {
                a.status = SolveStatus::converged;
                a.message = fmt::format("converged in {} iterations (relative change {:.2e}; "
                                        "{:.2e} from the iteration grid to the final one)",
                                        step,
                                        change,
                                        grid_change);
                break;
            }
            change = grid_change; // iterate on in the final grid
        }
        if (step == options.max_iterations) {
            a.status = SolveStatus::max_iterations;
            a.message =
                fmt::format("no fixed point in {} iterations: the standard deviations still "
                            "change by {:.2e} (tolerance {:.1e})",
                            step,
                            change,
                            options.tolerance);
            break;
        }
        const Linearisation lin =
            linearise(G, VectorXd::Zero(n), a.covariance_x, a.covariance_v, options.linearisation);
        if (!lin.ok()) {
            a.status = SolveStatus::numerical_failure;
            a.message = fmt::format("stochastic linearisation at iteration {}: {}{}{}",
                                    step + 1,
                                    lin.message,
                                    line_failure.empty() ? "" : "; ",
                                    line_failure);
            return a;
        }
        MatrixXd K = lin.K + fixed.stiffness();
        MatrixXd C = lin.C + fixed.damping();
        relaxed = false;
        if (step > 1 && change > previous_change) {
            // Oscillation or divergence: under-relax (theory.md 2.5.4.2).
            K = a.model.K + options.relaxation * (K - a.model.K);
            C = a.model.C + options.relaxation * (C - a.model.C);
            relaxed = true;
        }
        previous_change = change;
        a.model.K = K;
        a.model.C = C;
        a.parts.lines = K - fixed.stiffness();
        a.parts.damping = C - fixed.damping();
    }

    // The force spectra on the final grid, for the bandwidths of (2.61).
    for (const double w : a.response.omega) {
        a.wave_force.push_back(spectra[0](w).real());
        a.wind_force.push_back(spectra[1](w).real());
    }
    for (const auto& w : a.response.warnings)
        a.warnings.push_back(w);
    return a;
}

} // namespace hawser::response
