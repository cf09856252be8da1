#include "hawser/report/assess_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

using analysis::AssessAnalysis;
using analysis::ConditionAssessment;
using analysis::LineAssessment;

double assess_kN(double newtons) {
    return newtons / units::kN;
}

std::string assess_pass_word(bool pass) {
    return pass ? "pass" : "FAIL";
}

std::string assess_broken_text(const ConditionAssessment& k) {
    return k.broken_line ? std::to_string(*k.broken_line) : std::string("-");
}

std::string assess_factor_set_text(const AssessAnalysis& r) {
    const auto& o = r.options;
    if (o.code == assess::DesignCode::dnv_os_e301) {
        const auto& set = o.dnv();
        return fmt::format("ULS {:.2f}/{:.2f}, ALS {:.2f}/{:.2f}, S_c = {:.2f} MBS",
                           set.uls.mean,
                           set.uls.dynamic,
                           set.als.mean,
                           set.als.dynamic,
                           o.dnv_capacity_factor);
    }
    const auto set_text = [](const assess::ApiFactorSet& s) {
        return fmt::format("{:.2f}/{:.2f}/{:.2f}", s.intact, s.damaged, s.transient);
    };
    return fmt::format("FoS intact/damaged/transient: quasi-static {}, dynamic {}",
                       set_text(o.api_quasi_static),
                       set_text(o.api_dynamic));
}

std::string assess_code_text(const AssessAnalysis& r) {
    if (r.options.code == assess::DesignCode::api_rp_2sk)
        return std::string(assess::to_string(r.options.code));
    return fmt::format(
        "{}, class {}", assess::to_string(r.options.code), r.options.consequence_class);
}

std::string assess_condition_label(const ConditionAssessment& k) {
    return fmt::format("{:.1f} deg {}{}",
                       bearing_deg(k.heading),
                       assess::to_string(k.condition),
                       k.broken_line ? fmt::format(" (line {})", *k.broken_line) : std::string());
}

std::string assess_optional_fixed(const std::optional<double>& v, int width, int decimals) {
    return v ? fixed(*v, width, decimals) : fmt::format("{:>{}}", "-", width);
}

nlohmann::json assess_factors_json(const AssessAnalysis& r) {
    const auto& o = r.options;
    const auto dnv = [](const assess::DnvFactorSet& s) {
        return nlohmann::json{{"uls", {{"mean", s.uls.mean}, {"dynamic", s.uls.dynamic}}},
                              {"als", {{"mean", s.als.mean}, {"dynamic", s.als.dynamic}}}};
    };
    const auto api = [](const assess::ApiFactorSet& s) {
        return nlohmann::json{
            {"intact", s.intact}, {"damaged", s.damaged}, {"transient", s.transient}};
    };
    if (o.code == assess::DesignCode::dnv_os_e301)
        return {{"dnv", dnv(o.dnv())}, {"capacity_factor", o.dnv_capacity_factor}};
    return {{"quasi_static", api(o.api_quasi_static)}, {"dynamic", api(o.api_dynamic)}};
}

nlohmann::json assess_line_json(const LineAssessment& a) {
    return {{"line", a.line},
            {"segment", a.segment},
            {"method", std::string(tension::to_string(a.method))},
            {"analysis_type", std::string(assess::to_string(a.analysis_type))},
            {"mean_tension", a.tension.mean},
            {"dynamic_tension", a.tension.dynamic()},
            {"extreme_tension", a.tension.extreme},
            {"min_tension", optional_json(a.min_tension)},
            {"breaking_strength", a.tension.breaking_strength},
            {"design_tension", a.check.design_tension},
            {"capacity", a.check.capacity},
            {"factor_of_safety", optional_json(a.check.factor_of_safety)},
            {"required_factor_of_safety", optional_json(a.check.required_factor_of_safety)},
            {"utilisation", a.check.utilisation},
            {"uplift", a.uplift},
            {"uplift_allowed", a.uplift_allowed},
            {"slack", a.slack},
            {"pass", a.pass}};
}

nlohmann::json assess_governing_json(const AssessAnalysis& r,
                                     const analysis::GoverningCondition& g) {
    const auto& k = r.conditions[g.condition];
    return {{"line", g.line},
            {"utilisation", g.utilisation},
            {"heading", bearing(k.heading)},
            {"condition", std::string(assess::to_string(k.condition))},
            {"broken_line", k.broken_line ? nlohmann::json(*k.broken_line) : nlohmann::json()}};
}

} // namespace

std::string assess_choices(const AssessAnalysis& r) {
    std::string text = title_block("DESIGN ASSESSMENT OF THE MOORING");
    text += labelled_line("Design code", assess::to_string(r.options.code));
    if (r.options.code == assess::DesignCode::dnv_os_e301)
        text += labelled_line("Consequence class", std::to_string(r.options.consequence_class));
    text += labelled_line("Factor set", assess_factor_set_text(r));
    text += labelled_line("Tension method", tension::to_string(r.tension.method));
    text += labelled_line("Transient tension", "quasi-static + significant WF and LF (3.7.10)");
    const double first = bearing_deg(r.headings.front());
    const double last = bearing_deg(r.headings.back());
    text += labelled_line(
        "Headings (wave direction)",
        r.headings.size() == 1
            ? fmt::format("{:.1f} deg", first)
            : fmt::format("{} from {:.1f} to {:.1f} deg", r.headings.size(), first, last));
    return text + "\n";
}

std::string assess_table(const AssessAnalysis& r) {
    std::string text = title_block("LINE CHECKS BY HEADING AND CONDITION");
    text += "  Heading Condition Broken Line Seg   T mean    T dyn   T extr      MBS   Design "
            "Capacity    FoS  FoS req  Util. Upl Slk Pass\n";
    text += "      deg                              kN       kN       kN       kN       kN     "
            "  kN                                    \n";
    for (const auto& k : r.conditions) {
        for (const auto& a : k.lines)
            text += fmt::format(" {:>8.1f} {:<9} {:>6} {:>4} {:>3} {:>8.0f} {:>8.0f} {:>8.0f} "
                                "{:>8.0f} {:>8.0f} {:>8.0f} {} {} {} {:>3} {:>3} {}\n",
                                bearing_deg(k.heading),
                                assess::to_string(k.condition),
                                assess_broken_text(k),
                                a.line,
                                a.segment,
                                assess_kN(a.tension.mean),
                                assess_kN(a.tension.dynamic()),
                                assess_kN(a.tension.extreme),
                                assess_kN(a.tension.breaking_strength),
                                assess_kN(a.check.design_tension),
                                assess_kN(a.check.capacity),
                                assess_optional_fixed(a.check.factor_of_safety, 6, 2),
                                assess_optional_fixed(a.check.required_factor_of_safety, 8, 2),
                                fixed(a.check.utilisation, 6, 3),
                                a.uplift ? (a.uplift_allowed ? "ok" : "yes") : "-",
                                a.slack ? "yes" : "-",
                                assess_pass_word(a.pass));
        text += fmt::format("   {}: offset {} m ({}), {}{}\n",
                            assess_condition_label(k),
                            assess_optional_fixed(k.offset, 1, 1),
                            k.allowed_offset ? fmt::format("allowed {:.1f} m", *k.allowed_offset)
                                             : std::string("not checked"),
                            assess_pass_word(k.pass),
                            k.ok() ? std::string() : " (" + k.message + ")");
    }
    return text + "\n";
}

std::string assess_summary(const AssessAnalysis& r) {
    std::string text = title_block("GOVERNING CONDITIONS");
    text += "  Line  Utilisation  Condition\n";
    for (const auto& g : r.governing_lines)
        text += fmt::format(" {:>5}  {}  {}\n",
                            g.line,
                            fixed(g.utilisation, 11, 3),
                            assess_condition_label(r.conditions[g.condition]));
    std::size_t failed = 0;
    for (const auto& k : r.conditions)
        failed += k.pass ? 0 : 1;
    text += "\n";
    if (r.governing) {
        const auto& k = r.conditions[r.governing->condition];
        text += labelled_line("Governing condition", assess_condition_label(k));
        text += labelled_line("Governing line", std::to_string(r.governing->line));
        text += labelled_line(fmt::format("Utilisation ({})", assess_code_text(r)),
                              fixed(r.governing->utilisation, 0, 3));
    }
    text += labelled_line("Conditions failing or without answer",
                          fmt::format("{} of {}", failed, r.conditions.size()));
    text += labelled_line("Assessment", r.pass ? "PASS" : "FAIL");
    return text;
}

std::string assess_report(const AssessAnalysis& r) {
    return assess_choices(r) + assess_table(r) + assess_summary(r);
}

nlohmann::json assess_json(const AssessAnalysis& r) {
    nlohmann::json conditions = nlohmann::json::array();
    for (const auto& k : r.conditions) {
        nlohmann::json lines = nlohmann::json::array();
        for (const auto& a : k.lines)
            lines.push_back(assess_line_json(a));
        conditions.push_back(
            {{"heading", bearing(k.heading)},
             {"condition", std::string(assess::to_string(k.condition))},
             {"broken_line", k.broken_line ? nlohmann::json(*k.broken_line) : nlohmann::json()},
             {"status", std::string(to_string(k.status))},
             {"message", k.message},
             {"lines", lines},
             {"utilisation", k.utilisation},
             {"offset", optional_json(k.offset)},
             {"allowed_offset", optional_json(k.allowed_offset)},
             {"offset_pass", k.offset_pass},
             {"pass", k.pass}});
    }
    nlohmann::json governing_lines = nlohmann::json::array();
    for (const auto& g : r.governing_lines)
        governing_lines.push_back(assess_governing_json(r, g));
    nlohmann::json headings = nlohmann::json::array();
    for (const double h : r.headings)
        headings.push_back(bearing(h));
    return {{"code", std::string(assess::to_string(r.options.code))},
            {"consequence_class", r.options.consequence_class},
            {"factors", assess_factors_json(r)},
            {"tension_method", std::string(tension::to_string(r.tension.method))},
            {"headings", headings},
            {"conditions", conditions},
            {"governing",
             {{"overall", r.governing ? assess_governing_json(r, *r.governing) : nlohmann::json()},
              {"lines", governing_lines}}},
            {"pass", r.pass},
            {"status", std::string(to_string(r.status))},
            {"message", r.message}};
}

std::string assess_csv(const AssessAnalysis& r) {
    std::string text =
        "heading_deg,condition,broken_line,line,segment,analysis_type,mean_tension_kN,"
        "dynamic_tension_kN,extreme_tension_kN,breaking_strength_kN,design_tension_kN,capacity_kN,"
        "factor_of_safety,required_factor_of_safety,utilisation,uplift,slack,line_pass,offset_m,"
        "allowed_offset_m,condition_pass\n";
    const auto optional_cell = [](const std::optional<double>& v, int decimals) {
        return v ? fmt::format("{:.{}f}", *v, decimals) : std::string();
    };
    for (const auto& k : r.conditions) {
        const std::string tail = fmt::format("{},{},{}",
                                             optional_cell(k.offset, 3),
                                             optional_cell(k.allowed_offset, 3),
                                             k.pass ? 1 : 0);
        const std::string head = fmt::format("{:.3f},{},{}",
                                             bearing_deg(k.heading),
                                             assess::to_string(k.condition),
                                             k.broken_line ? std::to_string(*k.broken_line) : "");
        if (k.lines.empty()) text += head + ",,,,,,,,,,,,,,,," + tail + "\n";
        for (const auto& a : k.lines)
            text +=
                fmt::format("{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{:.5f},"
                            "{},{},{},{}\n",
                            head,
                            a.line,
                            a.segment,
                            assess::to_string(a.analysis_type),
                            assess_kN(a.tension.mean),
                            assess_kN(a.tension.dynamic()),
                            assess_kN(a.tension.extreme),
                            assess_kN(a.tension.breaking_strength),
                            assess_kN(a.check.design_tension),
                            assess_kN(a.check.capacity),
                            optional_cell(a.check.factor_of_safety, 4),
                            optional_cell(a.check.required_factor_of_safety, 2),
                            a.check.utilisation,
                            a.uplift ? 1 : 0,
                            a.slack ? 1 : 0,
                            a.pass ? 1 : 0,
                            tail);
    }
    return text;
}

namespace {

// The misalignment columns of the worst-environment table: wind and current offsets from the
// waves, when the sweep searched them.
struct WorstOffsetColumns {
    bool wind = false;
    bool current = false;
};

WorstOffsetColumns worst_offset_columns(const analysis::WorstEnvironmentAnalysis& r) {
    WorstOffsetColumns columns;
    for (const auto& h : r.headings) {
        columns.wind = columns.wind || h.wind_offset.has_value();
        columns.current = columns.current || h.current_offset.has_value();
    }
    return columns;
}

// A signed offset in degrees, -180..180.
double worst_offset_deg(double offset) {
    const double d = std::remainder(units::to_degrees(offset), 360.0);
    return d == 0.0 ? 0.0 : d;
}

std::string worst_environment_where(const WorstOffsetColumns& columns,
                                    const analysis::HeadingEnvironment& h) {
    std::string where = fmt::format("heading {:.1f} deg", bearing_deg(h.heading));
    if (columns.wind && h.wind_offset)
        where += fmt::format(", wind {:+.1f} deg", worst_offset_deg(*h.wind_offset));
    if (columns.current && h.current_offset)
        where += fmt::format(", current {:+.1f} deg", worst_offset_deg(*h.current_offset));
    return where;
}

} // namespace

std::string worst_environment_report(const analysis::WorstEnvironmentAnalysis& r) {
    const auto columns = worst_offset_columns(r);
    std::string text = title_block("MAXIMUM FORCE (worst combination of environment)");
    text += "  Heading";
    if (columns.wind) text += "     Wind";
    if (columns.current) text += "  Current";
    text += "     Force  Direction   Offset";
    text += r.line ? fmt::format("  Line {:>3} tension\n", *r.line) : std::string("\n");
    text += "      deg";
    if (columns.wind) text += "  rel deg";
    if (columns.current) text += "  rel deg";
    text += "        kN        deg        m";
    text += r.line ? std::string("                kN\n") : std::string("\n");
    for (const auto& h : r.headings) {
        text += fmt::format(" {:>8.1f}", bearing_deg(h.heading));
        if (columns.wind)
            text += h.wind_offset ? fmt::format(" {:>8.1f}", worst_offset_deg(*h.wind_offset))
                                  : fmt::format(" {:>8}", "-");
        if (columns.current)
            text += h.current_offset ? fmt::format(" {:>8.1f}", worst_offset_deg(*h.current_offset))
                                     : fmt::format(" {:>8}", "-");
        if (!h.ok()) {
            text += fmt::format("  no answer: {}\n", h.message);
            continue;
        }
        text += fmt::format(" {:>9.1f} {:>10.1f} {}",
                            assess_kN(h.force),
                            bearing_deg(h.force_direction),
                            assess_optional_fixed(h.offset, 8, 2));
        text += r.line
                    ? fmt::format(" {:>17}\n",
                                  h.line_tension ? fmt::format("{:.1f}", assess_kN(*h.line_tension))
                                                 : std::string("-"))
                    : std::string("\n");
    }
    text += "\n";
    const auto worst = [&](std::string_view what, const std::optional<std::size_t>& i, auto value) {
        if (!i) return;
        text += labelled_line(fmt::format("Largest {}", what),
                              fmt::format("{} at {}",
                                          value(r.headings[*i]),
                                          worst_environment_where(columns, r.headings[*i])));
    };
    worst("environmental force", r.worst_force, [](const auto& h) {
        return fmt::format("{:.1f} kN", assess_kN(h.force));
    });
    worst(
        "offset", r.worst_offset, [](const auto& h) { return fmt::format("{:.2f} m", *h.offset); });
    if (r.line)
        worst(fmt::format("tension of line {}", *r.line), r.worst_line_tension, [](const auto& h) {
            return fmt::format("{:.1f} kN", assess_kN(*h.line_tension));
        });
    return text;
}

nlohmann::json worst_environment_json(const analysis::WorstEnvironmentAnalysis& r) {
    nlohmann::json headings = nlohmann::json::array();
    for (const auto& h : r.headings)
        headings.push_back(
            {{"heading", bearing(h.heading)},
             {"wind_offset", optional_json(h.wind_offset)},
             {"current_offset", optional_json(h.current_offset)},
             {"force", h.ok() ? nlohmann::json(h.force) : nlohmann::json()},
             {"force_direction", h.ok() ? nlohmann::json(h.force_direction) : nlohmann::json()},
             {"offset", optional_json(h.offset)},
             {"line_tension", optional_json(h.line_tension)},
             {"status", std::string(to_string(h.status))},
             {"message", h.message}});
    const auto index = [](const std::optional<std::size_t>& i) {
        return i ? nlohmann::json(*i) : nlohmann::json();
    };
    return {{"line", r.line ? nlohmann::json(*r.line) : nlohmann::json()},
            {"headings", headings},
            {"worst",
             {{"force", index(r.worst_force)},
              {"offset", index(r.worst_offset)},
              {"line_tension", index(r.worst_line_tension)}}},
            {"status", std::string(to_string(r.status))},
            {"message", r.message}};
}

} // namespace hawser::report
