#include "hawser/loads/environment_forces.hpp"

#include <fmt/format.h>

#include "hawser/core/error.hpp"
#include "hawser/env/current.hpp"
#include "hawser/loads/frames.hpp"

namespace hawser::loads {

namespace {

void restrict(SourceForce& source, DofModel dof) {
    dof.restrict(source.force);
    dof.restrict(source.d_pose);
    dof.restrict(source.d_velocity);
}

} // namespace

VesselLoadModel load_model(const vessel::Vessel& vessel, const EnvironmentForceOptions& options) {
    VesselLoadModel model;
    if (!vessel.wind.empty()) model.wind.emplace(vessel.wind);
    model.current = current_coefficients(vessel);
    if (vessel.drift) {
        const bool aranha = options.interaction.drift_damping &&
                            options.drift_damping_source == DriftDampingSource::aranha;
        if (aranha) {
            if (!(options.ship_length > 0.0)) {
                throw invalid_value("EnvironmentForceOptions::ship_length",
                                    fmt::format("Aranha drift damping needs the ship length, "
                                                "found {} m",
                                                options.ship_length));
            }
            model.drift.emplace(
                aranha_drift_damping(*vessel.drift, options.ship_length, options.gravity));
        } else {
            model.drift.emplace(*vessel.drift);
        }
    }
    if (vessel.damping.linear_given || vessel.damping.quadratic_given)
        model.damping = vessel.damping;
    model.hydrostatic = vessel.hydrostatic;
    return model;
}

Vec6 EnvironmentForces::total() const {
    return wind.force + current.force + wave_drift.force + fixed.force + damping.force +
           hydrostatic.force;
}

Mat6 EnvironmentForces::total_d_pose() const {
    return wind.d_pose + current.d_pose + wave_drift.d_pose + fixed.d_pose + damping.d_pose +
           hydrostatic.d_pose;
}

Mat6 EnvironmentForces::total_d_velocity() const {
    return wind.d_velocity + current.d_velocity + wave_drift.d_velocity + fixed.d_velocity +
           damping.d_velocity + hydrostatic.d_velocity;
}

EnvironmentForces environment_forces(const VesselLoadModel& model,
                                     const env::SeaState& sea_state,
                                     const Vec6& pose,
                                     const Vec6& velocity,
                                     const EnvironmentForceOptions& options) {
    return environment_forces(model, sea_state, nullptr, pose, velocity, options);
}

std::optional<DriftSpectralWeights> drift_weights(const VesselLoadModel& model,
                                                  const env::SeaState& sea_state,
                                                  const EnvironmentForceOptions& options) {
    if (!model.drift) return std::nullopt;
    const auto components = env::directional_components(sea_state, options.spectrum_quadrature);
    if (components.empty()) return std::nullopt;
    return drift_spectral_weights(components, model.drift->table().frequencies, options.quadrature);
}

EnvironmentForces environment_forces(const VesselLoadModel& model,
                                     const env::SeaState& sea_state,
                                     const DriftSpectralWeights* weights,
                                     const Vec6& pose,
                                     const Vec6& velocity,
                                     const EnvironmentForceOptions& options) {
    EnvironmentForces result;
    const DofModel dof = options.dof;

    if (sea_state.wind && sea_state.wind->speed > 0.0) {
        if (model.wind) {
            const WindForce w = wind_force(*model.wind, *sea_state.wind, pose, options.wind);
            result.wind = {true, w.force, w.d_pose, Mat6::Zero()};
        } else {
            result.warnings.emplace_back("wind given, but the vessel has no wind coefficients: "
                                         "no wind force");
        }
    }

    const Vec2 current = env::vessel_current(sea_state.current);
    if (!model.current.empty()) {
        const CurrentForce c = current_force(model.current, current, pose, velocity);
        result.current = {true, c.force, c.d_pose, c.d_velocity};
    } else if (sea_state.current.speed > 0.0) {
        result.warnings.emplace_back("current given, but the vessel has no current coefficients: "
                                     "no current force");
    }

    std::optional<DriftSpectralWeights> computed;
    if (!weights) {
        computed = drift_weights(model, sea_state, options);
        if (computed) weights = &*computed;
    }
    const bool waves = weights != nullptr ||
                       !env::directional_components(sea_state, options.spectrum_quadrature).empty();
    if (waves) {
        if (model.drift && weights) {
            MeanDriftOptions drift_options = options.drift;
            drift_options.interaction = options.interaction;
            if (options.interaction.drift_damping && !model.drift->has_damping()) {
                result.warnings.emplace_back(
                    "wave-drift damping asked for, but the drift data have no damping "
                    "coefficients: no frequency-dependent wave-current interaction");
            }
            MeanWaveDrift d =
                mean_wave_drift(*weights, *model.drift, current, pose, velocity, drift_options);
            result.wave_drift = {true, d.force, d.d_pose, d.d_velocity};
            result.wave_drift_damping = d.damping;
            dof.restrict(result.wave_drift_damping);
            for (auto& w : d.warnings)
                result.warnings.push_back(std::move(w));
        } else {
            result.warnings.emplace_back("waves given, but the vessel has no wave-drift "
                                         "coefficients: no wave-drift force");
        }
    }

    if (options.fixed) {
        const FixedForceResult f = fixed_force(*options.fixed, pose, dof);
        result.fixed = {true, f.local, f.d_pose_local, Mat6::Zero()};
    }

    if (model.damping) {
        const DampingForce d = damping_force(*model.damping, velocity, options.damping_model, dof);
        result.damping = {true, d.force, Mat6::Zero(), d.d_velocity};
    }

    if (dof.six() && model.hydrostatic) {
        const StiffnessForce h = hydrostatic_force(*model.hydrostatic, pose);
        result.hydrostatic = {true, h.force, h.d_pose, Mat6::Zero()};
    }

    for (SourceForce* s : {&result.wind,
                           &result.current,
                           &result.wave_drift,
                           &result.fixed,
                           &result.damping,
                           &result.hydrostatic})
        restrict(*s, dof);
    return result;
}

EnvironmentForces environment_forces(const vessel::Vessel& vessel,
                                     const env::SeaState& sea_state,
                                     const Vec6& pose,
                                     const Vec6& velocity,
                                     const EnvironmentForceOptions& options) {
    return environment_forces(load_model(vessel, options), sea_state, pose, velocity, options);
}

} // namespace hawser::loads
