#include "hawser/cli/case_system.hpp"

#include <fmt/format.h>

namespace hawser::cli {

analysis::Case load_case(const std::string& path) {
    analysis::Case c = analysis::Case::load(path);
    for (const auto& w : c.warnings())
        fmt::print(stderr, "{}\n", w.describe());
    return c;
}

analysis::SystemVariant system_variant(bool ata_off, const std::vector<int>& broken) {
    return {broken, !ata_off};
}

} // namespace hawser::cli
