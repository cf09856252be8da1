// libFuzzer target for the numerical wave spectrum file (formats.md 5). Any input must either
// read or throw hawser::InputError; a table that reads must survive the writer exactly
// (write -> read gives the same doubles).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hawser/core/error.hpp"
#include "hawser/io/numerical_spectrum.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    hawser::env::NumericalSpectrum table;
    try {
        table = hawser::io::read_numerical_spectrum(input, "fuzz.spc");
    } catch (const hawser::InputError&) {
        return 0;
    }
    const std::string written = hawser::io::write_numerical_spectrum(table);
    try {
        const auto again = hawser::io::read_numerical_spectrum(written, "written.spc");
        if (again.omega != table.omega || again.directions != table.directions ||
            again.density != table.density) {
            std::fprintf(
                stderr, "fuzz_numerical_spectrum: round trip differs\n%s\n", written.c_str());
            std::abort();
        }
    } catch (const hawser::InputError& e) {
        std::fprintf(stderr,
                     "fuzz_numerical_spectrum: written table does not read back\n%s\n%s\n",
                     written.c_str(),
                     e.describe().c_str());
        std::abort();
    }
    return 0;
}
