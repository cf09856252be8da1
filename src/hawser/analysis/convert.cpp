#include "hawser/analysis/convert.hpp"

#include <fmt/format.h>

#include "hawser/io/vessel_file.hpp"

namespace hawser::analysis {

ConvertAnalysis convert_vessel(const ConvertRequest& request) {
    io::VesselFileOptions options;
    options.gravity = request.gravity;
    options.water_density = request.water_density;
    ConvertAnalysis r;
    r.vessel = io::read_vessel_file(request.vessel, options, &r.warnings);
    for (const auto block : io::vessel_blocks(r.vessel))
        r.source_of[block] = request.vessel;
    for (const auto& file : request.merges) {
        const auto extra = io::read_vessel_file(file, options, &r.warnings);
        try {
            r.vessel = io::merge_vessel(r.vessel, extra, {.replace = request.replace});
        } catch (const InputError& e) {
            throw InputError(
                e.where(),
                fmt::format("{} (the replace option takes them from {})", e.what(), file.string()));
        }
        for (const auto block : io::vessel_blocks(extra))
            r.source_of[block] = file;
    }
    return r;
}

} // namespace hawser::analysis
