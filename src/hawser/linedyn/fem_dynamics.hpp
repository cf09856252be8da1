#pragma once
// The finite-element dynamic model of a mooring line in the frequency domain (manual 2.6.3.2,
// eq. 2.92; theory.md 2.6.3.2; docs/theory/fem-dynamics.md). The bar model of line/fem_statics
// is linearised about its static shape:
//   M dr'' + C dr' + K dr = K0 r_WF + F                                               (2.92)
// over the 3(n - 1) free node displacements: M lumped (the line's mass, its normal added mass and
// the buoys' masses), K the converged static tangent (elastic + geometric stiffness of the bars,
// the buoys' force slopes, the seabed's support), C the drag linearised on the relative velocity
// of each node (current, long-crested wave particle velocity, line motion): stochastic
// linearisation for a spectrum, harmonic linearisation for one amplitude, iterated to a fixed
// point. The fairlead moves as prescribed in three components (K0 r_WF), the anchor is fixed.
// Each frequency is one block-tridiagonal complex solve (3 x 3 blocks, O(n)). Tensions are the
// bars' axial forces: dT = (dT/dl) t . (dr_(e+1) - dr_e).
//
// Axes: those of line/fem_statics (anchor at the origin, x horizontal towards the fairlead, y to
// its left, z up). Motion components: inline (horizontal, from the anchor towards the
// fairlead), transverse (horizontal, normal to it, to the left), vertical (up). SI throughout.

#include <array>
#include <complex>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/fem_statics.hpp"
#include "hawser/line/line_type.hpp"
#include "hawser/linedyn/transfer_table.hpp"

namespace hawser::linedyn {

using Complex = std::complex<double>;
using Vec3c = Eigen::Vector3cd;
using Mat3c = Eigen::Matrix3cd;

/// Defaults of the finite-element line dynamics (fem-dynamics.md).
namespace fem_dynamics_defaults {
/// Normal added-mass coefficient C_a of the line per unit length: the potential-flow value of a
/// circular section, as SAM (sam_defaults::added_mass_coefficient) [-].
inline constexpr double added_mass_coefficient = 1.0;
/// The fixed point of the drag linearisation stops when no linearised coefficient changes by
/// more than this fraction of the largest one: the tensions then move by less than that
/// fraction of their damped part [-].
inline constexpr double linearisation_tolerance = 1.0e-4;
/// Iterations of the fixed point (the geometric-mean step halves the error of ln c at least
/// each time, so 1e-4 needs some 14 at worst) [-].
inline constexpr int max_linearisation_iterations = 60;
/// A pivot block of the block-tridiagonal solve whose determinant is below this fraction of the
/// cube of its largest entry is singular (an undamped line at a natural frequency) [-].
inline constexpr double singular_pivot = 1.0e-13;
} // namespace fem_dynamics_defaults

/// Solver parameters of the finite-element line dynamics.
struct FemDynamicsOptions {
    double water_density = constants::sea_water_density;                           ///< [kg/m^3]
    double gravity = constants::standard_gravity;                                  ///< [m/s^2]
    double added_mass_coefficient = fem_dynamics_defaults::added_mass_coefficient; ///< C_a [-]
    double tolerance = fem_dynamics_defaults::linearisation_tolerance;             ///< [-]
    int max_iterations = fem_dynamics_defaults::max_linearisation_iterations;      ///< [-]
    double singular_pivot = fem_dynamics_defaults::singular_pivot;                 ///< [-]
    /// fem_spectral_response also fills FemSpectralResponse::tension_density (every node's
    /// tension spectrum: what a spectral fatigue analysis needs).
    bool tension_density = false;
};

/// What the dynamics needs of a segment beyond the statics' model, per unstretched metre.
struct FemSegmentProperties {
    double mass = 0.0;              ///< m = UWIW / (g WATFAC) [kg/m]
    double added_mass = 0.0;        ///< normal added mass C_a (UWIW / WATFAC - UWIW) / g [kg/m]
    double diameter = 0.0;          ///< DIA [m]
    double drag_normal = 0.0;       ///< CDN [-]
    double drag_longitudinal = 0.0; ///< CDL [-]
};

/// The properties of each segment of a LINPTY 2/3 characteristic. Throws InputError at
/// "fem_segment_properties(characteristic)" for a segment with WATFAC <= 0 or a negative DIA,
/// CDN or CDL.
[[nodiscard]] std::vector<FemSegmentProperties>
fem_segment_properties(const line::LineCharacteristic& characteristic,
                       const FemDynamicsOptions& options = {});

/// The three motion components of the fairlead.
enum class MotionComponent { inline_motion = 0, transverse = 1, vertical = 2 };

/// "inline", "transverse", "vertical".
[[nodiscard]] const char* to_string(MotionComponent component) noexcept;

/// The linearised line: the static shape and the matrices of (2.92), drag not yet linearised.
struct FemDynamicModel {
    std::vector<Vec3> positions;   ///< static node positions, anchor first [m]
    std::vector<double> arc;       ///< unstretched arc length of each node [m]
    std::vector<int> node_segment; ///< 1-based segment of the element above each node
    // Per element (node e to e + 1):
    std::vector<double> tension;          ///< static axial tension [N]
    std::vector<double> axial_stiffness;  ///< dT/dl of the static tangent [N/m]
    std::vector<Mat3> frame;              ///< columns t, n1 (in the vertical plane), n2
    std::vector<Mat3> stiffness;          ///< (dT/dl) t t^T + (T / l)(I - t t^T) [N/m]
    std::vector<Vec3> drag;               ///< 1/2 rho DIA (CDL, CDN, CDN) l, the whole bar's
                                          ///< quadratic drag in its frame [N s^2/m^2]
    std::vector<Vec3> node_mean_velocity; ///< current at each node (line axes) [m/s]
    std::vector<Mat3> mass;               ///< lumped node mass [kg]
    std::vector<Mat3> support;            ///< buoy force slope and seabed at each node [N/m]
    std::vector<Vec3> point_drag;         ///< buoy drag (CDH, CDH, CDV) [N s^2/m^2]
    Vec3 fairlead_force = Vec3::Zero();   ///< of the line on the vessel (static) [N]
    double fairlead_tension = 0.0;        ///< |fairlead_force| [N]
    double anchor_depth = 0.0;            ///< water depth at the anchor [m]
    /// Columns: the inline, transverse and vertical unit vectors in the line's axes.
    Mat3 motion_axes = Mat3::Identity();
    /// The unit tangent at the fairlead out of the line, -fairlead_force / |fairlead_force|:
    /// the direction of the top motion of SAM and of the external transfer functions.
    Vec3 top_tangent = Vec3::UnitX();

    [[nodiscard]] std::size_t nodes() const { return positions.size(); }
    [[nodiscard]] std::size_t elements() const { return tension.size(); }
    /// The static tension at each node: the end elements' at the ends (the fairlead's is
    /// |fairlead_force|, as the statics gives it), the mean of the two elements inside [N].
    [[nodiscard]] std::vector<double> node_mean_tension() const;
};

/// The model about the converged static solution `statics` of the problem `input`, with
/// `segments` from fem_segment_properties; the seabed holds the nodes the statics put on it
/// with the statics' stiffness (FemNode::on_seabed, FemStaticSolution::seabed_stiffness), so
/// that K is the statics' tangent whatever FemOptions::seabed_penetration. Throws InputError at
/// "build_fem_dynamic_model(...)" for a solution that did not converge, sizes that do not match, or
/// invalid options.
[[nodiscard]] FemDynamicModel
build_fem_dynamic_model(const line::FemLineInput& input,
                        const line::FemStaticSolution& statics,
                        std::span<const FemSegmentProperties> segments,
                        const FemDynamicsOptions& options = {});

/// The undamped natural frequencies of the line with both ends held, ascending [rad/s] (dense
/// generalised eigenproblem; for tests and reports, O(n^3)).
[[nodiscard]] std::vector<double> fem_natural_frequencies(const FemDynamicModel& model);

/// Long-crested linear waves for the drag's relative velocity: unit amplitude at `reference`.
struct WaveKinematics {
    bool enabled = false;
    double heading = 0.0;          ///< direction the waves travel, from x towards y [rad]
    Vec2 reference = Vec2::Zero(); ///< horizontal point where the elevation has phase 0 [m]
    double water_depth = 0.0;      ///< [m]; 0 = the model's anchor depth
};

/// The state and outcome of a response computation.
struct FemSolveReport {
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;    ///< of the linearisation's fixed point
    double residual = 0.0; ///< largest coefficient change over the largest coefficient [-]
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The response to a harmonic fairlead motion, harmonic linearisation at its amplitude.
struct FemHarmonicResponse : FemSolveReport {
    double omega = 0.0;                   ///< [rad/s]
    std::vector<Vec3c> displacement;      ///< every node, line axes (ends as prescribed) [m]
    std::vector<Complex> element_tension; ///< dynamic axial tension of each element [N]
    std::vector<Complex> node_tension;    ///< at each node, as node_mean_tension [N]
    [[nodiscard]] Complex fairlead() const { return node_tension.back(); }
    [[nodiscard]] Complex anchor() const { return node_tension.front(); }
};

/// The response to the fairlead motion r_f(t) = Re(amplitude e^(j omega t)) (line axes, m),
/// with the drag harmonically linearised for the amplitudes it gives. omega > 0 [rad/s].
/// Throws InputError at "fem_harmonic_response(omega)" for omega <= 0 or not finite. A fixed
/// point that does not converge or a singular solve gives a status and a message naming the
/// solver, the frequency and the residual.
[[nodiscard]] FemHarmonicResponse fem_harmonic_response(const FemDynamicModel& model,
                                                        double omega,
                                                        const Vec3c& amplitude,
                                                        const FemDynamicsOptions& options = {},
                                                        const WaveKinematics& waves = {});

/// Tension per unit fairlead motion in each component, harmonic linearisation at `amplitude`
/// [m] at every frequency.
struct FemTransferFunctions : FemSolveReport {
    std::vector<double> omega;                    ///< [rad/s]
    std::array<std::vector<Complex>, 3> fairlead; ///< by MotionComponent [N/m]
    std::array<std::vector<Complex>, 3> anchor;   ///< [N/m]
    std::vector<Complex> top_tangent;             ///< per unit motion along top_tangent [N/m]
    double amplitude = 0.0;                       ///< of the linearisation [m]
};

/// The transfer functions at `omega` (each > 0). Throws InputError at
/// "fem_transfer_functions(omega)" or "(amplitude)" for a value <= 0 or not finite.
[[nodiscard]] FemTransferFunctions fem_transfer_functions(const FemDynamicModel& model,
                                                          std::span<const double> omega,
                                                          double amplitude,
                                                          const FemDynamicsOptions& options = {});

/// The transfer function along the top tangent as a table of Appendix C (one tension level,
/// the mean fairlead tension; one deviation level, amplitude / sqrt(2); one depth, the anchor
/// depth), for the frequencies of `transfer` (at most transfer_limits::max_frequencies).
/// Throws InputError at "fem_transfer_table(transfer)" for a failed or too long result.
[[nodiscard]] LineTransferTable fem_transfer_table(const FemDynamicModel& model,
                                                   const FemTransferFunctions& transfer,
                                                   const std::string& title);

/// A stationary sea: the fairlead moves with RAO(omega) per unit wave amplitude (line axes,
/// complex, phase against the wave at the reference point of `waves`) in waves of spectrum S.
struct FemSpectralExcitation {
    std::vector<double> omega;         ///< increasing, > 0 [rad/s]
    std::vector<double> wave_spectrum; ///< S(omega) >= 0, one-sided [m^2 s/rad]
    std::vector<Vec3c> fairlead_rao;   ///< [m/m]
    WaveKinematics waves;              ///< the drag of the waves' particle velocity, if enabled
};

/// Statistics of the dynamic tensions in a sea state (stochastic linearisation).
struct FemSpectralResponse : FemSolveReport {
    std::vector<double> tension_std;      ///< at each node, as node_mean_tension [N]
    std::vector<double> tension_rate_std; ///< of dT/dt [N/s]
    /// |dT_fairlead| per unit wave amplitude [N/m]; with several wave components their
    /// frequencies one after the other, in the order of the components.
    std::vector<double> fairlead_rao;
    /// With FemDynamicsOptions::tension_density: the tension spectrum |dT_i|^2 S (times the
    /// spectrum scale) at node i, [node][frequency], frequencies as fairlead_rao [N^2 s/rad].
    std::vector<std::vector<double>> tension_density;
    [[nodiscard]] double fairlead_std() const { return tension_std.back(); }
    [[nodiscard]] double fairlead_rate_std() const { return tension_rate_std.back(); }
};

/// The response with every integral the trapezoid rule on the excitation's grid and the
/// spectrum multiplied by `spectrum_scale` (>= 0; the modified extreme's second run). Throws
/// InputError at "fem_spectral_response(excitation)" for sizes that differ, fewer than two
/// frequencies, a grid that does not increase or is not positive, a negative spectrum value.
[[nodiscard]] FemSpectralResponse fem_spectral_response(const FemDynamicModel& model,
                                                        const FemSpectralExcitation& excitation,
                                                        const FemDynamicsOptions& options = {},
                                                        double spectrum_scale = 1.0);

/// The response to independent wave components (a short-crested sea as its directional
/// components, waves and swell), each with its own grid, spectrum, fairlead RAO and wave
/// kinematics: their variances add, in the one stochastic linearisation of the drag. Throws as
/// the one-component form for each component, and for no component.
[[nodiscard]] FemSpectralResponse
fem_spectral_response(const FemDynamicModel& model,
                      std::span<const FemSpectralExcitation> components,
                      const FemDynamicsOptions& options = {},
                      double spectrum_scale = 1.0);

/// The linear coefficient of q v|v| for v = U + a cos(theta), harmonic balance (first Fourier
/// coefficient over a): 8 a / (3 pi) at U = 0, 2 |U| for |U| >= a [m/s].
[[nodiscard]] double harmonic_drag_factor(double mean, double amplitude);
/// The stochastic-linearisation coefficient E[d(v|v|)/dv] = 2 E|v| for a Gaussian v of mean U
/// and standard deviation sigma: sqrt(8/pi) sigma at U = 0, 2 |U| for sigma = 0 [m/s].
[[nodiscard]] double stochastic_drag_factor(double mean, double sigma);

} // namespace hawser::linedyn
