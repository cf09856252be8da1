// libFuzzer target for the LTS keyword records (formats.md 8.2). Each line of the input is read
// as a record onto the state the previous line left (as the LTS reader does). Any line must
// either read or throw hawser::InputError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. A line that reads must survive the writer:
// write -> read -> write gives the same text (the writer formats each number as a function of
// its double, so equal texts mean equal sea states in every written field).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hawser/core/error.hpp"
#include "hawser/io/environment_line.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_environment_line: %s\n%s\n", what, detail.c_str());
    std::abort();
}

hawser::io::EnvironmentLineOptions options() {
    hawser::io::EnvironmentLineOptions o;
    // No file system: every WA NUM names the same small table.
    o.load_numerical_spectrum = [](const std::string&, const hawser::SourceLocation&) {
        return hawser::env::NumericalSpectrum{
            {0.5, 1.0, 1.5}, {0.0, 1.0}, {{0, 1, 0}, {1, 2, 0}}, {}};
    };
    return o;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const auto opts = options();
    hawser::env::SeaState state;
    std::size_t start = 0;
    std::size_t number = 0;
    while (start <= input.size()) {
        const std::size_t end = std::min(input.find('\n', start), input.size());
        const std::string_view line(input.data() + start, end - start);
        start = end + 1;
        ++number;
        hawser::io::EnvironmentRecord record;
        try {
            record =
                hawser::io::read_environment_record(line, state, {"fuzz.env", number, 1}, opts);
        } catch (const hawser::InputError&) {
            continue; // rejected with a located message: fine
        }
        state = record.sea_state;
        const std::string written =
            hawser::io::write_environment_record(record.identification, state);
        hawser::io::EnvironmentRecord again;
        try {
            again = hawser::io::read_environment_record(written, {}, {"written.env", 1, 1}, opts);
        } catch (const hawser::InputError& e) {
            fail("written record does not read back", written + "\n" + e.describe());
        }
        const std::string rewritten =
            hawser::io::write_environment_record(again.identification, again.sea_state);
        if (rewritten != written)
            fail("write -> read -> write differs", written + "\n" + rewritten);
    }
    return 0;
}
