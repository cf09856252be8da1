#include "hawser/env/spectrum_summary.hpp"

#include <cmath>
#include <numbers>

#include "hawser/core/constants.hpp"

namespace hawser::env {

namespace {

constexpr int zeroth = 0;
constexpr int first = 1;
constexpr int second = 2;
constexpr double height_per_sqrt_m0 = 4.0; ///< Hm0 = 4 sqrt(m0)

std::optional<WaveSystemSummary> summarise(const WaveSpectrum& spectrum,
                                           const Spreading& spreading,
                                           const std::vector<double>& omega,
                                           const QuadratureOptions& options) {
    const auto components = directional_components(spectrum, spreading, options);
    if (components.empty()) return std::nullopt;
    WaveSystemSummary s;
    s.density.assign(omega.size(), 0.0);
    std::vector<double> energies;
    for (const auto& c : components) {
        for (std::size_t i = 0; i < omega.size(); ++i)
            s.density[i] += density(c, omega[i]);
        const double m0 = spectral_moment(c, zeroth, options);
        energies.push_back(m0);
        s.m0 += m0;
        s.m1 += spectral_moment(c, first, options);
        s.m2 += spectral_moment(c, second, options);
        s.directions.push_back(c.direction);
    }
    if (!(s.m0 > 0.0)) return std::nullopt;
    for (const double e : energies)
        s.weights.push_back(e / s.m0);
    s.Hm0 = height_per_sqrt_m0 * std::sqrt(s.m0);
    s.Tz = constants::two_pi * std::sqrt(s.m0 / s.m2);
    s.Tm01 = constants::two_pi * s.m0 / s.m1;
    s.peak = spectral_peak(spectral_parts(spectrum, options));
    return s;
}

} // namespace

SpectrumSummary summarise_spectra(const SeaState& sea_state,
                                  const std::vector<double>& omega,
                                  const std::vector<double>& frequencies_hz,
                                  const QuadratureOptions& options) {
    validate(sea_state);
    SpectrumSummary out;
    out.omega = omega;
    out.frequencies_hz = frequencies_hz;
    if (sea_state.waves)
        out.waves =
            summarise(sea_state.waves->spectrum, sea_state.waves->spreading, omega, options);
    if (sea_state.swell) out.swell = summarise(*sea_state.swell, Spreading{}, omega, options);
    if (sea_state.wind && sea_state.wind->speed > 0.0) {
        const Wind& wind = *sea_state.wind;
        WindSummary w;
        for (const double f : frequencies_hz)
            w.density_hz.push_back(gust_density_hz(wind, f));
        w.U10 = speed_at_10m(wind);
        w.speed = wind.speed;
        w.reference_height = wind.reference_height;
        w.variance = gust_variance(wind);
        out.wind = std::move(w);
    }
    return out;
}

} // namespace hawser::env
