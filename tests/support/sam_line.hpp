#pragma once
// A line of the shipped example (examples/semi-400m/mooring.mim, line characteristic 1: chain
// 700 m, wire 950 m, chain 150 m in 400 m of water) and a fairlead motion spectrum, for the
// tests of the SAM line dynamics.

#include <cmath>
#include <cstddef>
#include <vector>

#include "hawser/line/catenary.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::test {

inline line::Segment sam_segment(double length,
                                 double diameter,
                                 double modulus,
                                 double factor,
                                 double w,
                                 double watfac,
                                 double cdn,
                                 double cdl) {
    line::Segment s;
    s.elements = 10;
    s.length = length;
    s.breaking_strength = 8.0e6;
    s.diameter = diameter;
    s.modulus = modulus;
    s.elasticity_factor = factor;
    s.w = w;
    s.weight_ratio = watfac;
    s.drag_normal = cdn;
    s.drag_longitudinal = cdl;
    return s;
}

/// The example's chain-wire-chain make-up (file units converted: kN/m^2 -> Pa, kN/m -> N/m).
inline line::LineCharacteristic example_sam_characteristic() {
    line::LineCharacteristic c;
    c.number = 1;
    c.fairlead_z = 20.0;
    c.anchor_z = 400.0;
    c.friction = 1.0;
    c.segments = {sam_segment(700.0, 0.092, 5.437e10, 2.0, 1437.5, 0.87, 2.4, 0.37),
                  sam_segment(950.0, 0.100, 5.144e10, 1.0, 317.0, 0.81, 1.2, 0.01),
                  sam_segment(150.0, 0.092, 5.437e10, 2.0, 1437.5, 0.87, 2.4, 0.37)};
    return c;
}

/// Ends of `model` with the fairlead 20 m and the anchor 400 m deep at fairlead tension
/// `tension` [N] (the example's pretension is 1250 kN).
inline line::LineEnds ends_at_tension(const line::LineModel& model, double tension) {
    const auto s = line::solve_line_tension(model, tension, 20.0, 400.0);
    return {s.horizontal_distance, 20.0, 400.0};
}

/// Frequencies omega_i = first + i (last - first) / (n - 1) [rad/s].
inline std::vector<double> frequency_grid(double first, double last, std::size_t n) {
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i)
        w[i] = first + (last - first) * static_cast<double>(i) / static_cast<double>(n - 1);
    return w;
}

/// A Pierson-Moskowitz-shaped motion spectrum with standard deviation sigma [m] and peak
/// frequency wp [rad/s]: (5/16) Hs^2 wp^4 / w^5 exp(-5/4 (wp/w)^4) with Hs = 4 sigma
/// [m^2 s/rad] (its integral over (0, inf) is sigma^2).
inline double pm_motion_density(double sigma, double wp, double w) {
    if (w <= 0.0) return 0.0;
    const double r = wp / w;
    return 5.0 * sigma * sigma * std::pow(r, 4) / w * std::exp(-1.25 * std::pow(r, 4));
}

inline std::vector<double>
pm_motion_spectrum(const std::vector<double>& omega, double sigma, double wp) {
    std::vector<double> s;
    s.reserve(omega.size());
    for (const double w : omega)
        s.push_back(pm_motion_density(sigma, wp, w));
    return s;
}

} // namespace hawser::test
