// The aggregate of all environment forces: each source as its own function gives it, the
// 3-DOF restriction, warnings for missing vessel data, the Aranha option, and the total
// heading and velocity Jacobians against finite differences of the total force.

#include <cmath>

#include <gtest/gtest.h>

#include "hawser/loads/environment_forces.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "unit/loads/loads_fixtures.hpp"

namespace hawser::loads {
namespace {

using namespace test_fixtures;
using test::is_close;

vessel::DirectionalCoefficients directional(double scale) {
    vessel::DirectionalCoefficients c;
    c.directions = circle(20.0);
    for (const double b : c.directions) {
        c.values.push_back(scale * vec6(-std::cos(b) + 0.2,
                                        2.0 * std::sin(b),
                                        0.1 * std::cos(b),
                                        0.5 * std::sin(b),
                                        0.3 * std::cos(b),
                                        40.0 * std::sin(2.0 * b)));
    }
    c.six_dof = true;
    return c;
}

vessel::Vessel test_vessel() {
    vessel::Vessel v;
    v.name = "test";
    v.wind = directional(1.0e3);
    v.current_quadratic = directional(6.0e4);
    v.current_linear = directional(1.0e3);
    v.drift = drift_table(frequency_range(0.2, 2.0, 19), circle(15.0), [](double w, double b) {
        return vec6(1.0e4 * std::cos(b) * (1.0 + w),
                    8.0e3 * std::sin(b) * w,
                    500.0 * w,
                    1.0e4 * std::sin(b),
                    -2.0e4 * std::cos(b),
                    2.0e5 * std::sin(2.0 * b) * w * w);
    });
    v.damping.linear = 1.0e5 * Mat6::Identity();
    v.damping.quadratic = vec6(1.0e5, 2.0e5, 3.0e5, 1.0e9, 2.0e9, 4.0e10);
    v.damping.linear_given = v.damping.quadratic_given = true;
    Mat3 H;
    H << 5.0e6, 0.0, 1.0e7, 0.0, 2.0e9, 0.0, 1.0e7, 0.0, 8.0e9;
    v.hydrostatic = H;
    return v;
}

env::SeaState test_sea() {
    env::SeaState s = spread_sea(deg(200.0), 4.0, 11);
    s.swell = env::Swell{.Hs = 2.0, .Tp = 15.0, .direction = deg(150.0)};
    s.wind = env::Wind{.spectrum = env::Iso19901{}, .speed = 25.0, .direction = deg(210.0)};
    s.current.speed = 1.2;
    s.current.direction = deg(170.0);
    return s;
}

Vec6 test_pose() {
    Vec6 p;
    p << 12.0, -7.0, 0.3, 0.01, -0.02, deg(23.0);
    return p;
}

Vec6 test_velocity() {
    Vec6 v;
    v << 0.2, -0.1, 0.05, 0.001, 0.002, 0.003;
    return v;
}

TEST(EnvironmentForces, EachSourceIsItsOwnFunction) {
    const vessel::Vessel vessel = test_vessel();
    const env::SeaState sea = test_sea();
    EnvironmentForceOptions options;
    options.dof = DofModel::full();
    options.fixed = FixedForce{.force = Vec3(1.0e5, 0.0, 0.0)};
    const EnvironmentForces F =
        environment_forces(vessel, sea, test_pose(), test_velocity(), options);
    EXPECT_TRUE(F.warnings.empty());
    for (const SourceForce* s :
         {&F.wind, &F.current, &F.wave_drift, &F.fixed, &F.damping, &F.hydrostatic})
        EXPECT_TRUE(s->present);

    const WindForce wind =
        wind_force(vessel::DirectionalInterpolator(vessel.wind), *sea.wind, test_pose());
    EXPECT_TRUE(F.wind.force.isApprox(wind.force, 1e-14));
    const CurrentForce current = current_force(current_coefficients(vessel),
                                               env::vessel_current(sea.current),
                                               test_pose(),
                                               test_velocity());
    EXPECT_TRUE(F.current.force.isApprox(current.force, 1e-14));
    const MeanWaveDrift drift = mean_wave_drift(env::directional_components(sea),
                                                vessel::DriftInterpolator(*vessel.drift),
                                                env::vessel_current(sea.current),
                                                test_pose(),
                                                test_velocity());
    EXPECT_TRUE(F.wave_drift.force.isApprox(drift.force, 1e-14));
    const FixedForceResult fixed = fixed_force(*options.fixed, test_pose(), DofModel::full());
    EXPECT_TRUE(F.fixed.force.isApprox(fixed.local, 1e-14));
    const Vec6 sum = F.wind.force + F.current.force + F.wave_drift.force + F.fixed.force +
                     F.damping.force + F.hydrostatic.force;
    EXPECT_TRUE(F.total().isApprox(sum, 1e-15));
}

TEST(EnvironmentForces, ThreeDofHasNoHeaveRollPitchAndNoHydrostatics) {
    const EnvironmentForces F =
        environment_forces(test_vessel(), test_sea(), test_pose(), test_velocity());
    EXPECT_FALSE(F.hydrostatic.present);
    const Vec6 total = F.total();
    for (const int i : {2, 3, 4}) {
        EXPECT_EQ(total(i), 0.0);
        EXPECT_TRUE(F.total_d_pose().row(i).isZero(0.0));
        EXPECT_TRUE(F.total_d_velocity().col(i).isZero(0.0));
    }
    EXPECT_NE(total(0), 0.0);
    EXPECT_NE(total(5), 0.0);
}

TEST(EnvironmentForces, MissingVesselDataIsAWarningNotAZero) {
    vessel::Vessel bare;
    const EnvironmentForces F = environment_forces(bare, test_sea(), test_pose(), Vec6::Zero());
    EXPECT_FALSE(F.wind.present);
    EXPECT_FALSE(F.current.present);
    EXPECT_FALSE(F.wave_drift.present);
    EXPECT_EQ(F.warnings.size(), 3u); // wind, current, waves
    EXPECT_TRUE(F.total().isZero(0.0));
}

TEST(EnvironmentForces, AranhaNeedsAShipLength) {
    EnvironmentForceOptions options;
    options.interaction.drift_damping = true;
    options.drift_damping_source = DriftDampingSource::aranha;
    EXPECT_TRUE(test::throws_input_error([&] { (void)load_model(test_vessel(), options); },
                                         "EnvironmentForceOptions::ship_length",
                                         "needs the ship length"));
    options.ship_length = 150.0;
    const VesselLoadModel model = load_model(test_vessel(), options);
    ASSERT_TRUE(model.drift);
    EXPECT_TRUE(model.drift->has_damping());
    const EnvironmentForces F =
        environment_forces(model, test_sea(), test_pose(), test_velocity(), options);
    EXPECT_TRUE(F.warnings.empty());
    EXPECT_FALSE(F.wave_drift_damping.isZero(0.0));
    // Without any B in the vessel data, asking for drift damping is a warning.
    options.drift_damping_source = DriftDampingSource::vessel_data;
    const EnvironmentForces G =
        environment_forces(test_vessel(), test_sea(), test_pose(), test_velocity(), options);
    EXPECT_EQ(G.warnings.size(), 1u);
    EXPECT_TRUE(G.wave_drift_damping.isZero(0.0));
}

TEST(EnvironmentForces, TotalJacobiansMatchFiniteDifferences) {
    const vessel::Vessel vessel = test_vessel();
    const env::SeaState sea = test_sea();
    for (const bool six : {false, true}) {
        EnvironmentForceOptions options;
        options.dof = DofModel::with_six_dof(six);
        options.ship_length = 150.0;
        options.interaction.drift_damping = true;
        options.drift_damping_source = DriftDampingSource::aranha;
        options.interaction.constant = ConstantInteraction{.C_x = 0.3, .C_y = 0.2};
        options.fixed = FixedForce{.force = Vec3(1.0e5, -5.0e4, 2.0e4),
                                   .moment = Vec3(1.0e5, 2.0e5, 3.0e6),
                                   .point_of_attack = Vec3(40.0, 5.0, -10.0)};
        const VesselLoadModel model = load_model(vessel, options);
        const EnvironmentForces F =
            environment_forces(model, sea, test_pose(), test_velocity(), options);
        const double scale = F.total().cwiseAbs().maxCoeff();
        for (int j = 0; j < 6; ++j) {
            const Vec6 fd_pose = central_difference(
                [&](double x) {
                    Vec6 p = test_pose();
                    p(j) = x;
                    return environment_forces(model, sea, p, test_velocity(), options).total();
                },
                test_pose()(j),
                1e-6);
            const Vec6 fd_velocity = central_difference(
                [&](double x) {
                    Vec6 v = test_velocity();
                    v(j) = x;
                    return environment_forces(model, sea, test_pose(), v, options).total();
                },
                test_velocity()(j),
                1e-6);
            // Every source is piecewise linear in the directions (tables) and smooth otherwise;
            // a 1e-6 step stays on one piece: ~1e-9 relative to the largest force.
            for (int i = 0; i < 6; ++i) {
                EXPECT_TRUE(is_close(F.total_d_pose()(i, j), fd_pose(i), 1e-6, 1e-7 * scale))
                    << "pose " << i << j << " six " << six;
                EXPECT_TRUE(
                    is_close(F.total_d_velocity()(i, j), fd_velocity(i), 1e-6, 1e-7 * scale))
                    << "velocity " << i << j << " six " << six;
            }
        }
    }
}

} // namespace
} // namespace hawser::loads

namespace hawser::loads {
namespace {

TEST(EnvironmentForces, PrecomputedDriftWeightsGiveTheSameForces) {
    const vessel::Vessel vessel = test_vessel();
    const env::SeaState sea = test_sea();
    EnvironmentForceOptions options;
    options.dof = DofModel::full();
    const VesselLoadModel model = load_model(vessel, options);
    const auto weights = drift_weights(model, sea, options);
    ASSERT_TRUE(weights.has_value());
    const EnvironmentForces once =
        environment_forces(model, sea, &*weights, test_pose(), test_velocity(), options);
    const EnvironmentForces each =
        environment_forces(model, sea, test_pose(), test_velocity(), options);
    // The same weights and the same arithmetic: equal to the last bit.
    EXPECT_EQ(once.total(), each.total());
    EXPECT_EQ(once.total_d_pose(), each.total_d_pose());
    EXPECT_EQ(once.wave_drift_damping, each.wave_drift_damping);
    // No waves: no weights, and no drift force.
    env::SeaState calm = sea;
    calm.waves = {};
    calm.swell.reset();
    EXPECT_FALSE(drift_weights(model, calm, options).has_value());
}

} // namespace
} // namespace hawser::loads
