#pragma once
// The design assessment (analysis/assess.hpp): the choices it was made with, one row per
// (heading, condition, line), the governing condition of each line and of the system; as text
// (kN, degrees), JSON (SI) and CSV.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/analysis/assess.hpp"
#include "hawser/analysis/worst_environment.hpp"

namespace hawser::report {

/// The choices: code, consequence class, factor set, tension method, headings.
[[nodiscard]] std::string assess_choices(const analysis::AssessAnalysis& result);
/// One row per (heading, condition, line) and each condition's offset check.
[[nodiscard]] std::string assess_table(const analysis::AssessAnalysis& result);
/// The governing condition of each line and of the system, and the verdict.
[[nodiscard]] std::string assess_summary(const analysis::AssessAnalysis& result);
/// assess_choices + assess_table + assess_summary.
[[nodiscard]] std::string assess_report(const analysis::AssessAnalysis& result);
/// {"code", "consequence_class", "factors", "tension_method", "headings", "conditions": [...],
///  "governing": {"overall", "lines"}, "pass", "status", "message"}; SI.
[[nodiscard]] nlohmann::json assess_json(const analysis::AssessAnalysis& result);
/// One row per (heading, condition, line); tensions in kN, headings and offsets in deg and m.
[[nodiscard]] std::string assess_csv(const analysis::AssessAnalysis& result);

/// The worst-environment sweep: one row per heading (force in kN, offset in m, the line's
/// tension in kN) and the heading of the largest of each.
[[nodiscard]] std::string worst_environment_report(const analysis::WorstEnvironmentAnalysis& r);
/// {"line", "headings": [{"heading", "force", "force_direction", "offset", "line_tension",
///  "status", "message"}], "worst": {"force", "offset", "line_tension"}, "status", "message"}; SI.
[[nodiscard]] nlohmann::json worst_environment_json(const analysis::WorstEnvironmentAnalysis& r);

} // namespace hawser::report
