#pragma once
// Tables of the tension optimisation (manual 3.7.8 OPTIMUM LINE TENSIONS, 3.7.9 OPTIMUM FORCES
// IN POSITIONING SYSTEM; dialogue.md 5.9 items 8, 9): per line the present and the optimum
// horizontal tension, the winch run that realises it and the tension at the new equilibrium; the
// largest tension before and after; the thrusters of the least-squares method. And the JSON form
// in SI. Nothing is printed here.
//
// Writers of `hawser optimise`: optimise_report (text), optimise_json.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/analysis/optimise.hpp"

namespace hawser::report {

/// " * OPTIMUM LINE TENSIONS *" (minimax) or " * OPTIMUM FORCES IN POSITIONING SYSTEM *" (least
/// squares): the position, the offset, the table per line, the thrusters, the largest tensions
/// and the equilibrium of the winched system. A failed optimisation prints its message.
[[nodiscard]] std::string optimise_report(const analysis::OptimiseAnalysis& r);

/// {"method", "converged", "status", "message", "warnings", "pose", "offset": [dx1, dx2],
/// "required": [surge, sway, yaw], "largest_before", "largest_after", "largest_final",
/// "equilibrium_shift", "lines": [{"line", "intact", "free", "initial_tension", "initial",
/// "optimum", "offset_initial", "offset_optimum", "lower", "upper", "winch_change", "winch_run",
/// "achieved", "final_horizontal", "final_tension"}], "thrusters": [{"thruster", "azimuth",
/// "initial": [f1, f2], "optimum": [f1, f2], "capacity"}], "lp": {"iterations", "largest",
/// "equilibrium_multipliers", "rank", "least_change_step", "change_before", "change_after"}
/// (minimax; the sums of |dH| of the SLP's and the least-change optimum, decisions D-204),
/// "equilibrium": equilibrium_state_json or null}. SI: N, N m, m, rad.
[[nodiscard]] nlohmann::json optimise_json(const analysis::OptimiseAnalysis& r);

} // namespace hawser::report
