#include "hawser/report/convert_report.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hawser::report {

std::string convert_summary(const analysis::ConvertAnalysis& converted,
                            const std::filesystem::path& output) {
    std::vector<std::pair<std::string, std::vector<std::string>>> by_file;
    for (const auto block : io::vessel_blocks(converted.vessel)) {
        const std::string file = converted.source_of.at(block).string();
        auto it = std::find_if(
            by_file.begin(), by_file.end(), [&](const auto& entry) { return entry.first == file; });
        if (it == by_file.end()) it = by_file.insert(by_file.end(), {file, {}});
        it->second.emplace_back(io::block_name(block));
    }
    std::string blocks = "no data blocks";
    if (!by_file.empty()) {
        std::vector<std::string> parts;
        for (const auto& [file, names] : by_file)
            parts.push_back(fmt::format("{} from {}", fmt::join(names, ", "), file));
        blocks = fmt::format("{}", fmt::join(parts, "; "));
    }
    return fmt::format("wrote {}: {}\n", output.string(), blocks);
}

} // namespace hawser::report
