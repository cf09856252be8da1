#include "hawser/report/line_dynamics_report.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {
constexpr double newtons_per_kilonewton = 1.0e3;
const char* const component_names[3] = {"inline", "transverse", "vertical"};
} // namespace

nlohmann::json line_dynamics_json(const analysis::LineDynamicsAnswer& a) {
    nlohmann::json j;
    j["line"] = a.line;
    j["method"] = analysis::to_string(a.method);
    j["converged"] = a.ok();
    j["message"] = a.message;
    j["mean_fairlead_tension"] = a.mean_fairlead_tension;
    j["iterations"] = a.iterations;
    if (!a.omega.empty()) {
        j["omega"] = a.omega;
        nlohmann::json top, bottom;
        for (int c = 0; c < 3; ++c) {
            top[component_names[c]] = a.fairlead[c];
            bottom[component_names[c]] = a.anchor[c];
        }
        j["fairlead"] = top;
        j["anchor"] = bottom;
        return j;
    }
    j["fairlead_tension_amplitude"] = a.fairlead_tension_amplitude;
    j["anchor_tension_amplitude"] = a.anchor_tension_amplitude;
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& n : a.nodes)
        nodes.push_back({{"s", n.arc_length},
                         {"x", n.position.x()},
                         {"y", n.position.y()},
                         {"z", n.position.z()},
                         {"mean_tension", n.mean_tension},
                         {"tension_amplitude", n.tension_amplitude}});
    j["nodes"] = nodes;
    return j;
}

std::string line_dynamics_report(const analysis::LineDynamicsAnswer& a) {
    const std::string method = a.method == analysis::LineDynamicsMethod::fem ? "FEM" : "SAM";
    std::string out =
        title_block(fmt::format("LINE DYNAMICS, LINE {} ({} - analysis)", a.line, method));
    out += labelled_value(
        "Mean fairlead tension", a.mean_fairlead_tension / newtons_per_kilonewton, "kN");
    if (!a.ok()) {
        out += " " + a.message + "\n";
        return out;
    }
    if (!a.omega.empty()) {
        out += "\n  omega  period     Fairlead tension per unit motion (kN/m)\n";
        out += " (rad/s)   (s)       inline  transverse    vertical\n";
        for (std::size_t k = 0; k < a.omega.size(); ++k)
            out += fmt::format("{:8.3f}{:7.2f}{:13.2f}{:12.2f}{:12.2f}\n",
                               a.omega[k],
                               2.0 * std::numbers::pi / a.omega[k],
                               a.fairlead[0][k] / newtons_per_kilonewton,
                               a.fairlead[1][k] / newtons_per_kilonewton,
                               a.fairlead[2][k] / newtons_per_kilonewton);
        return out;
    }
    out += labelled_value(
        "Fairlead tension amplitude", a.fairlead_tension_amplitude / newtons_per_kilonewton, "kN");
    out += labelled_value(
        "Anchor tension amplitude", a.anchor_tension_amplitude / newtons_per_kilonewton, "kN");
    out += "\n  Node      s (m)      x (m)      y (m)      z (m)  Mean T (kN)  Ampl. (kN)\n";
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const auto& n = a.nodes[i];
        out += fmt::format("{:6d}{:11.2f}{:11.2f}{:11.2f}{:11.2f}{:13.2f}{:12.2f}\n",
                           i,
                           n.arc_length,
                           n.position.x(),
                           n.position.y(),
                           n.position.z(),
                           n.mean_tension / newtons_per_kilonewton,
                           n.tension_amplitude / newtons_per_kilonewton);
    }
    return out;
}

} // namespace hawser::report
