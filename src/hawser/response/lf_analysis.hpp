#pragma once
// The LF analysis of a moored vessel about its static equilibrium (theory.md 2.5.4, manual
// 2.5.4, 3.5.1.2; docs/theory/response.md "LF analysis"):
//   M = mass + zero-frequency added mass
//   K = K_lines (linearised) + K_environment (tangent, heading) + hydrostatics (6-DOF) + G_P
//   C = C_damping (linearised: current on the relative velocity, vessel damping models)
//       + C_wave_drift + G_V
//   S_F = S_drift (2.23, with the wave-current interaction) + S_wind (T.1)
// in vessel axes at the mean pose, 3 DOF (surge, sway, yaw) or 6. The lines and the damping are
// linearised stochastically (T.3) over the LF pose and velocity the model itself predicts, so
// the model is iterated to a fixed point: start from the tangent model, compute Cov(x), Cov(v),
// linearise, repeat until every standard deviation changes by less than the tolerance.
//
// The coordinates are the body displacement q (a translation along the vessel axes and a small
// rotation about them, as mooring::MooringForce::stiffness); the pose at q is the mean pose plus
// R^-1 q, R the body-perturbation rates of positioning.cpp (P.9), which is exact to first order.
// The environment's mean forces depend on the heading only; their tangent enters K unchanged
// (decisions D-52). Wave-drift damping is linear in the velocity and enters C unchanged. The ATA
// enters with its unsaturated gains (theory.md 2.6.4: no allocation in the LF model).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hawser/core/dof.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/loads/wave_drift.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/response/lf_model.hpp"
#include "hawser/response/linearisation.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::response {

/// Defaults of the LF fixed-point iteration (theory.md 2.5.4.2).
namespace lf_analysis_defaults {
/// Stop when every standard deviation of position and velocity changes by less than this share
/// of itself between two iterations [-].
inline constexpr double tolerance = 1e-3;
inline constexpr int max_iterations = 50; ///< then stop with status max_iterations
/// Largest max_iterations accepted: the under-relaxed fixed point converges in tens of
/// iterations or not at all, and each iteration solves the LF model on its grid (milliseconds in
/// 6 DOF), so 1000 iterations bound a run to seconds [-].
inline constexpr int max_iterations_limit = 1000;
/// Under-relaxation factor of K and C once the change grows between two iterations [-].
inline constexpr double relaxation = 0.5;
/// A DOF the tangent model leaves without damping (quadratic damping has no slope at v = 0) gets
/// this share of its critical damping 2 sqrt(K M) for the first response only, so that the
/// start is finite; the linearisation replaces it from the second iteration on [-].
inline constexpr double start_damping_ratio = 0.05;
/// The fixed point is found on a coarser grid than the answer's: this share of its base points
/// and at least this relative spacing kappa (14 points in each half-power band, an error of
/// about 2.5e-3 of a resonant peak's variance), then the model is solved once on the answer's
/// grid; when the standard deviations move by more than grid_change_limit there, the iteration
/// goes on in the answer's grid (D-56) [-].
inline constexpr double iteration_base_share = 0.5;
inline constexpr double iteration_relative_spacing = 0.1;
inline constexpr double grid_change_limit = 1e-2;
/// A mode with a natural period and a damping ratio below this lacks damping in the data (the
/// LF modes of moored floaters have 1-20 % of critical; 0.1 % gives resonant standard deviations
/// of tens of metres in heave): the analysis stops and names the DOF that needs damping [-].
inline constexpr double least_damping_ratio = 1e-3;
/// A standard deviation below this share of the largest of its kind (positions with positions,
/// velocities with velocities, in SI) is not used in the relative change [-].
inline constexpr double negligible_share = 1e-9;
} // namespace lf_analysis_defaults

struct LfAnalysisOptions {
    LinearisationOptions linearisation; ///< n Gauss–Hermite points (MIMOSA's 2), coupling
    LfGridOptions grid;
    /// Difference-frequency grid and quadrature of the drift spectra; its `interaction` is
    /// replaced by the one of the static system's load options.
    loads::SlowDriftOptions drift;
    double tolerance = lf_analysis_defaults::tolerance;                     ///< (0, 1)
    int max_iterations = lf_analysis_defaults::max_iterations;              ///< [1, ..._limit]
    double relaxation = lf_analysis_defaults::relaxation;                   ///< (0, 1]
    double start_damping_ratio = lf_analysis_defaults::start_damping_ratio; ///< >= 0
    /// Iterate on the coarser grid below, then answer on `grid`; false: every step on `grid`.
    bool coarse_iterations = true;
    double iteration_base_share = lf_analysis_defaults::iteration_base_share; ///< (0, 1]
    double iteration_relative_spacing =
        lf_analysis_defaults::iteration_relative_spacing;               ///< (0, 1]
    double grid_change_limit = lf_analysis_defaults::grid_change_limit; ///< > 0
};

/// One step of the fixed-point iteration.
struct LfIteration {
    Eigen::VectorXd sigma_x; ///< [m, rad]
    Eigen::VectorXd sigma_v; ///< [m/s, rad/s]
    double change = 0.0;     ///< largest relative change from the step before; 0 for the first
    bool relaxed = false;    ///< K and C of this step were under-relaxed
    bool final_grid = false; ///< on LfAnalysisOptions::grid (else the iteration grid)
};

/// The parts of the linear model, each n x n in the model's DOFs.
struct LfModelParts {
    Eigen::MatrixXd mass;          ///< structural mass [kg, kg m, kg m^2]
    Eigen::MatrixXd added_mass;    ///< zero-frequency added mass
    Eigen::MatrixXd lines;         ///< linearised line stiffness (T.3) [N/m, N, N m/rad]
    Eigen::MatrixXd environment;   ///< tangent of the mean wind, current and drift forces
    Eigen::MatrixXd hydrostatic;   ///< 6-DOF heave, roll and pitch; zero in 3-DOF
    Eigen::MatrixXd ata_stiffness; ///< G_P (unsaturated) [N/m, ...]
    Eigen::MatrixXd damping;       ///< linearised current and vessel damping (T.3) [N s/m, ...]
    Eigen::MatrixXd wave_drift_damping; ///< (2.34)-(2.36), (2.38)
    Eigen::MatrixXd ata_damping;        ///< G_V
};

/// The LF model at the fixed point and its response.
struct LfAnalysis {
    DofModel dof;
    std::vector<int> dofs; ///< dof.components() as ints (3-DOF: 0, 1, 5)
    Vec6 mean_pose = Vec6::Zero();
    LfModel model;      ///< M, C, K of the last iteration
    LfModelParts parts; ///< K and C split by source
    /// Responses[0] to the LF wave-drift force, [1] to the wind gust force, on one grid, with the
    /// eigensystem of `model`.
    LfResponse response;
    /// The wave-drift force spectral matrix on response.omega (real symmetric), for the
    /// bandwidths of (2.61) [N^2 s/rad, ...].
    std::vector<Eigen::MatrixXd> wave_force;
    /// The wind gust force spectral matrix on response.omega.
    std::vector<Eigen::MatrixXd> wind_force;
    Eigen::MatrixXd covariance_x; ///< waves + wind [m^2, m rad, rad^2]
    Eigen::MatrixXd covariance_v; ///< [m^2/s^2, ...]
    std::vector<LfIteration> history;
    int gauss_hermite_points = 0;
    std::size_t force_evaluations = 0; ///< of the lines and the damping, all iterations
    SolveStatus status = SolveStatus::invalid_input; ///< converged, max_iterations (the last
    ///< iteration is kept), invalid_input, numerical_failure (the LF response or a line failed)
    std::string message;
    std::vector<std::string> warnings;
    int iterations = 0;    ///< fixed-point iterations
    double residual = 0.0; ///< the last relative change
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
    /// Index of DOF `component` (0..5) in the model, or -1 when the model has no such DOF.
    [[nodiscard]] int index_of(int component) const;
};

/// The LF analysis of `system` in the sea state of `loads` about `mean_pose` (its static
/// equilibrium) for `vessel` (mass and added mass). Throws InputError at "Vessel::mass" for a
/// vessel without a mass, and at the member of `options` that is out of range
/// ("LfAnalysisOptions::tolerance", ...). A failure of the response or of a line (also at the
/// mean pose) is returned with its status and message, never thrown.
[[nodiscard]] LfAnalysis lf_analysis(const mooring::PositioningSystem& system,
                                     const mooring::SeaStateLoads& loads,
                                     const vessel::Vessel& vessel,
                                     const Vec6& mean_pose,
                                     const LfAnalysisOptions& options = {});

} // namespace hawser::response
