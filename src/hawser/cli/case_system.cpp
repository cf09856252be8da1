#include "hawser/cli/case_system.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/mooring/moves.hpp"

namespace hawser::cli {

LoadedSystem
load_system(const std::string& case_file, bool ata_off, const std::vector<int>& broken) {
    LoadedSystem l{io::load_case(case_file), {}, {}};
    for (const auto& w : l.c.warnings)
        fmt::print(stderr, "{}\n", w.describe());
    try {
        l.system = mooring::make_positioning_system(
            l.c.mooring, l.c.vessel ? &*l.c.vessel : nullptr, l.c.file.force_options);
        l.loads = mooring::SeaStateLoads(l.system, l.c.sea_state);
    } catch (const std::invalid_argument& e) {
        throw InputError({l.c.file.path.string(), 0, 0}, e.what());
    }
    l.system.thrust.ata_on = !ata_off;
    try {
        mooring::set_lines_intact(l.system.lines, broken, false);
    } catch (const std::invalid_argument& e) {
        throw InputError({"--broken", 0, 0}, e.what());
    }
    return l;
}

const std::vector<double>& expect_count(std::string_view option,
                                        const std::vector<double>& values,
                                        std::initializer_list<std::size_t> counts) {
    if (std::find(counts.begin(), counts.end(), values.size()) == counts.end())
        throw InputError({std::string(option), 0, 0},
                         fmt::format("expects {} comma-separated numbers, got {}",
                                     fmt::join(counts, " or "),
                                     values.size()));
    return values;
}

std::optional<Vec3> reference_point(const LoadedSystem& l, const std::vector<double>& option) {
    if (!option.empty()) {
        const auto& v = expect_count("--reference-point", option, {2, 3});
        return Vec3(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
    }
    if (l.c.mooring.assistance) {
        const Vec2 p = l.c.mooring.assistance->reference_point;
        if (p != Vec2::Zero()) return Vec3(p.x(), p.y(), 0.0);
    }
    return std::nullopt;
}

} // namespace hawser::cli
