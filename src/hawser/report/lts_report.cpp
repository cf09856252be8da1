#include "hawser/report/lts_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

// Lives beyond this are printed as such: a longer one says nothing more [years].
constexpr double longest_printed_life = 1.0e6;

nlohmann::json finite_or_null(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string years(double v) {
    if (!std::isfinite(v) || v > longest_printed_life) return fmt::format("{:>12}", "> 1e6");
    return fmt::format("{:>12.1f}", v);
}

nlohmann::json life_json(const fatigue::FatigueLife& f) {
    return {{"line", f.line},
            {"segment", f.segment},
            {"curve", f.curve},
            {"annual_damage", f.annual_damage},
            {"life_years", finite_or_null(f.life_years)},
            {"design_life_years", finite_or_null(f.design_life_years)},
            {"utilisation", f.utilisation},
            {"acceptable", f.acceptable}};
}

} // namespace

std::string long_term_table(const analysis::LtsLongTermResult& r) {
    std::string text;
    if (!r.lines.empty()) {
        text += title_block("LONG-TERM LINE TENSIONS");
        text += fmt::format(" {} sea states, weights summing to {:.4f}; {:g}-year values of the "
                            "largest fairlead tension in {:g} h\n",
                            r.sea_states,
                            r.weight,
                            r.options.return_period_years,
                            r.options.reference_duration / units::hour);
        text += " Line  Sea states  N-year tension (kN)\n";
        for (const auto& l : r.lines) {
            if (l.n_year.ok())
                text += fmt::format(" {:>4}  {:>10}  {:>19.1f}\n",
                                    l.line,
                                    l.sea_states,
                                    l.n_year.value / units::kN);
            else
                text += fmt::format(" {:>4}  {:>10}  {}\n", l.line, l.sea_states, l.n_year.message);
        }
    }
    if (r.fatigue) {
        if (!text.empty()) text += '\n';
        text += title_block("FATIGUE");
        text += " Line  Segm.  Curve      Annual damage   Life (years)  Design life  Utilisation\n";
        for (const auto& f : r.fatigue->segments)
            text += fmt::format(" {:>4}  {:>5}  {:<9}  {:>13.4e}  {}  {}  {:>11.3f}{}\n",
                                f.line,
                                f.segment,
                                f.curve,
                                f.annual_damage,
                                years(f.life_years),
                                years(f.design_life_years),
                                f.utilisation,
                                f.acceptable ? "" : "  FAILS");
        if (r.fatigue->governing)
            text += fmt::format(" Governing: line {} segment {}, design life {:.1f} years\n",
                                r.fatigue->governing->line,
                                r.fatigue->governing->segment,
                                r.fatigue->governing->design_life_years);
        // One segment's warning stands for the others that say the same of their sea states.
        if (!r.fatigue->warnings.empty()) {
            text += fmt::format(" warning: {}\n", r.fatigue->warnings.front());
            if (r.fatigue->warnings.size() > 1)
                text += fmt::format(" ({} more warnings of the same kind in the JSON output)\n",
                                    r.fatigue->warnings.size() - 1);
        }
    }
    return text;
}

nlohmann::json long_term_json(const analysis::LtsLongTermResult& r) {
    nlohmann::json j = {{"return_period_years", r.options.return_period_years},
                        {"reference_duration_s", r.options.reference_duration},
                        {"weight", r.weight},
                        {"sea_states", r.sea_states}};
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& l : r.lines)
        lines.push_back({{"line", l.line},
                         {"sea_states", l.sea_states},
                         {"n_year_tension",
                          l.n_year.ok() ? nlohmann::json(l.n_year.value) : nlohmann::json(nullptr)},
                         {"message", l.n_year.message},
                         {"curve", {{"tension", l.curve.x}, {"exceedance", l.curve.exceedance}}}});
    j["lines"] = lines;
    if (r.fatigue) {
        nlohmann::json segments = nlohmann::json::array();
        for (const auto& f : r.fatigue->segments)
            segments.push_back(life_json(f));
        j["fatigue"] = {
            {"segments", segments},
            {"governing",
             r.fatigue->governing ? life_json(*r.fatigue->governing) : nlohmann::json(nullptr)},
            {"warnings", r.fatigue->warnings}};
    } else {
        j["fatigue"] = nullptr;
    }
    return j;
}

nlohmann::json lts_json_lines_header(const std::vector<analysis::PickItem>& picks) {
    nlohmann::json header = {{"picks", nlohmann::json::array()}};
    for (const auto& p : picks)
        header["picks"].push_back({{"name", p.name}, {"si_unit", p.si_unit}});
    return header;
}

nlohmann::json lts_json_line(const analysis::LtsOutcome& outcome,
                             std::span<const double> identification) {
    const auto finite_or_null = [](double v) {
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    nlohmann::json values = nlohmann::json::array();
    for (double v : outcome.values)
        values.push_back(finite_or_null(v));
    nlohmann::json id = nlohmann::json::array();
    for (double v : identification)
        id.push_back(finite_or_null(v));
    return {{"record", outcome.number},
            {"identification", id},
            {"failure",
             outcome.ok() ? nlohmann::json(nullptr)
                          : nlohmann::json(analysis::to_string(outcome.failure))},
            {"message", outcome.message},
            {"values", values}};
}

} // namespace hawser::report
