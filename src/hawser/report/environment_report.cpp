#include "hawser/report/environment_report.hpp"

#include <cmath>
#include <variant>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

constexpr int density_width = 14;
constexpr int density_decimals = 6;

std::string value_with_unit(double value, std::string_view unit) {
    return fmt::format("{} {}", fixed(value, value_width, value_decimals), unit);
}

std::string label_of(std::string_view label, std::string_view suffix) {
    return fmt::format("{}{}", label, suffix);
}

std::string peaked_part(double Hs, double Tp, double direction, std::string_view suffix) {
    return labelled_line(label_of("Significant wave height", suffix), value_with_unit(Hs, "m")) +
           labelled_line(label_of("Peak period", suffix), value_with_unit(Tp, "s")) +
           labelled_line(label_of("Wave direction", suffix), degrees(direction));
}

std::string describe_parameters(const env::WaveSpectrum& spectrum) {
    return std::visit(
        Overloaded{
            [](const env::PiersonMoskowitz& s) {
                return labelled_line("Significant wave height", value_with_unit(s.Hs, "m")) +
                       labelled_line("Zero up-crossing period",
                                     value_with_unit(env::zero_crossing_period(s), "s")) +
                       labelled_line("Wave direction", degrees(s.direction));
            },
            [](const env::Jonswap& s) {
                return labelled_line("Significant wave height", value_with_unit(s.Hs, "m")) +
                       labelled_line("Peak period", value_with_unit(s.Tp, "s")) +
                       labelled_line("Beta", fixed(s.beta, value_width, value_decimals)) +
                       labelled_line("Gamma", fixed(s.gamma, value_width, value_decimals)) +
                       labelled_line("Sigma A", fixed(s.sigma_a, value_width, value_decimals)) +
                       labelled_line("Sigma B", fixed(s.sigma_b, value_width, value_decimals)) +
                       labelled_line("Wave direction", degrees(s.direction));
            },
            [](const env::Torsethaugen& s) { return peaked_part(s.Hs, s.Tp, s.direction, ""); },
            [](const env::OchiHubble& s) {
                std::string text;
                for (const auto& [part, suffix] :
                     {std::pair{&s.first, ", part 1"}, std::pair{&s.second, ", part 2"}}) {
                    text += peaked_part(part->Hs, part->Tp, part->direction, suffix);
                    text += labelled_line(label_of("Lambda", suffix),
                                          fixed(part->lambda, value_width, value_decimals));
                }
                return text;
            },
            [](const env::Swell& s) {
                return labelled_line("Swell significant height", value_with_unit(s.Hs, "m")) +
                       labelled_line("Swell peak period", value_with_unit(s.Tp, "s")) +
                       labelled_line("Swell period spread", value_with_unit(s.period_spread, "s")) +
                       labelled_line("Swell direction", degrees(s.direction));
            },
            [](const env::NumericalSpectrum& s) {
                return labelled_line("Frequencies x directions",
                                     fmt::format("{} x {}", s.omega.size(), s.directions.size()));
            },
        },
        spectrum);
}

std::string describe_gust(const env::GustSpectrum& spectrum) {
    return std::visit(
        Overloaded{
            [](const env::Davenport& s) {
                return labelled_line("Surface roughness coefficient",
                                     fmt::format("{:.4f}", s.surface_drag)) +
                       labelled_line("Scale length", value_with_unit(s.scale_length, "m"));
            },
            [](const env::Harris& s) {
                return labelled_line("Surface roughness coefficient",
                                     fmt::format("{:.4f}", s.surface_drag)) +
                       labelled_line("Scale length", value_with_unit(s.scale_length, "m"));
            },
            [](const env::ApiRp2a& s) {
                return labelled_line("Parameter C", fmt::format("{:.4f}", s.c));
            },
            [](const env::Iso19901&) { return std::string(); },
        },
        spectrum);
}

std::string wave_system_block(std::string_view title,
                              const env::WaveSystemSummary& s,
                              const std::vector<double>& omega) {
    std::string text = title_block(title);
    text += labelled_line("m0", fmt::format("{:.6g} m^2", s.m0));
    text += labelled_line("m1", fmt::format("{:.6g} m^2 rad/s", s.m1));
    text += labelled_line("m2", fmt::format("{:.6g} m^2 (rad/s)^2", s.m2));
    text += labelled_line("Significant wave height Hm0", value_with_unit(s.Hm0, "m"));
    text += labelled_line("Mean zero up-crossing period Tz", value_with_unit(s.Tz, "s"));
    text += labelled_line("Mean period Tm01", value_with_unit(s.Tm01, "s"));
    if (s.peak) text += labelled_line("Peak period Tp", value_with_unit(s.peak->period(), "s"));
    text += "\n Direction (going to) [deg]   Weight [-]\n";
    for (std::size_t k = 0; k < s.directions.size(); ++k)
        text += fmt::format(
            " {:>26.2f}   {:>10.6f}\n", units::to_degrees(s.directions[k]), s.weights[k]);
    text += "\n   Frequency [rad/s]   Density [m^2 s/rad]\n";
    for (std::size_t i = 0; i < omega.size(); ++i)
        text += fmt::format(
            " {:>19.4f}   {}\n", omega[i], fixed(s.density[i], density_width, density_decimals));
    return text;
}

nlohmann::json wave_system_json(const env::WaveSystemSummary& s) {
    nlohmann::json j = {{"S", s.density},
                        {"m0", s.m0},
                        {"m1", s.m1},
                        {"m2", s.m2},
                        {"Tz", s.Tz},
                        {"Tm01", s.Tm01},
                        {"Hm0", s.Hm0},
                        {"directions", s.directions},
                        {"weights", s.weights}};
    if (s.peak) j["Tp"] = s.peak->period();
    return j;
}

} // namespace

std::string spectrum_name(const env::WaveSpectrum& spectrum) {
    return std::visit(Overloaded{
                          [](const env::PiersonMoskowitz& s) -> std::string {
                              return s.Tz ? "Pierson-Moskowitz (two parameters)"
                                          : "Pierson-Moskowitz (one parameter)";
                          },
                          [](const env::Jonswap&) -> std::string { return "JONSWAP"; },
                          [](const env::Torsethaugen&) -> std::string { return "Doubly peaked"; },
                          [](const env::OchiHubble&) -> std::string { return "Ochi-Hubble"; },
                          [](const env::Swell&) -> std::string { return "Swell"; },
                          [](const env::NumericalSpectrum&) -> std::string { return "Numerical"; },
                      },
                      spectrum);
}

std::string gust_spectrum_name(const env::GustSpectrum& spectrum) {
    return std::visit(Overloaded{
                          [](const env::Davenport&) -> std::string { return "Davenport"; },
                          [](const env::Harris&) -> std::string { return "Harris"; },
                          [](const env::ApiRp2a&) -> std::string { return "API"; },
                          [](const env::Iso19901&) -> std::string { return "ISO 19901-1"; },
                      },
                      spectrum);
}

std::string environment_block(const env::SeaState& sea_state) {
    std::string text = title_block("ENVIRONMENTAL CONDITIONS");
    if (sea_state.waves) {
        text += labelled_line("Wave spectrum", spectrum_name(sea_state.waves->spectrum));
        text += describe_parameters(sea_state.waves->spectrum);
        const auto& spreading = sea_state.waves->spreading;
        text += labelled_line("Spreading exponent",
                              fixed(spreading.exponent, value_width, value_decimals));
        if (spreading.exponent > 0.0)
            text += labelled_line("Spreading directions", fmt::format("{}", spreading.directions));
    } else {
        text += labelled_line("Wave spectrum", "none");
    }
    if (sea_state.swell)
        text += describe_parameters(*sea_state.swell);
    else
        text += labelled_line("Swell", "none");
    if (sea_state.wind && sea_state.wind->speed > 0.0) {
        const auto& w = *sea_state.wind;
        text += labelled_line("Wind spectrum", gust_spectrum_name(w.spectrum));
        text += describe_gust(w.spectrum);
        text += labelled_line("Wind speed", value_with_unit(w.speed, "m/s"));
        text += labelled_line("Reference height", value_with_unit(w.reference_height, "m"));
        text += labelled_line("Wind direction", degrees(w.direction));
    } else {
        text += labelled_line("Wind", "none");
    }
    const auto& c = sea_state.current;
    text += labelled_line("Current speed", value_with_unit(c.speed, "m/s"));
    text += labelled_line("Current direction", degrees(c.direction));
    if (c.profile.empty()) text += labelled_line("Current profile", "none");
    for (std::size_t i = 0; i < c.profile.size(); ++i) {
        const auto& level = c.profile[i];
        text += labelled_line(fmt::format("Level {}: depth, speed, direction", i + 1),
                              fmt::format("{:.2f} m  {:.2f} m/s  {:.2f} deg",
                                          level.depth,
                                          level.speed,
                                          units::to_degrees(level.direction)));
    }
    return text;
}

std::string spectrum_tables(const env::SpectrumSummary& summary) {
    std::string text;
    if (summary.waves) text += wave_system_block("WAVE SPECTRUM", *summary.waves, summary.omega);
    if (summary.swell) {
        if (!text.empty()) text += '\n';
        text += wave_system_block("SWELL SPECTRUM", *summary.swell, summary.omega);
    }
    if (summary.wind) {
        if (!text.empty()) text += '\n';
        const auto& w = *summary.wind;
        text += title_block("WIND GUST SPECTRUM");
        text += labelled_line("Mean speed at 10 m", value_with_unit(w.U10, "m/s"));
        text += labelled_line("Gust variance", fmt::format("{:.6g} (m/s)^2", w.variance));
        text +=
            labelled_line("Gust standard deviation", value_with_unit(std::sqrt(w.variance), "m/s"));
        text += "\n   Frequency [Hz]   Density [(m/s)^2/Hz]\n";
        for (std::size_t i = 0; i < summary.frequencies_hz.size(); ++i)
            text += fmt::format(" {:>16.5f}   {}\n",
                                summary.frequencies_hz[i],
                                fixed(w.density_hz[i], density_width, density_decimals));
    }
    if (text.empty()) text = " No waves, swell or wind in this environment.\n";
    return text;
}

std::string spectrum_report(const env::SeaState& sea_state, const env::SpectrumSummary& summary) {
    return environment_block(sea_state) + '\n' + spectrum_tables(summary);
}

std::string spectrum_csv(const env::SpectrumSummary& summary) {
    std::string text;
    if (summary.waves || summary.swell) {
        text += "omega_rad_s";
        if (summary.waves) text += ",S_waves_m2s_rad";
        if (summary.swell) text += ",S_swell_m2s_rad";
        text += '\n';
        for (std::size_t i = 0; i < summary.omega.size(); ++i) {
            text += fmt::format("{:.9g}", summary.omega[i]);
            if (summary.waves) text += fmt::format(",{:.9g}", summary.waves->density[i]);
            if (summary.swell) text += fmt::format(",{:.9g}", summary.swell->density[i]);
            text += '\n';
        }
    }
    if (summary.wind) {
        if (!text.empty()) text += '\n';
        text += "f_hz,S_wind_m2_s\n";
        for (std::size_t i = 0; i < summary.frequencies_hz.size(); ++i)
            text += fmt::format(
                "{:.9g},{:.9g}\n", summary.frequencies_hz[i], summary.wind->density_hz[i]);
    }
    return text;
}

nlohmann::json spectrum_json(const env::SpectrumSummary& summary) {
    nlohmann::json j = nlohmann::json::object();
    j["omega"] = summary.omega;
    if (summary.waves) j["waves"] = wave_system_json(*summary.waves);
    if (summary.swell) j["swell"] = wave_system_json(*summary.swell);
    j["f"] = summary.frequencies_hz;
    if (summary.wind) {
        const auto& w = *summary.wind;
        j["wind"] = {{"S", w.density_hz},
                     {"U10", w.U10},
                     {"speed", w.speed},
                     {"reference_height", w.reference_height},
                     {"variance", w.variance}};
    }
    return j;
}

} // namespace hawser::report
