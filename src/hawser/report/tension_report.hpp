#pragma once
// The line-tension tables (dialogue.md 8.2-8.5, manual 3.7.6, 3.7.7): maximum line tensions per
// line and per segment, maximum anchor load, minimum line tensions, with MIMOSA's footers; and
// the one JSON (SI) and CSV form of the same result.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/tension/line_tension.hpp"

namespace hawser::report {

/// The largest safety factor a table prints (dialogue.md 8.2: MIMOSA caps at 99.99) [-].
inline constexpr double printed_safety_factor_cap = 99.99;

/// What the tensions were computed with: DOF model, methods, extreme statistics.
[[nodiscard]] std::string tension_options_block(const tension::TensionResult& result);
/// MAXIMUM LINE TENSIONS, per line (8.2).
[[nodiscard]] std::string max_line_tension_table(const tension::TensionResult& result);
/// MAXIMUM LINE TENSIONS, per segment (8.3).
[[nodiscard]] std::string max_segment_tension_table(const tension::TensionResult& result);
/// MAXIMUM ANCHOR LOAD (8.4), with the horizontal and vertical parts and the uplift flag.
[[nodiscard]] std::string max_anchor_load_table(const tension::TensionResult& result);
/// MINIMUM LINE TENSIONS (8.5), with the slack warnings.
[[nodiscard]] std::string min_line_tension_table(const tension::TensionResult& result);
/// The most loaded line (least safety factor) and the largest anchor load, in one paragraph.
[[nodiscard]] std::string tension_summary(const tension::TensionResult& result);
/// Everything above, in that order.
[[nodiscard]] std::string tension_report(const tension::TensionResult& result);

/// {"lines": [...], "options": {...}} in SI (N); see docs/user/tension.md.
[[nodiscard]] nlohmann::json tension_json(const tension::TensionResult& result);
/// One row per line and place (fairlead, each segment, anchor), tensions in kN.
[[nodiscard]] std::string tension_csv(const tension::TensionResult& result);

} // namespace hawser::report
