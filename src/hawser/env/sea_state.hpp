#pragma once
// The environment of one analysis (theory.md 2.2): a wind sea, a swell, wind and current, each
// optional. The LTS reader builds one per environment record (formats.md 8).

#include <optional>
#include <vector>

#include "hawser/env/current.hpp"
#include "hawser/env/spectrum.hpp"
#include "hawser/env/wind.hpp"

namespace hawser::env {

/// The waves of the "WA" input: a spectrum and its directional spreading.
struct Waves {
    WaveSpectrum spectrum;
    Spreading spreading; ///< applies to PM, JONSWAP, Torsethaugen and Ochi–Hubble part 1
};

struct SeaState {
    std::optional<Waves> waves; ///< wind sea; none when absent ("WA NONE")
    std::optional<Swell> swell; ///< separate long-crested swell; none when absent (Hs = 0)
    std::optional<Wind> wind;   ///< none when absent (wind speed 0)
    Current current;            ///< zero speed and no profile = no current
};

/// All directional wave components of the sea state: the waves' components (spreading
/// discretised) followed by the swell's.
[[nodiscard]] std::vector<DirectionalComponent>
directional_components(const SeaState& sea_state, const QuadratureOptions& options = {});

/// Throws InputError at the member ("Jonswap::Hs", "Spreading::exponent", "Wind::speed",
/// "Current::profile[0].depth", ...) when any part of the sea state is outside its domain.
void validate(const SeaState& sea_state);

} // namespace hawser::env
