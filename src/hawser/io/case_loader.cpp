#include "hawser/io/case_loader.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "hawser/io/line_transfer_file.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/io/vessel_file.hpp"

namespace hawser::io {

LoadedCase load_case(const std::filesystem::path& path) {
    return load_case_parts(read_case_file(path));
}

LoadedCase load_case_parts(CaseFile file) {
    LoadedCase c;
    c.file = std::move(file);
    c.mooring = read_mooring_file(c.file.mooring, &c.warnings);
    if (c.file.vessel)
        c.vessel = read_vessel_file(*c.file.vessel, vessel_file_options(c.file), &c.warnings);
    c.sea_state = read_case_environment(c.file);
    for (const auto& [line, transfer] : c.file.transfer_files) {
        const int number = line; // clang does not capture a structured binding in a lambda yet
        const bool known =
            std::ranges::any_of(c.mooring.lines, [&](const auto& l) { return l.number == number; });
        if (!known)
            throw InputError(transfer.at,
                             fmt::format("[tension.external] names line {}, which the mooring "
                                         "file does not have",
                                         line));
        c.file.tension_options.external_tables[line] =
            read_line_transfer_file(transfer.path, &c.warnings);
    }
    return c;
}

} // namespace hawser::io
