// libFuzzer target for the MOSSI vessel file reader (formats.md section 3). Any input must either
// parse or throw hawser::InputError; anything else (another exception, a crash, a sanitizer
// report, a hang) is a bug. An input that parses must also survive the writer: every written line
// fits 80 columns and write -> read -> write gives the same text. The writer formats each number
// as a function of its double (file values chosen so that their conversion gives the model's
// double back), so equal texts mean equal models in every written field.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/io/mossi.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_mossi: %s\n%s\n", what, detail.c_str());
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

bool contains(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

/// True when the writer says the file cannot give the model back exactly: records with fewer
/// digits to fit 80 columns, or transfer functions whose file form (a modulus and a phase in
/// (-180, 180] deg, the rotations divided by the wave number) converts back only to round-off,
/// as a negative amplitude or a phase beyond one turn read from a file does. Any other writer
/// warning for a model the reader made is a bug.
bool shortened(const std::vector<hawser::io::Diagnostic>& warnings, const std::string& written) {
    bool lossy = false;
    for (const auto& w : warnings) {
        if (contains(w.message, "written with fewer digits") ||
            contains(w.message, "converts back to exactly the same double")) {
            lossy = true;
        } else {
            fail("the writer warns about a model the reader made", w.describe() + "\n" + written);
        }
    }
    return lossy;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    hawser::vessel::Vessel vessel;
    try {
        vessel = hawser::io::read_mossi_text(input, "fuzz.mos");
    } catch (const hawser::InputError&) {
        return 0; // rejected with a located message: fine
    }
    std::vector<hawser::io::Diagnostic> warnings;
    const std::string written = hawser::io::write_mossi_file(vessel, {}, &warnings);
    check_line_width(written);
    // Records that fit 80 columns only with fewer digits (e.g. nine 17-digit drift damping
    // values) cannot round-trip exactly; the shortened file must still read back or be rejected
    // with an InputError (shortening may make frequencies or directions non-increasing).
    if (shortened(warnings, written)) {
        try {
            check_line_width(
                hawser::io::write_mossi_file(hawser::io::read_mossi_text(written, "written.mos")));
        } catch (const hawser::InputError&) {
        }
        return 0;
    }
    hawser::vessel::Vessel again;
    try {
        again = hawser::io::read_mossi_text(written, "written.mos");
    } catch (const hawser::InputError& e) {
        fail("the written file does not read back", e.describe() + "\n" + written);
    }
    const std::string rewritten = hawser::io::write_mossi_file(again);
    if (rewritten != written)
        fail("write -> read -> write changed the file", written + "---\n" + rewritten);
    return 0;
}
