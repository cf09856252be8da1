// libFuzzer target for the WAMIT reader (formats.md section 6). One input is a whole result set:
// lines "@<ext>" (e.g. "@out", "@1", "@hst") start the file with that extension; the text before
// the first marker is the .out. The files are written to a directory of this process and read
// with every RAO and drift source. Any set must either read or throw hawser::InputError; anything
// else (another exception, a crash, a sanitizer report, a hang) is a bug. A vessel that reads
// must have tables whose sizes match their grids and finite numbers.

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include "hawser/core/error.hpp"
#include "hawser/io/wamit.hpp"

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_wamit: %s\n", what);
    std::abort();
}

/// The files of one input: extension -> text.
std::map<std::string, std::string> split(const std::string& input) {
    std::map<std::string, std::string> files;
    std::string ext = "out";
    std::size_t start = 0;
    while (start <= input.size()) {
        std::size_t end = input.find('\n', start);
        if (end == std::string::npos) end = input.size();
        const std::string line = input.substr(start, end - start);
        if (line.size() > 1 && line.size() <= 4 && line[0] == '@') {
            ext = line.substr(1);
            files[ext];
        } else {
            files[ext] += line + "\n";
        }
        start = end + 1;
    }
    return files;
}

void check(const hawser::vessel::Vessel& v) {
    if (v.motion) {
        const auto& m = *v.motion;
        if (m.values.size() != m.directions.size()) fail("RAO directions do not match");
        for (const auto& by_component : m.values) {
            if (by_component.size() != 6) fail("RAO components are not 6");
            for (const auto& by_frequency : by_component) {
                if (by_frequency.size() != m.frequencies.size()) fail("RAO frequencies");
                for (const auto& h : by_frequency)
                    if (!std::isfinite(h.real()) || !std::isfinite(h.imag()))
                        fail("RAO not finite");
            }
        }
    }
    if (v.drift) {
        const auto& d = *v.drift;
        if (d.values.size() != d.directions.size()) fail("drift directions do not match");
        for (const auto& by_frequency : d.values)
            if (by_frequency.size() != d.frequencies.size()) fail("drift frequencies");
    }
}

/// The directory of this process's files, removed at exit.
struct ScratchDir {
    fs::path path = fs::temp_directory_path() / ("hawser_fuzz_wamit_" + std::to_string(::getpid()));
    ScratchDir() = default;
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ScratchDir scratch;
    const fs::path& dir = scratch.path;
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string input(reinterpret_cast<const char*>(data), size);
    for (const auto& [ext, text] : split(input)) {
        bool plain = !ext.empty();
        for (const char c : ext)
            plain = plain && std::isalnum(static_cast<unsigned char>(c));
        if (!plain) continue;
        std::ofstream(dir / ("set." + ext), std::ios::binary) << text;
    }
    for (const auto raos :
         {hawser::io::WamitRaoSource::automatic, hawser::io::WamitRaoSource::computed}) {
        hawser::io::WamitOptions options;
        options.raos = raos;
        options.drift = raos == hawser::io::WamitRaoSource::computed
                            ? hawser::io::WamitDriftSource::pressure
                            : hawser::io::WamitDriftSource::automatic;
        try {
            check(hawser::io::read_wamit(dir / "set.out", options));
        } catch (const hawser::InputError&) {
            // Bad input, reported as such.
        }
    }
    return 0;
}
