#pragma once
// The MAIS menu program (dialogue.md sections 3-5): the start-up questions, the SYSTEM menu and
// the menus reached from it, over one session's state: the DOF model, the mooring and vessel
// files read, the case built from them, the environment line and the report file. Every answer
// comes through an InputSystem (the terminal, macro files, batch). The computations are those of
// analysis/, the tables those of report/; an item this program does not offer yet answers
// "*** Option not available yet ***" and its menu stays.

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/distances.hpp"
#include "hawser/analysis/lts.hpp"
#include "hawser/analysis/optimise.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/io/lts_environment_file.hpp"
#include "hawser/mais/input_system.hpp"

namespace hawser::report {
struct PlotFigure;
} // namespace hawser::report

namespace hawser::mais {

/// Messages of the menu program (dialogue.md section 10, decisions D-132).
namespace program_messages {
inline constexpr std::string_view not_available_yet = "*** Option not available yet ***";
inline constexpr std::string_view no_mooring = "*** No mooring system defined ***";
inline constexpr std::string_view no_vessel = "*** No vessel data defined ***";
inline constexpr std::string_view equilibrium_not_found = "*** Equilibrium position not found ***";
inline constexpr std::string_view no_plotting =
    "*** Plots not drawn: this hawser was built without PLplot ***";
} // namespace program_messages

/// The name of the session's plot number `number` showing `what`, without an extension:
/// `<report file without its extension>-plot-<nn>-<what>` beside the report file (decisions
/// D-181), e.g. "REPORT-plot-01-plan" for REPORT.DAT.
[[nodiscard]] std::string
plot_file_stem(const std::string& report_name, int number, const std::string& what);

/// The environment as the MODIFY ENVIRONMENT dialogues left it (dialogue.md 5.3): the current
/// values, which are the defaults of the next dialogue, in the units shown (m, s, deg, m/s).
struct EnvironmentDialogue {
    std::string spectrum = "NONE"; ///< PM-1, PM-2, JO, DPS or NONE
    double hs = 0.0, period = 0.0, beta = 1.25, gamma = 3.3, sigma_a = 0.07, sigma_b = 0.09;
    double wave_direction = 0.0;
    int spreading = 0;
    double swell_hs = 0.0, swell_tp = 0.0, swell_spread = 1.0, swell_direction = 0.0;
    std::string wind_type = "N"; ///< D, H, N (ISO 19901-1) or A
    double wind_speed = 0.0, wind_height = 10.0, wind_direction = 0.0;
    double roughness = 0.0025, scale_length = 1200.0, api_c = 0.025;
    double current_speed = 0.0, current_direction = 0.0;
    /// The current profile: depth [m], speed [m/s], direction [deg] of each level.
    std::vector<std::array<double, 3>> levels;
    /// The keyword groups set by the dialogues (WA, SW, WI, CU; "" = not set).
    std::string wave_group, swell_group, wind_group, current_group;
};

/// The state of one session of the menu program.
struct SessionState {
    bool lts = false; ///< Long term simulation ? (Y)
    int dof = 3;      ///< 3 or 6
    std::string report_name = "REPORT.DAT";
    bool append = false;                             ///< append to an existing report file
    std::vector<std::string> identification{"", ""}; ///< the two run identification texts
    std::string mooring_file;                        ///< as the user gave it ("" = none read)
    std::string vessel_file;                         ///< as the user gave it ("" = none read)
    bool strip_model = false;     ///< D-02: the slender-body yaw term of the drift damping
    double vessel_length = 0.0;   ///< with the strip model [m]
    std::string environment;      ///< the environment line (case file syntax; "" = calm)
    EnvironmentDialogue dialogue; ///< the dialogues' values and groups (decisions D-133)
    bool at_equilibrium = false;  ///< the vessel was moved to its equilibrium position
    /// `Accept optimized tensions ?` / `forces ?` answered Y last (decisions D-205, D-214).
    bool optimum_accepted = false;
    /// The mooring system the session went on to: an accepted optimum's (lines winched, manual
    /// thrusters set, the vessel at the winched system's equilibrium) or MOVE VESSEL's (the
    /// vessel where the move put it, a winch move's lines winched). The next case is built on it
    /// instead of the mooring file's data, until a mooring file is read again (D-214).
    std::optional<mooring::MooringSystem> session_mooring;
    // Long-term simulation (dialogue.md 6).
    std::string environment_file = "ENV.DAT"; ///< READ ENVIRONMENT FILE's default
    int environment_record = 0;               ///< the record read last (0 = none)
    std::string response_file = "RES.DAT";    ///< WRITE RESPONSE FILE's defaults
    int values_per_record = 10;
    std::string identification_file = "ID_RES.DAT";
    std::size_t buffered_values = 0; ///< values picked since the last WRITE RESPONSE FILE
    int response_sets = 0;           ///< sets written to the response files in this session
    // MODIFY SYSTEM (dialogue.md 5.4, 5.5): what the next case is built with.
    std::vector<int> removed_lines;   ///< LINE DATA, Delete: out of every analysis (D-156)
    bool ata = true;                  ///< ATA SYSTEM ON/OFF
    bool statistics_set = false;      ///< SET STATISTICAL PARAMETERS was used
    double duration_h = 3.0;          ///< duration of short term statistics [h]
    std::string extreme = "expected"; ///< "expected", "most_probable" or "quantile"
    double quantile = 0.9;
    std::string lf_extremes = "non_gaussian";         ///< or "rayleigh"
    std::string wf_tension_extremes = "non_rayleigh"; ///< or "rayleigh"
    /// LINE CHARACTERISTICS DATA: segment lengths given, {characteristic, segment from the
    /// anchor (1-based), unstretched length [m]}, applied to the files' data in this order.
    std::vector<std::tuple<int, int, double>> segment_lengths;
    /// DEFINE REFERENCE POINT: vessel axes [m]; all zero = none (the ATA's when it has one).
    std::array<double, 3> reference_point{};
    /// RESET VESSEL POSITION: X1, X2 [m] and heading [deg] given (the files' position when not).
    bool position_set = false;
    std::array<double, 3> vessel_position{};
    /// FIXED FORCE: global force [kN], vessel-axes moment [kNm], point of attack [m].
    std::array<double, 3> fixed_force{}, fixed_moment{}, fixed_point{};
    // Curves and distances (dialogue.md 4.1 item 11, 5.6 items 8 and 9).
    std::string curve_file;                     ///< SYSTEM READ CURVE DATA's file ("" = none)
    std::string geometry_file = "LINEGEOM.DAT"; ///< STORE LINE GEOMETRY ON FILE's default
};

/// The menu program of one session. `directory` is where relative file names are found and the
/// report file is written.
class MenuProgram {
public:
    MenuProgram(InputSystem& input, std::filesystem::path directory);

    /// Runs the session: start-up, then the menus until Terminate (status 0) or a Termination
    /// of the input system (its status). Closes the input system's files and the report file.
    [[nodiscard]] int run();

    [[nodiscard]] const SessionState& state() const noexcept { return state_; }

private:
    enum class MainMenu { system, vessel_response, single_line, mooring };

    void start_up();
    void open_report();
    /// The four main menus, in turn until Terminate; each returns the next one to show and
    /// sets `terminate` for Terminate.
    void main_loop();
    [[nodiscard]] MainMenu system_menu(bool& terminate);
    [[nodiscard]] MainMenu vessel_response_menu(bool& terminate);
    [[nodiscard]] MainMenu single_line_menu(bool& terminate);
    [[nodiscard]] MainMenu mooring_menu(bool& terminate);
    /// MOORING SYSTEM COMPUTATION's initialisation (5.9.0); false when it cannot run.
    [[nodiscard]] bool initialise_mooring();

    void read_menu();
    /// SYSTEM READ 12 and 13 (dialogue.md 6.1, 6.2).
    void read_environment_file();
    void write_response_file();
    /// The sea state of the session's environment now (what the next record is applied to).
    [[nodiscard]] env::SeaState current_sea_state();
    /// A dialogue's group applied to the environment (to the record's sea state when the
    /// environment comes from an environment file, else composed with the other groups).
    void environment_group_changed(const std::string& group);
    /// In LTS mode: shows the pick list `list` and saves the values of the items picked from the
    /// analyses that `fill` sets (called only when something is picked).
    void pick(analysis::PickList list,
              const std::function<void(analysis::SeaStateAnalyses&)>& fill = {});
    void read_mooring();
    void read_vessel(bool all_data);
    void modify_system_menu();
    void modify_environment_menu();
    void wave_dialogue();
    void swell_dialogue();
    void wind_dialogue();
    void current_dialogue();
    /// The environment line of the dialogues' groups; the case follows it.
    void compose_environment();
    void print_menu();

    // The curve and distance items (menu_distances.cpp, decisions D-200).
    /// SYSTEM READ 11 CURVE DATA: the curves of a mooring-format file replace the session's.
    void read_curves();
    /// The session's curves: those read by CURVE DATA, else the mooring file's of `c`.
    [[nodiscard]] const std::vector<mooring::Curve>* session_curves(const analysis::Case& c) const;
    /// analysis::distances of `kind` at the vessel's position (the equilibrium when the vessel
    /// was moved there); false (message shown) when it cannot be had.
    bool distance_analysis(mooring::DistanceKind kind, analysis::DistanceAnalysis& r);
    /// PRINT/DRAW/STORE 8 and 9.
    void store_geometry_item();
    void distance_item();

    // The items of menu_analyses.cpp: each an analysis/ entry point and its report/ tables.
    void vessel_motion_item();
    void specific_force_item();
    void maximum_force_item();
    void restoring_item();
    void move_item();
    void mooring_force_item();
    void transient_item();
    /// OPTIMUM LINE TENSIONS and OPTIMUM FORCES IN POSITIONING SYSTEM (dialogue.md 5.9 items 8,
    /// 9; decisions D-205, D-206).
    void optimum_tensions_item();
    void optimum_forces_item();
    /// The optimisation's table, `accept` asked (Y: the session goes on with the winched
    /// system, D-214), Result to file ?
    void show_optimisation(const analysis::OptimiseAnalysis& r, std::string_view accept);
    void characteristics_item();
    void statistics_menu();
    void fixed_force_item();
    void ata_item();
    void line_data_menu();
    void line_characteristics_item();
    void reset_position_item();
    void reference_point_item();
    /// The response point prompts of VESSEL MOTION (O, P, D or F) into `options`.
    void ask_response_point(response::MotionOptions& options);
    /// The positioning system the analyses run on: the removed lines broken, the ATA.
    [[nodiscard]] analysis::SystemVariant system_variant() const;
    /// The case for an analysis of the mooring; null without it (no_mooring shown when no
    /// mooring file is read; the environment's error was shown when the case cannot be built).
    [[nodiscard]] const analysis::Case* mooring_case();
    /// The case for an analysis that needs the vessel; null (message shown) without it.
    [[nodiscard]] const analysis::Case* case_with_vessel();

    void equilibrium_item();
    void external_forces_item();
    void tension_item(bool maximum);
    void line_data_item();

    // The DRAW items (menu_draw.cpp, decisions D-181..D-186).
    /// DRAW HORIZONTAL (or VERTICAL) PROJECTION OF VESSEL (dialogue.md 5.6 items 4 and 5).
    void projection_item(bool horizontal);
    /// TRANSIENT MOTION OF SELECTED POINT and TENSION DURING TRANSIENT of the TRANSIENT menu.
    void transient_point_menu(const analysis::Case& c, analysis::TransientRequest request);
    void transient_tension_menu(const mooring::TransientResult& transient);
    /// Writes `figure`, with the run identification as its identification lines, as the
    /// session's next plot: plot_file_stem(...) + .svg, .png (drawn when the build draws) and
    /// .json (its data); one line naming the files, on the screen and in the report file.
    void draw(report::PlotFigure figure, const std::string& what);

    /// The case of the files read, in the session's environment; null without a mooring file.
    [[nodiscard]] const analysis::Case* current_case();
    /// Rebuilds the case from the files read; false (message shown) when it cannot.
    bool rebuild_case();
    /// The session goes on with `system` (session_mooring; RESET VESSEL POSITION's position is
    /// in it): the case built again on it, the session as it was when that fails.
    void go_on_with(const mooring::MooringSystem& system);
    /// Shows `table`; asks `question` and, on Y, writes it to the report file.
    void result_to_file(const std::string& table, std::string_view question = "Result to file ?");
    void to_report(const std::string& text);
    void not_available();
    [[nodiscard]] std::filesystem::path resolve(const std::string& name) const;

    InputSystem& input_;
    std::filesystem::path directory_;
    SessionState state_;
    std::ofstream report_;
    std::unique_ptr<analysis::Case> base_case_;    ///< from the files, calm
    std::unique_ptr<analysis::Case> current_case_; ///< in the session's environment
    // Long-term simulation.
    std::unique_ptr<io::EnvironmentFile> environment_file_; ///< open, at its next record
    std::string environment_file_open_;                     ///< its name as given
    std::unique_ptr<analysis::LtsRecord> record_;           ///< the record read last
    bool record_swell_ = false;       ///< some record gave a swell (the swell pick items)
    bool record_environment_ = false; ///< the environment is record_'s sea state
    /// One value picked since the last WRITE RESPONSE FILE: its item and its value (SI).
    struct PickedValue {
        analysis::PickItem item;
        double value = 0.0;
    };
    std::vector<PickedValue> picked_;
    std::string response_open_;          ///< the response file written to last ("" = none)
    std::size_t last_set_size_ = 0;      ///< values of the set written last
    int plots_ = 0;                      ///< the number of the plot drawn last
    std::vector<mooring::Curve> curves_; ///< read by SYSTEM READ CURVE DATA
    bool curves_read_ = false;           ///< curves_ replace the mooring file's curves
};

/// Runs one session of the menu program on `input`; returns the exit status.
[[nodiscard]] int run_menu_program(InputSystem& input, const std::filesystem::path& directory);

} // namespace hawser::mais
