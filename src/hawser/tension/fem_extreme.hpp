#pragma once
// The largest WF dynamic tension of the finite-element line model in a duration (manual
// 2.6.3.2.2, theory.md 2.6.3.2; docs/theory/fem-dynamics.md, "Extremes"): Rayleigh (2.53) on each
// node's tension from the stochastically linearised model, or MIMOSA's modified procedure:
//   1. sigma_T from the linear model; 2. T_ext by (2.53) for the statistic asked for;
//   3. R = T_ext / sigma_T; 4. near the extreme the response is a sinusoid of amplitude T_ext,
//   local std T_ext / sqrt(2); 5. the wave spectrum times 0.5 R^2, the drag re-linearised (K
//   does not change) and the response computed again; 6. T_ext = sqrt(2) sigma_T of that run,
//   at every node.

#include <span>
#include <string>
#include <vector>

#include "hawser/core/solve_status.hpp"
#include "hawser/linedyn/fem_dynamics.hpp"
#include "hawser/response/extremes.hpp"
#include "hawser/tension/sam_extreme.hpp"

namespace hawser::tension {

struct FemExtremeResult {
    linedyn::FemSpectralResponse first; ///< the linear model's statistics (step 1)
    /// The modified procedure's second run (empty statistics with Rayleigh).
    linedyn::FemSpectralResponse second;
    WfTensionExtremes method = WfTensionExtremes::rayleigh;
    double ratio = 0.0;                       ///< R = T_ext / sigma_T at the fairlead (step 3) [-]
    std::vector<double> extreme;              ///< the largest dynamic tension at each node [N]
    response::ExtremeValue fairlead_rayleigh; ///< step 2 at the fairlead
    SolveStatus status = SolveStatus::invalid_input;
    std::string message;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
    [[nodiscard]] double fairlead() const { return extreme.empty() ? 0.0 : extreme.back(); }
};

/// The extremes of `model` in the sea of `excitation` for `parameters` (duration, statistic),
/// Rayleigh or (non_rayleigh) the modified procedure. A linearisation that does not converge
/// gives its status and message. Throws as fem_spectral_response and validate(parameters).
[[nodiscard]] FemExtremeResult
fem_extreme_tension(const linedyn::FemDynamicModel& model,
                    const linedyn::FemSpectralExcitation& excitation,
                    const response::StatisticalParameters& parameters,
                    WfTensionExtremes method,
                    const linedyn::FemDynamicsOptions& options = {});

/// The same in independent wave components (fem_spectral_response's span form); the second run
/// of the modified procedure scales every component's spectrum. Only the first run fills the
/// tension spectra of FemDynamicsOptions::tension_density.
[[nodiscard]] FemExtremeResult
fem_extreme_tension(const linedyn::FemDynamicModel& model,
                    std::span<const linedyn::FemSpectralExcitation> components,
                    const response::StatisticalParameters& parameters,
                    WfTensionExtremes method,
                    const linedyn::FemDynamicsOptions& options = {});

} // namespace hawser::tension
