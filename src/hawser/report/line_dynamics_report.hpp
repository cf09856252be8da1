#pragma once
// The answer of `hawser line-dynamics` (analysis/line_dynamics.hpp; docs/user/line-dynamics.md):
// a text table (kN, m, kN/m) and its JSON form (SI). Nothing is printed here.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/analysis/line_dynamics.hpp"

namespace hawser::report {

/// The harmonic answer: {"line", "method", "mean_fairlead_tension", "fairlead_tension_amplitude",
/// "anchor_tension_amplitude", "iterations", "message", "nodes": [{"s", "x", "y", "z",
/// "mean_tension", "tension_amplitude"}, ...]}; the transfer functions: {"line", "method",
/// "mean_fairlead_tension", "amplitude"?, "omega": [...], "fairlead": {"inline", "transverse",
/// "vertical"}, "anchor": {...}} (N/m). SI.
[[nodiscard]] nlohmann::json line_dynamics_json(const analysis::LineDynamicsAnswer& answer);

/// The text form: a title block, the labelled fairlead and anchor values, and the node table
/// (harmonic) or the transfer function table (kN/m against rad/s and s).
[[nodiscard]] std::string line_dynamics_report(const analysis::LineDynamicsAnswer& answer);

} // namespace hawser::report
