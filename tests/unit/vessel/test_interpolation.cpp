// Symmetry expansion of direction-dependent vessel data and interpolation in frequency and
// direction (formats.md 3.5-3.7): the mirror sign vectors, images that fall on given directions,
// values exact at the nodes, linear in between, held outside the frequency range, periodic in
// direction across 2 pi -> 0.

#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "hawser/vessel/interpolation.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::vessel {
namespace {

using test::is_close;
using test::throws_input_error;
using cplx = std::complex<double>;

constexpr double pi = std::numbers::pi;

double deg(double degrees) {
    return degrees * pi / 180.0;
}

/// A made-up value of component c at direction index d and frequency index f, distinct for
/// every (d, c, f).
cplx sample(std::size_t d, int c, std::size_t f) {
    return {1.0 + 10.0 * static_cast<double>(d) + static_cast<double>(c) +
                0.1 * static_cast<double>(f),
            0.5 - static_cast<double>(c) + 0.01 * static_cast<double>(f)};
}

MotionTransferFunctions rao_on(std::vector<double> directions, Symmetry symmetry) {
    MotionTransferFunctions rao;
    rao.frequencies = {0.3, 0.6, 0.9};
    rao.directions = std::move(directions);
    rao.symmetry = symmetry;
    for (std::size_t d = 0; d < rao.directions.size(); ++d) {
        rao.values.emplace_back(dof);
        for (int c = 0; c < dof; ++c) {
            for (std::size_t f = 0; f < rao.frequencies.size(); ++f)
                rao.values[d][static_cast<std::size_t>(c)].push_back(sample(d, c, f));
        }
    }
    return rao;
}

TEST(SymmetryExpansion, SignVectorsOfTheSpec) {
    // formats.md 3.6: s = (+1, -1, +1, -1, +1, -1), f = (-1, +1, +1, +1, -1, -1).
    const std::array<int, dof> s = {1, -1, 1, -1, 1, -1};
    const std::array<int, dof> f = {-1, 1, 1, 1, -1, -1};
    for (int c = 0; c < dof; ++c) {
        const auto i = static_cast<std::size_t>(c);
        EXPECT_EQ(mirror_sign(Mirror::none, c), 1);
        EXPECT_EQ(mirror_sign(Mirror::port_starboard, c), s[i]);
        EXPECT_EQ(mirror_sign(Mirror::fore_aft, c), f[i]);
        EXPECT_EQ(mirror_sign(Mirror::both, c), s[i] * f[i]);
    }
    // Drift damping rows/columns surge, sway, yaw: s_i s_j.
    EXPECT_EQ(damping_mirror_sign(Mirror::port_starboard, 0, 0), 1);
    EXPECT_EQ(damping_mirror_sign(Mirror::port_starboard, 0, 1), -1); // B12
    EXPECT_EQ(damping_mirror_sign(Mirror::port_starboard, 0, 2), -1); // B16
    EXPECT_EQ(damping_mirror_sign(Mirror::port_starboard, 1, 2), 1);  // B26: (-1)(-1)
    EXPECT_EQ(damping_mirror_sign(Mirror::fore_aft, 0, 1), -1);       // f1 f2
    EXPECT_EQ(damping_mirror_sign(Mirror::fore_aft, 0, 2), 1);        // f1 f6
    EXPECT_EQ(damping_mirror_sign(Mirror::fore_aft, 1, 2), -1);       // f2 f6
    EXPECT_EQ(damping_mirror_sign(Mirror::both, 2, 2), 1);
}

TEST(SymmetryExpansion, PortStarboardHalfCircle) {
    // Going-to 0, 90, 180 deg: the half circle x2 >= 0 (MOSSI coming-from 180, 270, 0).
    const std::vector<double> given = {deg(0), deg(90), deg(180)};
    const auto circle = expand_directions(given, Symmetry::port_starboard);
    ASSERT_EQ(circle.size(), 4u); // 0 and 180 are their own images
    EXPECT_EQ(circle[0].direction, 0.0);
    EXPECT_EQ(circle[1].direction, deg(90));
    EXPECT_EQ(circle[2].direction, deg(180));
    EXPECT_TRUE(is_close(circle[3].direction, deg(270), 1e-15, 0.0));
    EXPECT_EQ(circle[3].source, 1u);
    EXPECT_EQ(circle[3].mirror, Mirror::port_starboard);
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(circle[static_cast<std::size_t>(i)].mirror, Mirror::none);
}

TEST(SymmetryExpansion, QuadrantGivesEightDirectionsFromThree) {
    const std::vector<double> given = {deg(0), deg(45), deg(90)};
    const auto circle = expand_directions(given, Symmetry::quadrant);
    ASSERT_EQ(circle.size(), 8u);
    for (std::size_t i = 0; i < circle.size(); ++i)
        EXPECT_TRUE(is_close(circle[i].direction, deg(45.0 * static_cast<double>(i)), 0, 1e-14));
    EXPECT_EQ(circle[1].mirror, Mirror::none);           // 45
    EXPECT_EQ(circle[3].mirror, Mirror::fore_aft);       // 135 = 180 - 45
    EXPECT_EQ(circle[4].source, 0u);                     // 180 = image of 0
    EXPECT_EQ(circle[5].mirror, Mirror::both);           // 225 = 180 + 45
    EXPECT_EQ(circle[7].mirror, Mirror::port_starboard); // 315 = -45
    // The other quadrant form [90, 180] expands to the same circle.
    const std::vector<double> other = {deg(90), deg(135), deg(180)};
    EXPECT_EQ(expand_directions(other, Symmetry::quadrant).size(), 8u);
}

TEST(SymmetryExpansion, NoSymmetrySortsAndNormalises) {
    const std::vector<double> given = {deg(200), deg(-30), deg(370)};
    const auto circle = expand_directions(given, Symmetry::none);
    ASSERT_EQ(circle.size(), 3u);
    EXPECT_TRUE(is_close(circle[0].direction, deg(10), 0, 1e-14));
    EXPECT_EQ(circle[0].source, 2u);
    EXPECT_TRUE(is_close(circle[1].direction, deg(200), 0, 1e-14));
    EXPECT_TRUE(is_close(circle[2].direction, deg(330), 0, 1e-14));
}

TEST(SymmetryExpansion, RaoReproducesGivenDataAndMirrorsWithSigns) {
    const auto rao = rao_on({deg(0), deg(60), deg(120), deg(180)}, Symmetry::port_starboard);
    const auto full = expand(rao);
    EXPECT_EQ(full.symmetry, Symmetry::none);
    ASSERT_EQ(full.directions.size(), 6u); // 0 60 120 180 240 300
    EXPECT_EQ(full.frequencies, rao.frequencies);
    // Given directions: identical values.
    for (std::size_t d = 0; d < 4; ++d) {
        EXPECT_EQ(full.directions[d], rao.directions[d]);
        EXPECT_EQ(full.values[d], rao.values[d]);
    }
    // 240 = image of 120, 300 = image of 60: H_c(360 - a) = s_c H_c(a).
    const std::array<int, dof> s = {1, -1, 1, -1, 1, -1};
    for (int c = 0; c < dof; ++c) {
        const auto i = static_cast<std::size_t>(c);
        for (std::size_t f = 0; f < 3; ++f) {
            EXPECT_EQ(full.values[4][i][f], static_cast<double>(s[i]) * rao.values[2][i][f]);
            EXPECT_EQ(full.values[5][i][f], static_cast<double>(s[i]) * rao.values[1][i][f]);
        }
    }
}

TEST(SymmetryExpansion, QuadrantRaoUsesBothSignVectors) {
    const auto rao = rao_on({deg(0), deg(30), deg(90)}, Symmetry::quadrant);
    const auto full = expand(rao);
    // 0 30 90 150 180 210 270 330.
    ASSERT_EQ(full.directions.size(), 8u);
    const std::array<int, dof> s = {1, -1, 1, -1, 1, -1};
    const std::array<int, dof> f = {-1, 1, 1, 1, -1, -1};
    for (std::size_t c = 0; c < 6; ++c) {
        const auto h30 = rao.values[1][c][1];
        EXPECT_EQ(full.values[3][c][1], static_cast<double>(f[c]) * h30);                 // 150
        EXPECT_EQ(full.values[5][c][1], static_cast<double>(s[c] * f[c]) * h30);          // 210
        EXPECT_EQ(full.values[7][c][1], static_cast<double>(s[c]) * h30);                 // 330
        EXPECT_EQ(full.values[4][c][1], static_cast<double>(f[c]) * rao.values[0][c][1]); // 180
    }
}

TEST(SymmetryExpansion, DriftDampingMirrorsWithProductSigns) {
    DriftCoefficients drift;
    drift.frequencies = {0.5};
    drift.directions = {deg(0), deg(45), deg(90)};
    drift.symmetry = Symmetry::port_starboard;
    Mat3 b;
    b << 11, 12, 16, 21, 22, 26, 61, 62, 66;
    for (std::size_t d = 0; d < 3; ++d) {
        Vec6 v;
        v << 1, 2, 3, 4, 5, 6;
        drift.values.push_back({v * static_cast<double>(d + 1)});
        drift.damping.push_back({b * static_cast<double>(d + 1)});
    }
    const auto full = expand(drift);
    ASSERT_EQ(full.directions.size(), 5u);    // 0 45 90 270 315
    const Mat3 mirrored = full.damping[4][0]; // 315 = image of 45
    Mat3 expected;
    expected << 11, -12, -16, -21, 22, 26, -61, 62, 66;
    EXPECT_EQ(mirrored, expected * 2.0);
    Vec6 expected_c;
    expected_c << 1, -2, 3, -4, 5, -6;
    EXPECT_EQ(full.values[4][0], expected_c * 2.0);
    EXPECT_EQ(full.values[3][0], expected_c * 3.0); // 270 = image of 90
}

TEST(SymmetryExpansion, RejectsInconsistentTables) {
    auto rao = rao_on({0.0, 1.0}, Symmetry::none);
    rao.values.pop_back();
    EXPECT_TRUE(throws_input_error([&] { (void)expand(rao); },
                                   "MotionTransferFunctions::values",
                                   "2 directions but values for 1"));
    auto short_component = rao_on({0.0, 1.0}, Symmetry::none);
    short_component.values[1][3].pop_back();
    EXPECT_TRUE(throws_input_error([&] { (void)expand(short_component); },
                                   "MotionTransferFunctions::values"));
    DirectionalCoefficients c;
    EXPECT_TRUE(throws_input_error([&] { (void)expand(c); },
                                   "DirectionalCoefficients::directions")); // empty
    DriftCoefficients drift;
    drift.frequencies = {0.5};
    drift.directions = {0.0};
    drift.values = {{Vec6::Zero()}};
    drift.damping = {{}};
    EXPECT_TRUE(throws_input_error(
        [&] { (void)expand(drift); }, "DriftCoefficients::damping", "drift damping"));
}

TEST(Brackets, FrequencyHeldOutsideAndLinearInside) {
    const std::vector<double> grid = {0.2, 0.4, 1.0};
    const auto below = frequency_bracket(grid, 0.05);
    EXPECT_EQ(below.lower, 0u);
    EXPECT_EQ(below.weight, 0.0);
    const auto above = frequency_bracket(grid, 3.0);
    EXPECT_EQ(above.lower, 2u);
    EXPECT_EQ(above.weight, 0.0);
    const auto node = frequency_bracket(grid, 0.4);
    EXPECT_EQ(node.lower, 1u);
    EXPECT_EQ(node.weight, 0.0);
    const auto inside = frequency_bracket(grid, 0.7);
    EXPECT_EQ(inside.lower, 1u);
    EXPECT_EQ(inside.upper, 2u);
    EXPECT_TRUE(is_close(inside.weight, 0.5, 1e-15, 0.0));
}

TEST(Brackets, DirectionIsPeriodic) {
    const std::vector<double> d = {deg(30), deg(120), deg(270)};
    const auto across = direction_bracket(d, deg(330)); // between 270 and 30 + 360
    EXPECT_EQ(across.lower, 2u);
    EXPECT_EQ(across.upper, 0u);
    EXPECT_TRUE(is_close(across.weight, 0.5, 1e-14, 0.0));
    const auto before_first = direction_bracket(d, deg(0)); // 90 deg after 270
    EXPECT_EQ(before_first.lower, 2u);
    EXPECT_TRUE(is_close(before_first.weight, 0.75, 1e-14, 0.0));
    const auto negative = direction_bracket(d, deg(-270)); // = 90
    EXPECT_EQ(negative.lower, 0u);
    EXPECT_TRUE(is_close(negative.weight, 2.0 / 3.0, 1e-14, 0.0));
    EXPECT_EQ(direction_bracket(std::vector<double>{1.0}, 4.0).weight, 0.0);
}

TEST(MotionInterpolator, ExactAtNodesLinearBetween) {
    const auto rao = rao_on({deg(0), deg(90), deg(180), deg(270)}, Symmetry::none);
    const MotionInterpolator h(rao);
    for (std::size_t d = 0; d < 4; ++d) {
        for (int c = 0; c < dof; ++c) {
            for (std::size_t f = 0; f < 3; ++f) {
                EXPECT_EQ(h.value(c, rao.frequencies[f], rao.directions[d]),
                          rao.values[d][static_cast<std::size_t>(c)][f]);
            }
        }
    }
    // Midway in frequency and direction: the mean of the four corners (bilinear).
    const cplx mid = h.value(2, 0.45, deg(45));
    const cplx expected =
        0.25 * (sample(0, 2, 0) + sample(0, 2, 1) + sample(1, 2, 0) + sample(1, 2, 1));
    EXPECT_TRUE(is_close(mid.real(), expected.real(), 1e-14, 0.0));
    EXPECT_TRUE(is_close(mid.imag(), expected.imag(), 1e-14, 0.0));
    // Across 2 pi: 315 deg is midway between 270 (index 3) and 360 = 0 (index 0).
    const cplx wrap = h.value(4, 0.3, deg(315));
    const cplx expected_wrap = 0.5 * (sample(3, 4, 0) + sample(0, 4, 0));
    EXPECT_TRUE(is_close(wrap.real(), expected_wrap.real(), 1e-14, 0.0));
    // Held outside the frequency range.
    EXPECT_EQ(h.value(1, 0.01, deg(90)), sample(1, 1, 0));
    EXPECT_EQ(h.value(1, 5.0, deg(90)), sample(1, 1, 2));
    EXPECT_EQ(h.values(0.6, deg(180))[5], sample(2, 5, 1));
    EXPECT_THROW((void)h.value(6, 0.5, 0.0), InternalError); // only a bug asks for component 6
}

TEST(MotionInterpolator, MirroredHalfCircle) {
    const auto rao = rao_on({deg(0), deg(90), deg(180)}, Symmetry::port_starboard);
    const MotionInterpolator h(rao);
    // At the image 270 of 90: sway and yaw change sign, heave does not.
    EXPECT_EQ(h.value(1, 0.6, deg(270)), -sample(1, 1, 1));
    EXPECT_EQ(h.value(2, 0.6, deg(270)), sample(1, 2, 1));
    // At 225, midway between 180 and 270 (image of 90).
    const cplx v = h.value(3, 0.6, deg(225));
    const cplx expected = 0.5 * (sample(2, 3, 1) - sample(1, 3, 1));
    EXPECT_TRUE(is_close(v.real(), expected.real(), 1e-14, 0.0));
    EXPECT_TRUE(is_close(v.imag(), expected.imag(), 1e-14, 0.0));
    EXPECT_EQ(h.table().directions.size(), 4u);
}

TEST(MotionInterpolator, RejectsBadFrequencies) {
    auto rao = rao_on({0.0}, Symmetry::none);
    rao.frequencies = {0.3, 0.3, 0.9};
    EXPECT_TRUE(throws_input_error([&] { MotionInterpolator{rao}; },
                                   "MotionTransferFunctions::frequencies",
                                   "found 0.3 after 0.3 rad/s"));
    auto empty = rao_on({}, Symmetry::none);
    EXPECT_TRUE(throws_input_error([&] { MotionInterpolator{empty}; },
                                   "MotionTransferFunctions::directions"));
}

TEST(DriftInterpolator, LinearInBothHeldOutsideAndDamping) {
    DriftCoefficients drift;
    drift.frequencies = {0.4, 0.8};
    drift.directions = {deg(0), deg(90), deg(180)};
    drift.symmetry = Symmetry::port_starboard;
    for (std::size_t d = 0; d < 3; ++d) {
        std::vector<Vec6> row;
        std::vector<Mat3> damping;
        for (std::size_t f = 0; f < 2; ++f) {
            Vec6 v = Vec6::Zero();
            v(0) = 100.0 * static_cast<double>(d) + 10.0 * static_cast<double>(f) + 1.0;
            v(1) = 7.0 * static_cast<double>(d + 1);
            v(5) = -3.0 * static_cast<double>(f + 1);
            row.push_back(v);
            damping.push_back(Mat3::Identity() * (static_cast<double>(d + f) + 1.0));
        }
        drift.values.push_back(row);
        drift.damping.push_back(damping);
    }
    const DriftInterpolator c(drift);
    EXPECT_TRUE(c.has_damping());
    EXPECT_EQ(c.coefficients(0.4, deg(90)), drift.values[1][0]);
    EXPECT_EQ(c.coefficients(0.1, deg(90)), drift.values[1][0]); // held below
    EXPECT_EQ(c.coefficients(2.0, deg(90)), drift.values[1][1]); // held above
    EXPECT_TRUE(is_close(c.coefficients(0.6, deg(45))(0), 0.25 * (1 + 11 + 101 + 111), 1e-14, 0));
    // Image 270 of 90: sway and yaw change sign.
    EXPECT_EQ(c.coefficients(0.8, deg(270))(1), -drift.values[1][1](1));
    EXPECT_EQ(c.coefficients(0.8, deg(270))(5), -drift.values[1][1](5));
    EXPECT_EQ(c.damping(0.8, deg(180)), drift.damping[2][1]);
    EXPECT_TRUE(is_close(c.damping(0.6, deg(135))(2, 2), 0.25 * (2 + 3 + 3 + 4), 1e-14, 0));
    drift.damping.clear();
    const DriftInterpolator no_damping(drift);
    EXPECT_FALSE(no_damping.has_damping());
    EXPECT_EQ(no_damping.damping(0.5, 0.0), Mat3::Zero());
}

TEST(DirectionalInterpolator, PeriodicLinearWithSymmetry) {
    DirectionalCoefficients cq;
    cq.directions = {deg(0), deg(90), deg(180)};
    cq.symmetry = Symmetry::port_starboard;
    for (const double sway : {0.0, 2.0e5, 0.0}) {
        Vec6 v = Vec6::Zero();
        v(1) = sway;
        v(0) = 1.0e5 - sway / 2;
        cq.values.push_back(v);
    }
    const DirectionalInterpolator c(cq);
    EXPECT_EQ(c.value(deg(90)), cq.values[1]);
    EXPECT_EQ(c.value(deg(270))(1), -2.0e5); // mirrored
    EXPECT_EQ(c.value(deg(270))(0), 0.0);
    EXPECT_TRUE(is_close(c.value(deg(45))(1), 1.0e5, 1e-14, 0.0));
    EXPECT_TRUE(is_close(c.value(deg(315))(1), -1.0e5, 1e-14, 0.0));
    EXPECT_TRUE(is_close(c.value(deg(-45))(1), -1.0e5, 1e-14, 0.0));
    EXPECT_TRUE(throws_input_error([] { DirectionalInterpolator{DirectionalCoefficients{}}; },
                                   "DirectionalCoefficients::directions"));
}

} // namespace
} // namespace hawser::vessel
