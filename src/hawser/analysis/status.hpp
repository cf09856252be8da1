#pragma once
// What every analysis result carries besides its data (style.md E1): how it ended, a message with
// the numbers, and the warnings met on the way.

#include <string>
#include <vector>

#include "hawser/core/solve_status.hpp"

namespace hawser::analysis {

struct AnalysisStatus {
    /// converged: the analysis answered; otherwise the status of the solver that stopped it
    /// (max_iterations, numerical_failure, ...), the data holding what was reached.
    SolveStatus status = SolveStatus::converged;
    std::string message;
    std::vector<std::string> warnings;
    [[nodiscard]] bool ok() const noexcept { return status == SolveStatus::converged; }
};

/// The variant of the case's positioning system an analysis runs on: lines broken for the whole
/// analysis (INTACT = 0) and the automatic thruster assistance.
struct SystemVariant {
    std::vector<int> broken; ///< line numbers; InputError (field "broken lines") for a non-line
    bool ata = true;         ///< the ATA as the mooring file gives it; false switches it off
    [[nodiscard]] bool is_as_loaded() const noexcept { return broken.empty() && ata; }
};

} // namespace hawser::analysis
