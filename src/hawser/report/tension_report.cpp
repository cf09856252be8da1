#include "hawser/report/tension_report.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/core/units.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

using tension::LineTension;
using tension::TensionMethod;
using tension::TensionResult;
using tension::TensionRow;

double kN(double newtons) {
    return newtons / units::kN;
}

std::string motion_title(const TensionResult& r) {
    if (r.lf && r.wf) return "LF AND WF MOTION";
    return r.wf ? "WF MOTION" : "LF MOTION";
}

std::string safety(const std::optional<double>& factor) {
    return fixed(
        std::min(factor.value_or(printed_safety_factor_cap), printed_safety_factor_cap), 8, 2);
}

/// The seven tension columns of a row: static, LF std and extreme, WF base, WF std and extreme,
/// total, F9.1 in kN.
std::string row_columns(const TensionRow& row) {
    std::string text;
    for (const double v : {row.static_tension,
                           row.lf_sdev,
                           row.lf_extreme,
                           row.wf_base,
                           row.wf_sdev,
                           row.wf_extreme,
                           row.total})
        text += fixed(kN(v), 9, 1);
    return text;
}

/// The method that gave a line's WF values: its own, or quasi-static where it does not apply.
TensionMethod used_method(const LineTension& t) {
    return t.not_applicable ? TensionMethod::quasi_static : t.method;
}

std::string method_words(TensionMethod method) {
    switch (method) {
    case TensionMethod::quasi_static:
        return "quasistatic model";
    case TensionMethod::sam:
        return "simplified dynamic model";
    case TensionMethod::external:
        return "external transfer functions";
    case TensionMethod::fem:
        return "finite element model";
    }
    return "unknown model";
}

std::string statistic_words(const response::StatisticalParameters& p) {
    switch (p.statistic) {
    case response::ExtremeStatistic::expected:
        return "Expected";
    case response::ExtremeStatistic::most_probable:
        return "Most probable";
    case response::ExtremeStatistic::quantile:
        return fmt::format("Quantile, q = {:.2f}", p.quantile);
    }
    return "unknown";
}

/// MIMOSA's footer lines (dialogue.md 8.2): the WF method (per group of lines when they differ),
/// the LF and WF extreme methods, the statistic. `bound` is "Max" or "Min".
std::string footer(const TensionResult& r, std::string_view bound) {
    std::map<TensionMethod, std::vector<int>> by_method;
    for (const auto& t : r.lines)
        if (t.ok()) by_method[used_method(t)].push_back(t.line);
    std::string text;
    if (r.wf) {
        for (const auto& [method, lines] : by_method) {
            text += fmt::format(" WF tensions calculated using {}", method_words(method));
            if (by_method.size() > 1) text += fmt::format(" (lines {})", fmt::join(lines, ", "));
            text += "\n";
        }
    }
    if (r.lf)
        text += fmt::format(
            " {} LF: {} based\n",
            bound,
            r.lf_extremes == response::LfExtremeChoice::non_gaussian ? "Non-Rayleigh" : "Rayleigh");
    if (r.wf) {
        const bool sam = by_method.contains(TensionMethod::sam);
        const bool fem = by_method.contains(TensionMethod::fem);
        const bool dynamic = sam || fem;
        const bool quasi_static = by_method.contains(TensionMethod::quasi_static) ||
                                  by_method.contains(TensionMethod::external);
        const std::string_view dynamic_words =
            r.options.wf_extremes == tension::WfTensionExtremes::non_rayleigh ? "Non-Rayleigh"
                                                                              : "Rayleigh";
        const std::string_view dynamic_models = sam && fem ? "simplified dynamic and finite "
                                                             "element models"
                                                : sam      ? "simplified dynamic model"
                                                           : "finite element model";
        if (dynamic && quasi_static)
            text += fmt::format(" {} WF: {} based ({}), Rayleigh based (the other lines)\n",
                                bound,
                                dynamic_words,
                                dynamic_models);
        else
            text += fmt::format(" {} WF: {} based\n", bound, dynamic ? dynamic_words : "Rayleigh");
    }
    text += fmt::format(" Maxima: {}\n", statistic_words(r.statistics));
    return text;
}

std::string not_applicable_row(const LineTension& t) {
    return fmt::format("{:4d}   ** Chosen method of calculation not applicable ** ({}); "
                       "quasi-static values:\n",
                       t.line,
                       *t.not_applicable);
}

std::string failed_row(const LineTension& t) {
    return fmt::format("{:4d}   ** no tension: {} **\n", t.line, t.message);
}

/// The rows of the top-tension table of the maximum (or the minimum): a failed line says why, a
/// line whose method does not apply says so before its quasi-static row.
std::string top_tension_rows(const TensionResult& r, bool maximum) {
    std::string text;
    for (const auto& t : r.lines) {
        if (!t.ok()) {
            text += failed_row(t);
            continue;
        }
        if (t.not_applicable) text += not_applicable_row(t);
        text += fmt::format("{:4d}{}{}{:5d}\n",
                            t.line,
                            row_columns(maximum ? t.max : t.min),
                            safety(maximum ? t.least_segment_safety_factor : t.min_safety_factor),
                            maximum ? t.least_segment : t.min_safety_segment);
    }
    return text;
}

const LineTension* most_loaded(const TensionResult& r) {
    const LineTension* most = nullptr;
    for (const auto& t : r.lines) {
        if (!t.ok() || !t.least_segment_safety_factor) continue;
        if (!most || *t.least_segment_safety_factor < *most->least_segment_safety_factor) most = &t;
    }
    return most;
}

nlohmann::json statistics_json(double sdev, double significant, double extreme) {
    return {{"std", sdev}, {"significant", significant}, {"max", extreme}};
}

nlohmann::json row_json(const TensionRow& row) {
    return {{"static", row.static_tension},
            {"lf", statistics_json(row.lf_sdev, row.lf_significant, row.lf_extreme)},
            {"wf_base", row.wf_base},
            {"wf", statistics_json(row.wf_sdev, row.wf_significant, row.wf_extreme)},
            {"total", row.total}};
}

nlohmann::json dynamic_json(const linedyn::SamResult& sam, const tension::SamExtreme& extreme) {
    const auto& c = sam.coefficients;
    return {{"model", "sam"},
            {"std", sam.sigma_td},
            {"std_rate", sam.sigma_td_dot},
            {"max", extreme.value},
            {"extremes", std::string(to_string(extreme.method))},
            {"statistic", std::string(response::to_string(extreme.statistic))},
            {"cycles", extreme.cycles},
            {"drag_parameter",
             extreme.pure_drag ? nlohmann::json("pure_drag") : nlohmann::json(extreme.k)},
            {"motion_std", sam.sigma_xt},
            {"line_motion_std", sam.sigma_u},
            {"line_velocity_std", sam.sigma_u_dot},
            {"mass", c.mass},
            {"quadratic_drag", c.drag},
            {"damping", c.damping},
            {"geometric_stiffness", c.geometric_stiffness},
            {"elastic_stiffness", c.elastic_stiffness},
            {"quasi_static_stiffness", c.quasi_static_stiffness},
            {"tangent", {c.tangent.x(), c.tangent.y()}},
            {"iterations", sam.iterations},
            {"residual", sam.residual}};
}

nlohmann::json fem_dynamic_json(const tension::FemLineDynamics& fem,
                                const tension::SamExtreme& extreme) {
    const tension::FemExtremeResult& r = fem.extremes;
    return {{"model", "fem"},
            {"std", r.first.tension_std.empty() ? 0.0 : r.first.fairlead_std()},
            {"std_rate", r.first.tension_rate_std.empty() ? 0.0 : r.first.fairlead_rate_std()},
            {"max", extreme.value},
            {"extremes", std::string(to_string(r.method))},
            {"statistic", std::string(response::to_string(extreme.statistic))},
            {"cycles", extreme.cycles},
            {"ratio", r.ratio},
            {"anchor_std", r.first.tension_std.empty() ? 0.0 : r.first.tension_std.front()},
            {"anchor_max", r.extreme.empty() ? 0.0 : r.extreme.front()},
            {"arc_length", fem.arc},
            {"node_std", r.first.tension_std},
            {"node_max", r.extreme},
            {"wave_components", fem.wave_components},
            {"iterations", r.first.iterations},
            {"residual", r.first.residual}};
}

nlohmann::json line_json(const LineTension& t) {
    nlohmann::json j = {{"line", t.line},
                        {"method", std::string(to_string(t.method))},
                        {"status", std::string(to_string(t.status))},
                        {"message", t.message}};
    j["not_applicable"] = t.not_applicable ? nlohmann::json(*t.not_applicable) : nlohmann::json();
    if (!t.ok()) return j;
    j["static"] = t.max.static_tension;
    j["lf"] = statistics_json(t.max.lf_sdev, t.max.lf_significant, t.max.lf_extreme);
    j["wf_base"] = t.max.wf_base;
    j["wf"] = statistics_json(t.max.wf_sdev, t.max.wf_significant, t.max.wf_extreme);
    j["max_total"] = t.max.total;
    j["min_total"] = t.min.total;
    j["maximum"] = row_json(t.max);
    j["minimum"] = row_json(t.min);
    j["breaking_strength"] = t.breaking_strength;
    j["safety_factor"] = optional_json(t.safety_factor);
    j["least_segment_safety_factor"] = optional_json(t.least_segment_safety_factor);
    j["least_segment"] = t.least_segment;
    j["min_safety_factor"] = optional_json(t.min_safety_factor);
    j["slack"] = t.slack;
    j["anchor"] = {{"max_horizontal", t.anchor.max_horizontal},
                   {"max_vertical", t.anchor.max_vertical},
                   {"max_total", t.anchor.max.total},
                   {"min_total", t.anchor.min.total},
                   {"uplift", t.anchor.uplift},
                   {"maximum", row_json(t.anchor.max)},
                   {"minimum", row_json(t.anchor.min)}};
    nlohmann::json segments = nlohmann::json::array();
    for (const auto& s : t.segments)
        segments.push_back({{"segment", s.segment},
                            {"breaking_strength", s.breaking_strength},
                            {"max_total", s.max.total},
                            {"min_total", s.min.total},
                            {"safety_factor", optional_json(s.safety_factor)},
                            {"maximum", row_json(s.max)},
                            {"minimum", row_json(s.min)}});
    j["segments"] = segments;
    if (t.sam_max && t.dynamic_max)
        j["dynamic"] = {{"maximum_side", dynamic_json(*t.sam_max, *t.dynamic_max)},
                        {"minimum_side", dynamic_json(*t.sam_min, *t.dynamic_min)}};
    if (t.fem_max && t.fem_min && t.dynamic_max && t.dynamic_min)
        j["dynamic"] = {{"maximum_side", fem_dynamic_json(*t.fem_max, *t.dynamic_max)},
                        {"minimum_side", fem_dynamic_json(*t.fem_min, *t.dynamic_min)}};
    const auto& q = t.quasi_static;
    j["wf_base_point"] = {{"horizontal_distance", q.max.wf_base.position.x()},
                          {"height_above_anchor", q.max.wf_base.position.y()},
                          {"after_lf_extreme", q.max.base_after_lf_extreme}};
    return j;
}

} // namespace

std::string tension_options_block(const TensionResult& r) {
    std::string text = title_block("LINE TENSION OPTIONS");
    text += labelled_line("Degrees of freedom of the LF model", r.dof.six() ? "6" : "3");
    text +=
        labelled_line("WF tension method (every line)", std::string(to_string(r.options.method)));
    for (const auto& [line, method] : r.options.line_methods)
        text += labelled_line(fmt::format("WF tension method of line {}", line),
                              std::string(to_string(method)));
    text += labelled_value(
        "Duration of short term statistics", r.statistics.duration / units::hour, "h");
    text += labelled_line("Maxima", statistic_words(r.statistics));
    text += labelled_line("WF tension extremes (dynamic models)",
                          r.options.wf_extremes == tension::WfTensionExtremes::non_rayleigh
                              ? "Non-Rayleigh (drag-based peaks, 2.88)"
                              : "Rayleigh");
    text += labelled_line("LF tension extremes",
                          r.lf_extremes == response::LfExtremeChoice::non_gaussian
                              ? "Non-Rayleigh (Stansberg-type, reconstructed)"
                              : "Rayleigh");
    return text + "\n";
}

std::string max_line_tension_table(const TensionResult& r) {
    std::string text = title_block("MAXIMUM LINE TENSIONS. " + motion_title(r));
    text += " Line ----------------- Top tension (kN) ----------------------- Safety Segm.\n";
    text += " No.   Static   StD LF   Max LF  WF Base   StD WF   Max WF  Max Tot  factor  No.\n";
    return text + top_tension_rows(r, true) + footer(r, "Max") + "\n";
}

std::string max_segment_tension_table(const TensionResult& r) {
    std::string text = title_block("MAXIMUM LINE TENSIONS. " + motion_title(r));
    text += " Line Seg. ------------------- Tensions (kN) ------------------------ Safety\n";
    text += " No.  No.   Static   StD LF   Max LF  WF Base   StD_WF   Max_WF  Max_Tot  factor\n";
    for (const auto& t : r.lines) {
        if (!t.ok()) continue;
        if (t.segments.empty()) {
            // A direct-table line: its own tension and strength as segment 1 (formats.md A-02).
            text += fmt::format(
                "{:4d}{:5d}{}{}\n", t.line, 1, row_columns(t.max), safety(t.safety_factor));
        }
        for (const auto& s : t.segments)
            text += fmt::format(
                "{:4d}{:5d}{}{}\n", t.line, s.segment, row_columns(s.max), safety(s.safety_factor));
        text += "\n";
    }
    return text + footer(r, "Max") + "\n";
}

std::string max_anchor_load_table(const TensionResult& r) {
    std::string text = title_block("MAXIMUM ANCHOR LOAD (kN). " + motion_title(r));
    text += " Line No.   Static   StD LF   Max LF  WF Base   StD WF   Max WF  Max Tot  Horiz.  "
            "Vert. Uplift\n";
    for (const auto& t : r.lines) {
        if (!t.ok()) continue; // a line whose method does not apply: its quasi-static load
        text += fmt::format("{:8d}{}{}{} {}\n",
                            t.line,
                            row_columns(t.anchor.max),
                            fixed(kN(t.anchor.max_horizontal), 8, 1),
                            fixed(kN(t.anchor.max_vertical), 7, 1),
                            t.anchor.uplift ? "  yes" : "   no");
    }
    return text + "\n";
}

std::string min_line_tension_table(const TensionResult& r) {
    std::string text = title_block("MINIMUM LINE TENSIONS. " + motion_title(r));
    text += " Line ----------------- Top tension (kN) ----------------------- Safety Segm.\n";
    text += " No.   Static   StD LF   Min LF  WF Base   StD WF   Min WF  Min Tot  factor  No.\n";
    text += top_tension_rows(r, false);
    std::vector<int> slack;
    for (const auto& t : r.lines)
        if (t.ok() && t.slack) slack.push_back(t.line);
    text += footer(r, "Min");
    if (!slack.empty())
        text += fmt::format(" WARNING: line(s) {} may go slack (minimum tension zero)\n",
                            fmt::join(slack, ", "));
    return text + "\n";
}

std::string tension_summary(const TensionResult& r) {
    std::string text;
    if (const LineTension* t = most_loaded(r))
        text += fmt::format(" Most loaded line: {} (segment {}), maximum tension {:.1f} kN, "
                            "safety factor {:.2f}\n",
                            t->line,
                            t->least_segment,
                            kN(t->max.total),
                            *t->least_segment_safety_factor);
    const LineTension* anchor = nullptr;
    for (const auto& t : r.lines)
        if (t.ok() && (!anchor || t.anchor.max.total > anchor->anchor.max.total)) anchor = &t;
    if (anchor)
        text += fmt::format(" Largest anchor load: line {}, {:.1f} kN ({:.1f} kN horizontal, "
                            "{:.1f} kN vertical{})\n",
                            anchor->line,
                            kN(anchor->anchor.max.total),
                            kN(anchor->anchor.max_horizontal),
                            kN(anchor->anchor.max_vertical),
                            anchor->anchor.uplift ? ", uplift" : "");
    if (r.failed_lines > 0) text += fmt::format(" {} line(s) without tension\n", r.failed_lines);
    return text;
}

std::string tension_report(const TensionResult& r) {
    return tension_options_block(r) + max_line_tension_table(r) + max_segment_tension_table(r) +
           max_anchor_load_table(r) + min_line_tension_table(r) + tension_summary(r);
}

nlohmann::json tension_json(const TensionResult& r) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& t : r.lines)
        lines.push_back(line_json(t));
    nlohmann::json methods = nlohmann::json::object();
    for (const auto& [line, method] : r.options.line_methods)
        methods[std::to_string(line)] = std::string(to_string(method));
    nlohmann::json options = {
        {"dof", r.dof.six() ? 6 : 3},
        {"method", std::string(to_string(r.options.method))},
        {"line_methods", methods},
        {"duration", r.statistics.duration},
        {"extreme", std::string(response::to_string(r.statistics.statistic))},
        {"quantile", r.statistics.quantile},
        {"lf_extremes", std::string(response::to_string(r.lf_extremes))},
        {"wf_tension_extremes", std::string(to_string(r.options.wf_extremes))},
        {"lf", r.lf},
        {"wf", r.wf}};
    return {{"lines", lines}, {"options", options}, {"failed_lines", r.failed_lines}};
}

std::string tension_csv(const TensionResult& r) {
    std::string text = "line,place,method,static_kN,lf_std_kN,lf_max_kN,wf_base_kN,wf_std_kN,"
                       "wf_max_kN,max_total_kN,min_total_kN,breaking_strength_kN,safety_factor\n";
    const auto row = [&](const LineTension& t,
                         std::string_view place,
                         const TensionRow& max,
                         const TensionRow& min,
                         double strength,
                         const std::optional<double>& factor) {
        text += fmt::format(
            "{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{}\n",
            t.line,
            place,
            to_string(used_method(t)),
            kN(max.static_tension),
            kN(max.lf_sdev),
            kN(max.lf_extreme),
            kN(max.wf_base),
            kN(max.wf_sdev),
            kN(max.wf_extreme),
            kN(max.total),
            kN(min.total),
            kN(strength),
            factor ? fmt::format("{:.4f}", *factor) : std::string());
    };
    for (const auto& t : r.lines) {
        if (!t.ok()) continue;
        row(t, "fairlead", t.max, t.min, t.breaking_strength, t.safety_factor);
        for (const auto& s : t.segments)
            row(t,
                fmt::format("segment {}", s.segment),
                s.max,
                s.min,
                s.breaking_strength,
                s.safety_factor);
        row(t, "anchor", t.anchor.max, t.anchor.min, 0.0, std::nullopt);
    }
    return text;
}

} // namespace hawser::report
