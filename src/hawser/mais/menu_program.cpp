#include "hawser/mais/menu_program.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <exception>
#include <utility>

#include <fmt/format.h>

#include "hawser/analysis/environment.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/lts_input.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/environment_line.hpp"
#include "hawser/io/response_file.hpp"
#include "hawser/mais/menu_helpers.hpp"
#include "hawser/mais/prompts.hpp"
#include "hawser/report/environment_report.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/forces_report.hpp"
#include "hawser/report/line_report.hpp"
#include "hawser/report/plot_figure.hpp"
#include "hawser/report/tension_report.hpp"

namespace hawser::mais {

namespace {

constexpr int menu_terminate = 99;
constexpr std::size_t menu_identification_width = 72; ///< characters of an identification text
constexpr double menu_max_vessel_length = 1000.0;     ///< m: the longest vessel asked for
constexpr double menu_max_line_tension = 1.0e6;       ///< kN: the largest fairlead tension asked
constexpr double menu_max_distance = 1.0e5;           ///< m: the longest horizontal distance asked

Menu system_main_menu() {
    return make_menu("SYSTEM",
                     "SYSTEM",
                     MenuStyle::main,
                     {{1, "READ SYSTEM"},
                      {2, "DEFINE ENVIRONMENT"},
                      {3, "MODIFY SYSTEM"},
                      {4, "PRINT/DRAW/STORE SYSTEM"},
                      {5, "VESSEL RESPONSE COMPUTATION", true},
                      {6, "SINGLE LINE COMPUTATION", true},
                      {7, "MOORING SYSTEM COMPUTATION", true},
                      {menu_terminate, "Terminate"}});
}

Menu system_read_menu(bool lts) {
    std::vector<MenuItem> items{{0, "Return"},
                                {1, "MASS"},
                                {2, "CURRENT AND DAMPING COEFFICIENTS"},
                                {3, "WIND COEFFICIENTS"},
                                {4, "MOTION TRANSFER FUNCTIONS"},
                                {5, "WAVE-DRIFT COEFFICIENTS"},
                                {6, "ALL DATA (as listed above)"},
                                {7, "MOORING SYSTEM"},
                                {8, "LINE DYNAMICS TRANSFER FUNCTIONS"},
                                {9, "THRUSTER DATA"},
                                {10, "AUTOMATIC THRUSTER ASSISTANCE DATA"},
                                {11, "CURVE DATA"}};
    if (lts) {
        items.push_back({12, "READ ENVIRONMENT FILE"});
        items.push_back({13, "WRITE RESPONSE FILE"});
    }
    return make_menu("SYSTEM READ", "SYSTEM READ", MenuStyle::main, std::move(items));
}

Menu modify_system_main_menu() {
    return make_menu("MODIFY SYSTEM",
                     "SYSTEM.MODIFY",
                     MenuStyle::main,
                     {{0, "Return"},
                      {1, "VESSEL MASS AND DAMPING DATA"},
                      {2, "LINE DATA"},
                      {3, "LINE CHARACTERISTICS DATA"},
                      {4, "BUOY DATA"},
                      {5, "WAVE-DRIFT DAMPING"},
                      {6, "THRUSTERS"},
                      {7, "ATA SYSTEM ON/OFF"},
                      {8, "AUTOMATIC THRUSTER ASSISTANCE DATA"},
                      {9, "STATISTICAL PARAMETERS"},
                      {10, "DEFINE REFERENCE POINT"},
                      {11, "RESET VESSEL POSITION"},
                      {12, "FIXED FORCE"},
                      {13, "ENVIRONMENTAL CONDITIONS"}});
}

/// MODIFY ENVIRONMENT with the items of dialogue.md 5.3 and, for now, the environment line as a
/// whole (decisions D-133).
Menu modify_environment_main_menu() {
    return make_menu("MODIFY ENVIRONMENT",
                     "SYSTEM.MODIFY.ENVIRONMENT",
                     MenuStyle::main,
                     {{0, "Return"},
                      {1, "WAVE"},
                      {2, "SWELL"},
                      {3, "WIND"},
                      {4, "CURRENT"},
                      {5, "ENVIRONMENT LINE"}});
}

Menu print_store_menu() {
    return make_menu("PRINT/DRAW/STORE POSITIONING SYSTEM DATA",
                     "SYSTEM.PRINT",
                     MenuStyle::plain,
                     {{0, "Return"},
                      {1, "POSITIONING SYSTEM PRINTOUT"},
                      {2, "LINE CHARACTERISTICS PRINTOUT"},
                      {3, "ENVIRONMENTAL CONDITIONS PRINTOUT"},
                      {4, "DRAW HORIZONTAL PROJECTION OF VESSEL"},
                      {5, "DRAW VERTICAL PROJECTION OF VESSEL"},
                      {6, "MOORING SYSTEM TO FILE"},
                      {7, "THRUSTER DATA TO FILE"},
                      {8, "STORE LINE GEOMETRY ON FILE"},
                      {9, "DISTANCE CALCULATIONS"},
                      {10, "TRANSFER FUNCTION PRINTOUT"},
                      {11, "WRITE DATA TO MOSSI FILE"}});
}

Menu vessel_response_main_menu() {
    return make_menu("VESSEL RESPONSE COMPUTATION",
                     "VESSEL RESPONSE COMPUTATION",
                     MenuStyle::main,
                     {{1, "VESSEL MOTION"},
                      {2, "SPECIFIC FORCE"},
                      {3, "EXTERNAL FORCES (static)"},
                      {4, "MAXIMUM FORCE (worst combination of environment)"},
                      {5, "SYSTEM", true},
                      {6, "SINGLE LINE COMPUTATION", true},
                      {7, "MOORING SYSTEM COMPUTATION", true},
                      {menu_terminate, "Terminate"}});
}

Menu single_line_main_menu() {
    return make_menu("SINGLE LINE COMPUTATIONS",
                     "SINGLE LINE COMPUTATIONS",
                     MenuStyle::plain,
                     {{1, "CHARACTERISTICS (Draw/Print)"},
                      {2, "COMPUTATION OF LINE DATA (Draw/Print line profile)"},
                      {3, "SYSTEM", true},
                      {4, "VESSEL RESPONSE", true},
                      {5, "MOORING SYSTEM COMPUTATION", true},
                      {menu_terminate, "Terminate"}});
}

Menu mooring_main_menu() {
    return make_menu("MOORING SYSTEM COMPUTATIONS",
                     "MOORING SYSTEM COMPUTATION",
                     MenuStyle::main,
                     {{1, "RESTORING FORCE/MOMENT"},
                      {2, "STATIC FORCE FROM MOORING SYSTEM"},
                      {3, "STATIC EXTERNAL FORCES"},
                      {4, "MOVE VESSEL"},
                      {5, "EQUILIBRIUM POSITION"},
                      {6, "MAXIMUM LINE TENSIONS"},
                      {7, "MINIMUM LINE TENSIONS"},
                      {8, "OPTIMUM LINE TENSIONS"},
                      {9, "OPTIMUM FORCES IN POSITIONING SYSTEM (THRUSTERS, LINES)"},
                      {10, "TRANSIENT MOTION"},
                      {11, "SYSTEM", true},
                      {12, "SINGLE LINE COMPUTATIONS", true},
                      {13, "VESSEL RESPONSE COMPUTATIONS", true},
                      {menu_terminate, "Terminate"}});
}

Menu equilibrium_check_menu(bool thrusters) {
    std::vector<MenuItem> items{
        {0, "Return"}, {1, "LINE TENSIONS AT EQUILIBRIUM"}, {2, "FORCE BALANCE"}};
    if (thrusters) items.push_back({3, "THRUSTER FORCES"});
    return make_menu("Which (if any) result shall be checked ?",
                     "EQUILIBRIUM.CHECK",
                     MenuStyle::plain,
                     std::move(items));
}

Menu tension_motion_menu() {
    return make_menu("MOTION FOR TENSION CALCULATION",
                     "MOTION FOR TENSION CALCULATION",
                     MenuStyle::plain,
                     {{1, "WF MOTION"}, {2, "LF MOTION"}, {3, "WF + LF MOTION"}},
                     true);
}

Menu tension_method_menu() {
    return make_menu("METHOD OF TENSION CALCULATION",
                     "METHOD OF TENSION CALCULATION",
                     MenuStyle::plain,
                     {{1, "QUASI-STATIC"}, {2, "SIMPLIFIED DYNAMIC MODEL"}, {3, "ELEMENT METHOD"}},
                     true);
}

/// The banner of dialogue.md section 3, step 1, with this program's own identity.
std::string menu_banner() {
    std::string text;
    text += "  **************************************\n";
    text += "  *                                    *\n";
    text += "  *          M I M O S A               *\n";
    text += "  *                                    *\n";
    text += "  *        Mooring Analysis            *\n";
    text += "  *                                    *\n";
    text += "  **************************************\n\n";
    text += fmt::format("  Program id       : hawser {}\n", HAWSER_VERSION);
    text += "  Implementation   : a re-implementation of MIMOSA 6.3's dialogue\n\n";
    return text;
}

constexpr std::string_view menu_info_box =
    "*******************************************************\n"
    "*** For information on the MIMOSA macro file system ***\n"
    "*** you can give the following command anywhere     ***\n"
    "*** in the program: @HELP                           ***\n"
    "*******************************************************\n";

/// The date and time now, UTC, as "YYYY-MM-DD HH:MM:SS UTC".
std::string menu_now_text() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[32];
    const std::size_t n = std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &utc);
    return std::string(buffer, n);
}

/// A TOML basic string of `text` (the file names the user gave).
std::string menu_toml_string(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

/// A TOML float of `value`: the shortest text that reads back to it, with a decimal point.
std::string menu_toml_number(double value) {
    std::string text = fmt::format("{}", value);
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    return text;
}

} // namespace

std::array<double, 3>
ask_vessel_point(InputSystem& input, std::string_view lead, const std::array<double, 3>& defaults) {
    constexpr std::array<std::string_view, 3> axes{"x", "y", "z"};
    std::array<double, 3> point{};
    for (std::size_t i = 0; i < axes.size(); ++i)
        point[i] = ask_real(input,
                            fmt::format("{} {} (m)", lead, axes[i]),
                            defaults[i],
                            -menu_max_coordinate,
                            menu_max_coordinate);
    return point;
}

Menu make_menu(std::string title,
               std::string label,
               MenuStyle style,
               std::vector<MenuItem> items,
               bool one_shot) {
    Menu menu;
    menu.title = std::move(title);
    menu.label = std::move(label);
    menu.style = style;
    menu.items = std::move(items);
    menu.one_shot = one_shot;
    return menu;
}

MenuProgram::MenuProgram(InputSystem& input, std::filesystem::path directory)
    : input_(input), directory_(std::move(directory)) {}

int MenuProgram::run() {
    int status = exit_status::normal;
    try {
        start_up();
        main_loop();
    } catch (const Termination& end) {
        status = end.status();
    }
    input_.set_report(nullptr);
    input_.close_all();
    if (report_.is_open()) report_.close();
    return status;
}

std::filesystem::path MenuProgram::resolve(const std::string& name) const {
    const std::filesystem::path path(name);
    return path.is_absolute() || directory_.empty() ? path : directory_ / path;
}

void MenuProgram::start_up() {
    input_.print(menu_banner());
    state_.lts = ask_yes_no(input_, "Long term simulation ?", false);
    NumberPrompt dof;
    dof.lead = "Number of degrees of freedom (3 or 6)";
    dof.default_value = state_.dof;
    dof.integer = true;
    dof.allowed = {3, 6};
    state_.dof = static_cast<int>(ask_number(input_, dof));
    input_.print(menu_info_box);
    OldNewPrompt report_block;
    report_block.heading = "Name of report file";
    report_block.old_value = state_.report_name;
    state_.report_name = ask_old_new(input_, report_block);
    state_.append = ask_yes_no(input_, "Append data to file if it already exists ?", false);
    OldNewPrompt identification;
    identification.heading = "Give text to identify the run.";
    identification.dashes = layout::text_dashes;
    identification.max_length = menu_identification_width;
    state_.identification = ask_old_new_lines(input_, identification, state_.identification);
    open_report();
}

void MenuProgram::open_report() {
    const auto path = resolve(state_.report_name);
    report_.open(path, state_.append ? std::ios::app : std::ios::trunc);
    if (!report_) {
        input_.application_error("*** Report file cannot be written: " + state_.report_name +
                                 " ***");
        return;
    }
    report_ << fmt::format(" hawser {}   {}\n", HAWSER_VERSION, menu_now_text());
    for (const auto& text : state_.identification)
        report_ << " " << text << "\n";
    report_ << "\n";
    report_.flush();
    input_.set_report(&report_);
}

void MenuProgram::main_loop() {
    MainMenu menu = MainMenu::system;
    bool terminate = false;
    while (!terminate) {
        switch (menu) {
        case MainMenu::system:
            menu = system_menu(terminate);
            break;
        case MainMenu::vessel_response:
            menu = vessel_response_menu(terminate);
            break;
        case MainMenu::single_line:
            menu = single_line_menu(terminate);
            break;
        case MainMenu::mooring:
            menu = mooring_menu(terminate);
            break;
        }
    }
}

MenuProgram::MainMenu MenuProgram::system_menu(bool& terminate) {
    const Menu menu = system_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 1:
            read_menu();
            break;
        case 2:
            modify_environment_menu();
            break;
        case 3:
            modify_system_menu();
            break;
        case 4:
            print_menu();
            break;
        case 5:
            return MainMenu::vessel_response;
        case 6:
            return MainMenu::single_line;
        case 7:
            if (initialise_mooring()) return MainMenu::mooring;
            break;
        case menu_terminate:
            terminate = true;
            return MainMenu::system;
        default:
            break;
        }
    }
}

MenuProgram::MainMenu MenuProgram::vessel_response_menu(bool& terminate) {
    const Menu menu = vessel_response_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 1:
            vessel_motion_item();
            break;
        case 2:
            specific_force_item();
            break;
        case 3:
            external_forces_item();
            break;
        case 4:
            maximum_force_item();
            break;
        case 5:
            return MainMenu::system;
        case 6:
            return MainMenu::single_line;
        case 7:
            if (initialise_mooring()) return MainMenu::mooring;
            break;
        case menu_terminate:
            terminate = true;
            return MainMenu::system;
        default:
            not_available();
            break;
        }
    }
}

MenuProgram::MainMenu MenuProgram::single_line_menu(bool& terminate) {
    const Menu menu = single_line_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 1:
            characteristics_item();
            break;
        case 2:
            line_data_item();
            break;
        case 3:
            return MainMenu::system;
        case 4:
            return MainMenu::vessel_response;
        case 5:
            if (initialise_mooring()) return MainMenu::mooring;
            break;
        case menu_terminate:
            terminate = true;
            return MainMenu::system;
        default:
            not_available();
            break;
        }
    }
}

MenuProgram::MainMenu MenuProgram::mooring_menu(bool& terminate) {
    const Menu menu = mooring_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 1:
            restoring_item();
            break;
        case 2:
            mooring_force_item();
            break;
        case 3:
            external_forces_item();
            break;
        case 4:
            move_item();
            break;
        case 5:
            equilibrium_item();
            break;
        case 8:
            optimum_tensions_item();
            break;
        case 9:
            optimum_forces_item();
            break;
        case 10:
            transient_item();
            break;
        case 6:
            tension_item(true);
            break;
        case 7:
            tension_item(false);
            break;
        case 11:
            return MainMenu::system;
        case 12:
            return MainMenu::single_line;
        case 13:
            return MainMenu::vessel_response;
        case menu_terminate:
            terminate = true;
            return MainMenu::system;
        default:
            not_available();
            break;
        }
    }
}

bool MenuProgram::initialise_mooring() {
    const analysis::Case* c = current_case();
    if (c == nullptr) {
        input_.application_error(program_messages::no_mooring);
        return false;
    }
    analysis::LineDataAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::line_data(*c); })) return false;
    std::vector<report::SolvedLine> solved;
    std::string failures;
    for (const auto& a : r.lines) {
        if (a.ok())
            solved.push_back({a.number, a.solution, a.table});
        else
            failures += fmt::format(
                "*** Line initialisation not found: line {} ***\n{}\n", a.number, a.message);
    }
    const std::string table =
        " * INITIAL LINE DATA *\n\n" + report::lines_report(solved) + failures;
    result_to_file(table);
    // The lines at the mooring file's position, for the picks (NaN when they do not solve).
    std::unique_ptr<mooring::MooringForce> initial;
    pick(analysis::PickList::initialisation, [&initial, c](analysis::SeaStateAnalyses& a) {
        try {
            initial = std::make_unique<mooring::MooringForce>(analysis::initial_mooring_force(*c));
            a.initial = initial.get();
        } catch (const std::exception&) {
            a.initial = nullptr;
        }
    });
    if (r.failures > 0) {
        input_.application_error("*** Line initialisation not found ***");
        return false;
    }
    return true;
}

void MenuProgram::read_menu() {
    const Menu menu = system_read_menu(state_.lts);
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 6:
            read_vessel(true);
            break;
        case 7:
            read_mooring();
            break;
        case 11:
            read_curves();
            break;
        case 12:
            read_environment_file();
            break;
        case 13:
            write_response_file();
            break;
        default:
            not_available();
            break;
        }
    }
}

void MenuProgram::read_mooring() {
    OldNewPrompt block;
    block.heading = "Name of mooring system file";
    block.old_value = state_.mooring_file;
    const std::string name = ask_old_new(input_, block);
    if (!std::filesystem::exists(resolve(name))) {
        input_.application_error("*** File not found: " + name + " ***");
        return;
    }
    const std::string previous = state_.mooring_file;
    auto went_on_with = std::move(state_.session_mooring);
    state_.mooring_file = name;
    state_.session_mooring.reset(); // a file read again is the system as the file gives it
    if (!rebuild_case()) {
        state_.mooring_file = previous;
        state_.session_mooring = std::move(went_on_with);
        rebuild_case();
        return;
    }
    const auto& mooring = base_case_->mooring();
    input_.print_line(fmt::format("Mooring system read: {} lines", mooring.lines.size()));
}

void MenuProgram::read_vessel(bool all_data) {
    OldNewPrompt block;
    block.heading = "Name of vessel data file";
    block.old_value = state_.vessel_file;
    const std::string name = ask_old_new(input_, block);
    if (!std::filesystem::exists(resolve(name))) {
        input_.application_error("*** File not found: " + name + " ***");
        return;
    }
    const auto previous = state_;
    state_.vessel_file = name;
    if (all_data) {
        state_.strip_model = ask_yes_no(input_, "Do you want to use a \"strip\" model ?", false);
        if (state_.strip_model)
            state_.vessel_length = ask_real(
                input_, "Length of vessel (m)", state_.vessel_length, 0.0, menu_max_vessel_length);
    }
    if (state_.mooring_file.empty()) {
        input_.print_line("Vessel data file noted: it is read with the mooring system file");
        return;
    }
    if (!rebuild_case()) {
        state_ = previous;
        rebuild_case();
        return;
    }
    input_.print_line("Vessel data read: " + name);
}

bool MenuProgram::rebuild_case() {
    base_case_.reset();
    current_case_.reset();
    if (state_.mooring_file.empty()) return true;
    std::string text =
        "mooring = " + menu_toml_string(resolve(state_.mooring_file).string()) + "\n";
    if (!state_.vessel_file.empty())
        text += "vessel = " + menu_toml_string(resolve(state_.vessel_file).string()) + "\n";
    text += fmt::format("dof = {}\n", state_.dof);
    if (state_.strip_model && state_.vessel_length > 0.0)
        text += fmt::format("[loads]\nwave_drift_damping = \"aranha\"\nship_length = {}\n",
                            state_.vessel_length);
    // MODIFY SYSTEM's statistical parameters and fixed force (dialogue.md 5.4, 5.5): the case
    // file's [statistics] and [fixed_force], so that a modified system is a new case.
    if (state_.statistics_set)
        text += fmt::format("[statistics]\nduration_h = {}\nextreme = \"{}\"\nquantile = {}\n"
                            "lf_extremes = \"{}\"\nwf_tension_extremes = \"{}\"\n",
                            menu_toml_number(state_.duration_h),
                            state_.extreme,
                            menu_toml_number(state_.quantile),
                            state_.lf_extremes,
                            state_.wf_tension_extremes);
    const auto nonzero = [](const std::array<double, 3>& v) {
        return std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; });
    };
    if (nonzero(state_.fixed_force) || nonzero(state_.fixed_moment))
        text += fmt::format("[fixed_force]\nforce_kN = [{}, {}, {}]\nmoment_kNm = [{}, {}, {}]\n"
                            "point_m = [{}, {}, {}]\n",
                            menu_toml_number(state_.fixed_force[0]),
                            menu_toml_number(state_.fixed_force[1]),
                            menu_toml_number(state_.fixed_force[2]),
                            menu_toml_number(state_.fixed_moment[0]),
                            menu_toml_number(state_.fixed_moment[1]),
                            menu_toml_number(state_.fixed_moment[2]),
                            menu_toml_number(state_.fixed_point[0]),
                            menu_toml_number(state_.fixed_point[1]),
                            menu_toml_number(state_.fixed_point[2]));
    const auto build = [&] {
        // Without a vessel the mooring file alone makes the case (Case::load), for the statics
        // of the lines.
        const bool options_set =
            state_.statistics_set || nonzero(state_.fixed_force) || nonzero(state_.fixed_moment);
        auto made = state_.vessel_file.empty() && !options_set
                        ? analysis::Case::load(resolve(state_.mooring_file))
                        : analysis::Case::from_text(text, resolve("session.toml"));
        // The system the session went on to (an accepted optimum, a move, the transient's last
        // position) replaces the mooring file's data (D-214).
        if (state_.session_mooring) made = made.with_mooring(*state_.session_mooring);
        if (!state_.segment_lengths.empty() || state_.position_set) {
            // LINE CHARACTERISTICS DATA and RESET VESSEL POSITION on the files' data (D-156).
            auto modified = made.mooring();
            if (state_.position_set) {
                if (!modified.vessel) modified.vessel.emplace();
                modified.vessel->x1 = state_.vessel_position[0];
                modified.vessel->x2 = state_.vessel_position[1];
                modified.vessel->heading = units::from_degrees(state_.vessel_position[2]);
            }
            for (const auto& [number, segment, length] : state_.segment_lengths)
                for (auto& characteristic : modified.characteristics)
                    if (characteristic.number == number &&
                        segment <= static_cast<int>(characteristic.segments.size()))
                        characteristic.segments[static_cast<std::size_t>(segment - 1)].length =
                            length;
            made = made.with_mooring(std::move(modified));
        }
        base_case_ = std::make_unique<analysis::Case>(std::move(made));
    };
    return run_analysis(input_, build);
}

void MenuProgram::go_on_with(const mooring::MooringSystem& system) {
    const auto previous = state_;
    state_.session_mooring = system;
    state_.position_set = false; // the system's own position is where the session goes on
    if (!rebuild_case()) {
        state_ = previous;
        rebuild_case();
    }
}

const analysis::Case* MenuProgram::current_case() {
    if (!base_case_) return nullptr;
    if (!current_case_) {
        if (record_environment_ && record_) {
            if (!run_analysis(input_, [&] {
                    current_case_ = std::make_unique<analysis::Case>(
                        base_case_->with_sea_state(record_->sea_state));
                }))
                return nullptr;
        } else if (state_.environment.empty()) {
            current_case_ = std::make_unique<analysis::Case>(*base_case_);
        } else {
            if (!run_analysis(input_, [&] {
                    current_case_ = std::make_unique<analysis::Case>(
                        base_case_->with_environment(state_.environment));
                }))
                return nullptr;
        }
    }
    return current_case_.get();
}

void MenuProgram::modify_system_menu() {
    const Menu menu = modify_system_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 2:
            line_data_menu();
            break;
        case 3:
            line_characteristics_item();
            break;
        case 7:
            ata_item();
            break;
        case 9:
            statistics_menu();
            break;
        case 10:
            reference_point_item();
            break;
        case 11:
            reset_position_item();
            break;
        case 12:
            fixed_force_item();
            break;
        case 13:
            modify_environment_menu();
            break;
        default:
            not_available();
            break;
        }
    }
}

void MenuProgram::modify_environment_menu() {
    const Menu menu = modify_environment_main_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 5: {
            TextPrompt line;
            line.lead = "Environment line (WA, SW, WI, CU)";
            line.default_value = state_.environment;
            line.check = [this](const std::string& value) -> std::string {
                if (value.empty() || !base_case_) return {};
                try {
                    (void)base_case_->with_environment(value);
                } catch (const InputError& e) {
                    return e.describe();
                }
                return {};
            };
            state_.environment = ask_text(input_, line);
            // The line replaces the environment; a dialogue used after it replaces the line by
            // the dialogues' groups (decisions D-133).
            state_.dialogue.wave_group.clear();
            state_.dialogue.swell_group.clear();
            state_.dialogue.wind_group.clear();
            state_.dialogue.current_group.clear();
            record_environment_ = false;
            current_case_.reset();
            break;
        }
        case 1:
            wave_dialogue();
            break;
        case 2:
            swell_dialogue();
            break;
        case 3:
            wind_dialogue();
            break;
        case 4:
            current_dialogue();
            break;
        default:
            not_available();
            break;
        }
    }
}

namespace {

constexpr double menu_max_hs = 30.0;             ///< m (dialogue.md 5.3)
constexpr double menu_min_period = 0.5;          ///< s
constexpr double menu_max_period = 40.0;         ///< s
constexpr int menu_max_spreading = 30;           ///< cos^n exponent
constexpr double menu_max_wind_speed = 100.0;    ///< m/s
constexpr double menu_min_height = 1.0;          ///< m
constexpr double menu_max_height = 200.0;        ///< m
constexpr double menu_max_current = 10.0;        ///< m/s
constexpr int menu_max_levels = 20;              ///< levels of a current profile
constexpr double menu_max_depth = 1.0e4;         ///< m
constexpr double menu_harris_length = 1800.0;    ///< m: Harris's scale length
constexpr double menu_davenport_length = 1200.0; ///< m: Davenport's scale length

/// `value` as the environment line reads it back to the same double.
std::string menu_number(double value) {
    return fmt::format("{}", value);
}

} // namespace

void MenuProgram::wave_dialogue() {
    auto& d = state_.dialogue;
    const std::vector<std::string> codes{"PM-1", "PM-2", "JO", "DPS", "OH", "NUM", "NONE"};
    std::size_t current = 0;
    while (current < codes.size() && codes[current] != d.spectrum)
        ++current;
    const std::size_t chosen = ask_choice(
        input_, {"Wave spectrum (PM-1, PM-2, JO, DPS or OH, NUM or NONE)", codes, current});
    const std::string& code = codes[chosen];
    if (code == "OH" || code == "NUM") {
        not_available();
        return;
    }
    d.spectrum = code;
    if (code == "NONE") {
        d.wave_group = "WA NONE";
        environment_group_changed(d.wave_group);
        return;
    }
    d.hs = ask_real(input_, "Sign. height (m)", d.hs, 0.0, menu_max_hs);
    std::string group = "WA " + code + " " + menu_number(d.hs);
    if (code != "PM-1") {
        const std::string lead = code == "PM-2" ? "Zero up-crossing period (s)" : "Peak period (s)";
        d.period = ask_real(input_, lead, d.period, menu_min_period, menu_max_period);
        group += " " + menu_number(d.period);
    }
    if (code == "JO") {
        d.beta = ask_real(input_, "Beta", d.beta, 0.1, 5.0);
        d.gamma = ask_real(input_, "Gamma", d.gamma, 1.0, 20.0);
        d.sigma_a = ask_real(input_, "Sigma A", d.sigma_a, 0.01, 1.0);
        d.sigma_b = ask_real(input_, "Sigma B", d.sigma_b, 0.01, 1.0);
        group += fmt::format(" {} {} {} {}",
                             menu_number(d.beta),
                             menu_number(d.gamma),
                             menu_number(d.sigma_a),
                             menu_number(d.sigma_b));
    }
    d.wave_direction = ask_real(
        input_, "Wave direction (deg)", d.wave_direction, -menu_max_direction, menu_max_direction);
    d.spreading = ask_integer(
        input_, "Spreading exponent (0 = long-crested)", d.spreading, 0, menu_max_spreading);
    group += fmt::format(" {} {}", menu_number(d.wave_direction), d.spreading);
    d.wave_group = group;
    environment_group_changed(group);
}

void MenuProgram::swell_dialogue() {
    auto& d = state_.dialogue;
    d.swell_hs = ask_real(input_, "Sign. height (m)", d.swell_hs, 0.0, menu_max_hs);
    d.swell_tp = ask_real(input_, "Peak period (s)", d.swell_tp, 0.0, menu_max_period);
    d.swell_spread =
        ask_real(input_, "Period spread, delta T (s)", d.swell_spread, 0.0, menu_max_period);
    d.swell_direction = ask_real(input_,
                                 "Swell direction (deg)",
                                 d.swell_direction,
                                 -menu_max_direction,
                                 menu_max_direction);
    d.swell_group = fmt::format("SW {} {} {} {}",
                                menu_number(d.swell_hs),
                                menu_number(d.swell_tp),
                                menu_number(d.swell_spread),
                                menu_number(d.swell_direction));
    environment_group_changed(d.swell_group);
}

void MenuProgram::wind_dialogue() {
    auto& d = state_.dialogue;
    const std::vector<std::string> codes{"D", "H", "N", "A", "I"};
    std::size_t current = 0;
    while (current < codes.size() && codes[current] != d.wind_type)
        ++current;
    std::string type = codes[ask_choice(input_, {"Choose type (D, H, N or A)", codes, current})];
    if (type == "I") type = "N";
    if (type != d.wind_type && (type == "D" || type == "H"))
        d.scale_length = type == "D" ? menu_davenport_length : menu_harris_length;
    d.wind_type = type;
    d.wind_speed = ask_real(input_, "Wind speed (m/s)", d.wind_speed, 0.0, menu_max_wind_speed);
    d.wind_height = ask_real(input_,
                             "Reference height for wind speed (m)",
                             d.wind_height,
                             menu_min_height,
                             menu_max_height);
    d.wind_direction = ask_real(
        input_, "Wind direction (deg)", d.wind_direction, -menu_max_direction, menu_max_direction);
    std::string group = fmt::format("WI {} {} {} {}",
                                    type == "N" ? "I" : type,
                                    menu_number(d.wind_speed),
                                    menu_number(d.wind_height),
                                    menu_number(d.wind_direction));
    if (type == "D" || type == "H") {
        d.roughness = ask_real(input_, "Surface roughness coefficient", d.roughness, 1e-6, 1.0);
        d.scale_length = ask_real(input_, "Scale length (m)", d.scale_length, 1.0, menu_max_depth);
        group += fmt::format(" {} {}", menu_number(d.roughness), menu_number(d.scale_length));
    } else if (type == "A") {
        d.api_c = ask_real(input_, "Parameter C", d.api_c, 0.01, 0.1);
        group += " " + menu_number(d.api_c);
    }
    d.wind_group = group;
    environment_group_changed(group);
}

void MenuProgram::current_dialogue() {
    auto& d = state_.dialogue;
    d.current_speed =
        ask_real(input_, "Current speed (m/s)", d.current_speed, 0.0, menu_max_current);
    d.current_direction = ask_real(input_,
                                   "Current direction (deg)",
                                   d.current_direction,
                                   -menu_max_direction,
                                   menu_max_direction);
    const int n = ask_integer(input_,
                              "Number of levels in current profile (0 = none)",
                              static_cast<int>(d.levels.size()),
                              0,
                              menu_max_levels);
    d.levels.resize(static_cast<std::size_t>(n));
    std::string group = fmt::format(
        "CU {} {} {}", menu_number(d.current_speed), menu_number(d.current_direction), n);
    for (int i = 1; i <= n; ++i) {
        auto& level = d.levels[static_cast<std::size_t>(i - 1)];
        level[0] = ask_real(
            input_, fmt::format("Depth of level {} (m)", i), level[0], 0.0, menu_max_depth);
        level[1] = ask_real(input_,
                            fmt::format("Current speed at level {} (m/s)", i),
                            level[1],
                            0.0,
                            menu_max_current);
        level[2] = ask_real(input_,
                            fmt::format("Current direction at level {} (deg)", i),
                            level[2],
                            -menu_max_direction,
                            menu_max_direction);
        group += fmt::format(
            " {} {} {}", menu_number(level[0]), menu_number(level[1]), menu_number(level[2]));
    }
    d.current_group = group;
    environment_group_changed(group);
}

void MenuProgram::compose_environment() {
    const auto& d = state_.dialogue;
    std::string line;
    for (const std::string* group :
         {&d.wave_group, &d.swell_group, &d.wind_group, &d.current_group})
        if (!group->empty()) line += (line.empty() ? "" : " ") + *group;
    state_.environment = line;
    current_case_.reset();
    if (base_case_) {
        (void)run_analysis(input_, [&] { (void)base_case_->with_environment(line); });
    }
}

void MenuProgram::print_menu() {
    const Menu menu = print_store_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 3: {
            const analysis::Case* c = current_case();
            if (c == nullptr) {
                input_.application_error(program_messages::no_mooring);
                break;
            }
            result_to_file(report::environment_block(c->sea_state()));
            break;
        }
        case 4:
            projection_item(true);
            break;
        case 5:
            projection_item(false);
            break;
        case 8:
            store_geometry_item();
            break;
        case 9:
            distance_item();
            break;
        default:
            not_available();
            break;
        }
    }
}

void MenuProgram::equilibrium_item() {
    const analysis::Case* c = current_case();
    if (c == nullptr) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    analysis::EquilibriumAnalysis r;
    if (!run_analysis(input_, [&] {
            analysis::EquilibriumRequest request;
            request.system = system_variant();
            const auto& p = state_.reference_point;
            if (p[0] != 0.0 || p[1] != 0.0 || p[2] != 0.0)
                request.reference_point = Vec3(p[0], p[1], p[2]);
            r = analysis::equilibrium(*c, request);
        }))
        return;
    const auto& e = r.equilibrium;
    std::string position = report::equilibrium_position_block(e, r.dof);
    if (r.reference_point)
        position += "\n" + report::reference_point_block(*r.reference_point, r.dof);
    input_.print(position);
    if (!r.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    state_.at_equilibrium = ask_yes_no(input_, "Move vessel to equilibrium position?", true);
    if (ask_yes_no(input_, "Results to file ?", false)) to_report(position);
    const auto at_equilibrium = [&e](analysis::SeaStateAnalyses& a) { a.equilibrium = &e; };
    pick(analysis::PickList::equilibrium_position, at_equilibrium);
    result_to_file(report::external_forces_table(
        report::external_forces(e.forces.environment, e.solution.pose, r.dof),
        "ENVIRONMENTAL FORCES AT EQUILIBRIUM"));
    pick(analysis::PickList::equilibrium_forces, at_equilibrium);
    const std::string thrusters = report::thruster_forces_table(e.forces.thrust);
    const Menu check = equilibrium_check_menu(!thrusters.empty());
    for (;;) {
        switch (ask_menu(input_, check)) {
        case 0:
            return;
        case 1:
            result_to_file(report::line_tensions_table(e.forces.mooring));
            break;
        case 2:
            result_to_file(report::force_balance_table(e.forces, r.dof));
            break;
        case 3:
            result_to_file(thrusters);
            break;
        default:
            break;
        }
    }
}

void MenuProgram::external_forces_item() {
    const analysis::Case* c = current_case();
    if (c == nullptr) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    if (c->vessel() == nullptr) {
        input_.application_error(program_messages::no_vessel);
        return;
    }
    (void)run_analysis(input_, [&] {
        const auto r = analysis::forces(*c);
        auto table = report::external_forces(r.environment, r.pose, r.dof, r.thrust);
        result_to_file(report::external_forces_table(table, "STATIC EXTERNAL FORCES"));
    });
}

void MenuProgram::tension_item(bool maximum) {
    const analysis::Case* c = current_case();
    if (c == nullptr) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    if (c->vessel() == nullptr) {
        input_.application_error(program_messages::no_vessel);
        return;
    }
    constexpr int wf_and_lf = 3;
    const int motion = ask_menu(input_, tension_motion_menu());
    if (motion == 0) return;
    if (motion != wf_and_lf) {
        not_available();
        return;
    }
    const int method = ask_menu(input_, tension_method_menu());
    if (method == 0) return;
    int max_line = 0;
    for (const auto& l : c->mooring().lines)
        max_line = std::max(max_line, l.number);
    const int line = ask_integer(input_, "Line number (0 = all lines)", 0, 0, max_line);
    analysis::TensionRequest request;
    auto options = c->file().tension_options;
    // The menu's items in order; ELEMENT METHOD also in short-crested seas, each direction
    // exciting the line on its own (decisions D-195, D-213).
    constexpr std::array<tension::TensionMethod, 3> methods = {tension::TensionMethod::quasi_static,
                                                               tension::TensionMethod::sam,
                                                               tension::TensionMethod::fem};
    options.method = methods.at(static_cast<std::size_t>(method - 1));
    options.line_methods.clear();
    request.tension = options;
    request.system = system_variant();
    analysis::TensionAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::tension(*c, request); })) return;
    if (!r.equilibrium.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    if (r.tension.lines.empty()) {
        input_.application_error("*** Line tensions not found: " + r.message + " ***");
        return;
    }
    if (line > 0) {
        std::erase_if(r.tension.lines, [&](const auto& t) { return t.line != line; });
        if (r.tension.lines.empty()) {
            input_.application_error(fmt::format("*** No intact line {} ***", line));
            return;
        }
    }
    if (maximum) {
        result_to_file(report::max_line_tension_table(r.tension) + "\n" +
                       report::max_anchor_load_table(r.tension));
        if (ask_yes_no(input_, "Print tensions for each segment ?", false))
            result_to_file(report::max_segment_tension_table(r.tension));
    } else {
        result_to_file(report::min_line_tension_table(r.tension));
    }
    pick(maximum ? analysis::PickList::maximum_tension : analysis::PickList::minimum_tension,
         [&r](analysis::SeaStateAnalyses& a) {
             a.equilibrium = &r.equilibrium;
             a.motion = &r.motion;
             a.tension = &r.tension;
         });
}

void MenuProgram::line_data_item() {
    const analysis::Case* c = current_case();
    if (c == nullptr) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    const auto& lines = c->mooring().lines;
    if (lines.empty()) {
        input_.application_error(program_messages::no_mooring);
        return;
    }
    int first = lines.front().number;
    int last = first;
    for (const auto& l : lines) {
        first = std::min(first, l.number);
        last = std::max(last, l.number);
    }
    analysis::LineRequest request;
    request.line = ask_integer(input_, "Line number", lines.front().number, first, last);
    const std::size_t given =
        ask_choice(input_, {"Given tension or horizontal distance (T or D)", {"T", "D"}, 0});
    if (given == 0)
        request.tension =
            ask_real(input_, "Line tension (kN)", 0.0, 0.0, menu_max_line_tension) * units::kN;
    else
        request.distance =
            ask_real(input_, "Horizontal distance to anchor (m)", 0.0, 0.0, menu_max_distance);
    analysis::LineDataAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::line_data(*c, request); })) return;
    std::vector<report::SolvedLine> solved;
    for (const auto& a : r.lines) {
        if (!a.ok()) {
            input_.application_error("*** Line data not found: " + a.message + " ***");
            return;
        }
        solved.push_back({a.number, a.solution, a.table});
    }
    result_to_file(report::lines_report(solved));
    if (ask_yes_no(input_, "Print line profile ?", false)) not_available();
    if (!ask_yes_no(input_, "Draw line profile ?", false)) return;
    // The profile of the line as solved here, at the tension or distance given (D-184).
    request.profile = true;
    analysis::LineDataAnalysis p;
    if (!run_analysis(input_, [&] { p = analysis::line_data(*c, request); })) return;
    if (p.lines.empty() || !p.lines.front().ok() || p.lines.front().profile.empty()) {
        input_.application_error("*** No line profile ***");
        return;
    }
    const auto& answer = p.lines.front();
    draw(report::line_profile_figure(answer.number, answer.profile),
         fmt::format("profile-{}", answer.number));
}

// Long-term simulation (dialogue.md 6) -------------------------------------------------------

namespace {

/// The question asked when an old-form environment file is opened, its codes in the order of
/// the question and the default (JO).
constexpr std::string_view lts_old_form_question =
    "Wave spectrum for environment file (PM-2, JO, DPS or OH)";
constexpr std::size_t lts_old_form_default = 1;

/// Where the menus' environment groups are located in messages.
SourceLocation menu_environment_location() {
    return SourceLocation("environment", 1, 0, "environment");
}

} // namespace

env::SeaState MenuProgram::current_sea_state() {
    if (record_environment_ && record_) return record_->sea_state;
    if (base_case_) {
        if (const analysis::Case* c = current_case()) return c->sea_state();
    }
    return io::read_environment_groups(state_.environment, {}, menu_environment_location());
}

void MenuProgram::environment_group_changed(const std::string& group) {
    if (!record_environment_ || !record_) {
        compose_environment();
        return;
    }
    // The group changes the record's sea state; the next record is applied to the result.
    (void)run_analysis(input_, [&] {
        record_->sea_state =
            io::read_environment_groups(group, record_->sea_state, menu_environment_location());
    });
    current_case_.reset();
}

void MenuProgram::read_environment_file() {
    OldNewPrompt block;
    block.heading = "Name of environment file";
    block.old_value = state_.environment_file;
    const std::string name = ask_old_new(input_, block);
    state_.environment_file = name;
    if (!environment_file_ || name != environment_file_open_) {
        environment_file_.reset();
        environment_file_open_.clear();
        const auto path = resolve(name);
        if (!std::filesystem::is_regular_file(path)) {
            input_.application_error("*** File not found: " + name + " ***");
            return;
        }
        if (analysis::is_scatter_diagram(path)) {
            input_.application_error("*** A scatter diagram is read by hawser lts: " + name +
                                     " ***");
            return;
        }
        try {
            auto file = io::EnvironmentFile::open(path);
            if (file.form() != io::EnvironmentFileForm::keyword) {
                std::vector<std::string> codes{"PM-2", "JO", "DPS", "OH"};
                const std::size_t chosen = ask_choice(
                    input_, {std::string(lts_old_form_question), codes, lts_old_form_default});
                io::EnvironmentFileOptions options;
                options.old_form_spectrum = *io::old_form_spectrum_from_code(codes[chosen]);
                file = io::EnvironmentFile::open(path, options);
            }
            environment_file_ = std::make_unique<io::EnvironmentFile>(std::move(file));
        } catch (const InputError& e) {
            input_.application_error(e.describe());
            return;
        }
        environment_file_open_ = name;
    }
    std::optional<io::LtsEnvironmentRecord> next;
    if (!run_analysis(input_, [&] { next = environment_file_->next(current_sea_state()); })) return;
    if (!next) {
        input_.application_error("*** End of environment file " + name + " ***");
        return;
    }
    auto record = std::make_unique<analysis::LtsRecord>();
    record->number = next->number;
    std::copy(next->record.identification.begin(),
              next->record.identification.end(),
              record->identification.begin());
    record->sea_state = std::move(next->record.sea_state);
    record_swell_ = record_swell_ || next->record.given.swell;
    record_ = std::move(record);
    record_environment_ = true;
    current_case_.reset();
    state_.environment_record = record_->number;
    const auto& t = record_->identification;
    input_.print_line(fmt::format("ENVIRONMENT RECORD {} FROM {}: T = {:g} {:g} {:g} {:g} {:g}",
                                  record_->number,
                                  name,
                                  t[0],
                                  t[1],
                                  t[2],
                                  t[3],
                                  t[4]));
    input_.print(report::environment_block(record_->sea_state));
    pick(analysis::PickList::record);
}

void MenuProgram::write_response_file() {
    TextPrompt file;
    file.lead = "Response file";
    file.default_value = state_.response_file;
    state_.response_file = ask_text(input_, file);
    NumberPrompt per_record;
    per_record.lead = "Values per record (5,10 or 100)";
    per_record.default_value = state_.values_per_record;
    per_record.integer = true;
    for (const int n : io::response_file::allowed_values_per_record)
        per_record.allowed.push_back(n);
    state_.values_per_record = static_cast<int>(ask_number(input_, per_record));
    OldNewPrompt identification;
    identification.heading = "File for identification of stored data";
    identification.old_value = state_.identification_file;
    state_.identification_file = ask_old_new(input_, identification);
    if (picked_.empty()) {
        input_.print_line("*** No values picked since the last response: nothing written ***");
        return;
    }
    if (last_set_size_ != 0 && picked_.size() != last_set_size_)
        input_.print_line(fmt::format(
            "*** Warning: {} values in this set, {} in the one before: the response file "
            "becomes irregular ***",
            picked_.size(),
            last_set_size_));
    std::vector<double> values;
    std::vector<std::string> names;
    for (const auto& p : picked_) {
        values.push_back(io::response_file_unit(p.value, p.item.file_unit));
        names.push_back(p.item.name);
    }
    // The identification file first: when it cannot be written the response file is left as
    // it was (not truncated for a set that is not written).
    std::ofstream id(resolve(state_.identification_file), std::ios::trunc);
    if (!id) {
        input_.application_error(
            "*** Response file cannot be written: " + state_.identification_file + " ***");
        return;
    }
    // RS-4: the first write to a name creates the file, later writes to it append; another name
    // between them closes it (decisions D-154).
    const bool append = response_open_ == state_.response_file;
    std::ofstream response(resolve(state_.response_file), append ? std::ios::app : std::ios::trunc);
    if (!response) {
        input_.application_error("*** Response file cannot be written: " + state_.response_file +
                                 " ***");
        return;
    }
    io::write_response_set(response, values, state_.values_per_record);
    io::write_identification_file(id, names);
    response.flush();
    id.flush();
    if (!response || !id) {
        input_.application_error("*** Response file cannot be written: " + state_.response_file +
                                 " ***");
        return;
    }
    response_open_ = state_.response_file;
    last_set_size_ = picked_.size();
    picked_.clear();
    state_.buffered_values = 0;
    ++state_.response_sets;
}

void MenuProgram::pick(analysis::PickList list,
                       const std::function<void(analysis::SeaStateAnalyses&)>& fill) {
    if (!state_.lts) return;
    const auto& p = state_.reference_point;
    const bool has_reference_point = p[0] != 0.0 || p[1] != 0.0 || p[2] != 0.0;
    std::vector<analysis::PickItem> items;
    if (base_case_ && (list != analysis::PickList::record || record_))
        items = analysis::pick_list(
            analysis::pick_catalogue(
                *base_case_, {.reference_point = has_reference_point, .swell = record_swell_}),
            list);
    std::vector<std::string> names;
    names.reserve(items.size());
    for (const auto& item : items)
        names.push_back(item.name);
    const std::vector<std::size_t> chosen = ask_pick_list(input_, names);
    if (chosen.empty()) return;
    analysis::SeaStateAnalyses a;
    a.record = record_.get();
    a.dof = base_case_->dof();
    if (has_reference_point)
        a.reference_point = Vec3(p[0], p[1], p[2]);
    else
        a.reference_point = analysis::default_reference_point(*base_case_);
    if (fill) fill(a);
    for (const std::size_t i : chosen)
        picked_.push_back({items[i], items[i].value(a)});
    state_.buffered_values = picked_.size();
}

void MenuProgram::result_to_file(const std::string& table, std::string_view question) {
    input_.print(table);
    if (ask_yes_no(input_, question, false)) to_report(table);
}

void MenuProgram::to_report(const std::string& text) {
    if (!report_.is_open()) return;
    report_ << text << "\n";
    report_.flush();
}

void MenuProgram::not_available() {
    input_.print_line(program_messages::not_available_yet);
}

int run_menu_program(InputSystem& input, const std::filesystem::path& directory) {
    MenuProgram program(input, directory);
    return program.run();
}

} // namespace hawser::mais
