// SAM under a harmonic top motion (linedyn/sam_harmonic.hpp): the drag's harmonic
// linearisation at the fixed point, and its limits.

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/linedyn/sam_harmonic.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"
#include "support/sam_line.hpp"

namespace hawser::linedyn {
namespace {

TEST(SamHarmonic, DampingIsTheHarmonicLinearisationAtTheMotionItGives) {
    const auto c = test::example_sam_characteristic();
    const auto model = line::make_line_model(c, {});
    const auto base = test::ends_at_tension(model, 1.25e6);
    const auto k = sam_coefficients(c, model, base, 1.0);
    ASSERT_TRUE(k.ok()) << k.message;
    for (const double omega : {0.3, 0.6, 1.2}) {
        const double x = 1.5;
        const auto r = sam_harmonic_tension(k.coefficients, omega, x);
        ASSERT_TRUE(r.ok()) << r.message;
        // c* = 8/(3 pi) c_Q omega |u| at the bisection's 1e-12.
        EXPECT_TRUE(test::is_close(r.damping,
                                   8.0 / (3.0 * std::numbers::pi) * k.coefficients.drag * omega *
                                       std::abs(r.motion),
                                   1e-10,
                                   0.0));
        // T_D is (2.82) with that damping, times the amplitude: the same formula, rounding.
        SamCoefficients with = k.coefficients;
        with.damping = r.damping;
        EXPECT_TRUE(test::is_close(
            std::abs(r.tension), std::abs(sam_tension_transfer(with, omega)) * x, 1e-12, 0.0));
    }
    // No motion, no tension.
    EXPECT_EQ(std::abs(sam_harmonic_tension(k.coefficients, 0.6, 0.0).tension), 0.0);
    EXPECT_TRUE(
        test::throws_input_error([&] { (void)sam_harmonic_tension(k.coefficients, 0.0, 1.0); },
                                 "sam_harmonic_tension(omega)"));
}

TEST(SamHarmonic, NoMotionAtResonanceIsAConvergedZero) {
    // Z0 = kG + kE - omega^2 m* = 0 exactly (omega^2 = 4, m* = 2 kg, kG + kE = 8 N/m, all
    // exact in binary), the drag present, the top still: the solve must not divide 0 by 0.
    SamCoefficients k;
    k.mass = 2.0;
    k.drag = 10.0;
    k.geometric_stiffness = 3.0;
    k.elastic_stiffness = 5.0;
    const auto r = sam_harmonic_tension(k, 2.0, 0.0);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.tension, std::complex<double>(0.0, 0.0));
    EXPECT_EQ(r.motion, std::complex<double>(0.0, 0.0));
    EXPECT_EQ(r.damping, 0.0);
    // Without drag too (beta = 0): the same.
    k.drag = 0.0;
    const auto undamped = sam_harmonic_tension(k, 2.0, 0.0);
    ASSERT_TRUE(undamped.ok()) << undamped.message;
    EXPECT_EQ(undamped.tension, std::complex<double>(0.0, 0.0));
    // A drive at that resonance with drag is still solved (the drag bounds |u|).
    k.drag = 10.0;
    const auto driven = sam_harmonic_tension(k, 2.0, 1.0);
    ASSERT_TRUE(driven.ok()) << driven.message;
    EXPECT_TRUE(std::isfinite(std::abs(driven.tension)));
}

} // namespace
} // namespace hawser::linedyn
