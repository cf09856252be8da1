#pragma once
// One sea state of a long-term simulation (manual 3.8; dialogue.md 9): the pick items a run
// saves, and the analysis of one environment record that gives their values. Every sea state is
// an independent analysis of one shared `Case`, so any number of threads (or MPI ranks) may run
// them at once; the runner (lts/) orders, stores and writes the results.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/fatigue/line_fatigue.hpp"
#include "hawser/io/scatter_file.hpp"

namespace hawser::analysis {

/// The number of free identification values T1..T5 of an environment record (formats.md 8).
inline constexpr std::size_t lts_identification_items = 5;

/// One environment record: its number in the file (1-based), T1..T5 and the sea state it gives
/// (the case's, with the record's groups applied cumulatively, formats.md 8.2 LE-6).
struct LtsRecord {
    int number = 0;
    std::array<double, lts_identification_items> identification{};
    env::SeaState sea_state;
    /// The sea state's probability (a scatter diagram's row); absent for a hindcast record,
    /// whose weight is its share of the hindcast's duration.
    std::optional<double> probability;
};

/// The sea state of row `number` (1-based) of a scatter diagram on case `c`: the case's sea
/// state with the row's Hs and Tp (the case's wave spectrum type and its other parameters,
/// env::with_height_and_period; a JONSWAP of MIMOSA's defaults when the case has no waves, a swell
/// or a numerical spectrum),
/// turned so that the waves go towards the row's heading (wind, current and swell keep their
/// offsets from the waves, as in `hawser assess`), and the row's wind and current speeds when it
/// gives them (the current profile scaled with the speed). T1..T5 = the row number, Hs [m], Tp
/// [s], heading [deg] and probability.
[[nodiscard]] LtsRecord scatter_record(const Case& c, const io::ScatterRow& row, int number);

/// Which analysis a pick item needs; each sea state runs the least that gives all the picks.
enum class PickNeed : std::uint8_t {
    none,        ///< the record itself
    lines,       ///< the lines at the mooring file's position (the mooring initialisation)
    equilibrium, ///< the equilibrium in the sea state
    motion,      ///< the vessel motion about it
    tension,     ///< the line tensions (includes the equilibrium and the motion)
    transient,   ///< the transient after lines break from the equilibrium
};

/// What a pick evaluates: the analyses of one sea state, each pointer set when some pick needs
/// that analysis and it ran (its result may still have failed: the picks read what it reached,
/// NaN for the rest). `hawser lts` fills it in analyse_sea_state; the menu program (mais/) from
/// the analyses the user runs, one at a time.
struct SeaStateAnalyses {
    const LtsRecord* record = nullptr; ///< the environment record (the record items)
    DofModel dof;
    const mooring::MooringForce* initial = nullptr; ///< the lines at the mooring file's position
    const mooring::Equilibrium* equilibrium = nullptr;
    const response::MotionResult* motion = nullptr;
    const tension::TensionResult* tension = nullptr;
    const mooring::TransientResult* transient = nullptr;
    std::optional<Vec3> reference_point; ///< vessel axes [m]
};

/// The pick list of the menu program that shows an item (dialogue.md 9.1-9.7): the result it is
/// one of.
enum class PickList : std::uint8_t {
    record,               ///< 9.1 READ ENVIRONMENT FILE
    initialisation,       ///< 9.2 the mooring initialisation
    equilibrium_position, ///< 9.3 EQUILIBRIUM POSITION, the position list
    equilibrium_forces,   ///< 9.3 EQUILIBRIUM POSITION, the force list
    maximum_tension,      ///< 9.4 MAXIMUM LINE TENSIONS
    minimum_tension,      ///< 9.4 MINIMUM LINE TENSIONS
    transient,            ///< 9.5 TRANSIENT MOTION
    vessel_motion,        ///< 9.6 VESSEL MOTION
    specific_force,       ///< 9.6 SPECIFIC FORCE
    mooring_force,        ///< 9.7 STATIC FORCE FROM MOORING SYSTEM (at the equilibrium)
    thruster_force,       ///< 9.7 the thruster forces (at the equilibrium)
};

/// One item of the pick catalogue (dialogue.md 9): the name written to the identification file,
/// the analysis it needs, the unit of its name (the response file's: kN, deg, ...; converted by
/// io::response_file_unit) and how it is read from the analyses. A value the sea state does not
/// have (a part of the motion the case lacks, a failed analysis) is NaN.
struct PickItem {
    std::string name;
    PickNeed need = PickNeed::none;
    std::string file_unit; ///< "kN", "kNm", "deg", "m", "s", "m/s", "m/s2", "" (a number)
    std::string si_unit;   ///< "N", "N m", "rad", "m", "s", "m/s", "m/s2", "" (a number)
    std::function<double(const SeaStateAnalyses&)> value; ///< SI
    PickList list = PickList::record; ///< the menu program's pick list that shows it
};

/// What the catalogue depends on besides the case.
struct PickCatalogueOptions {
    bool reference_point = false; ///< the reference-point position items of 9.3
    bool swell = false;           ///< the swell items of 9.1 (the file's records give swell)
};

/// Every pick item of the case (its lines, its DOF model), in the catalogue's order: record,
/// initialisation, equilibrium positions and forces, maximum and minimum tensions, transient,
/// vessel motion, static forces.
[[nodiscard]] std::vector<PickItem> pick_catalogue(const Case& c,
                                                   const PickCatalogueOptions& options = {});

/// The items named by `answers`, in their order. An answer selects the catalogue item it names
/// (case-insensitive, runs of blanks as one); else the one item it begins (the manual's
/// `Total environmental force,`); an answer ending in `*` selects every item that begins with
/// the rest, in catalogue order (`Max total tension, kN, line *`). InputError (field "pick",
/// the answer) for an answer that names nothing or more than one item, listing the candidates.
[[nodiscard]] std::vector<PickItem> select_picks(std::span<const PickItem> catalogue,
                                                 std::span<const std::string> answers);

/// The items of `catalogue` that the menu program's pick list `list` shows, in catalogue order.
[[nodiscard]] std::vector<PickItem> pick_list(std::span<const PickItem> catalogue, PickList list);

/// The values of `picks` from the analyses `a`, in pick order, in SI (NaN for a value `a` does
/// not have). What analyse_sea_state does with its own analyses.
[[nodiscard]] std::vector<double> evaluate_picks(std::span<const PickItem> picks,
                                                 const SeaStateAnalyses& a);

/// The forces of the lines at the mooring file's position in the system variant (the mooring
/// initialisation of the pick items of 9.2). Throws as Case::positioning.
[[nodiscard]] mooring::MooringForce initial_mooring_force(const Case& c,
                                                          const SystemVariant& system = {});

/// The default picks of `hawser lts`: T1..T5, the equilibrium X, Y and heading, and the
/// maximum total tension of every line.
[[nodiscard]] std::vector<std::string> default_pick_names(const Case& c);

/// What a long-term simulation does in each sea state besides the case file's options.
struct LtsRequest {
    SystemVariant system;
    /// The lines that break at t = 0 for the transient picks; InputError (field "transient") when
    /// a transient item is picked without any.
    std::vector<int> transient_breaks;
    /// Also each line's fairlead tension statistics for the long-term extremes (mean, standard
    /// deviation and zero up-crossing period of the LF + WF tension).
    bool long_term = false;
    /// Also each segment's fatigue damage rate (fatigue/line_fatigue.hpp) with these options.
    std::optional<fatigue::FatigueOptions> fatigue;
};

/// Where the long-term statistics of a sea state are in LtsOutcome::statistics and
/// LtsOutcome::damage_rates: the lines in the mooring file's order, and the segments (line,
/// segment from the anchor) of the lines that have a make-up.
struct LtsLayout {
    std::vector<int> lines;
    std::vector<std::pair<int, int>> segments;
};
/// Values per line in LtsOutcome::statistics: mean [N], standard deviation [N], zero up-crossing
/// period [s] of the fairlead tension.
inline constexpr std::size_t lts_statistics_per_line = 3;
[[nodiscard]] LtsLayout lts_layout(const Case& c);

/// Why a sea state has no (or not every) value.
enum class LtsFailure : std::uint8_t {
    none,
    invalid_sea_state,     ///< the record's sea state is outside the models' domain
    no_equilibrium,        ///< the equilibrium solver failed
    lf_not_converged,      ///< the LF stochastic linearisation did not converge
    line_failed,           ///< a line did not solve at one of its positions
    transient_failed,      ///< the transient run stopped
    method_not_applicable, ///< a line's WF tension method did not apply (quasi-static used)
    other,
};
/// "no equilibrium", "LF motion not converged", ... (for summaries).
[[nodiscard]] std::string_view to_string(LtsFailure failure) noexcept;

/// The values of one sea state, in pick order and in SI (NaN where a value is missing).
struct LtsOutcome {
    int number = 0; ///< the record's
    std::vector<double> values;
    /// With LtsRequest::long_term: lts_statistics_per_line values per line of lts_layout (NaN
    /// for a line without them); else empty.
    std::vector<double> statistics;
    /// With LtsRequest::fatigue: the damage rate [1/s] of each segment of lts_layout (NaN where
    /// there is none); else empty.
    std::vector<double> damage_rates;
    /// none when every value was computed by the methods asked for; method_not_applicable keeps
    /// every value (the WF tension of the lines named is quasi-static); the other reasons leave
    /// the values that could not be computed NaN.
    LtsFailure failure = LtsFailure::none;
    std::string message; ///< the solver's message, with the numbers; empty when none
    [[nodiscard]] bool ok() const noexcept { return failure == LtsFailure::none; }
};

/// The analysis of one record with the picks' values. Never throws for what a sea state can
/// meet (a failed solver, a sea state outside a model's domain): the outcome carries the reason.
/// Throws InputError only for a request that no record can satisfy (a transient pick without
/// breaks, a broken line that does not exist).
[[nodiscard]] LtsOutcome analyse_sea_state(const Case& c,
                                           const LtsRecord& record,
                                           std::span<const PickItem> picks,
                                           const LtsRequest& request = {});

/// Throws InputError for a request that no record can satisfy with these picks.
void validate_lts_request(const Case& c,
                          std::span<const PickItem> picks,
                          const LtsRequest& request);

} // namespace hawser::analysis
