#pragma once
// Wave-drift forces on the vessel (theory.md 2.3.1, 2.3.2, 2.3.6; docs/theory/loads.md "Wave
// drift"):
//   mean        F_i = sum_k 2 int C_i(w, b_k) S_k(w) dw                                 (2.20-21)
//   slow drift  S_ij(mu) = sum_k a_k 8 int C_i(w + mu/2, b_k) C_j(w + mu/2, b_k)
//                                          S_k(w) S_k(w + mu) dw,  a_k = m0 / m0k        (2.22-25)
//   wave-current interaction: C <- C + B u_rel (2.33), drift damping b_ij (2.34-36),
//   constant interaction coefficients (2.37-38 with the sign rule T.2), Aranha's estimate of B
//   (2.39-41).
// b_k is the component's going-to direction relative to the vessel (global direction minus the
// heading x6). C and B come from a vessel::DriftInterpolator: linear in frequency, held at the
// end values outside the table (as the interpolator does, manual B3), periodic-linear in
// direction.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/env/spectrum.hpp"
#include "hawser/vessel/interpolation.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::loads {

/// Defaults of the slowly varying drift force spectra (theory.md 2.3.2, project choice).
namespace slow_drift_defaults {
inline constexpr double mu_max = 0.6;    ///< upper end of the difference-frequency grid [rad/s]
inline constexpr double mu_step = 0.005; ///< spacing of the difference-frequency grid [rad/s]
/// The grid reaches at least this multiple of the half-power width of S [-].
inline constexpr double half_power_width_factor = 2.0;
inline constexpr int frequency_points = 400; ///< least trapezoid points of the wave grid (>= 200)
/// The table of S_k at shifted arguments has this many nodes per wave-grid step (cubic between
/// them) [-].
inline constexpr int table_refinement = 4;
/// The wave grid covers, for each component, where S_k exceeds this share of its peak above
/// the peak frequency [-] ...
inline constexpr double density_cutoff = 1e-3;
/// ... and this share below it: there S_k(w) multiplies S_k(w + mu) near the peak, whereas
/// above it both factors are small; the low flank falls super-exponentially, so this costs
/// little range [-].
inline constexpr double low_density_cutoff = 1e-8;
inline constexpr int scan_points = 2000; ///< points of the scan that finds those ranges
/// The scan reaches this multiple of the highest peak frequency of a peaked part [-] ...
inline constexpr double scan_peak_multiple = 10.0;
/// ... and this many half-widths above the peak of a Gaussian (swell) part [-].
inline constexpr double scan_gaussian_widths = 8.0;
} // namespace slow_drift_defaults

/// Stopping rule of the frequency quadratures of the mean drift.
struct DriftQuadratureOptions {
    /// Adaptive Gauss-Kronrod on each interval of the drift table stops when its error estimate
    /// is below this times the L1 norm of the integrand [-].
    double relative_tolerance = 1e-10;
    unsigned max_depth = 12; ///< largest number of interval bisections
};

/// Spectral weights of the wave components on the drift table's frequencies: for any table T
/// linear between the frequencies and held outside them, int_0^inf T(w) S_k(w) dw =
/// sum_j weights[k][j] T_j. They depend on the sea state only, so an equilibrium iteration over
/// the heading computes them once.
struct DriftSpectralWeights {
    std::vector<double> frequencies;          ///< the drift table's frequencies [rad/s]
    std::vector<double> directions;           ///< global going-to direction of each component [rad]
    std::vector<std::vector<double>> weights; ///< [component][frequency] [m^2]
    std::vector<double> m0;                   ///< m0k of each component [m^2]
    double energy_outside_table = 0.0;        ///< share of sum m0k outside [w_1, w_n] [-]
};

/// The weights (hat-function integrals of S_k, adaptive Gauss-Kronrod per table interval; the
/// part above the last frequency as m0k minus the rest, so that sum_j weights[k][j] = m0k).
/// Throws InputError at "drift_spectral_weights(frequencies)" for no frequencies or frequencies
/// that do not increase.
[[nodiscard]] DriftSpectralWeights
drift_spectral_weights(std::span<const env::DirectionalComponent> components,
                       std::span<const double> frequencies,
                       const DriftQuadratureOptions& options = {});

/// Constant interaction coefficients (2.37, 2.38) [s/m].
struct ConstantInteraction {
    double C_x = 0.0; ///< surge [s/m]
    double C_y = 0.0; ///< sway [s/m]
};

/// How current modifies the wave drift (theory.md 2.3.6). Both may apply; the constant
/// coefficients come on top of the drift damping coefficients (manual 2.3.6.3.1).
struct WaveCurrentInteraction {
    /// C <- C + B u_rel with the interpolator's B (2.33-2.36): the vessel data's, or
    /// aranha_drift_damping()'s estimate.
    bool drift_damping = false;
    std::optional<ConstantInteraction> constant; ///< absent = not used
};

/// The factor of (T.2): F(u) = F(0) (1 + C u sgn F(0)); 1 when F(0) = 0 [-]. A positive C
/// increases |F| when F(0) and the current have equal signs (manual's sign rule).
[[nodiscard]] double
constant_interaction_factor(double zero_current_force, double coefficient, double current);
/// The wave-drift damping of (2.38): |F(0)| C [N s/m].
[[nodiscard]] double constant_interaction_damping(double zero_current_force, double coefficient);

struct MeanDriftOptions {
    WaveCurrentInteraction interaction;
    /// Warn when more than this share of the wave energy lies outside the drift table's
    /// frequency range (where C is held at its end values) [-].
    double outside_energy_warning = 0.01;
};

/// Mean wave-drift force in vessel axes, its derivatives and the wave-drift damping.
struct MeanWaveDrift {
    /// (2.21) with the interaction: C + B u_rel, u_rel = (u_c1 - v1, u_c2 - v2, -v6), and the
    /// constant coefficients F0 + |F0| C (u_c - v) in surge and sway [N, N m]
    Vec6 force = Vec6::Zero();
    Vec6 zero_current_force = Vec6::Zero(); ///< F(0): (2.21) without interaction [N, N m]
    Mat6 d_pose = Mat6::Zero();     ///< d force / d pose; only the heading column is non-zero
    Mat6 d_velocity = Mat6::Zero(); ///< d force / d velocity = -damping
    /// C_WDD of (2.34)-(2.36) (columns surge, sway, yaw) plus |F(0)| C of (2.38) on the surge and
    /// sway diagonal [N s/m, N s, N m s/m, N m s]
    Mat6 damping = Mat6::Zero();
    double energy_outside_table = 0.0; ///< as DriftSpectralWeights [-]
    std::vector<std::string> warnings;
};

/// The mean drift force for the vessel current `current` (north, east) [m/s] at pose `pose`
/// (only the heading matters) moving with `velocity` (vessel axes; the drift damping force
/// -damping * v; MIMOSA's mean force is the one at v = 0). Weights computed on other
/// frequencies than the interpolator's are a bug of the caller (InternalError).
[[nodiscard]] MeanWaveDrift mean_wave_drift(const DriftSpectralWeights& weights,
                                            const vessel::DriftInterpolator& drift,
                                            const Vec2& current,
                                            const Vec6& pose,
                                            const Vec6& velocity,
                                            const MeanDriftOptions& options = {});
/// The same, computing the weights.
[[nodiscard]] MeanWaveDrift mean_wave_drift(std::span<const env::DirectionalComponent> components,
                                            const vessel::DriftInterpolator& drift,
                                            const Vec2& current,
                                            const Vec6& pose,
                                            const Vec6& velocity,
                                            const MeanDriftOptions& options = {},
                                            const DriftQuadratureOptions& quadrature = {});

struct SlowDriftOptions {
    WaveCurrentInteraction interaction;
    /// Difference frequencies to evaluate at; empty = the grid l * mu_step, l = 0..L, up to at
    /// least max(mu_max, half_power_width_factor * half-power width of S) [rad/s].
    std::vector<double> mu;
    double mu_step = slow_drift_defaults::mu_step;                                 ///< [rad/s]
    double mu_max = slow_drift_defaults::mu_max;                                   ///< [rad/s]
    double half_power_width_factor = slow_drift_defaults::half_power_width_factor; ///< [-]
    /// Least number of wave-grid points, >= 2. On the default mu grid the spacing is made
    /// mu_step / m (m a whole number), so that w_i + mu_l and w_i + mu_l / 2 fall on nodes.
    int frequency_points = slow_drift_defaults::frequency_points;
    int table_refinement = slow_drift_defaults::table_refinement;            ///< even, >= 2
    double density_cutoff = slow_drift_defaults::density_cutoff;             ///< [-]
    double low_density_cutoff = slow_drift_defaults::low_density_cutoff;     ///< [-]
    int scan_points = slow_drift_defaults::scan_points;                      ///< >= 2
    double scan_peak_multiple = slow_drift_defaults::scan_peak_multiple;     ///< [-]
    double scan_gaussian_widths = slow_drift_defaults::scan_gaussian_widths; ///< [-]
    DriftQuadratureOptions quadrature; ///< for F(0) of the constant interaction coefficients
};

/// Auto and cross spectra of the slowly varying wave-drift force.
struct SlowDriftSpectra {
    std::vector<double> mu;    ///< difference frequencies [rad/s]
    std::vector<Mat6> density; ///< S_ij(mu[l]), real and symmetric [N^2 s/rad, N^2 m s/rad, ...]
    std::vector<double> direction_factors; ///< a_k = m0 / m0k per component (2.24) [-]
    /// Factors f_i of the constant interaction coefficients: S_ij is multiplied by f_i f_j
    /// (f_surge = 1 + C_x u_c1 sgn F_1(0), f_sway likewise, 1 elsewhere) [-]
    Vec6 interaction_factors = Vec6::Ones();
    double omega_min = 0.0;        ///< first point of the wave grid [rad/s]
    double omega_max = 0.0;        ///< last point of the wave grid [rad/s]
    double d_omega = 0.0;          ///< its spacing [rad/s]
    double half_power_width = 0.0; ///< of sum_k S_k: where it exceeds half its peak [rad/s]
    std::vector<std::string> warnings;
};

/// The slowly varying drift force spectra (2.23) by Newman's approximation with the
/// version-6.3 factor a_k, for the vessel current `current` (north, east) at pose `pose`
/// (vessel velocity zero in the interaction). Inner integral: trapezoid on a uniform wave grid
/// (its spacing and range), written in the midpoint w + mu/2 where C is taken, so that one
/// matrix product over the grid gives every mu; S_k at w and w + mu cubic between the nodes of a
/// table table_refinement times finer than the grid (nodes on the default mu grid, where the sum
/// is the trapezoid rule on the wave grid itself). Throws InputError at the member
/// ("SlowDriftOptions::mu_step", ...) for invalid options.
[[nodiscard]] SlowDriftSpectra
slow_drift_spectra(std::span<const env::DirectionalComponent> components,
                   const vessel::DriftInterpolator& drift,
                   const Vec2& current,
                   const Vec6& pose,
                   const SlowDriftOptions& options = {});

/// Aranha's drift damping (2.39)-(2.41) at one frequency and direction from C and its partial
/// derivatives (rows and columns surge, sway, yaw):
///   B_i1 = (w/g) [w cos b dC_i/dw - 2 sin b dC_i/db + 4 cos b C_i]
///   B_i2 = (w/g) [w sin b dC_i/dw + 2 cos b dC_i/db + 4 sin b C_i]
///   B_16 = B_26 = 0, B_66 = (L^2/12) B_22
/// [N s/m^3, N s/m^2, N s/m].
[[nodiscard]] Mat3 aranha_damping(const Vec6& C,
                                  const Vec6& dC_domega,
                                  const Vec6& dC_dbeta,
                                  double omega,
                                  double beta,
                                  double ship_length,
                                  double gravity = constants::standard_gravity);

/// The drift table expanded to the full circle with B estimated by Aranha at every node (any B
/// given is replaced). Derivatives by central differences over the neighbouring nodes
/// (three-point, second order on an uneven grid; periodic in direction; one-sided at the
/// lowest and highest frequency; zero along an axis with one node). Throws InputError at
/// "aranha_drift_damping(ship_length)" or "(gravity)" for ship_length <= 0 or gravity <= 0, and
/// as vessel::expand for an inconsistent table ("DriftCoefficients::frequencies", ...).
[[nodiscard]] vessel::DriftCoefficients
aranha_drift_damping(const vessel::DriftCoefficients& drift,
                     double ship_length,
                     double gravity = constants::standard_gravity);

} // namespace hawser::loads
