#pragma once
// What the case commands share: the case loaded (its warnings to stderr) and the system variant
// of the common options.

#include <string>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"

namespace hawser::cli {

/// Reads `path` (a case file, or a mooring file alone) with analysis::Case::load and prints the
/// readers' warnings to stderr.
[[nodiscard]] analysis::Case load_case(const std::string& path);

/// `--ata-off` and `--broken N,...` as the request's system variant.
[[nodiscard]] analysis::SystemVariant system_variant(bool ata_off, const std::vector<int>& broken);

} // namespace hawser::cli
