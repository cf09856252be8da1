// libFuzzer target for the mooring system file reader (formats.md section 2). Any input must
// either parse or throw hawser::InputError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. An input that parses must also survive the writer: every
// written line fits 80 columns and write -> read -> write gives the same text. The writer formats
// each number as a function of its double, so equal texts mean equal models in every written field.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/io/mooring_file.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_mooring_file: %s\n%s\n", what, detail.c_str());
    std::abort();
}

void check_line_width(const std::string& text) {
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::size_t stop = end == std::string::npos ? text.size() : end;
        if (stop - start > hawser::io::free_format::line_width) {
            fail("written line longer than 80 columns", text.substr(start, stop - start));
        }
        start = stop + 1;
    }
}

bool shortened(const std::vector<hawser::io::Diagnostic>& warnings) {
    for (const auto& w : warnings) {
        if (w.message.rfind("numbers shortened", 0) == 0) return true;
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    hawser::mooring::MooringSystem system;
    try {
        system = hawser::io::read_mooring_text(input, "fuzz.mim");
    } catch (const hawser::InputError&) {
        return 0; // rejected with a located message: fine
    }
    std::vector<hawser::io::Diagnostic> warnings;
    const std::string written = hawser::io::write_mooring_file(system, {}, &warnings);
    check_line_width(written);
    // Records that could only fit 80 columns with fewer digits (e.g. "4*" repeats of 17-digit
    // numbers) are reported by the writer. They cannot round-trip exactly; the shortened file must
    // still read back or be rejected with an InputError (shortening may make XLLC non-increasing).
    if (shortened(warnings)) {
        try {
            check_line_width(hawser::io::write_mooring_file(
                hawser::io::read_mooring_text(written, "written.mim")));
        } catch (const hawser::InputError&) {
        }
        return 0;
    }
    hawser::mooring::MooringSystem again;
    try {
        again = hawser::io::read_mooring_text(written, "written.mim");
    } catch (const hawser::InputError& e) {
        fail("the written file does not read back", e.describe() + "\n" + written);
    }
    const std::string rewritten = hawser::io::write_mooring_file(again);
    if (rewritten != written)
        fail("write -> read -> write changed the file", written + "---\n" + rewritten);
    return 0;
}
