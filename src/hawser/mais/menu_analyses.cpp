// The menu program's items beyond the first set (dialogue.md 5.4, 5.5, 5.7, 5.8, 5.9): each asks
// its prompts, runs one analysis/ entry point on the session's case and shows the report/ table
// of the matching `hawser` command, then asks `Result to file ? (N)` and, in LTS mode, the pick
// list of its result. No physics here.

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/optimise.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/worst_environment.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/solve_status.hpp"
#include "hawser/core/units.hpp"
#include "hawser/mais/menu_helpers.hpp"
#include "hawser/mais/menu_program.hpp"
#include "hawser/mais/prompts.hpp"
#include "hawser/report/assess_report.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/line_report.hpp"
#include "hawser/report/motion_report.hpp"
#include "hawser/report/move_report.hpp"
#include "hawser/report/optimise_report.hpp"
#include "hawser/report/plot_figure.hpp"
#include "hawser/report/positioning_report.hpp"
#include "hawser/report/tables.hpp"
#include "hawser/report/transient_report.hpp"

namespace hawser::mais {

namespace {

constexpr double items_max_offset = 1.0e4;      ///< m: the longest restoring offset
constexpr double items_default_offset = 50.0;   ///< m (dialogue.md 5.9 item 1)
constexpr double items_max_rotation = 180.0;    ///< deg: the largest restoring rotation
constexpr double items_default_rotation = 10.0; ///< deg
constexpr int items_default_steps = 10;
constexpr int items_max_steps = 1000;
constexpr double items_default_time_step = 2.0;     ///< s (dialogue.md 5.9 item 10)
constexpr double items_default_duration = 200.0;    ///< s
constexpr double items_max_time = 1.0e6;            ///< s
constexpr double items_default_heading_step = 15.0; ///< deg (dialogue.md 5.7 item 4)
constexpr double items_least_duration_h = 0.01;     ///< h (dialogue.md 5.5)
constexpr double items_largest_duration_h = 100.0;
constexpr double items_least_quantile = 0.001;
constexpr double items_largest_quantile = 0.999;
constexpr double items_max_force = 1.0e6;           ///< kN or kNm: the largest fixed force asked
constexpr double items_least_segment_length = 0.1;  ///< m
constexpr double items_max_segment_length = 1.0e5;  ///< m
constexpr double items_max_weight = 1.0e6;          ///< the largest weight parameter c asked [-]
constexpr double items_least_weight = 1.0e-6;       ///< the smallest (c > 0) [-]
constexpr double items_least_reference_kn = 1.0e-3; ///< kN: the smallest reference force H_max
/// Least squares: a line's reference force H_max is its breaking strength over this (manual
/// 2.6.2.2, the prompt's default) [-].
constexpr double items_strength_divisor = 3.0;

/// VESSEL MOTION (dialogue.md 5.7): one-shot, no default.
Menu vessel_motion_menu() {
    return make_menu("CALCULATION OF VESSEL MOTION",
                     "VESSEL MOTION - STATISTICS",
                     MenuStyle::main,
                     {{1, "WF MOTION"},
                      {2, "LF MOTION"},
                      {3, "WF + LF MOTION"},
                      {4, "CALCULATION OPTION, LF motions"}},
                     true);
}

/// SET STATISTICAL PARAMETERS (dialogue.md 5.5).
Menu statistics_main_menu() {
    return make_menu("SET STATISTICAL PARAMETERS",
                     "SET STATISTICAL PARAMETERS",
                     MenuStyle::plain,
                     {{0, "Return"},
                      {1, "DURATION;  Short term statistics"},
                      {2, "LF MOTION; Rayleigh/Non-Rayleigh extremes"},
                      {3, "WF TENSION; Rayleigh/Non-Rayleigh extremes"},
                      {4, "EXPECTED MAXIMA should be calculated"},
                      {5, "MOST PROBABLE MAXIMA should be calculated"},
                      {6, "QUANTILE used to calculate maxima"},
                      {7, "Value of QUANTILE"}});
}

/// LINE DATA of MODIFY SYSTEM (dialogue.md 5.4 item 2).
Menu line_data_main_menu() {
    return make_menu("LINE DATA",
                     "SYSTEM.MODIFY.LINE DATA",
                     MenuStyle::main,
                     {{0, "Return"},
                      {1, "MODIFY OR ADD LINE"},
                      {2, "Delete data for line(s)"},
                      {3, "LIST LINE DATA"}});
}

/// The TRANSIENT menu (dialogue.md 5.9 item 10).
Menu transient_main_menu() {
    return make_menu("TRANSIENT",
                     "TRANSIENT",
                     MenuStyle::plain,
                     {{0, "Return"},
                      {1, "DATA MODIFICATION"},
                      {2, "TRANSIENT MOTION OF SELECTED POINT"},
                      {3, "TENSION DURING TRANSIENT"}});
}

/// The offsets 0, max/n, ..., max of a restoring curve.
std::vector<double> items_steps(double largest, int steps) {
    std::vector<double> values;
    for (int i = 0; i <= steps; ++i)
        values.push_back(largest * i / steps);
    return values;
}

/// Whether `lines` (a mooring's lines) has one numbered `number`; else the message "*** No line
/// <number> ***" is shown.
template <class Lines> bool items_line_given(InputSystem& input, const Lines& lines, int number) {
    if (std::any_of(
            lines.begin(), lines.end(), [number](const auto& l) { return l.number == number; }))
        return true;
    input.application_error(fmt::format("*** No line {} ***", number));
    return false;
}

bool items_print_or_draw(InputSystem& input) {
    return ask_choice(input, {"Print or draw (P or D)", {"P", "D"}, 0}) == 0;
}

/// True when case `c` can be optimised (3 DOF); else the menu's message and false.
bool optimisation_applies(InputSystem& input, const analysis::Case& c) {
    if (!c.dof().six()) return true;
    input.application_error("*** The tension optimisation is a 3-DOF operation ***");
    return false;
}

} // namespace

analysis::SystemVariant MenuProgram::system_variant() const {
    analysis::SystemVariant v;
    v.broken = state_.removed_lines;
    v.ata = state_.ata;
    return v;
}

const analysis::Case* MenuProgram::mooring_case() {
    const analysis::Case* c = current_case();
    if (c == nullptr && !base_case_) input_.application_error(program_messages::no_mooring);
    return c;
}

const analysis::Case* MenuProgram::case_with_vessel() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return nullptr;
    if (c->vessel() == nullptr) {
        input_.application_error(program_messages::no_vessel);
        return nullptr;
    }
    return c;
}

void MenuProgram::ask_response_point(response::MotionOptions& options) {
    const std::size_t kind = ask_choice(
        input_,
        {"Response point: origin, point, point and direction or fairleads (O, P, D or F)",
         {"O", "P", "D", "F"},
         0});
    options.point.reset();
    options.direction.reset();
    options.fairleads = kind == 3;
    if (kind == 1 || kind == 2) {
        const auto point = ask_vessel_point(input_, "Point in vessel");
        options.point = Vec3(point[0], point[1], point[2]);
    }
    if (kind == 2)
        options.direction = units::from_degrees(ask_real(
            input_, "Direction in vessel (deg)", 0.0, -menu_max_direction, menu_max_direction));
}

void MenuProgram::vessel_motion_item() {
    const analysis::Case* c = case_with_vessel();
    if (c == nullptr) return;
    constexpr int wf_item = 1, lf_item = 2, both_item = 3, option_item = 4;
    const int item = ask_menu(input_, vessel_motion_menu());
    if (item == option_item) {
        const std::size_t choice =
            ask_choice(input_,
                       {"LF motion extremes, Rayleigh or Non-Rayleigh (R or N)",
                        {"R", "N"},
                        state_.lf_extremes == "rayleigh" ? 0U : 1U});
        state_.lf_extremes = choice == 0 ? "rayleigh" : "non_gaussian";
        state_.statistics_set = true;
        rebuild_case();
        return;
    }
    if (item != wf_item && item != lf_item && item != both_item) return;
    auto options = c->file().motion_options;
    options.wf = item != lf_item;
    options.lf = item != wf_item;
    int derivative = 0;
    if (options.wf)
        derivative = static_cast<int>(ask_choice(
            input_, {"Offset, velocity or acceleration (O, V or A)", {"O", "V", "A"}, 0}));
    // One response point for WF + LF: one analysis (decisions D-157).
    ask_response_point(options);
    analysis::MotionAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::motion(*c, {system_variant(), options}); }))
        return;
    if (!r.equilibrium.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    const auto point_tables = [&r]() {
        std::string text = report::point_motion_table(r.motion);
        const std::string fairleads = report::fairlead_motion_table(r.motion);
        if (!fairleads.empty()) text += (text.empty() ? "" : "\n") + fairleads;
        return text;
    };
    if (options.wf) {
        std::string table = report::wf_motion_table(r.motion);
        if (derivative > 0) table += "\n" + report::wf_derivative_table(r.motion, derivative);
        if (item == wf_item) {
            const std::string point = point_tables();
            if (!point.empty()) table += "\n" + point;
        }
        result_to_file(table);
    }
    if (options.lf) {
        std::string table = report::lf_motion_table(r.motion);
        if (item == lf_item) {
            const std::string point = point_tables();
            if (!point.empty()) table += "\n" + point;
        }
        result_to_file(table);
        const std::string failed = report::lf_not_converged(r.motion);
        if (!failed.empty()) input_.print(failed);
        if (ask_yes_no(input_, "Print LF model matrices ?", false)) {
            if (r.motion.lf)
                result_to_file(report::lf_matrices_block(*r.motion.lf));
            else
                input_.print_line("*** No LF model ***");
        }
        if (ask_yes_no(input_, "Print eigensystem ?", false)) {
            if (r.motion.lf)
                result_to_file(report::eigensystem_block(r.motion.lf->response.eigensystem, true));
            else
                input_.print_line("*** No LF model ***");
        }
    }
    if (item == both_item) {
        std::string table = report::total_motion_table(r.motion);
        const std::string point = point_tables();
        if (!point.empty()) table += "\n" + point;
        result_to_file(table);
    }
    pick(analysis::PickList::vessel_motion, [&r](analysis::SeaStateAnalyses& a) {
        a.equilibrium = &r.equilibrium;
        a.motion = &r.motion;
    });
}

void MenuProgram::specific_force_item() {
    const analysis::Case* c = case_with_vessel();
    if (c == nullptr) return;
    auto options = c->file().motion_options;
    const auto point = ask_vessel_point(input_, "Point in vessel");
    options.point = Vec3(point[0], point[1], point[2]);
    options.direction.reset();
    analysis::MotionAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::motion(*c, {system_variant(), options}); }))
        return;
    if (!r.equilibrium.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    const std::string failed = report::lf_not_converged(r.motion);
    if (!failed.empty()) input_.print(failed);
    result_to_file(report::specific_force_table(r.motion));
    pick(analysis::PickList::specific_force, [&r](analysis::SeaStateAnalyses& a) {
        a.equilibrium = &r.equilibrium;
        a.motion = &r.motion;
    });
}

void MenuProgram::maximum_force_item() {
    const analysis::Case* c = case_with_vessel();
    if (c == nullptr) return;
    const double step =
        ask_real(input_, "Direction step (deg)", items_default_heading_step, 1.0, 180.0);
    analysis::WorstEnvironmentRequest request;
    for (double h = 0.0; h < menu_max_direction - 1e-9; h += step)
        request.headings.push_back(units::from_degrees(h));
    analysis::WorstEnvironmentAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::worst_environment(*c, request); })) return;
    result_to_file(report::worst_environment_report(r));
    if (!r.ok()) input_.application_error("*** " + r.message + " ***");
}

void MenuProgram::restoring_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return;
    const bool force =
        ask_choice(input_, {"Restoring force or moment (F or M)", {"F", "M"}, 0}) == 0;
    analysis::RestoringRequest request;
    request.system = system_variant();
    if (force) {
        request.direction = units::from_degrees(ask_real(
            input_, "Direction of offset (deg)", 0.0, -menu_max_direction, menu_max_direction));
        const double largest =
            ask_real(input_, "Maximum offset (m)", items_default_offset, 0.0, items_max_offset);
        const int steps =
            ask_integer(input_, "Number of steps", items_default_steps, 1, items_max_steps);
        request.offsets = items_steps(largest, steps);
    } else {
        request.yaw = true;
        const double largest = ask_real(
            input_, "Maximum rotation (deg)", items_default_rotation, 0.0, items_max_rotation);
        const int steps =
            ask_integer(input_, "Number of steps", items_default_steps, 1, items_max_steps);
        for (const double deg : items_steps(largest, steps))
            request.offsets.push_back(units::from_degrees(deg));
    }
    const bool print = items_print_or_draw(input_);
    analysis::RestoringAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::restoring(*c, request); })) return;
    const std::string failures =
        force ? report::restoring_failures(r.points) : report::yaw_restoring_failures(r.points);
    if (!print) {
        if (!failures.empty()) input_.print(failures);
        draw(report::restoring_figure(r), force ? "restoring" : "restoring-yaw");
        return;
    }
    result_to_file((force ? report::restoring_report(r.direction, r.points)
                          : report::yaw_restoring_report(r.points)) +
                   failures);
}

void MenuProgram::move_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return;
    Vec6 pose = Vec6::Zero();
    if (!run_analysis(input_,
                      [&] { pose = analysis::initial_mooring_force(*c, system_variant()).pose; }))
        return;
    // A winch move is 3-DOF only (dialogue.md 5.9 item 4): the question is asked in 3-DOF.
    const bool winches =
        c->dof().six()
            ? false
            : ask_choice(input_,
                         {"Move by winches or with winches locked (W or L)", {"W", "L"}, 1}) == 0;
    analysis::MoveRequest request;
    request.system = system_variant();
    request.planar_target = true;
    request.how = winches ? analysis::MoveHow::winches_running : analysis::MoveHow::winches_locked;
    request.target = pose;
    request.target[0] = ask_real(
        input_, "New position X1, north (m)", pose[0], -menu_max_coordinate, menu_max_coordinate);
    request.target[1] = ask_real(
        input_, "New position X2, east (m)", pose[1], -menu_max_coordinate, menu_max_coordinate);
    request.target[5] = units::from_degrees(ask_real(input_,
                                                     "New heading (deg)",
                                                     units::to_degrees(pose[5]),
                                                     -menu_max_direction,
                                                     menu_max_direction));
    analysis::MoveAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::move(*c, request); })) return;
    if (r.move.status == SolveStatus::invalid_input) {
        input_.application_error("*** " + r.move.message + " ***");
        return;
    }
    result_to_file(report::move_report(r.move, r.dof, r.equilibrium));
    if (!r.move.ok()) {
        input_.application_error("*** " + r.move.message + " ***");
        return;
    }
    // The vessel stays where it was moved, a winch move's lines winched (decisions D-214).
    if (r.moved_system) go_on_with(*r.moved_system);
}

void MenuProgram::mooring_force_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return;
    std::unique_ptr<mooring::MooringForce> force;
    if (!run_analysis(input_, [&] {
            force = std::make_unique<mooring::MooringForce>(
                analysis::initial_mooring_force(*c, system_variant()));
        }))
        return;
    result_to_file(report::mooring_force_table(*force, c->dof()));
}

void MenuProgram::transient_item() {
    const analysis::Case* c = case_with_vessel();
    if (c == nullptr) return;
    analysis::TransientRequest request;
    request.system = system_variant();
    auto& o = request.transient;
    o.integration.time_step =
        ask_real(input_, "Time step (s)", items_default_time_step, 1e-3, items_max_time);
    o.integration.duration =
        ask_real(input_, "Simulation time (s)", items_default_duration, 1e-3, items_max_time);
    // The lines that break (decisions D-158): the lines of the case, 0 = end of the list.
    int largest = 0;
    for (const auto& l : c->mooring().lines)
        largest = std::max(largest, l.number);
    for (;;) {
        const int n = ask_integer(input_, "Line that breaks at t = 0 (0 = end)", 0, 0, largest);
        if (n == 0) break;
        // Each number checked as it is given, not by the analysis after the prompts.
        if (items_line_given(input_, c->mooring().lines, n)) o.broken_lines.push_back(n);
    }
    if (o.broken_lines.empty()) {
        input_.application_error("*** No line breaks: no transient ***");
        return;
    }
    analysis::TransientAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::transient(*c, request); })) return;
    if (!r.intact.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    std::string table = report::transient_report(r.transient, o);
    if (r.tension_maximum) table += "\n" + report::transient_tension_block(*r.tension_maximum);
    result_to_file(table);
    if (!r.ok()) input_.print_line("*** " + r.message + " ***");
    pick(analysis::PickList::transient, [&r](analysis::SeaStateAnalyses& a) {
        a.equilibrium = &r.intact;
        a.transient = &r.transient;
    });
    const Menu menu = transient_main_menu();
    for (bool more = true; more;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            more = false;
            break;
        case 2:
            transient_point_menu(*c, request);
            break;
        case 3:
            transient_tension_menu(r.transient);
            break;
        default:
            not_available();
            break;
        }
    }
    // Y: the session goes on from the last position, the lines that broke broken (D-214).
    if (ask_yes_no(input_, "Shall vessel remain in last position of transient ?", false) &&
        r.final_system)
        go_on_with(*r.final_system);
}

void MenuProgram::characteristics_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return;
    int largest = 1;
    for (const auto& l : c->mooring().lines)
        largest = std::max(largest, l.characteristic);
    const int number = ask_integer(input_, "Line characteristic number", 1, 1, largest);
    const bool print = items_print_or_draw(input_);
    // The characteristic of the first line that uses it (decisions D-159).
    const auto& lines = c->mooring().lines;
    const auto line = std::find_if(
        lines.begin(), lines.end(), [number](const auto& l) { return l.characteristic == number; });
    if (line == lines.end()) {
        input_.application_error(fmt::format("*** No line uses characteristic {} ***", number));
        return;
    }
    analysis::CharacteristicAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::characteristics(*c, line->number); })) return;
    if (!r.ok() && !r.partial()) {
        input_.application_error("*** " + r.message + " ***");
        return;
    }
    // A finite-element table that stopped at a row: the rows solved, then why it stopped.
    if (!print)
        draw(report::characteristic_figure(r), fmt::format("characteristic-{}", number));
    else
        result_to_file(r.is_given() ? report::characteristic_table(r.characteristic, r.given)
                                    : report::characteristic_table(r.characteristic, r.table));
    if (!r.ok()) input_.application_error("*** " + r.message + " ***");
}

void MenuProgram::statistics_menu() {
    const Menu menu = statistics_main_menu();
    for (;;) {
        const int item = ask_menu(input_, menu);
        switch (item) {
        case 0:
            return;
        case 1:
            state_.duration_h = ask_real(input_,
                                         "Duration of short term statistics (hours)",
                                         state_.duration_h,
                                         items_least_duration_h,
                                         items_largest_duration_h);
            break;
        case 2:
            state_.lf_extremes =
                ask_choice(input_,
                           {"LF motion extremes, Rayleigh or Non-Rayleigh (R or N)",
                            {"R", "N"},
                            state_.lf_extremes == "rayleigh" ? 0U : 1U}) == 0
                    ? "rayleigh"
                    : "non_gaussian";
            break;
        case 3:
            state_.wf_tension_extremes =
                ask_choice(input_,
                           {"WF tension extremes, Rayleigh or Non-Rayleigh (R or N)",
                            {"R", "N"},
                            state_.wf_tension_extremes == "rayleigh" ? 0U : 1U}) == 0
                    ? "rayleigh"
                    : "non_rayleigh";
            break;
        case 4:
            state_.extreme = "expected";
            input_.print_line("Expected maxima will be calculated");
            break;
        case 5:
            state_.extreme = "most_probable";
            input_.print_line("Most probable maxima will be calculated");
            break;
        case 6:
            state_.extreme = "quantile";
            input_.print_line(
                fmt::format("Quantile maxima will be calculated (q = {:.2f})", state_.quantile));
            break;
        case 7:
            state_.quantile = ask_real(input_,
                                       "Value of quantile (0 < q < 1)",
                                       state_.quantile,
                                       items_least_quantile,
                                       items_largest_quantile);
            break;
        default:
            break;
        }
        state_.statistics_set = true;
        rebuild_case();
    }
}

void MenuProgram::fixed_force_item() {
    const bool six = state_.dof == 6;
    auto& f = state_.fixed_force;
    auto& m = state_.fixed_moment;
    auto& p = state_.fixed_point;
    f[0] = ask_real(input_, "Fixed force, global X1 (kN)", f[0], -items_max_force, items_max_force);
    f[1] = ask_real(input_, "Fixed force, global X2 (kN)", f[1], -items_max_force, items_max_force);
    if (six) {
        f[2] = ask_real(
            input_, "Fixed force, global X3 (kN)", f[2], -items_max_force, items_max_force);
        m[0] = ask_real(
            input_, "Fixed moment, local X1 (kNm)", m[0], -items_max_force, items_max_force);
        m[1] = ask_real(
            input_, "Fixed moment, local X2 (kNm)", m[1], -items_max_force, items_max_force);
    }
    m[2] =
        ask_real(input_, "Fixed moment, local X3 (kNm)", m[2], -items_max_force, items_max_force);
    p = ask_vessel_point(input_, "Point of attack", p);
    rebuild_case();
}

void MenuProgram::line_characteristics_item() {
    if (!base_case_) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    const auto& characteristics = base_case_->mooring().characteristics;
    int largest = 1;
    for (const auto& ch : characteristics)
        largest = std::max(largest, ch.number);
    const int number = ask_integer(input_, "Line characteristic number", 1, 1, largest);
    const auto found = std::find_if(characteristics.begin(),
                                    characteristics.end(),
                                    [number](const auto& ch) { return ch.number == number; });
    if (found == characteristics.end() || found->segments.empty()) {
        input_.application_error(
            fmt::format("*** No line characteristic {} with segments ***", number));
        return;
    }
    // The segments' lengths (decisions D-156); the lines that use the characteristic are
    // initialised again when the case is rebuilt.
    const auto previous = state_.segment_lengths;
    for (std::size_t i = 0; i < found->segments.size(); ++i) {
        const int segment = static_cast<int>(i + 1);
        const double length = ask_real(input_,
                                       fmt::format("Length of segment {} (m)", segment),
                                       found->segments[i].length,
                                       items_least_segment_length,
                                       items_max_segment_length);
        if (length != found->segments[i].length)
            state_.segment_lengths.emplace_back(number, segment, length);
    }
    if (state_.segment_lengths.size() == previous.size()) return;
    if (!rebuild_case()) {
        state_.segment_lengths = previous;
        rebuild_case();
        return;
    }
    input_.print_line(fmt::format("Lines with line characteristic {} initialised again", number));
}

void MenuProgram::reset_position_item() {
    if (!base_case_) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    const auto& vessel = base_case_->mooring().vessel;
    std::array<double, 3> position{};
    if (vessel) position = {vessel->x1, vessel->x2, units::to_degrees(vessel->heading)};
    const auto previous = state_;
    state_.vessel_position[0] = ask_real(input_,
                                         "Vessel position X1, north (m)",
                                         position[0],
                                         -menu_max_coordinate,
                                         menu_max_coordinate);
    state_.vessel_position[1] = ask_real(input_,
                                         "Vessel position X2, east (m)",
                                         position[1],
                                         -menu_max_coordinate,
                                         menu_max_coordinate);
    state_.vessel_position[2] = ask_real(
        input_, "Vessel heading (deg)", position[2], -menu_max_direction, menu_max_direction);
    if (state_.vessel_position == position) {
        state_ = previous;
        return;
    }
    state_.position_set = true;
    // Every line initialised again at the new position by its INILIN (dialogue.md 5.4 item 11).
    if (!rebuild_case()) {
        state_ = previous;
        rebuild_case();
    }
}

void MenuProgram::reference_point_item() {
    auto& p = state_.reference_point;
    p = ask_vessel_point(input_, "Reference point", p);
}

void MenuProgram::ata_item() {
    state_.ata = ask_yes_no(input_, "ATA system on ?", state_.ata);
}

void MenuProgram::line_data_menu() {
    const Menu menu = line_data_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 2: {
            if (!base_case_) {
                input_.application_error(program_messages::no_mooring);
                break;
            }
            int largest = 0;
            for (const auto& l : base_case_->mooring().lines)
                largest = std::max(largest, l.number);
            for (;;) {
                const int n = ask_integer(input_, "Line number to delete (0 = end)", 0, 0, largest);
                if (n == 0) break;
                if (!items_line_given(input_, base_case_->mooring().lines, n)) continue;
                auto& removed = state_.removed_lines;
                if (std::find(removed.begin(), removed.end(), n) == removed.end())
                    removed.push_back(n);
                input_.print_line(fmt::format("Line {} deleted", n));
            }
            break;
        }
        case 3: {
            const analysis::Case* c = mooring_case();
            if (c == nullptr) break;
            (void)run_analysis(input_, [&] {
                result_to_file(report::line_tensions_table(
                    analysis::initial_mooring_force(*c, system_variant()), "LINE DATA"));
            });
            break;
        }
        default:
            not_available();
            break;
        }
    }
}

void MenuProgram::show_optimisation(const analysis::OptimiseAnalysis& r, std::string_view accept) {
    const std::string table = report::warning_lines(r.warnings) + report::optimise_report(r);
    input_.print(table);
    if (r.ok()) {
        state_.optimum_accepted = ask_yes_no(input_, accept, true);
        // The winches run and the thrusters are set: the next analyses start from there.
        if (state_.optimum_accepted && r.optimised_system) go_on_with(*r.optimised_system);
    }
    if (ask_yes_no(input_, "Result to file ?", false)) to_report(table);
    if (!r.ok()) input_.application_error("*** " + r.message + " ***");
}

void MenuProgram::optimum_tensions_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr || !optimisation_applies(input_, *c)) return;
    analysis::OptimiseRequest request;
    request.system = system_variant();
    request.method = analysis::OptimiseMethod::minimax;
    int largest = 0;
    for (const auto& l : c->mooring().lines)
        largest = std::max(largest, l.number);
    for (;;) {
        const int n = ask_integer(input_, "Line with unchanged tension (0 = end)", 0, 0, largest);
        if (n == 0) break;
        if (items_line_given(input_, c->mooring().lines, n)) request.limits.fixed.push_back(n);
    }
    // 0: each free line keeps half its present tension (decisions D-137, D-205).
    const double lower =
        ask_real(input_, "Lower limit for line tension (kN)", 0.0, 0.0, items_max_force);
    if (lower > 0.0) request.limits.min_tension = lower * units::kN;
    const double amplitude =
        ask_real(input_, "Amplitude of dynamic offset (m)", 0.0, 0.0, items_max_offset);
    const double direction = units::from_degrees(ask_real(
        input_, "Direction of dynamic offset (deg)", 0.0, -menu_max_direction, menu_max_direction));
    request.offset = amplitude * Vec2(std::cos(direction), std::sin(direction));
    analysis::OptimiseAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::optimise(*c, request); })) return;
    show_optimisation(r, "Accept optimized tensions ?");
}

void MenuProgram::optimum_forces_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr || !optimisation_applies(input_, *c)) return;
    analysis::OptimiseRequest request;
    request.system = system_variant();
    request.method = analysis::OptimiseMethod::least_squares;
    request.include_lines = ask_yes_no(input_, "Include mooring lines ?", true);
    request.include_thrusters = ask_yes_no(input_, "Include thrusters ?", true);
    // The prompts' defaults: each line's H at the equilibrium where the optimisation works
    // (decisions D-136), its strength / 3, each manual thruster.
    analysis::EquilibriumAnalysis e;
    if (!run_analysis(input_, [&] {
            analysis::EquilibriumRequest er;
            er.system = system_variant();
            e = analysis::equilibrium(*c, er);
        }))
        return;
    if (!e.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    const auto& lines = c->positioning().lines;
    const auto& forces = e.equilibrium.forces.mooring.lines;
    const auto& removed = state_.removed_lines;
    const auto winched = [&](std::size_t i) {
        return lines[i].intact && lines[i].winch_operable && i < forces.size() &&
               forces[i].intact &&
               std::find(removed.begin(), removed.end(), lines[i].number) == removed.end();
    };
    if (request.include_lines) {
        int largest = 0;
        for (const auto& l : lines)
            largest = std::max(largest, l.number);
        NumbersPrompt which;
        which.lead = "Line numbers to optimize (0 = all)";
        which.defaults = {0.0};
        which.min = 0.0;
        which.max = largest;
        which.integer = true;
        which.max_values = lines.size();
        for (const double v : ask_numbers(input_, which)) {
            const int n = static_cast<int>(v);
            if (n == 0) continue;
            if (!items_line_given(input_, lines, n)) continue;
            request.least_squares_lines.push_back(n);
        }
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const int n = lines[i].number;
            const auto& chosen = request.least_squares_lines;
            if (!chosen.empty() && std::find(chosen.begin(), chosen.end(), n) == chosen.end())
                continue;
            if (!winched(i)) {
                if (!chosen.empty())
                    input_.print_line(fmt::format(
                        "*** Line {} is broken or has no winch: its tension is kept ***", n));
                continue;
            }
            analysis::LeastSquaresWeighting w;
            w.number = n;
            const double h = forces[i].solution.fairlead_horizontal / units::kN;
            w.bias = units::kN * ask_real(input_,
                                          fmt::format("Bias, horizontal tension, line {} (kN)", n),
                                          h,
                                          0.0,
                                          items_max_force);
            // Strength / 3; unknown: the present fairlead tension (D-138's three times it, / 3).
            const double reference =
                lines[i].breaking_strength > 0.0
                    ? lines[i].breaking_strength / units::kN / items_strength_divisor
                    : forces[i].solution.fairlead_tension / units::kN;
            w.reference = units::kN * ask_real(input_,
                                               fmt::format("Reference force Hmax, line {} (kN)", n),
                                               reference,
                                               items_least_reference_kn,
                                               items_max_force);
            w.weight_factor = ask_real(input_,
                                       fmt::format("Weight parameter c, line {}", n),
                                       1.0,
                                       items_least_weight,
                                       items_max_weight);
            request.weighting.push_back(w);
        }
    }
    if (request.include_thrusters && c->positioning().thrusters) {
        for (const auto& t : c->positioning().thrusters->thrusters) {
            if (t.control != mooring::ThrusterControl::manual) continue;
            analysis::LeastSquaresWeighting w;
            w.number = t.number;
            w.thruster = true;
            w.weight_factor = ask_real(input_,
                                       fmt::format("Weight parameter c, thruster {}", t.number),
                                       1.0,
                                       items_least_weight,
                                       items_max_weight);
            request.weighting.push_back(w);
        }
    }
    analysis::OptimiseAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::optimise(*c, request); })) return;
    show_optimisation(r, "Accept optimized forces ?");
}

} // namespace hawser::mais
