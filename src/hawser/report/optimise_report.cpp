#include "hawser/report/optimise_report.hpp"

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

constexpr int optimise_tension_width = 10;
constexpr int optimise_tension_decimals = 1;
constexpr int optimise_run_width = 9;
constexpr int optimise_run_decimals = 3;

std::string optimise_kn(double newton) {
    return fixed(newton / units::kN, optimise_tension_width, optimise_tension_decimals);
}

} // namespace

std::string optimise_report(const analysis::OptimiseAnalysis& r) {
    const bool minimax = r.method == analysis::OptimiseMethod::minimax;
    std::string text;
    if (!r.ok() && r.lines.empty()) {
        text += fmt::format(" *** {} not found ***\n {}\n",
                            minimax ? "Optimum line tensions" : "Optimum forces",
                            r.message);
        return text;
    }
    if (!r.ok()) text += fmt::format(" *** {} ***\n", r.message);
    text += title_block(minimax ? "OPTIMUM LINE TENSIONS"
                                : "OPTIMUM FORCES IN POSITIONING SYSTEM (THRUSTERS, LINES)");
    text += labelled_line("Method", std::string(analysis::to_string(r.method)));
    text += labelled_value("Position X1 (north)", r.pose[0], "m");
    text += labelled_value("Position X2 (east)", r.pose[1], "m");
    text += labelled_line("Heading", degrees(r.pose[component::yaw]));
    if (minimax) {
        text += labelled_value("Dynamic offset X1 (north)", r.offset.x(), "m");
        text += labelled_value("Dynamic offset X2 (east)", r.offset.y(), "m");
    }
    text += labelled_value("Lines' force, surge", r.required[0] / units::kN, "kN");
    text += labelled_value("Lines' force, sway", r.required[1] / units::kN, "kN");
    text += labelled_value("Lines' moment, yaw", r.required[2] / units::kN, "kN m");
    text += '\n';
    text += " Line   Hor. tension   Optimum    At offset  At offset   Winch run  Run now   Final "
            "hor.   Final\n";
    text += " No.    before (kN)    (kN)       before     optimum     (m)        (m)       "
            "tension    tension\n";
    for (const auto& l : r.lines) {
        if (!l.intact) {
            text += fmt::format(" {:>4}  broken\n", l.number);
            continue;
        }
        text += fmt::format(" {:>4}{} {}  {} {} {}  {} {} {} {}\n",
                            l.number,
                            l.free ? ' ' : '*',
                            optimise_kn(l.initial),
                            optimise_kn(l.optimum),
                            optimise_kn(l.offset_initial),
                            optimise_kn(l.offset_optimum),
                            fixed(l.winch_change, optimise_run_width, optimise_run_decimals),
                            fixed(l.winch_run, optimise_run_width, optimise_run_decimals),
                            optimise_kn(l.final_horizontal),
                            optimise_kn(l.final_tension));
    }
    text += " *: tension unchanged (fixed, or no winch). Winch run: hauled in (negative: paid "
            "out).\n Final: at the equilibrium of the winched system (fairlead tension in the "
            "last column).\n";
    if (!r.thrusters.empty()) {
        text += '\n';
        text += " Thruster  Force before (kN)   Optimum force (kN)   Capacity\n";
        text += " No.       F1        F2        F1        F2         (kN)\n";
        for (const auto& t : r.thrusters)
            text += fmt::format(" {:>4}{}  {}{}{}{} {}\n",
                                t.number,
                                t.azimuth ? 'A' : 'F',
                                optimise_kn(t.initial.x()),
                                optimise_kn(t.initial.y()),
                                optimise_kn(t.optimum.x()),
                                optimise_kn(t.optimum.y()),
                                optimise_kn(t.capacity));
        text += " A: azimuth, F: fixed direction; vessel axes.\n";
    }
    text += '\n';
    text += labelled_value(minimax && r.offset != Vec2::Zero()
                               ? "Largest hor. tension before (at offset)"
                               : "Largest hor. tension before",
                           r.largest_before / units::kN,
                           "kN");
    text += labelled_value(minimax && r.offset != Vec2::Zero()
                               ? "Largest hor. tension optimum (at offset)"
                               : "Largest hor. tension optimum",
                           r.largest_after / units::kN,
                           "kN");
    if (r.minimax && r.minimax->least_change_step > 0) {
        text += labelled_value(
            "Sum of tension changes, minimax", r.minimax->change_before / units::kN, "kN");
        text += labelled_value(
            "Sum of tension changes, least change", r.minimax->change_after / units::kN, "kN");
    }
    text += labelled_value(
        "Largest hor. tension at new equilibrium", r.largest_final / units::kN, "kN");
    text += labelled_value("New equilibrium from optimised position", r.equilibrium_shift, "m");
    if (r.ok()) text += fmt::format(" {}\n", r.message);
    return text;
}

nlohmann::json optimise_json(const analysis::OptimiseAnalysis& r) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& l : r.lines)
        lines.push_back({{"line", l.number},
                         {"intact", l.intact},
                         {"free", l.free},
                         {"initial_tension", l.initial_tension},
                         {"initial", l.initial},
                         {"optimum", l.optimum},
                         {"offset_initial", l.offset_initial},
                         {"offset_optimum", l.offset_optimum},
                         {"lower", l.lower},
                         {"upper", l.upper},
                         {"winch_change", l.winch_change},
                         {"winch_run", l.winch_run},
                         {"achieved", l.achieved},
                         {"final_horizontal", l.final_horizontal},
                         {"final_tension", l.final_tension}});
    nlohmann::json thrusters = nlohmann::json::array();
    for (const auto& t : r.thrusters)
        thrusters.push_back({{"thruster", t.number},
                             {"azimuth", t.azimuth},
                             {"initial", {t.initial.x(), t.initial.y()}},
                             {"optimum", {t.optimum.x(), t.optimum.y()}},
                             {"capacity", t.capacity}});
    nlohmann::json j = {{"method", std::string(analysis::to_string(r.method))},
                        {"converged", r.ok()},
                        {"status", std::string(to_string(r.status))},
                        {"message", r.message},
                        {"warnings", r.warnings},
                        {"pose", pose_json(r.pose)},
                        {"offset", {r.offset.x(), r.offset.y()}},
                        {"required", vec3_json(r.required)},
                        {"largest_before", r.largest_before},
                        {"largest_after", r.largest_after},
                        {"largest_final", r.largest_final},
                        {"equilibrium_shift", r.equilibrium_shift},
                        {"lines", lines},
                        {"thrusters", thrusters}};
    if (r.minimax)
        j["lp"] = {
            {"iterations", r.minimax->iterations},
            {"largest", r.minimax->last_lp.largest},
            {"equilibrium_multipliers", vec3_json(r.minimax->last_lp.equilibrium_multipliers)},
            {"rank", r.minimax->rank},
            {"least_change_step", r.minimax->least_change_step},
            {"change_before", r.minimax->change_before},
            {"change_after", r.minimax->change_after}};
    j["equilibrium"] =
        r.equilibrium ? equilibrium_state_json(*r.equilibrium, r.dof) : nlohmann::json(nullptr);
    return j;
}

} // namespace hawser::report
