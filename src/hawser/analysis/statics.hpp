#pragma once
// The mooring-system statics of a case (manual 3.7): the equilibrium in a sea state, the
// positioning-system stiffness, restoring curves, vessel moves and the transient motion after
// lines break. Each entry point is pure and re-entrant on a `const Case&`: its request carries
// everything that varies (the system variant, the sea state, the options), its result the answer
// with its status, message and warnings.

#include <optional>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/transient.hpp"
#include "hawser/tension/transient_tension.hpp"

namespace hawser::analysis {

/// The positioning system of `c` in the variant `v` (the case's own when v is as loaded).
[[nodiscard]] mooring::PositioningSystem system_for(const Case& c, const SystemVariant& v);

/// The positioning system of `c` in the variant `v` without a copy when it is the case's own: the
/// case's system itself when the variant is as loaded, else a variant made once here.
class SystemRef {
public:
    SystemRef(const Case& c, const SystemVariant& v);
    SystemRef(const SystemRef&) = delete;
    SystemRef& operator=(const SystemRef&) = delete;
    [[nodiscard]] const mooring::PositioningSystem& operator*() const noexcept { return *system_; }
    [[nodiscard]] const mooring::PositioningSystem* operator->() const noexcept { return system_; }

private:
    std::optional<mooring::PositioningSystem> variant_;
    const mooring::PositioningSystem* system_ = nullptr;
};

// Equilibrium (manual 3.7.5) ----------------------------------------------------------------

struct EquilibriumRequest {
    SystemVariant system;
    /// The manual's reference point (3.4.3.8), vessel axes [m]; absent = default_reference_point.
    std::optional<Vec3> reference_point;
    mooring::EquilibriumOptions solver;
};

struct EquilibriumAnalysis : AnalysisStatus {
    DofModel dof;
    mooring::Equilibrium equilibrium;
    std::optional<mooring::ReferencePointForce> reference_point; ///< none without a point
};

/// The ATA's reference point (VREFX1, VREFX2, 0) when the mooring file has ATA data with a
/// non-zero reference point; none otherwise (decisions D-25).
[[nodiscard]] std::optional<Vec3> default_reference_point(const Case& c);

/// The equilibrium of the case in the sea state of `loads` (the case's own by the overload).
/// Status and message of the equilibrium solver (or of the lines at the solution) when it fails.
[[nodiscard]] EquilibriumAnalysis equilibrium(const Case& c,
                                              const mooring::SeaStateLoads& loads,
                                              const EquilibriumRequest& request = {});
[[nodiscard]] EquilibriumAnalysis equilibrium(const Case& c,
                                              const EquilibriumRequest& request = {});

// Stiffness and restoring (manual 3.7.1, 3.7.2) -----------------------------------------------

struct StiffnessRequest {
    SystemVariant system;
    mooring::StiffnessAxes axes = mooring::StiffnessAxes::vessel;
};

struct StiffnessAnalysis : AnalysisStatus {
    DofModel dof;
    Vec6 pose = Vec6::Zero();
    mooring::StiffnessAxes axes = mooring::StiffnessAxes::vessel;
    Mat6 stiffness = Mat6::Zero(); ///< in `axes`, about the vessel origin; dof's entries only
};

/// The positioning system's stiffness (lines and ATA) at the mooring file's position.
/// ConvergenceError when a line does not solve there.
[[nodiscard]] StiffnessAnalysis stiffness(const Case& c, const StiffnessRequest& request = {});

struct RestoringRequest {
    SystemVariant system;
    double direction = 0.0;      ///< global, from north clockwise [rad]; offsets only
    std::vector<double> offsets; ///< [m] along `direction`, or rotations [rad] for a yaw curve
    bool yaw = false;            ///< a yaw restoring curve (offsets are heading rotations)
};

struct RestoringAnalysis : AnalysisStatus {
    DofModel dof;
    bool yaw = false;
    double direction = 0.0;        ///< [rad]; 0 for a yaw curve
    std::vector<int> line_numbers; ///< the order of each point's tensions
    std::vector<mooring::PositioningPoint> points;
    int failed_points = 0; ///< points where an intact line did not solve
};

/// The restoring force (or yaw moment) of the positioning system against offset (or rotation)
/// from the mooring file's position.
[[nodiscard]] RestoringAnalysis restoring(const Case& c, const RestoringRequest& request);

// Moves (manual 3.7.4, 3.4.3.9) -----------------------------------------------------------------

enum class MoveHow { winches_locked, winches_running, reset };

struct MoveRequest {
    SystemVariant system;
    bool from_equilibrium = false; ///< start from the equilibrium (else the file's position)
    /// The new pose (global, SI) or, when `relative`, the increment of the pose.
    Vec6 target = Vec6::Zero();
    bool relative = false;
    /// The target gives X1, X2 and the heading only: heave, roll and pitch stay those of the
    /// start (absolute targets; an increment's are zero).
    bool planar_target = false;
    MoveHow how = MoveHow::winches_locked;
    bool equilibrium_after = false; ///< then the equilibrium of the moved system
};

struct MoveAnalysis : AnalysisStatus {
    DofModel dof;
    /// The equilibrium the move started from (from_equilibrium); when it failed nothing moved.
    std::optional<mooring::Equilibrium> start;
    mooring::MoveResult move;
    std::optional<mooring::Equilibrium> equilibrium; ///< of the moved system, when asked for
    /// The mooring file that reproduces the state the next analysis starts from: at the moved
    /// system's equilibrium when it was found, else where the move put the vessel (D-27).
    std::optional<mooring::MooringSystem> moved_system;
};

/// A move of the vessel. Status invalid_input for a move the mode cannot make (a winch move in
/// 6-DOF, a run longer than the top segment), with the reason; numerical_failure when the start
/// equilibrium, a line after the move or the moved equilibrium fails.
[[nodiscard]] MoveAnalysis
move(const Case& c, const mooring::SeaStateLoads& loads, const MoveRequest& request);
[[nodiscard]] MoveAnalysis move(const Case& c, const MoveRequest& request);

// Transient (manual 2.5.2, 3.7.10) ----------------------------------------------------------------

struct TransientRequest {
    SystemVariant system;                ///< lines broken before the transient starts
    mooring::TransientOptions transient; ///< the lines that break at t = 0, steps, the point
    /// Also the maximum tension with the significant WF and LF motion added (3.7.10): the motion
    /// about the pose of the maximum, the LF model linearised there (the case file's motion
    /// options). Needs the vessel's RAOs for the WF part.
    bool tension_with_motion = true;
};

struct TransientAnalysis : AnalysisStatus {
    DofModel dof;
    mooring::Equilibrium intact; ///< where the lines break
    mooring::TransientResult transient;
    /// The mooring file of the last position, lines placed there, broken ones INTACT = 0 (the
    /// vessel remains in its last position, 3.7.10); none when the equilibrium failed.
    std::optional<mooring::MooringSystem> final_system;
    /// The maximum tension with the significant motions (when asked and the run has a maximum);
    /// a failure of its motion or line solves is its own status, not the transient's.
    std::optional<tension::TransientTensionMaximum> tension_maximum;
};

/// The transient motion after options.broken_lines break with the vessel at rest in its intact
/// equilibrium. InputError when the case has no vessel or the vessel no mass.
[[nodiscard]] TransientAnalysis
transient(const Case& c, const mooring::SeaStateLoads& loads, const TransientRequest& request);
[[nodiscard]] TransientAnalysis transient(const Case& c, const TransientRequest& request);

/// Copies a failed equilibrium's status and message into `status` ("*** Equilibrium position not
/// found ***" and the solver's message, as the manual prints it).
void take_equilibrium_failure(AnalysisStatus& status, const mooring::Equilibrium& e);

} // namespace hawser::analysis
