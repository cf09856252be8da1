#pragma once
// The long-term results of a long-term simulation: each line's N-year fairlead tension and each
// segment's fatigue life, as a table (kN, years) and as JSON (SI: N, s; lives in years).

#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hawser/analysis/lts.hpp"
#include "hawser/analysis/lts_long_term.hpp"

namespace hawser::report {

/// " * LONG-TERM LINE TENSIONS *" (one row per line: sea states with statistics, N-year
/// tension) and " * FATIGUE *" (one row per segment: curve, annual damage, life, design life,
/// utilisation), each when the result has it.
[[nodiscard]] std::string long_term_table(const analysis::LtsLongTermResult& r);

/// {"return_period_years", "reference_duration_s", "weight", "sea_states",
///  "lines": [{"line", "sea_states", "n_year_tension", "message", "curve": {"tension",
///  "exceedance"}}], "fatigue": {"method", "design_fatigue_factor", "design_life_years",
///  "segments": [{"line", "segment", "curve", "annual_damage", "life_years",
///  "design_life_years", "utilisation", "acceptable"}], "governing": {...}, "warnings"}}
[[nodiscard]] nlohmann::json long_term_json(const analysis::LtsLongTermResult& r);

/// The first line of `hawser lts --json-lines`: {"picks": [{"name", "si_unit"}, ...]}.
[[nodiscard]] nlohmann::json lts_json_lines_header(const std::vector<analysis::PickItem>& picks);

/// One sea state's line of `hawser lts --json-lines`: {"record", "identification" (T1..T5),
/// "failure" (null or the reason), "message", "values" (the picks', SI)}; a value that is not
/// finite is null.
[[nodiscard]] nlohmann::json lts_json_line(const analysis::LtsOutcome& outcome,
                                           std::span<const double> identification);

} // namespace hawser::report
