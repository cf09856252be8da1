// libFuzzer target for the SESAM interface file reader (formats.md section 7). Any input must
// either give a vessel or throw hawser::InputError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. A vessel that is read must hold what the model promises:
// frequencies positive and strictly increasing, directions increasing in [0, 2 pi], tables of
// the right shape and every number finite.

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/io/sesam.hpp"

namespace {

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_sesam: %s\n", what);
    std::abort();
}

void check_axes(const std::vector<double>& frequencies, const std::vector<double>& directions) {
    if (frequencies.empty() || directions.empty()) fail("empty grid");
    for (std::size_t i = 0; i < frequencies.size(); ++i) {
        if (!std::isfinite(frequencies[i]) || !(frequencies[i] > 0.0)) fail("bad frequency");
        if (i > 0 && !(frequencies[i] > frequencies[i - 1])) fail("frequencies not increasing");
    }
    for (std::size_t i = 0; i < directions.size(); ++i) {
        if (!(directions[i] >= 0.0 && directions[i] <= 2.0 * std::numbers::pi))
            fail("direction outside [0, 2 pi]");
        if (i > 0 && !(directions[i] > directions[i - 1])) fail("directions not increasing");
    }
}

void check(const hawser::vessel::Vessel& v) {
    if (v.mass && !v.mass->allFinite()) fail("mass not finite");
    if (v.added_mass && !v.added_mass->allFinite()) fail("added mass not finite");
    if (v.motion) {
        const auto& m = *v.motion;
        check_axes(m.frequencies, m.directions);
        if (!(m.water_depth >= 0.0) || !std::isfinite(m.water_depth)) fail("bad water depth");
        if (m.values.size() != m.directions.size()) fail("motion: wrong number of directions");
        for (const auto& by_component : m.values) {
            if (by_component.size() != hawser::vessel::dof) fail("motion: wrong components");
            for (const auto& by_frequency : by_component) {
                if (by_frequency.size() != m.frequencies.size()) fail("motion: wrong frequencies");
                for (const auto& x : by_frequency) {
                    if (!std::isfinite(x.real()) || !std::isfinite(x.imag()))
                        fail("motion value not finite");
                }
            }
        }
    }
    if (v.drift) {
        const auto& d = *v.drift;
        check_axes(d.frequencies, d.directions);
        if (d.values.size() != d.directions.size()) fail("drift: wrong number of directions");
        for (const auto& by_frequency : d.values) {
            if (by_frequency.size() != d.frequencies.size()) fail("drift: wrong frequencies");
            for (const auto& x : by_frequency) {
                if (!x.allFinite()) fail("drift value not finite");
            }
        }
    }
    if (!v.mass && !v.added_mass && !v.motion && !v.drift) fail("a vessel without data");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::vector<hawser::io::Diagnostic> warnings;
    try {
        check(hawser::io::read_sesam_text(input, "fuzz.SIF", {}, &warnings));
    } catch (const hawser::InputError&) {
        return 0; // rejected with a located message: fine
    }
    return 0;
}
