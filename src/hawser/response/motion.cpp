#include "hawser/response/motion.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/dof.hpp"
#include "hawser/core/error.hpp"
#include "hawser/mooring/positioning.hpp"

namespace hawser::response {

namespace {

using Eigen::VectorXd;

constexpr int translations = 3;
constexpr int roll = 3;
constexpr int pitch = 4;

/// The LF combination of a 6-vector of motion weights, in the model's DOFs; absent when it has
/// no weight on any of them (LF heave in 3 DOF).
std::optional<VectorXd> lf_weights(const LfAnalysis& lf, const Vec6& weights) {
    VectorXd c = VectorXd::Zero(static_cast<Eigen::Index>(lf.dofs.size()));
    for (std::size_t i = 0; i < lf.dofs.size(); ++i)
        c(static_cast<Eigen::Index>(i)) = weights(lf.dofs[i]);
    if (c.isZero(0.0)) return std::nullopt;
    return c;
}

/// Row `axis` of the point motion H_P = H_t + H_r x r (wf_motion.hpp) as weights of the six
/// motion components.
Vec6 point_weights(const Vec3& r, int axis) {
    return point_response(r, axis).displacement;
}

/// The LF wave force seen by the response c^T x, for its bandwidth B_F (2.61): each DOF's force
/// as the quasi-static displacement of its own stiffness, F_i / K_ii, combined by c (D-58). For a
/// single DOF this is S_ii / K_ii^2, whose bandwidth is that of S_ii (theory.md: SISO, the
/// couplings ignored); for a point it adds forces and moments in one unit.
std::vector<double> projected_force(const LfAnalysis& lf, const VectorXd& c) {
    VectorXd w = c;
    for (Eigen::Index i = 0; i < c.size(); ++i)
        if (lf.model.K(i, i) > 0.0) w(i) = c(i) / lf.model.K(i, i);
    std::vector<double> s;
    s.reserve(lf.wave_force.size());
    for (const auto& S : lf.wave_force)
        s.push_back(std::max(0.0, quadratic_form(S, w)));
    return s;
}

class MotionContext {
public:
    MotionContext(const MotionOptions& options,
                  const std::optional<WfSpectralData>& wf,
                  const std::optional<LfAnalysis>& lf)
        : options_(options), wf_(wf), lf_(lf) {}

    /// The statistics of the response with WF definition `wf` and motion weights `weights`.
    [[nodiscard]] ResponseStatistics statistics(const ResponseDefinition& wf,
                                                const Vec6& weights) const {
        ResponseStatistics r;
        if (wf_) r.wf = wf_response_statistics(*wf_, wf, options_.statistics);
        r.lf = lf_only(weights);
        if (r.wf && r.lf) {
            r.total_max = combined_wf_lf_extreme(
                r.wf->position.sigma, r.wf->position.extreme.value, r.lf->sigma, r.lf->max);
        }
        return r;
    }

    /// The LF statistics alone; absent without a converged LF part or weights on its DOFs.
    [[nodiscard]] std::optional<LfResponseStatistics> lf_only(const Vec6& weights) const {
        if (!lf_ || !lf_->ok()) return std::nullopt;
        const auto c = lf_weights(*lf_, weights);
        if (!c) return std::nullopt;
        return lf_statistics(*c);
    }

private:
    [[nodiscard]] LfResponseStatistics lf_statistics(const VectorXd& c) const {
        const LfResponse& response = lf_->response;
        const StatisticalParameters& p = options_.statistics;
        LfResponseStatistics s;
        // The wave-induced spectrum once, for m4 and the bandwidth B_x.
        const std::vector<double> wave = lf_combination_spectrum(response, 0, c);
        s.wave = signal_statistics(quadratic_form(response.responses[0].covariance_x, c),
                                   quadratic_form(response.responses[0].covariance_v, c),
                                   trapezoid_moments(response.omega, wave).order(4),
                                   p);
        s.wind = response::lf_statistics(response, 1, c, p);
        const double variance = quadratic_form(lf_->covariance_x, c);
        const double velocity_variance = quadratic_form(lf_->covariance_v, c);
        s.sigma = std::sqrt(std::max(variance, 0.0));
        s.significant = 2.0 * s.sigma;
        if (variance > 0.0 && velocity_variance > 0.0)
            s.zero_crossing_period =
                2.0 * std::numbers::pi * std::sqrt(variance / velocity_variance);

        s.non_gaussian.method = LfExtremeMethod::rayleigh;
        s.non_gaussian.extreme = s.wave.extreme;
        if (s.wave.sigma > 0.0 && s.wave.zero_crossing_period) {
            s.force_bandwidth = spectrum_bandwidth(response.omega, projected_force(*lf_, c));
            s.response_bandwidth = spectrum_bandwidth(response.omega, wave);
            if (s.force_bandwidth > 0.0 && s.response_bandwidth > 0.0) {
                s.non_gaussian = stansberg_extreme(s.wave.sigma,
                                                   s.force_bandwidth,
                                                   s.response_bandwidth,
                                                   *s.wave.zero_crossing_period,
                                                   p);
            }
        }
        s.max_rayleigh = combined_lf_extreme(s.wave.extreme.value, s.wind.extreme.value);
        s.max_non_gaussian =
            combined_lf_extreme(s.non_gaussian.extreme.value, s.wind.extreme.value);
        s.max = options_.lf_extremes == LfExtremeChoice::non_gaussian ? s.max_non_gaussian
                                                                      : s.max_rayleigh;
        return s;
    }

    const MotionOptions& options_;
    const std::optional<WfSpectralData>& wf_;
    const std::optional<LfAnalysis>& lf_;
};

/// The specific force along vessel axis `axis` at `point` (T.5): WF accelerations and angles,
/// plus in 6-DOF the LF roll and pitch angles (independent of the WF part).
SpecificForceStatistics specific_force(const std::optional<WfSpectralData>& wf,
                                       const std::optional<LfAnalysis>& lf,
                                       const Vec3& point,
                                       int axis,
                                       double gravity,
                                       const StatisticalParameters& parameters) {
    double m0 = 0.0;
    double m2 = 0.0;
    SpecificForceStatistics s;
    if (wf) {
        const WfResponseStatistics w =
            wf_response_statistics(*wf, specific_force_response(point, axis, gravity), parameters);
        m0 += w.moments.order(0);
        m2 += w.moments.order(2);
        s.sigma_wf = w.position.sigma;
    }
    if (lf && lf->ok() && lf->dof.six() && axis < 2) {
        // s_x = a_x + g x5, s_y = a_y - g x4: the LF angle's variance times g^2.
        const int i = lf->index_of(axis == 0 ? pitch : roll);
        const double g2 = gravity * gravity;
        m0 += g2 * std::max(lf->covariance_x(i, i), 0.0);
        m2 += g2 * std::max(lf->covariance_v(i, i), 0.0);
        s.sigma_lf = gravity * std::sqrt(std::max(lf->covariance_x(i, i), 0.0));
    }
    const SignalStatistics total = signal_statistics(m0, m2, std::nullopt, parameters);
    s.sigma = total.sigma;
    s.zero_crossing_period = total.zero_crossing_period;
    s.extreme = total.extreme;
    return s;
}

} // namespace

ResponseStatistics motion_response_statistics(const MotionResult& motion,
                                              const ResponseDefinition& wf,
                                              const Vec6& weights) {
    return MotionContext(motion.options, motion.wf_data, motion.lf).statistics(wf, weights);
}

std::optional<LfResponseStatistics> motion_lf_statistics(const MotionResult& motion,
                                                         const Vec6& weights) {
    return MotionContext(motion.options, motion.wf_data, motion.lf).lf_only(weights);
}

ResponseDefinition directed_point_response(const Vec3& point, const Vec3& direction) {
    ResponseDefinition r;
    for (int axis = 0; axis < translations; ++axis)
        r.displacement += direction(axis) * point_response(point, axis).displacement;
    return r;
}

std::string_view to_string(LfExtremeChoice choice) noexcept {
    switch (choice) {
    case LfExtremeChoice::non_gaussian:
        return "non-Gaussian";
    case LfExtremeChoice::rayleigh:
        return "Rayleigh";
    }
    return "unknown";
}

MotionResult motion_analysis(const mooring::PositioningSystem& system,
                             const mooring::SeaStateLoads& loads,
                             const vessel::Vessel& vessel,
                             const Vec6& mean_pose,
                             const MotionOptions& options) {
    validate(options.statistics);
    MotionResult result;
    result.dof = system.dof;
    result.mean_pose = mean_pose;
    result.options = options;
    result.gravity = system.load_options.gravity;

    std::optional<WfSpectralData> wf;
    if (options.wf) {
        if (!vessel.motion)
            throw invalid_value(
                "Vessel::motion",
                fmt::format("WF motion needs the motion transfer functions; vessel '{}' has none",
                            vessel.name));
        const vessel::MotionInterpolator motion(*vessel.motion);
        wf = wf_spectral_data(motion,
                              loads.sea_state(),
                              mean_pose(component::yaw),
                              options.wf_grid,
                              system.load_options.spectrum_quadrature);
        result.wf_grid = grid_summary(*wf);
        for (const auto& w : wf->warnings)
            result.warnings.push_back(w);
    }
    if (options.lf) {
        result.lf = lf_analysis(system, loads, vessel, mean_pose, options.lf_analysis);
        if (!result.lf->ok())
            result.warnings.push_back(fmt::format("LF analysis ({}): {}; no LF statistics",
                                                  to_string(result.lf->status),
                                                  result.lf->message));
        for (const auto& w : result.lf->warnings)
            result.warnings.push_back(w);
    }

    result.wf_data = std::move(wf);
    const MotionContext context(options, result.wf_data, result.lf);
    for (int j = 0; j < vessel::dof; ++j) {
        Vec6 unit = Vec6::Zero();
        unit(j) = 1.0;
        result.components[static_cast<std::size_t>(j)] =
            context.statistics(component_response(j), unit);
    }
    const Vec3 point = options.point.value_or(Vec3::Zero());
    if (options.point) {
        for (int axis = 0; axis < translations; ++axis)
            result.point[static_cast<std::size_t>(axis)] =
                context.statistics(point_response(point, axis), point_weights(point, axis));
        if (options.direction) {
            const ResponseDefinition along = projected_response(point, *options.direction);
            result.point_along_direction = context.statistics(along, along.displacement);
        }
    }
    if (options.fairleads) {
        const mooring::MooringForce lines =
            mooring::mooring_force(system.lines, mean_pose, system.positioning);
        for (std::size_t i = 0; i < system.lines.size(); ++i) {
            const mooring::LineState& state = system.lines[i];
            if (!state.intact) continue;
            FairleadMotion f;
            f.line = state.number;
            f.point = state.fairlead_local;
            f.direction = wrapped_angle(lines.lines[i].azimuth - mean_pose(component::yaw));
            const ResponseDefinition along = projected_response(f.point, f.direction);
            f.motion = context.statistics(along, along.displacement);
            result.fairleads.push_back(std::move(f));
        }
    }
    std::array<SpecificForceStatistics, translations> s;
    for (int axis = 0; axis < translations; ++axis)
        s[static_cast<std::size_t>(axis)] = specific_force(
            result.wf_data, result.lf, point, axis, result.gravity, options.statistics);
    result.specific_force = s;
    return result;
}

} // namespace hawser::response
