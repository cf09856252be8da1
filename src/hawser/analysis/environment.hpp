#pragma once
// The environment of a case (manual 3.3, 3.7.3): its spectra and moments, and the static external
// forces on the vessel at its position.

#include <optional>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/env/spectrum_summary.hpp"
#include "hawser/loads/environment_forces.hpp"

namespace hawser::analysis {

struct SpectrumRequest {
    std::vector<double> omega;       ///< wave grid [rad/s]
    std::vector<double> frequencies; ///< wind grid [Hz]
};

struct SpectrumAnalysis : AnalysisStatus {
    env::SeaState sea_state;
    env::SpectrumSummary summary;
};

/// The spectra of `sea_state` on the request's grids. InputError for a sea state outside the
/// spectra's domain.
[[nodiscard]] SpectrumAnalysis spectrum(const env::SeaState& sea_state,
                                        const SpectrumRequest& request);

struct ForcesAnalysis : AnalysisStatus {
    DofModel dof;
    Vec6 pose = Vec6::Zero(); ///< the mooring file's vessel position
    env::SeaState sea_state;
    loads::EnvironmentForces environment;
    /// Manual thrusters and the ATA at the pose, at rest, vessel axes; absent without thrusters
    /// and ATA [N, N m].
    std::optional<Vec6> thrust;
};

/// The static external forces of the case's sea state on its vessel at the mooring file's
/// position (manual 3.7.3), and the thrusters'. Without a vessel only the fixed force acts (a
/// warning says so).
[[nodiscard]] ForcesAnalysis forces(const Case& c);

} // namespace hawser::analysis
