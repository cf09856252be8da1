#pragma once
// The simplified analytic model (SAM) of a mooring line's wave-frequency dynamics (manual
// 2.6.3.1, eqs. 2.79-2.83; docs/theory/line-dynamics.md, "SAM"). One degree of freedom u, the
// motion of the line along its top tangent t, is driven through the elastic spring kE by the
// fairlead's WF motion x_t along t:
//   m* u'' + c* u' + (kG + kE) u = kE x_t,   T_D = kE (x_t - u)                 (2.79), (2.80)
// m* and the quadratic drag c_Q of u come from the line's mode shape: the displacement of each
// point per unit top motion, the difference of the quasi-static shapes at base +- delta t.
// c* = sqrt(8/pi) c_Q sigma_u' is the stochastic linearisation of c_Q u'|u'|, found by a fixed
// point on sigma_u'. Pure physics: the caller gives the motion spectrum S_xt (from the RAOs).

#include <complex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/line/catenary.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::linedyn {

/// Defaults, tolerances and limits of the SAM model (line-dynamics.md, "SAM").
namespace sam_defaults {
/// Normal added-mass coefficient C_a of a slender cylinder (potential flow about a circular
/// section, the value design codes give for chain and wire) [-].
inline constexpr double added_mass_coefficient = 1.0;
/// kG is the secant stiffness over +- this many standard deviations of x_t (manual 2.6.3.1.1:
/// "displaced two times the standard deviation") [-].
inline constexpr double secant_factor = 2.0;
/// Least top offset delta of the shapes that give the mode shape, used when secant_factor ·
/// sigma_xt is smaller (or zero): 1 cm is some 1e5 times the catenary's closure tolerance on a
/// 2 km line and small against any WF motion [m].
inline constexpr double min_offset = 0.01;
/// Elements per segment of the profiles that give the mode shape are at least this many ... [-]
inline constexpr int min_profile_elements = 8;
/// ... and short enough that no element is longer than this: the linear interpolation between
/// profile points then errs by at most (length^2 · curvature / 8) ~ 1 cm on a chain hanging
/// at 1 MN, against offsets delta of metres [m].
inline constexpr double max_element_length = 10.0;
/// Largest ratio kG / kE: when the quasi-static secant stiffness reaches kE (a straight elastic
/// line), kG is this multiple of kE, so that H_TD(0) errs by 1/(1 + ratio) at most [-].
inline constexpr double max_stiffness_ratio = 1.0e6;
/// The fixed point on sigma_u' starts from this multiple of sigma_xt': the velocity of an
/// inelastic line that follows the top without drag [-].
inline constexpr double initial_velocity_ratio = 1.0;
/// The fixed point on sigma_u' stops when |g(sigma) - sigma| <= this · sigma [-].
inline constexpr double velocity_tolerance = 1.0e-10;
/// Evaluations of the fixed point (the safeguarded secant of line-dynamics.md needs 5-6 on
/// the example line) [-].
inline constexpr int max_iterations = 100;
} // namespace sam_defaults

/// Options of the SAM model.
struct SamOptions {
    double water_density = constants::sea_water_density;                  ///< rho [kg/m^3]
    double gravity = constants::standard_gravity;                         ///< g [m/s^2]
    double added_mass_coefficient = sam_defaults::added_mass_coefficient; ///< C_a [-]
    double secant_factor = sam_defaults::secant_factor; ///< delta = factor · sigma_xt [-]
    double min_offset = sam_defaults::min_offset;       ///< least delta [m]
    int min_profile_elements = sam_defaults::min_profile_elements;  ///< per segment [-]
    double max_element_length = sam_defaults::max_element_length;   ///< [m]
    double max_stiffness_ratio = sam_defaults::max_stiffness_ratio; ///< largest kG / kE [-]
    /// sigma_u' where the fixed point starts, over sigma_xt' [-].
    double initial_velocity_ratio = sam_defaults::initial_velocity_ratio;
    double velocity_tolerance = sam_defaults::velocity_tolerance; ///< relative [-]
    int max_iterations = sam_defaults::max_iterations;            ///< of the fixed point
};

/// The reason SAM does not apply to a line, worded as MIMOSA's rule: a directly given table
/// (LINPTY 1: no make-up), or a segment with a buoy or clump weight (IBUOY > 0). nullopt when
/// it applies.
[[nodiscard]] std::optional<std::string>
sam_not_applicable(const line::LineCharacteristic& characteristic);

/// The coefficients of the one-DOF model at the WF base position.
struct SamCoefficients {
    double mass = 0.0;                   ///< m* [kg]
    double drag = 0.0;                   ///< c_Q of c_Q u'|u'| [N s^2/m^2]
    double damping = 0.0;                ///< c* = sqrt(8/pi) c_Q sigma_u' [N s/m]
    double geometric_stiffness = 0.0;    ///< kG [N/m]
    double elastic_stiffness = 0.0;      ///< kE [N/m]
    double quasi_static_stiffness = 0.0; ///< k_qs = kG kE / (kG + kE) unless limited [N/m]
    bool stiffness_limited = false;      ///< kG was set to max_stiffness_ratio · kE
    Vec2 tangent = Vec2::Zero(); ///< t = (H, V) / T at the fairlead (x to the fairlead, z up)
    double top_tension = 0.0;    ///< fairlead tension of the base solution [N]
    double offset = 0.0;         ///< delta of the shapes at base +- delta t [m]
};

/// The coefficients (damping left 0) for a top motion of standard deviation sigma_xt >= 0 [m]:
/// solves the line at base and at base +- delta t. A line that does not solve gives a status
/// (the line solver's message); InputError for sigma_xt < 0 or a model that does not match the
/// characteristic.
struct SamCoefficientsResult {
    SamCoefficients coefficients;
    SolveStatus status = SolveStatus::invalid_input;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};
[[nodiscard]] SamCoefficientsResult
sam_coefficients(const line::LineCharacteristic& characteristic,
                 const line::LineModel& model,
                 const line::LineEnds& base,
                 double sigma_xt,
                 const SamOptions& options = {},
                 const line::CatenaryOptions& catenary_options = {});

/// H_TD(omega) of (2.82) with the coefficients' m*, c*, kG, kE [N/m].
[[nodiscard]] std::complex<double> sam_tension_transfer(const SamCoefficients& coefficients,
                                                        double omega);

/// The SAM dynamic tension of one line.
struct SamResult {
    SamCoefficients coefficients;
    double sigma_xt = 0.0;           ///< std of x_t [m]
    double sigma_xt_dot = 0.0;       ///< std of x_t' [m/s]
    double sigma_u = 0.0;            ///< [m]
    double sigma_u_dot = 0.0;        ///< [m/s]
    double sigma_td = 0.0;           ///< std of the dynamic tension [N]
    double sigma_td_dot = 0.0;       ///< std of its time derivative [N/s]
    std::vector<double> tension_rao; ///< |H_TD(omega)| on the grid [N/m]
    SolveStatus status = SolveStatus::invalid_input;
    int iterations = 0;    ///< of the fixed point on sigma_u'
    double residual = 0.0; ///< |g(sigma_u') - sigma_u'| / sigma_u' at the end [-]
    std::string message;

    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// SAM at the WF base ends `base` for the fairlead's WF motion along the top tangent, spectrum
/// `tangential_motion_spectrum` S_xt [m^2 s/rad] on the grid `omega` [rad/s] (ascending, >= 0;
/// the integrals of (2.83) by the trapezoidal rule on it). Throws InputError for sizes that
/// differ, fewer than 2 points, a grid that does not increase, a negative or non-finite spectrum
/// value, or invalid options. A line to which SAM does not apply, or that does not solve, gives
/// a status with the reason; never a throw.
[[nodiscard]] SamResult sam_dynamic_tension(const line::LineCharacteristic& characteristic,
                                            const line::LineModel& model,
                                            const line::LineEnds& base,
                                            std::span<const double> omega,
                                            std::span<const double> tangential_motion_spectrum,
                                            const SamOptions& options = {},
                                            const line::CatenaryOptions& catenary_options = {});

} // namespace hawser::linedyn
