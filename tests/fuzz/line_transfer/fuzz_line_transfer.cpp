// libFuzzer target for the line dynamics transfer function file (formats.md 4). Any input must
// either read or throw hawser::InputError; a table that reads must survive the writer exactly
// (write -> read gives the same title and doubles).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hawser/core/error.hpp"
#include "hawser/io/line_transfer_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    hawser::linedyn::LineTransferTable table;
    try {
        table = hawser::io::read_line_transfer_table(input, "fuzz.tf");
    } catch (const hawser::InputError&) {
        return 0;
    }
    const std::string written = hawser::io::write_line_transfer_table(table);
    try {
        const auto again = hawser::io::read_line_transfer_table(written, "written.tf");
        if (again.title != table.title || again.tension != table.tension ||
            again.deviation != table.deviation || again.depth != table.depth ||
            again.omega != table.omega || again.moduli != table.moduli) {
            std::fprintf(stderr, "fuzz_line_transfer: round trip differs\n%s\n", written.c_str());
            std::abort();
        }
    } catch (const hawser::InputError& e) {
        std::fprintf(stderr,
                     "fuzz_line_transfer: written table does not read back\n%s\n%s\n",
                     written.c_str(),
                     e.describe().c_str());
        std::abort();
    }
    return 0;
}
