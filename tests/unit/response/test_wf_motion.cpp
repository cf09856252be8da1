// WF motion (theory.md 2.5.3): response spectra from RAOs and directional wave components, the
// grid, statistics, point motion with its sign convention, and the specific force.

#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "hawser/core/error.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/response/wf_motion.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::response {
namespace {

using test::is_close;
using test::throws_input_error;
using Complex = std::complex<double>;
using Rao = std::array<Complex, vessel::dof>;
constexpr double pi = std::numbers::pi;

double deg(double degrees) {
    return degrees * pi / 180.0;
}

/// A full-circle RAO table (directions every `step` degrees, 40 frequencies on [w0, w1]) with
/// values f(omega, beta).
vessel::MotionTransferFunctions rao_table(const std::function<Rao(double, double)>& f,
                                          double w0 = 0.2,
                                          double w1 = 3.0,
                                          double step = 30.0,
                                          vessel::Symmetry symmetry = vessel::Symmetry::none,
                                          double last_direction = 330.0) {
    vessel::MotionTransferFunctions t;
    for (int i = 0; i < 40; ++i)
        t.frequencies.push_back(w0 + (w1 - w0) * i / 39.0);
    for (double a = 0.0; a <= last_direction + 1e-9; a += step)
        t.directions.push_back(deg(a));
    t.symmetry = symmetry;
    for (const double b : t.directions) {
        std::vector<std::vector<Complex>> components(vessel::dof);
        for (const double w : t.frequencies) {
            const Rao h = f(w, b);
            for (int j = 0; j < vessel::dof; ++j)
                components[static_cast<std::size_t>(j)].push_back(h[static_cast<std::size_t>(j)]);
        }
        t.values.push_back(std::move(components));
    }
    return t;
}

Rao unit(int component, Complex value = 1.0) {
    Rao h{};
    h[static_cast<std::size_t>(component)] = value;
    return h;
}

/// JONSWAP Hs 4 m, Tp 10 s, spread cos^2 over 11 directions about 30 deg, plus a swell.
env::SeaState sea_with_swell() {
    env::SeaState s;
    s.waves = env::Waves{env::Jonswap{.Hs = 4.0, .Tp = 10.0, .direction = deg(30.0)},
                         env::Spreading{.exponent = 2.0, .directions = 11}};
    s.swell = env::Swell{.Hs = 2.0, .Tp = 16.0, .period_spread = 1.0, .direction = deg(100.0)};
    return s;
}

/// int_a^b w^n sum_k S_k(w) dw by adaptive Gauss–Kronrod (reference for the grid's trapezoid).
double reference_moment(const env::SeaState& sea, int n, double a, double b) {
    const auto components = env::directional_components(sea);
    auto f = [&](double w) {
        double S = 0.0;
        for (const auto& c : components)
            S += env::density(c, w);
        return std::pow(w, n) * S;
    };
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, 10, 1e-11);
}

TEST(WfMotion, UnitSurgeRaoReturnsTheWaveSpectrum) {
    const vessel::MotionInterpolator motion(rao_table([](double, double) { return unit(0); }));
    const env::SeaState sea = sea_with_swell();
    const WfSpectralData data = wf_spectral_data(motion, sea, deg(-20.0));
    ASSERT_EQ(data.omega.size(), 200u);
    EXPECT_EQ(data.density.size(), 12u); // 11 sectors + swell
    const double a = data.omega.front();
    const double b = data.omega.back();
    // The grid is inside the RAO range and cut where the spectrum has energy.
    EXPECT_GE(a, 0.2);
    EXPECT_LE(b, 3.0);
    EXPECT_GT(a, 0.2); // below ~0.3 rad/s S < 1e-6 of its peak (swell peak 0.39 rad/s)

    const WfResponseStatistics surge = wf_response_statistics(data, component_response(0));
    const double m0 = reference_moment(sea, 0, a, b);
    const double m2 = reference_moment(sea, 2, a, b);
    const double m4 = reference_moment(sea, 4, a, b);
    // Trapezoid on 200 points (d_omega = 0.0138 rad/s against a JONSWAP peak width
    // sigma_a wp = 0.044 rad/s and a swell width of 0.025 rad/s). JONSWAP's curvature jumps at wp
    // (sigma_a -> sigma_b), so the error is O(h^3) and depends on where the nodes fall: observed
    // -1.4e-5 (m0) here, between -2e-5 and +2.4e-6 as the grid shifts, 1e-6 on 400 points and
    // 5e-8 on 800. Allow 5e-5.
    EXPECT_TRUE(is_close(surge.moments.order(0), m0, 5e-5, 0.0));
    EXPECT_TRUE(is_close(surge.moments.order(2), m2, 5e-5, 0.0));
    EXPECT_TRUE(is_close(surge.moments.order(4), m4, 5e-5, 0.0));
    EXPECT_TRUE(is_close(surge.position.sigma, std::sqrt(m0), 5e-5, 0.0));
    EXPECT_TRUE(is_close(surge.velocity.sigma, std::sqrt(m2), 5e-5, 0.0));
    EXPECT_TRUE(is_close(surge.acceleration.sigma, std::sqrt(m4), 5e-5, 0.0));
    ASSERT_TRUE(surge.position.zero_crossing_period.has_value());
    EXPECT_TRUE(
        is_close(*surge.position.zero_crossing_period, 2.0 * pi * std::sqrt(m0 / m2), 5e-5, 0.0));
    EXPECT_TRUE(is_close(surge.position.significant, 2.0 * surge.position.sigma, 1e-15, 0.0));

    // Against the whole spectrum (to infinity): the grid ends at the RAO table's 3 rad/s, above
    // which the JONSWAP tail (5/16) Hs^2 wp^4 w^-5 times the scale 0.626 of (2.5) holds
    // 0.626 (5/16) 16 wp^4 / (4 * 3^4) = 1.5e-3 m^2, 0.12 % of m0 = 1.25 m^2.
    EXPECT_TRUE(is_close(data.energy_outside_grid, 1.0 - m0 / data.wave_m0, 0.0, 5e-5));
    EXPECT_GT(data.energy_outside_grid, 1e-3);
    EXPECT_LT(data.energy_outside_grid, 2e-3);
    EXPECT_TRUE(data.warnings.empty());
    // The other components are zero.
    const WfMotion all = wf_statistics(data);
    EXPECT_EQ(all.components[1].position.sigma, 0.0);
    EXPECT_EQ(all.components[1].position.extreme.status, ExtremeStatus::no_response);
    EXPECT_EQ(all.grid.frequencies, 200);
}

TEST(WfMotion, ExtremesFollowFromTheMoments) {
    // Hand-picked moments: m0 = 1 m^2, m2 = (2 pi / 10)^2, so Tz = 10 s; N = 1080 in 3 h.
    SpectralMoments m;
    m.m = {1.0, std::pow(2.0 * pi / 10.0, 2), 2.0 * std::pow(2.0 * pi / 10.0, 4), 0.0, 0.0};
    const WfResponseStatistics s = response_statistics(m);
    EXPECT_TRUE(is_close(*s.position.zero_crossing_period, 10.0, 1e-15, 0.0));
    EXPECT_TRUE(is_close(s.position.extreme.cycles, 1080.0, 1e-13, 0.0));
    // sqrt(2) (sqrt(ln 1080) + 0.2886 / sqrt(ln 1080)), mpmath.
    EXPECT_TRUE(is_close(s.position.extreme.value, 3.89200648354246178, 1e-13, 0.0));
    // eps = sqrt(1 - m2^2 / (m0 m4)) = sqrt(1 - 1/2).
    EXPECT_TRUE(is_close(s.position.spectral_width, std::sqrt(0.5), 1e-15, 0.0));
    // Velocity: sigma = sqrt(m2) = 2 pi / 10; its Tz = 2 pi sqrt(m2 / m4) = 10 / sqrt(2).
    EXPECT_TRUE(is_close(s.velocity.sigma, 2.0 * pi / 10.0, 1e-15, 0.0));
    EXPECT_TRUE(is_close(*s.velocity.zero_crossing_period, 10.0 / std::sqrt(2.0), 1e-14, 0.0));
    // m6 = 0: no period and no width for the acceleration, and a flagged extreme, not NaN.
    EXPECT_FALSE(s.acceleration.zero_crossing_period.has_value());
    EXPECT_EQ(s.acceleration.extreme.status, ExtremeStatus::few_cycles);
    EXPECT_TRUE(std::isfinite(s.acceleration.extreme.value));

    StatisticalParameters q{.duration = 3600.0, .statistic = ExtremeStatistic::quantile};
    const WfResponseStatistics sq = response_statistics(m, q);
    // N = 360: sqrt(-2 ln(1 - 0.9^(1/360))) = 3.93484... computed with the same formula.
    EXPECT_TRUE(is_close(sq.position.extreme.value,
                         std::sqrt(-2.0 * std::log(1.0 - std::pow(0.9, 1.0 / 360.0))),
                         1e-13,
                         0.0));
}

TEST(WfMotion, RelativeDirectionIsWaveDirectionMinusHeading) {
    // H1 = cos(beta): full surge in head/following waves, none in beam waves. Table nodes every
    // 30 degrees, so beta = 0 and 90 are exact nodes.
    const vessel::MotionInterpolator motion(
        rao_table([](double, double b) { return unit(0, std::cos(b)); }));
    env::SeaState sea;
    sea.waves = env::Waves{env::Jonswap{.Hs = 3.0, .Tp = 9.0, .direction = deg(90.0)}, {}};
    const auto heading_east = wf_statistics(motion, sea, deg(90.0));  // beta = 0
    const auto heading_north = wf_statistics(motion, sea, deg(0.0));  // beta = 90 deg
    const auto heading_west = wf_statistics(motion, sea, deg(270.0)); // beta = -180 deg
    EXPECT_GT(heading_east.components[0].position.sigma, 0.5);
    // cos(90 deg) = 6e-17 in the table: rounding only.
    EXPECT_TRUE(is_close(heading_north.components[0].position.sigma, 0.0, 0.0, 1e-15));
    EXPECT_TRUE(is_close(heading_west.components[0].position.sigma,
                         heading_east.components[0].position.sigma,
                         1e-14,
                         0.0));
}

TEST(WfMotion, SymmetricRaoTablesAreExpandedByTheVesselInterpolator) {
    // Port/starboard symmetric data on [0, 180] deg: sway RAO sin(beta) given, mirrored with
    // sign -1 for beta < 0. Waves going to port and to starboard give the same sigma.
    const vessel::MotionInterpolator motion(
        rao_table([](double, double b) { return unit(1, std::sin(b)); },
                  0.2,
                  3.0,
                  30.0,
                  vessel::Symmetry::port_starboard,
                  180.0));
    env::SeaState sea;
    sea.waves = env::Waves{env::Jonswap{.Hs = 3.0, .Tp = 9.0, .direction = deg(75.0)}, {}};
    const auto starboard = wf_statistics(motion, sea, 0.0);   // beta = 75 deg
    const auto port = wf_statistics(motion, sea, deg(150.0)); // beta = -75 deg
    EXPECT_GT(starboard.components[1].position.sigma, 0.1);
    EXPECT_TRUE(is_close(
        port.components[1].position.sigma, starboard.components[1].position.sigma, 1e-14, 0.0));
    // Linear in direction between the nodes 60 and 90 deg: H = 0.5 sin 60 + 0.5 sin 90.
    const double h75 = 0.5 * (std::sin(deg(60.0)) + std::sin(deg(90.0)));
    const WfSpectralData data = wf_spectral_data(motion, sea, 0.0);
    const double wave_sigma = std::sqrt(trapezoid_moments(data.omega, data.density[0]).order(0));
    EXPECT_TRUE(is_close(starboard.components[1].position.sigma, h75 * wave_sigma, 1e-13, 0.0));
}

/// Rotation matrix of a right-handed rotation by `angle` about vessel axis `axis` (0..2).
Mat3 rotation(int axis, double angle) {
    return Eigen::AngleAxisd(angle, Vec3::Unit(axis)).toRotationMatrix();
}

TEST(WfMotion, PointResponseIsTheSmallRotationOfThePoint) {
    // Displacement of a point r under small rotations x4, x5, x6 (right-handed about x1 bow,
    // x2 starboard, x3 down): d = (R - I) r ~= x_r cross r. The coefficients of point_response
    // must be these derivatives.
    const Vec3 r(20.0, 5.0, -10.0); // 20 m forward, 5 m to starboard, 10 m above the origin
    constexpr double eps = 1e-7;
    for (int rot = 0; rot < 3; ++rot) {
        const Vec3 d = (rotation(rot, eps) - Mat3::Identity()) * r / eps;
        for (int axis = 0; axis < 3; ++axis) {
            const ResponseDefinition p = point_response(r, axis);
            // Finite rotation by 1e-7 rad: second-order term 1e-7 * |r|.
            EXPECT_TRUE(is_close(p.displacement(3 + rot), d(axis), 0.0, 1e-5))
                << "rotation " << rot << " axis " << axis;
            EXPECT_EQ(p.displacement(axis), 1.0);
        }
    }
    // Hand case: pure roll at a point z = 10 m above the origin (x3 = -10): sway = +10 roll.
    // A positive roll lowers the starboard side and moves points above the deck to starboard.
    EXPECT_EQ(point_response(Vec3(0.0, 0.0, -10.0), 1).displacement(3), 10.0);
}

TEST(WfMotion, PointMotionCombinesTranslationAndRotationWithPhases) {
    // H1 = 1, H5 = 0.02 j rad/m, H6 = 0.01 rad/m at the origin; point r = (20, 5, -10):
    // H_P1 = H1 + r3 H5 - r2 H6 = 1 - 0.2 j - 0.05 = 0.95 - 0.2 j, |H_P1|^2 = 0.9425.
    // H_P2 = H2 + r1 H6 - r3 H4 = 0.2, |H_P2|^2 = 0.04.
    // H_P3 = H3 + r2 H4 - r1 H5 = -0.4 j, |H_P3|^2 = 0.16.
    const vessel::MotionInterpolator motion(rao_table([](double, double) {
        Rao h{};
        h[0] = 1.0;
        h[4] = Complex(0.0, 0.02);
        h[5] = 0.01;
        return h;
    }));
    env::SeaState sea;
    sea.waves = env::Waves{env::Jonswap{.Hs = 3.0, .Tp = 9.0}, {}};
    const WfSpectralData data = wf_spectral_data(motion, sea, 0.0);
    const double m0 = trapezoid_moments(data.omega, data.density[0]).order(0);
    const std::array<Vec3, 2> points = {Vec3(20.0, 5.0, -10.0), Vec3::Zero()};
    const auto motions = wf_point_statistics(data, points);
    ASSERT_EQ(motions.size(), 2u);
    // Products of table values and the trapezoid of the same density: rounding only.
    EXPECT_TRUE(is_close(motions[0].translations[0].moments.order(0), 0.9425 * m0, 1e-13, 0.0));
    EXPECT_TRUE(is_close(motions[0].translations[1].moments.order(0), 0.04 * m0, 1e-13, 0.0));
    EXPECT_TRUE(is_close(motions[0].translations[2].moments.order(0), 0.16 * m0, 1e-13, 0.0));
    EXPECT_TRUE(is_close(motions[1].translations[0].moments.order(0), m0, 1e-13, 0.0));
    // Along 30 deg (towards starboard of the bow): cos30 H_P1 + sin30 H_P2
    // = 0.95 cos30 + 0.1 - 0.2 cos30 j.
    const double c = std::cos(deg(30.0));
    const Complex h(0.95 * c + 0.1, -0.2 * c);
    const auto along = wf_projected_statistics(data, points[0], deg(30.0));
    EXPECT_TRUE(is_close(along.moments.order(0), std::norm(h) * m0, 1e-13, 0.0));
}

TEST(WfMotion, SpecificForceAddsGravityFromRollAndPitch) {
    // Heave H3 = 1 and pitch H5 = 0.01 rad/m at the origin, sampled at the origin:
    // s_z = -w^2 H3 (its m0 is heave's m4), s_x = g H5 (the acceleration of the origin in x is 0).
    const vessel::MotionInterpolator motion(rao_table([](double, double) {
        Rao h{};
        h[2] = 1.0;
        h[4] = 0.01;
        return h;
    }));
    env::SeaState sea;
    sea.waves = env::Waves{env::Jonswap{.Hs = 3.0, .Tp = 9.0}, {}};
    const WfSpectralData data = wf_spectral_data(motion, sea, 0.0);
    const SpectralMoments wave = trapezoid_moments(data.omega, data.density[0]);
    const double g = 9.81;
    const auto sz = wf_response_statistics(data, specific_force_response(Vec3::Zero(), 2, g));
    const auto sx = wf_response_statistics(data, specific_force_response(Vec3::Zero(), 0, g));
    const auto heave = wf_response_statistics(data, component_response(2));
    // Same sums, rounding only.
    EXPECT_TRUE(is_close(sz.position.sigma, heave.acceleration.sigma, 1e-13, 0.0));
    EXPECT_TRUE(is_close(sx.position.sigma, g * 0.01 * std::sqrt(wave.order(0)), 1e-13, 0.0));
    // At a point 10 m above the origin, the pitch acceleration adds r3 (-w^2 H5) to a_x:
    // s_x = g H5 - w^2 (-10) H5 = (g + 10 w^2) H5.
    const auto sx_high =
        wf_response_statistics(data, specific_force_response(Vec3(0.0, 0.0, -10.0), 0, g));
    double m0 = 0.0;
    for (std::size_t i = 0; i < data.omega.size(); ++i) {
        const double w2 = data.omega[i] * data.omega[i];
        const double weight =
            (i == 0 || i + 1 == data.omega.size()) ? 0.5 * data.d_omega : data.d_omega;
        m0 += weight * std::pow((g + 10.0 * w2) * 0.01, 2) * data.density[0][i];
    }
    EXPECT_TRUE(is_close(sx_high.position.sigma, std::sqrt(m0), 1e-12, 0.0));
}

TEST(WfMotion, WarnsWhenTheRaoRangeMissesTheWaveEnergy) {
    // RAOs from 0.6 rad/s only; a 16 s swell peaks at 0.39 rad/s.
    const vessel::MotionInterpolator motion(
        rao_table([](double, double) { return unit(0); }, 0.6, 3.0));
    env::SeaState sea;
    sea.swell = env::Swell{.Hs = 2.0, .Tp = 16.0, .period_spread = 1.0};
    const WfSpectralData data = wf_spectral_data(motion, sea, 0.0);
    EXPECT_GT(data.energy_outside_grid, 0.9);
    ASSERT_EQ(data.warnings.size(), 1u);
    EXPECT_NE(data.warnings[0].find("outside the WF grid"), std::string::npos);
}

TEST(WfMotion, CalmSeaGivesNoResponse) {
    const vessel::MotionInterpolator motion(rao_table([](double, double) { return unit(0); }));
    const WfMotion calm = wf_statistics(motion, env::SeaState{}, 0.0);
    for (const auto& c : calm.components) {
        EXPECT_EQ(c.position.sigma, 0.0);
        EXPECT_EQ(c.position.extreme.status, ExtremeStatus::no_response);
        EXPECT_FALSE(c.position.zero_crossing_period.has_value());
    }
    EXPECT_EQ(calm.grid.components, 0);
}

TEST(WfMotion, ExplicitGridAndItsValidation) {
    const vessel::MotionInterpolator motion(rao_table([](double, double) { return unit(0); }));
    env::SeaState sea;
    sea.waves = env::Waves{env::Jonswap{.Hs = 3.0, .Tp = 9.0}, {}};
    WfGridOptions grid;
    grid.frequencies = 1000;
    grid.omega_min = 0.1;
    grid.omega_max = 4.0;
    const WfSpectralData data = wf_spectral_data(motion, sea, 0.0, grid);
    EXPECT_EQ(data.omega.size(), 1000u);
    EXPECT_EQ(data.omega.front(), 0.1);
    EXPECT_EQ(data.omega.back(), 4.0);
    grid.omega_max = 0.05;
    EXPECT_TRUE(throws_input_error([&] { (void)wf_spectral_data(motion, sea, 0.0, grid); },
                                   "WfGridOptions::omega_max",
                                   "found 0.1 and 0.05 rad/s"));
    grid.omega_min = -0.1;
    EXPECT_TRUE(throws_input_error([&] { (void)wf_spectral_data(motion, sea, 0.0, grid); },
                                   "WfGridOptions::omega_min"));
    grid.omega_max.reset();
    EXPECT_TRUE(throws_input_error([&] { (void)wf_spectral_data(motion, sea, 0.0, grid); },
                                   "WfGridOptions::omega_max",
                                   "only omega_min"));
    grid = {};
    grid.frequencies = 1;
    EXPECT_TRUE(throws_input_error([&] { (void)wf_spectral_data(motion, sea, 0.0, grid); },
                                   "WfGridOptions::frequencies",
                                   "found 1"));
    // The largest grid is made; one point more is refused before any point is.
    grid.frequencies = wf_defaults::frequencies_limit;
    EXPECT_EQ(wf_spectral_data(motion, sea, 0.0, grid).omega.size(),
              static_cast<std::size_t>(wf_defaults::frequencies_limit));
    grid.frequencies = wf_defaults::frequencies_limit + 1;
    try {
        (void)wf_spectral_data(motion, sea, 0.0, grid);
        ADD_FAILURE() << "a grid beyond the limit must be refused";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().field, "WfGridOptions::frequencies");
        EXPECT_NE(std::string(e.what()).find("frequencies_limit"), std::string::npos) << e.what();
    }
    grid = {};
    EXPECT_TRUE(throws_input_error([&] { (void)wf_spectral_data(motion, sea, std::nan(""), grid); },
                                   "wf_spectral_data(heading)"));
}

TEST(WfMotion, ResponsesOutsideTheirComponentsAreRefused) {
    EXPECT_TRUE(throws_input_error(
        [] { (void)component_response(6); }, "component_response(component)", "found 6"));
    EXPECT_TRUE(throws_input_error(
        [] { (void)point_response(Vec3::Zero(), 3); }, "point_response(axis)", "found 3"));
    EXPECT_TRUE(throws_input_error([] { (void)specific_force_response(Vec3::Zero(), -1); },
                                   "specific_force_response(axis)",
                                   "found -1"));
}

TEST(SpectralStatistics, RefusesGridsItCannotIntegrate) {
    const std::vector<double> omega{0.1, 0.2, 0.3};
    const std::vector<double> density{1.0, 2.0};
    EXPECT_TRUE(throws_input_error([&] { (void)trapezoid_moments(omega, density); },
                                   "trapezoid_moments(density)",
                                   "3 frequencies, 2 densities"));
    EXPECT_TRUE(throws_input_error(
        [&] { (void)spectrum_bandwidth(std::span(omega).first(1), std::span(density).first(1)); },
        "spectrum_bandwidth(omega)",
        "found 1"));
    EXPECT_TRUE(throws_input_error([] { (void)signal_statistics(std::nan(""), 1.0, std::nullopt); },
                                   "signal_statistics(m_a)"));
}

} // namespace
} // namespace hawser::response
