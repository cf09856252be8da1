#pragma once
// The spectra of a sea state tabulated on the user's frequencies, with the moments that
// characterise them (manual 3.4.2 "LIST SPECTRA"; the numbers behind `hawser spectrum`). Moments
// are integrated to infinity from the analytic parts (env/spectrum.hpp), never from the grid.

#include <optional>
#include <vector>

#include "hawser/env/sea_state.hpp"

namespace hawser::env {

/// One wave system (the wind sea or the swell) on the angular-frequency grid.
struct WaveSystemSummary {
    std::vector<double> density; ///< omnidirectional S(omega) on the grid [m^2 s/rad]
    double m0 = 0.0;             ///< [m^2]
    double m1 = 0.0;             ///< [m^2 rad/s]
    double m2 = 0.0;             ///< [m^2 (rad/s)^2]
    double Tz = 0.0;             ///< 2 pi sqrt(m0 / m2) [s]
    double Tm01 = 0.0;           ///< 2 pi m0 / m1 [s]
    double Hm0 = 0.0;            ///< 4 sqrt(m0) [m]
    std::optional<SpectralPeak> peak;
    /// The directional components: propagation directions [rad] and their energy shares, which
    /// sum to one (m0 of the component over m0 of the system; for cos^n spreading these are the
    /// sector weights).
    std::vector<double> directions;
    std::vector<double> weights;
};

/// The wind gust spectrum on the frequency grid in Hz.
struct WindSummary {
    std::vector<double> density_hz; ///< S(f) [(m/s)^2/Hz]
    double U10 = 0.0;               ///< mean speed at 10 m by the spectrum's profile [m/s]
    double speed = 0.0;             ///< mean speed at the reference height [m/s]
    double reference_height = 0.0;  ///< [m]
    double variance = 0.0;          ///< integral of S(f) over all f [(m/s)^2]
};

struct SpectrumSummary {
    std::vector<double> omega; ///< [rad/s]
    std::optional<WaveSystemSummary> waves;
    std::optional<WaveSystemSummary> swell;
    std::vector<double> frequencies_hz; ///< [Hz]
    std::optional<WindSummary> wind;
};

/// The spectra of `sea_state` on `omega` [rad/s] and `frequencies_hz` [Hz]. A wave system
/// without energy (Hs = 0, "WA NONE") and a wind of zero speed are absent. Throws
/// InputError at the member (as validate(const SeaState&)) for a sea state outside its domain.
[[nodiscard]] SpectrumSummary summarise_spectra(const SeaState& sea_state,
                                                const std::vector<double>& omega,
                                                const std::vector<double>& frequencies_hz,
                                                const QuadratureOptions& options = {});

} // namespace hawser::env
