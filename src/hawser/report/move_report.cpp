#include "hawser/report/move_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

constexpr int pose_width = 9;

std::string pose_pair(double before, double after, std::string_view unit) {
    return fmt::format("{} -> {} {}",
                       fixed(before, pose_width, value_decimals),
                       fixed(after, pose_width, value_decimals),
                       unit);
}

/// The move's own tables (without the equilibrium after it).
std::string move_tables(const mooring::MoveResult& r, DofModel dof) {
    std::string text;
    if (!r.ok()) text += fmt::format(" *** Move not completed ***\n {}\n", r.message);
    text += title_block("VESSEL MOVED");
    text += labelled_line("Move", std::string(mooring::to_string(r.mode)));
    const Vec6& a = r.pose_before;
    const Vec6& b = r.pose_after;
    text += labelled_line("Position X1 (north)", pose_pair(a[0], b[0], "m"));
    text += labelled_line("Position X2 (east)", pose_pair(a[1], b[1], "m"));
    if (dof.six()) {
        text += labelled_line("Position X3 (down)", pose_pair(a[2], b[2], "m"));
        text += labelled_line("Roll",
                              pose_pair(units::to_degrees(a[3]), units::to_degrees(b[3]), "deg"));
        text += labelled_line("Pitch",
                              pose_pair(units::to_degrees(a[4]), units::to_degrees(b[4]), "deg"));
    }
    text += labelled_line("Heading",
                          pose_pair(units::to_degrees(a[5]), units::to_degrees(b[5]), "deg"));
    if (r.force_after.lines.size() != r.moves.size()) {
        // Stopped before the lines were solved at the new position: nothing to tabulate but the
        // lines that stopped it.
        for (const auto& m : r.moves)
            if (!m.ok()) text += fmt::format(" Line {:>4}: {}\n", m.number, m.message);
        return text;
    }
    text += '\n';
    text += title_block("LINE TENSIONS AFTER MOVE");
    text += " Line  Tension before  Tension after  Hor. distance  Winch run  Run now  Azimuth  "
            "Safety\n";
    text += " No.       (kN)            (kN)           (m)          (m)        (m)     (deg)   "
            "factor\n";
    for (const auto& m : r.moves) {
        if (!m.intact) {
            text += fmt::format(" {:>4}  broken\n", m.number);
            continue;
        }
        if (!m.ok()) {
            text += fmt::format(" {:>4}  no solution: {}\n", m.number, m.message);
            continue;
        }
        text += fmt::format(" {:>4}  {}  {}  {}  {}  {}  {}  {}\n",
                            m.number,
                            fixed(m.tension_before / units::kN, 14, 1),
                            fixed(m.tension_after / units::kN, 13, 1),
                            fixed(m.distance_after, 13, 1),
                            fixed(m.winch_change, 9, 3),
                            fixed(m.winch_run, 7, 3),
                            fixed(bearing_deg(m.azimuth_after), 7, 1),
                            m.safety_factor ? fixed(*m.safety_factor, 6, 2)
                                            : fmt::format("{:>6}", "n/a"));
    }
    text += " Winch run: line hauled in by this move (negative: paid out); run now: in all.\n";
    return text;
}

} // namespace

std::string move_report(const mooring::MoveResult& r,
                        DofModel dof,
                        const std::optional<mooring::Equilibrium>& e) {
    std::string text = move_tables(r, dof);
    if (e) {
        text += '\n';
        text += equilibrium_position_block(*e, dof) + '\n';
        text += line_tensions_table(e->forces.mooring) + '\n';
        text += force_balance_table(e->forces, dof);
    }
    return text;
}

nlohmann::json move_json(const mooring::MoveResult& r,
                         DofModel dof,
                         const std::optional<mooring::Equilibrium>& e) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& m : r.moves) {
        nlohmann::json l = {{"line", m.number},
                            {"intact", m.intact},
                            {"winch_operable", m.winch_operable},
                            {"tension_before", m.tension_before},
                            {"tension_after", m.tension_after},
                            {"distance_before", m.distance_before},
                            {"distance_after", m.distance_after},
                            {"azimuth_before", bearing(m.azimuth_before)},
                            {"azimuth_after", bearing(m.azimuth_after)},
                            {"anchor_before", {m.anchor_before.x(), m.anchor_before.y()}},
                            {"anchor_after", {m.anchor_after.x(), m.anchor_after.y()}},
                            {"projection", m.projection},
                            {"winch_change", m.winch_change},
                            {"winch_run", m.winch_run},
                            {"status", std::string(to_string(m.status))}};
        l["safety_factor"] = optional_json(m.safety_factor);
        if (!m.ok()) {
            l["message"] = m.message;
            l["residual"] = m.residual;
        }
        lines.push_back(l);
    }
    nlohmann::json j = {{"mode", std::string(mooring::to_string(r.mode))},
                        {"converged", r.ok()},
                        {"message", r.message},
                        {"iterations", r.iterations},
                        {"residual", r.residual},
                        {"pose_before", pose_json(r.pose_before)},
                        {"pose_after", pose_json(r.pose_after)},
                        {"force_order", force_order_json(dof)},
                        {"force_before", force_components_json(r.force_before.force, dof)},
                        {"force_after", force_components_json(r.force_after.force, dof)},
                        {"lines", lines}};
    if (e) j["equilibrium"] = equilibrium_state_json(*e, dof);
    return j;
}

} // namespace hawser::report
