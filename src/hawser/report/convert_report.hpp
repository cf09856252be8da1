#pragma once
// The report of `convert`: which data blocks were written, from which file.

#include <filesystem>
#include <string>

#include "hawser/analysis/convert.hpp"

namespace hawser::report {

/// "wrote OUT: a, b from f1; c from f2": each block with the file it was taken from, files in the
/// order of their first block.
[[nodiscard]] std::string convert_summary(const analysis::ConvertAnalysis& converted,
                                          const std::filesystem::path& output);

} // namespace hawser::report
