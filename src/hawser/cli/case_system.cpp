#include "hawser/cli/case_system.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "hawser/mooring/moves.hpp"

namespace hawser::cli {

LoadedSystem
load_system(const std::string& case_file, bool ata_off, const std::vector<int>& broken) {
    LoadedSystem l{io::load_case(case_file), {}};
    for (const auto& w : l.c.warnings)
        fmt::print(stderr, "{}\n", w.describe());
    try {
        l.system = mooring::make_static_system(l.c.mooring,
                                               l.c.vessel ? &*l.c.vessel : nullptr,
                                               l.c.sea_state,
                                               l.c.file.force_options);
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

std::optional<Vec3> reference_point(const LoadedSystem& l, const std::optional<Vec3>& given) {
    if (given) return given;
    if (l.c.mooring.assistance) {
        const Vec2 p = l.c.mooring.assistance->reference_point;
        if (p != Vec2::Zero()) return Vec3(p.x(), p.y(), 0.0);
    }
    return std::nullopt;
}

} // namespace hawser::cli
