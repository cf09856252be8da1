// The SAM one-DOF line dynamics (docs/theory/line-dynamics.md, "SAM"): the undamped and static
// limits, the closed form of a straight elastic line, the fixed point of the linearised drag,
// the rule for buoys and tables, and bad input.

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/core/constants.hpp"
#include "hawser/linedyn/sam.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "support/sam_line.hpp"

namespace hawser::linedyn {
namespace {

using test::is_close;

constexpr double pretension = 1.25e6; // the example's [N]
constexpr double storm_sigma = 1.5;   // std of the fairlead's WF motion along t [m]
constexpr double storm_peak = 0.55;   // [rad/s], Tp = 11.4 s

struct ExampleLine {
    line::LineCharacteristic characteristic = test::example_sam_characteristic();
    line::LineModel model = line::make_line_model(characteristic, {});
    line::LineEnds base = test::ends_at_tension(model, pretension);
};

line::LineCharacteristic without_drag(line::LineCharacteristic c) {
    for (auto& s : c.segments)
        s.drag_normal = s.drag_longitudinal = 0.0;
    return c;
}

TEST(Sam, WithoutDragTheTensionIsTheIntegralOfTheUndampedTransferFunction) {
    const ExampleLine line;
    const auto c = without_drag(line.characteristic);
    // Without damping |H_TD| has a pole at sqrt((kG + kE) / m*), 1.18 rad/s for this line: the
    // grid stops below it.
    const auto omega = test::frequency_grid(0.2, 1.0, 200);
    const auto s = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
    const SamResult r = sam_dynamic_tension(c, line.model, line.base, omega, s);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.coefficients.drag, 0.0);
    EXPECT_EQ(r.coefficients.damping, 0.0);
    // (2.82) with c* = 0, written out here: kE (kG - w^2 m*) / (kG + kE - w^2 m*).
    const double m = r.coefficients.mass;
    const double kg = r.coefficients.geometric_stiffness;
    const double ke = r.coefficients.elastic_stiffness;
    double variance = 0.0;
    double rate_variance = 0.0;
    for (std::size_t i = 1; i < omega.size(); ++i) {
        const auto h2 = [&](std::size_t j) {
            const double w2 = omega[j] * omega[j];
            const double h = ke * (kg - w2 * m) / (kg + ke - w2 * m);
            return h * h * s[j];
        };
        const double dw = omega[i] - omega[i - 1];
        variance += 0.5 * (h2(i - 1) + h2(i)) * dw;
        rate_variance +=
            0.5 * (omega[i - 1] * omega[i - 1] * h2(i - 1) + omega[i] * omega[i] * h2(i)) * dw;
    }
    // The same sums in another order: round-off only.
    EXPECT_TRUE(is_close(r.sigma_td, std::sqrt(variance), 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.sigma_td_dot, std::sqrt(rate_variance), 1e-12, 0.0));
    // The undamped resonance lies above the grid, or the sums would be of a pole.
    EXPECT_GT(std::sqrt((kg + ke) / m), omega.back());
}

TEST(Sam, OnAVerySlowMotionTheTensionFollowsTheQuasiStaticSecantStiffness) {
    const ExampleLine line;
    // A narrow band about 0.001 rad/s (a period of 1 h 45 min).
    const auto omega = test::frequency_grid(0.0008, 0.0012, 101);
    const std::vector<double> s(omega.size(), storm_sigma * storm_sigma / 0.0004);
    const SamResult r = sam_dynamic_tension(line.characteristic, line.model, line.base, omega, s);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_FALSE(r.coefficients.stiffness_limited);
    const double k_qs = r.coefficients.quasi_static_stiffness;
    // |H_TD(w)| / k_qs - 1 = -w^2 m* kE / (kG (kG + kE)) + O((w c* / kG)^2): for this line
    // (m* 3.0e5 kg, kG 5.1e4 N/m, kE 3.6e5 N/m) 5e-6 at 0.001 rad/s (and 1.3e-4 at 0.005).
    EXPECT_TRUE(is_close(r.sigma_td, k_qs * r.sigma_xt, 2e-5, 0.0));
    EXPECT_TRUE(is_close(std::abs(sam_tension_transfer(r.coefficients, 0.0)), k_qs, 1e-12, 0.0));

    // k_qs is the secant of the line's own tension over +-2 sigma_xt along the top tangent.
    const auto at_base = line::solve_line_ends(line.model, line.base);
    ASSERT_TRUE(at_base.ok());
    const double T = at_base.fairlead_tension;
    const double tx = at_base.fairlead_horizontal / T;
    const double tz = at_base.fairlead_vertical / T;
    const double d = 2.0 * r.sigma_xt;
    const auto tension = [&](double sign) {
        const line::LineEnds e{line.base.horizontal_distance + sign * d * tx,
                               line.base.fairlead_depth - sign * d * tz,
                               line.base.anchor_depth};
        const auto sol = line::solve_line_ends(line.model, e);
        EXPECT_TRUE(sol.ok()) << sol.message;
        return sol.fairlead_tension;
    };
    // Both differences are of solutions closed to 1e-10 of the length: 1e-7 of the secant.
    EXPECT_TRUE(is_close(k_qs, (tension(1.0) - tension(-1.0)) / (2.0 * d), 1e-7, 0.0));
    EXPECT_TRUE(is_close(r.coefficients.top_tension, T, 1e-9, 0.0));
}

TEST(Sam, AStraightElasticLineMovesByItsStretchAlone) {
    // 500 m of light rope (1 N/m) stretched 1 % between an anchor 400 m and a fairlead 20 m deep:
    // the sag is negligible, so a top motion along the line moves the point at s by s/L along
    // the line: phi_t = s / L, phi_n = 0. Then
    //   m*  = int m (s/L)^2 ds = m L / 3,  c_Q = int 1/2 rho D CDL (s/L)^3 ds = 1/2 rho D CDL L/4,
    //   kE = k_qs = EA / L.
    constexpr double L = 500.0, EA = 1.0e8, w = 1.0, dia = 0.1, watfac = 0.8, cdl = 0.3;
    line::LineCharacteristic c;
    c.segments = {test::sam_segment(
        L, dia, EA / (std::numbers::pi * dia * dia / 4.0), 1.0, w, watfac, 1.2, cdl)};
    const auto model = line::make_line_model(c, {});
    const double chord = 1.01 * L;
    const double rise = 380.0;
    const line::LineEnds base{std::sqrt(chord * chord - rise * rise), 20.0, 400.0};
    const auto r = sam_coefficients(c, model, base, 1.0);
    ASSERT_TRUE(r.ok()) << r.message;
    const double m = w / (constants::standard_gravity * watfac);
    // Left out: the sag's normal motion, phi_n ~ w L EA / (8 T^2) ~ 6e-3, whose share of m* is
    // ~1e-4; the midpoint rule on (s/L)^2 over 50 elements errs by 1/(4 · 50^2) = 1e-4.
    EXPECT_TRUE(is_close(r.coefficients.mass, m * L / 3.0, 1e-3, 0.0));
    EXPECT_TRUE(is_close(
        r.coefficients.drag, 0.5 * constants::sea_water_density * dia * cdl * L / 4.0, 1e-3, 0.0));
    EXPECT_TRUE(is_close(r.coefficients.elastic_stiffness, EA / L, 1e-12, 0.0));
    EXPECT_TRUE(is_close(r.coefficients.quasi_static_stiffness, EA / L, 1e-4, 0.0));
    // The top tangent is the chord's direction, but for the sag angle w L cos(angle) / (2T),
    // 1.7e-4 rad.
    EXPECT_TRUE(is_close(r.coefficients.tangent.y(), rise / chord, 0.0, 5e-4));
}

TEST(Sam, TheModeShapeIsResolvedByTheDefaultProfile) {
    const ExampleLine line;
    const auto coarse = sam_coefficients(line.characteristic, line.model, line.base, storm_sigma);
    SamOptions fine_options;
    fine_options.max_element_length /= 4.0;
    const auto fine =
        sam_coefficients(line.characteristic, line.model, line.base, storm_sigma, fine_options);
    ASSERT_TRUE(coarse.ok() && fine.ok()) << coarse.message << fine.message;
    // Elements 4 times shorter (2.5 m) move m* and c_Q by 1.5e-4 and 1.9e-4 (1 m elements:
    // 1.6e-4, 2.0e-4): the interpolation and midpoint errors fall with the square of the
    // element length. 1e-3 fails 40 m elements (1.4e-3 and 2.6e-3 from the 2.5 m ones).
    EXPECT_TRUE(is_close(coarse.coefficients.mass, fine.coefficients.mass, 1e-3, 0.0));
    EXPECT_TRUE(is_close(coarse.coefficients.drag, fine.coefficients.drag, 1e-3, 0.0));
    // The stiffnesses come from the solutions, not from the profile.
    EXPECT_TRUE(is_close(coarse.coefficients.quasi_static_stiffness,
                         fine.coefficients.quasi_static_stiffness,
                         1e-9,
                         0.0));
}

TEST(Sam, TheElasticStiffnessUsesTheWaveFrequencyModulusOfIstrain) {
    // The wire given a stress-strain curve: with ISTRAIN 2 kE takes the curve's slope, with
    // ISTRAIN 1 EMOD. A straight curve of slope EMOD changes nothing; one of slope 2 EMOD
    // stiffens the wire for both the statics and (with ISTRAIN 2 only) kE.
    const ExampleLine line;
    const auto plain = sam_coefficients(line.characteristic, line.model, line.base, storm_sigma);
    ASSERT_TRUE(plain.ok()) << plain.message;
    const auto with_curve = [&](double slope, line::WaveFrequencyElasticity istrain) {
        auto c = line.characteristic;
        auto& wire = c.segments[1];
        constexpr double stress = 1.0e9; // [Pa]
        wire.stress_strain = {{0.0, 0.0}, {stress, stress / (slope * wire.modulus)}};
        wire.wf_elasticity = istrain;
        const auto model = line::make_line_model(c, {});
        const auto r = sam_coefficients(c, model, line.base, storm_sigma);
        EXPECT_TRUE(r.ok()) << r.message;
        return r.coefficients.elastic_stiffness;
    };
    using line::WaveFrequencyElasticity;
    // Same elasticity, written two ways: the solutions agree to their closure tolerance.
    EXPECT_TRUE(is_close(with_curve(1.0, WaveFrequencyElasticity::tangent),
                         plain.coefficients.elastic_stiffness,
                         1e-9,
                         0.0));
    const double given = with_curve(2.0, WaveFrequencyElasticity::given_modulus);
    const double tangent = with_curve(2.0, WaveFrequencyElasticity::tangent);
    // EMOD for ISTRAIN 1: kE moves only with the suspended length (the stiffer wire lifts a
    // little more chain), by well under 1 %.
    EXPECT_TRUE(is_close(given, plain.coefficients.elastic_stiffness, 1e-2, 0.0));
    // The wire's compliance is most of 1/kE (950 m of 4.0e8 N against 850 m of chain at
    // 7.2e8 N), so doubling its EA raises kE by well over a third.
    EXPECT_GT(tangent, 1.35 * given);
}

TEST(Sam, TheLinearisedDampingIsConsistentWithTheVelocityItProduces) {
    const ExampleLine line;
    const auto omega = test::frequency_grid(0.2, 2.0, 200);
    const auto s = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
    const SamResult r = sam_dynamic_tension(line.characteristic, line.model, line.base, omega, s);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_GT(r.coefficients.drag, 0.0);
    EXPECT_LE(r.iterations, 12);
    EXPECT_LE(r.residual, sam_defaults::velocity_tolerance);
    // c* = sqrt(8/pi) c_Q sigma_u' to the fixed point's tolerance.
    EXPECT_TRUE(is_close(r.coefficients.damping,
                         std::sqrt(8.0 / std::numbers::pi) * r.coefficients.drag * r.sigma_u_dot,
                         1e-9,
                         0.0));
    // The RAO on the grid is |H_TD|; drag lowers the tension below the undamped model's.
    ASSERT_EQ(r.tension_rao.size(), omega.size());
    EXPECT_DOUBLE_EQ(r.tension_rao[57], std::abs(sam_tension_transfer(r.coefficients, omega[57])));
    const SamResult undamped =
        sam_dynamic_tension(without_drag(line.characteristic), line.model, line.base, omega, s);
    EXPECT_GT(r.sigma_td, 0.0);
    EXPECT_NE(r.sigma_td, undamped.sigma_td);
    EXPECT_TRUE(is_close(r.sigma_xt, storm_sigma, 1e-2, 0.0)); // the grid holds 99 % of it
}

TEST(Sam, DoesNotApplyToALineWithABuoyOrToATable) {
    ExampleLine line;
    EXPECT_FALSE(sam_not_applicable(line.characteristic).has_value());
    auto with_buoy = line.characteristic;
    with_buoy.segments[1].buoy = 1;
    EXPECT_EQ(sam_not_applicable(with_buoy).value_or(""),
              "the simplified dynamic model does not apply to a line with a buoy or clump weight "
              "(segment 2)");
    auto table = line.characteristic;
    table.source = line::CharacteristicSource::direct_table;
    ASSERT_TRUE(sam_not_applicable(table).has_value());
    EXPECT_NE(sam_not_applicable(table)->find("LINPTY 1"), std::string::npos);
    // The analysis gets a status with the reason, not a throw.
    const auto omega = test::frequency_grid(0.2, 2.0, 20);
    const auto s = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
    const auto r = sam_dynamic_tension(with_buoy, line.model, line.base, omega, s);
    EXPECT_EQ(r.status, SolveStatus::invalid_input);
    EXPECT_NE(r.message.find("buoy or clump weight"), std::string::npos);
}

TEST(Sam, ALineThatDoesNotSolveGivesTheSolversStatus) {
    const ExampleLine line;
    const auto omega = test::frequency_grid(0.2, 2.0, 20);
    const auto s = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
    line::CatenaryOptions bad;
    bad.closure_tolerance = -1.0;
    const auto r =
        sam_dynamic_tension(line.characteristic, line.model, line.base, omega, s, {}, bad);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.message.find("WF base position"), std::string::npos) << r.message;
}

TEST(Sam, NoMotionGivesNoTension) {
    const ExampleLine line;
    const auto omega = test::frequency_grid(0.2, 2.0, 20);
    const std::vector<double> s(omega.size(), 0.0);
    const auto r = sam_dynamic_tension(line.characteristic, line.model, line.base, omega, s);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.sigma_td, 0.0);
    EXPECT_EQ(r.coefficients.damping, 0.0);
    // k_qs is then the tangent stiffness t^T K t of the base solution.
    EXPECT_GT(r.coefficients.quasi_static_stiffness, 0.0);
}

TEST(Sam, RejectsBadSpectraAndGrids) {
    const ExampleLine line;
    const auto omega = test::frequency_grid(0.2, 2.0, 20);
    auto s = test::pm_motion_spectrum(omega, storm_sigma, storm_peak);
    const auto call = [&](const std::vector<double>& w, const std::vector<double>& v) {
        return [&, w, v] {
            (void)sam_dynamic_tension(line.characteristic, line.model, line.base, w, v);
        };
    };
    const std::vector<double> shorter(s.begin(), s.end() - 1);
    EXPECT_TRUE(test::throws_input_error(
        call(omega, shorter), "sam_dynamic_tension(tangential_motion_spectrum)", "19"));
    auto negative = s;
    negative[3] = -1e-9;
    EXPECT_TRUE(test::throws_input_error(
        call(omega, negative), "sam_dynamic_tension(tangential_motion_spectrum)", "S[3]"));
    auto unordered = omega;
    std::swap(unordered[4], unordered[5]);
    EXPECT_TRUE(
        test::throws_input_error(call(unordered, s), "sam_dynamic_tension(omega)", "omega[5]"));
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)sam_coefficients(line.characteristic, line.model, line.base, -1.0); },
        "sam_coefficients(sigma_xt)"));
    SamOptions options;
    options.added_mass_coefficient = -1.0;
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)sam_coefficients(line.characteristic, line.model, line.base, 1.0, options); },
        "SamOptions::added_mass_coefficient"));
    line::LineModel short_model = line.model;
    short_model.segments.pop_back();
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)sam_coefficients(line.characteristic, short_model, line.base, 1.0); },
        "sam(model)"));
}

} // namespace
} // namespace hawser::linedyn
