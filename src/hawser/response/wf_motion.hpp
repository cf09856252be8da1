#pragma once
// Wave-frequency (WF) vessel motion in the frequency domain (theory.md 2.5.3, manual eqs.
// 2.46-2.54; docs/theory/response.md "WF motion"):
//   S_r(w) = sum_k |H_r(w, b_k)|^2 S_k(w),   b_k = (going-to direction of component k) - heading
// for the directional components S_k of a sea state (wind sea sectors and swell), and for any
// response r that is a linear combination of the six motion transfer functions
//   H_r(w, b) = sum_j (a_j - w^2 c_j) H_j(w, b)
// (a motion component, the motion of a point, its projection on a horizontal direction, the WF
// specific force). Statistics of position, velocity and acceleration come from the moments
// m_n = int w^n S_r dw, n = 0, 2, ..., 8, by the trapezoid rule on a uniform grid.
//
// The transfer functions come from a vessel::MotionInterpolator (real and imaginary parts linear
// in frequency and direction, symmetry expanded, held outside the tabulated frequencies). The
// relative direction is loads::relative_direction(b_k, heading).
//
// Point motion (small rotations, vessel axes x1 bow, x2 starboard, x3 down, rotations right-handed
// about them): H_P = H_t + H_r x r with H_t = (H1, H2, H3), H_r = (H4, H5, H6) and r the point:
//   H_P1 = H1 + r3 H5 - r2 H6,  H_P2 = H2 + r1 H6 - r3 H4,  H_P3 = H3 + r2 H4 - r1 H5.
// E.g. pure roll at a point above the origin (r3 = -z < 0): sway = +z roll (a positive roll, the
// starboard side down, moves a point above the deck to starboard).

#include <array>
#include <complex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/env/spectrum.hpp"
#include "hawser/response/extremes.hpp"
#include "hawser/response/spectral_statistics.hpp"
#include "hawser/vessel/interpolation.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::response {

/// Defaults of the WF frequency grid (theory.md 2.5.3: 200 frequencies as MIMOSA, uniform,
/// trapezoid).
namespace wf_defaults {
inline constexpr int frequencies = 200; ///< grid points (MIMOSA's 200)
/// Most grid points a grid may have: 50 times MIMOSA's 200, far past where the trapezoid's moments
/// stop changing, while the grid's transfer functions (points x components x 6 complex numbers)
/// stay some ten megabytes for a spread sea [-].
inline constexpr int frequencies_limit = 10'000;
/// The grid covers where sum_k S_k exceeds this share of its largest value on the scan; the
/// flanks of wave spectra fall fast, so the energy cut off is far below this share [-].
inline constexpr double density_cutoff = 1e-6;
inline constexpr int scan_points = 1000; ///< points of the scan of the RAO range for that cut
/// Warn when more than this share of the sea's m0 lies outside the grid [-].
inline constexpr double outside_energy_warning = 0.01;
} // namespace wf_defaults

/// The WF frequency grid.
struct WfGridOptions {
    int frequencies = wf_defaults::frequencies; ///< in [2, wf_defaults::frequencies_limit]
    /// Explicit range [rad/s]; when absent, the range is the RAO table's [w_first, w_last]
    /// intersected with the range where the spectrum has energy (density_cutoff).
    std::optional<double> omega_min;
    std::optional<double> omega_max;
    double density_cutoff = wf_defaults::density_cutoff;                 ///< [-]
    int scan_points = wf_defaults::scan_points;                          ///< >= 2
    double outside_energy_warning = wf_defaults::outside_energy_warning; ///< [-]
};

struct WfOptions {
    WfGridOptions grid;
    StatisticalParameters statistics;
    env::QuadratureOptions quadrature; ///< for the analytic m0 of the components
};

/// The transfer functions and wave spectra of one sea state and heading on the WF grid: what
/// every response of that sea state needs. Building it costs the RAO interpolation
/// (frequencies x components x 6); each response after that a few multiplications per point.
struct WfSpectralData {
    std::vector<double> omega;                ///< the uniform grid [rad/s]
    double d_omega = 0.0;                     ///< its spacing [rad/s]
    std::vector<double> relative_directions;  ///< b_k per component, in (-pi, pi] [rad]
    std::vector<std::vector<double>> density; ///< S_k(omega_i), [k][i] [m^2 s/rad]
    /// H_j(omega_i, b_k), [k][i][j] [m/m, rad/m]
    std::vector<std::vector<std::array<std::complex<double>, vessel::dof>>> rao;
    double wave_m0 = 0.0;             ///< sum_k m0k, analytic (to infinity) [m^2]
    double grid_m0 = 0.0;             ///< trapezoid of sum_k S_k on the grid [m^2]
    double energy_outside_grid = 0.0; ///< max(0, 1 - grid_m0 / wave_m0) [-]
    std::vector<std::string> warnings;
};

/// The data for directional components `components` (global going-to directions) and vessel
/// heading `heading` [rad]. Throws InputError at the member of `grid` that is out of range
/// ("WfGridOptions::frequencies", ..., "WfGridOptions::omega_max" for an explicit range with
/// omega_max <= omega_min or only one end), at "wf_spectral_data(heading)" for a heading that is
/// not finite, or (without an explicit range) at "MotionTransferFunctions::frequencies" for an
/// RAO table with fewer than 2 frequencies.
[[nodiscard]] WfSpectralData wf_spectral_data(const vessel::MotionInterpolator& motion,
                                              std::span<const env::DirectionalComponent> components,
                                              double heading,
                                              const WfGridOptions& grid = {},
                                              const env::QuadratureOptions& quadrature = {});
/// The same for all wave components of a sea state (waves and swell).
[[nodiscard]] WfSpectralData wf_spectral_data(const vessel::MotionInterpolator& motion,
                                              const env::SeaState& sea_state,
                                              double heading,
                                              const WfGridOptions& grid = {},
                                              const env::QuadratureOptions& quadrature = {});

/// A WF response as a combination of the six motion transfer functions:
/// H_r(w) = sum_j (displacement_j - w^2 acceleration_j) H_j(w).
struct ResponseDefinition {
    Vec6 displacement = Vec6::Zero(); ///< a_j [response unit per m or per rad]
    Vec6 acceleration = Vec6::Zero(); ///< c_j, weights of the accelerations -w^2 H_j [s^2 ...]
};

/// Motion component `component` (0..5: surge, sway, heave, roll, pitch, yaw) at the origin.
/// Throws InputError at "component_response(component)" outside 0..5.
[[nodiscard]] ResponseDefinition component_response(int component);
/// Translation along vessel axis `axis` (0..2) of the vessel point `point` (vessel axes,
/// x1 bow, x2 starboard, x3 down) [m]: row `axis` of H_t + H_r x r. Throws InputError at
/// "point_response(axis)" outside 0..2.
[[nodiscard]] ResponseDefinition point_response(const Vec3& point, int axis);
/// Horizontal motion of `point` along the vessel-axis direction `direction` [rad] (from x1
/// towards x2): cos(direction) H_P1 + sin(direction) H_P2.
[[nodiscard]] ResponseDefinition projected_response(const Vec3& point, double direction);
/// WF part of the specific force at `point` along vessel axis `axis` (theory.md T.5):
/// s_x = a_x + g x5, s_y = a_y - g x4, s_z = a_z with a the acceleration of the point [m/s^2].
/// Throws InputError at "specific_force_response(axis)" outside 0..2.
[[nodiscard]] ResponseDefinition
specific_force_response(const Vec3& point, int axis, double gravity = constants::standard_gravity);

/// S_r(omega_i) on the grid of `data` [response unit^2 s/rad].
[[nodiscard]] std::vector<double> response_spectrum(const WfSpectralData& data,
                                                    const ResponseDefinition& response);

/// Statistics of a WF response: position, velocity (w^2 S) and acceleration (w^4 S).
struct WfResponseStatistics {
    SpectralMoments moments;
    SignalStatistics position;
    SignalStatistics velocity;
    SignalStatistics acceleration;
};

/// Statistics from the moments.
[[nodiscard]] WfResponseStatistics
response_statistics(const SpectralMoments& moments, const StatisticalParameters& parameters = {});
/// Statistics of one response of `data`.
[[nodiscard]] WfResponseStatistics
wf_response_statistics(const WfSpectralData& data,
                       const ResponseDefinition& response,
                       const StatisticalParameters& parameters = {});

/// What the grid was and how much of the sea it held.
struct WfGridSummary {
    double omega_min = 0.0;           ///< [rad/s]
    double omega_max = 0.0;           ///< [rad/s]
    double d_omega = 0.0;             ///< [rad/s]
    int frequencies = 0;              ///< [-]
    int components = 0;               ///< directional wave components [-]
    double energy_outside_grid = 0.0; ///< share of m0 not on the grid [-]
    std::vector<std::string> warnings;
};

/// WF motion of the six components at the vessel origin.
struct WfMotion {
    std::array<WfResponseStatistics, vessel::dof> components;
    WfGridSummary grid;
};
/// WF motion of the three translations of a point.
struct WfPointMotion {
    Vec3 point = Vec3::Zero(); ///< vessel axes [m]
    std::array<WfResponseStatistics, 3> translations;
};

/// WF statistics of the six motion components for sea state `sea_state` (waves + swell) at
/// vessel heading `heading` [rad].
[[nodiscard]] WfMotion wf_statistics(const vessel::MotionInterpolator& motion,
                                     const env::SeaState& sea_state,
                                     double heading,
                                     const WfOptions& options = {});
/// The same from precomputed data.
[[nodiscard]] WfMotion wf_statistics(const WfSpectralData& data,
                                     const StatisticalParameters& parameters = {});
/// Translations of each point of `points` (vessel axes) [m].
[[nodiscard]] std::vector<WfPointMotion>
wf_point_statistics(const WfSpectralData& data,
                    std::span<const Vec3> points,
                    const StatisticalParameters& parameters = {});
/// Horizontal motion of `point` along the vessel-axis direction `direction` [rad].
[[nodiscard]] WfResponseStatistics
wf_projected_statistics(const WfSpectralData& data,
                        const Vec3& point,
                        double direction,
                        const StatisticalParameters& parameters = {});

/// A summary of the grid of `data`.
[[nodiscard]] WfGridSummary grid_summary(const WfSpectralData& data);

} // namespace hawser::response
