#pragma once
// The report of `check`: what was read, one fact a line, and the closing verdict.

#include <string>

#include "hawser/analysis/check.hpp"

namespace hawser::report {

/// "model: 3-DOF, g = ...", "mooring system: ...", "lines initialised: ...", "vessel: ...",
/// "environment: ... -> waves Hm0 ...", then "<case>: no problems found" or "<case>: N problems
/// found". Problems and warnings are for the error stream (check_diagnostics).
[[nodiscard]] std::string check_report(const analysis::CaseCheck& check);

/// The warnings, then the problems, one a line.
[[nodiscard]] std::string check_diagnostics(const analysis::CaseCheck& check);

} // namespace hawser::report
