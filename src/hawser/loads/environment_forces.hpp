#pragma once
// All environment forces on the vessel at one pose and velocity, per source, in vessel axes
// (theory.md 2.3, 2.4; manual (2.44) lists current, wind, wave drift and fixed force): the
// numbers behind the `hawser forces` command and the environment part of the equilibrium
// residual and Jacobian. docs/theory/loads.md "Aggregate".

#include <optional>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/loads/current_load.hpp"
#include "hawser/loads/fixed_force.hpp"
#include "hawser/loads/wave_drift.hpp"
#include "hawser/loads/wind_load.hpp"
#include "hawser/vessel/interpolation.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::loads {

/// Where the drift damping coefficients B of the wave-current interaction come from.
enum class DriftDampingSource {
    vessel_data, ///< the drift data's own B (MOSSI 42xxx, SESAM); none = no drift damping
    aranha,      ///< estimated from the drift coefficients (2.39-2.41); needs ship_length
};

struct EnvironmentForceOptions {
    DofModel dof; ///< 3-DOF (surge, sway, yaw; heave, roll, pitch zero) or 6-DOF
    WindLoadOptions wind;
    DampingModel damping_model = DampingModel::extended;
    WaveCurrentInteraction interaction;
    DriftDampingSource drift_damping_source = DriftDampingSource::vessel_data;
    double ship_length = 0.0;                     ///< L of (2.41), for the Aranha estimate [m]
    double gravity = constants::standard_gravity; ///< [m/s^2]
    std::optional<FixedForce> fixed;              ///< none = no fixed force
    MeanDriftOptions drift; ///< its `interaction` is replaced by the one above
    DriftQuadratureOptions quadrature;
    env::QuadratureOptions spectrum_quadrature; ///< for the directional components
};

/// The vessel data the loads need, interpolators built once (expanding tables is not free).
struct VesselLoadModel {
    std::optional<vessel::DirectionalInterpolator> wind;
    CurrentCoefficients current;
    std::optional<vessel::DriftInterpolator> drift; ///< with the Aranha B when asked for
    std::optional<vessel::Damping> damping;         ///< when any damping was given
    std::optional<Mat3> hydrostatic;
};
/// Throws InputError at "EnvironmentForceOptions::ship_length" when the Aranha estimate is asked
/// for without a ship length, and as vessel::expand for inconsistent vessel tables.
[[nodiscard]] VesselLoadModel load_model(const vessel::Vessel& vessel,
                                         const EnvironmentForceOptions& options = {});

/// One source's force in vessel axes and its derivatives.
struct SourceForce {
    bool present = false;       ///< the source exists in the sea state and the vessel has its data
    Vec6 force = Vec6::Zero();  ///< [N, N m]
    Mat6 d_pose = Mat6::Zero(); ///< d force / d pose
    Mat6 d_velocity = Mat6::Zero(); ///< d force / d velocity
};

struct EnvironmentForces {
    SourceForce wind;                       ///< (2.26)
    SourceForce current;                    ///< (2.28)
    SourceForce wave_drift;                 ///< (2.21) with the wave-current interaction
    SourceForce fixed;                      ///< (2.43)
    SourceForce damping;                    ///< (2.29) or (2.30), (2.31); zero at rest
    SourceForce hydrostatic;                ///< (2.32), 6-DOF only
    Mat6 wave_drift_damping = Mat6::Zero(); ///< (2.34)-(2.36), (2.38), for the LF model
    std::vector<std::string> warnings;      ///< data missing for a source, energy outside tables

    [[nodiscard]] Vec6 total() const;            ///< sum of all sources [N, N m]
    [[nodiscard]] Mat6 total_d_pose() const;     ///< sum of all d_pose
    [[nodiscard]] Mat6 total_d_velocity() const; ///< sum of all d_velocity
};

/// The forces of sea state `sea_state` on the vessel at `pose` (global) with `velocity` (over
/// ground, vessel axes). A source the sea state has but the vessel has no data for is absent
/// with a warning (manual 2.5.1: any force but the mooring force may be left out).
[[nodiscard]] EnvironmentForces environment_forces(const VesselLoadModel& model,
                                                   const env::SeaState& sea_state,
                                                   const Vec6& pose,
                                                   const Vec6& velocity,
                                                   const EnvironmentForceOptions& options = {});
/// The same with the wave-drift spectral weights given (drift_weights(): they depend on the sea
/// state only, so a loop over poses or time steps computes them once); null computes them.
[[nodiscard]] EnvironmentForces environment_forces(const VesselLoadModel& model,
                                                   const env::SeaState& sea_state,
                                                   const DriftSpectralWeights* weights,
                                                   const Vec6& pose,
                                                   const Vec6& velocity,
                                                   const EnvironmentForceOptions& options = {});
/// The spectral weights of the waves of `sea_state` on the drift table of `model`; none without
/// waves or drift data.
[[nodiscard]] std::optional<DriftSpectralWeights>
drift_weights(const VesselLoadModel& model,
              const env::SeaState& sea_state,
              const EnvironmentForceOptions& options = {});
/// The same, building the load model first.
[[nodiscard]] EnvironmentForces environment_forces(const vessel::Vessel& vessel,
                                                   const env::SeaState& sea_state,
                                                   const Vec6& pose,
                                                   const Vec6& velocity,
                                                   const EnvironmentForceOptions& options = {});

} // namespace hawser::loads
