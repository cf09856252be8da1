#pragma once
// A case, loaded once (architecture.md "The analysis layer"): the mooring system, the vessel, the
// DOF model, the environment and the options of a case file, with the positioning system built
// from them and the loads of the case's own sea state. Immutable after loading: copies share one
// state, every analysis takes it by const reference, and any number of threads may run analyses
// on one Case at once.

#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include "hawser/core/dof.hpp"
#include "hawser/env/sea_state.hpp"
#include "hawser/io/case_file.hpp"
#include "hawser/io/case_loader.hpp"
#include "hawser/io/tokenizer.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/system.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::analysis {

class Case {
public:
    /// Reads a case file (`.toml`) and everything it names; or a mooring file (any other
    /// extension) alone, which makes a case without vessel or environment, for the line and
    /// positioning-system statics. Throws InputError with the location of the first problem.
    [[nodiscard]] static Case load(const std::filesystem::path& path);
    /// A case from parts already read (a library caller builds them in memory). Throws
    /// InputError when the positioning system cannot be built (a line that does not solve at its
    /// initial position, a load model that lacks data an option needs).
    [[nodiscard]] static Case from_parts(io::LoadedCase parts);
    /// A case from the text of a case file; `path` names it in messages and anchors its relative
    /// paths (no file need exist there). Throws as load.
    [[nodiscard]] static Case from_text(std::string_view text, const std::filesystem::path& path);

    /// This case in another sea state: the environment line `line` (the case file's
    /// `environment` syntax) applied to a calm sea, the rest shared. InputError located in
    /// "environment" (line 1, the column in `line`) for a line that does not read.
    [[nodiscard]] Case with_environment(std::string_view line) const;
    /// This case in the sea state `sea_state` (an LTS environment record, read by io/), the rest
    /// shared; file().environment is left as written. InputError (env::validate) for a sea state
    /// outside the models' domain.
    [[nodiscard]] Case with_sea_state(env::SeaState sea_state) const;
    /// This case with the mooring system `mooring` (a modified copy of mooring(): the menu
    /// program's MODIFY SYSTEM), the positioning system built again from it (its lines
    /// initialised); the rest shared. Throws as from_parts.
    [[nodiscard]] Case with_mooring(mooring::MooringSystem mooring) const;

    /// The case file as written (for a mooring file alone: its path, mooring, DOF 3, defaults).
    [[nodiscard]] const io::CaseFile& file() const noexcept;
    [[nodiscard]] const mooring::MooringSystem& mooring() const noexcept;
    /// The vessel, or null when the case has none.
    [[nodiscard]] const vessel::Vessel* vessel() const noexcept;
    [[nodiscard]] DofModel dof() const noexcept;
    /// Whether the positioning system could be built (every line solves at its initial
    /// position); the single-line analyses run without it.
    [[nodiscard]] bool has_positioning() const noexcept;
    /// The positioning system as loaded: every line intact as the file says, the ATA as the
    /// file says. Throws ConvergenceError naming the line when a line does not solve at its
    /// initial position.
    [[nodiscard]] const mooring::PositioningSystem& positioning() const;
    /// The case's own sea state and its loads (calm water when the case has no environment).
    [[nodiscard]] const env::SeaState& sea_state() const noexcept;
    [[nodiscard]] const mooring::SeaStateLoads& loads() const; ///< throws as positioning()
    /// The loads of another sea state on this case's vessel (a long-term simulation's loop);
    /// throws as positioning().
    [[nodiscard]] mooring::SeaStateLoads loads_for(env::SeaState sea_state) const;
    /// What the readers warned about, in reading order.
    [[nodiscard]] const std::vector<io::Diagnostic>& warnings() const noexcept;

private:
    struct State;
    explicit Case(std::shared_ptr<const State> state) : state_(std::move(state)) {}
    std::shared_ptr<const State> state_;
};

/// How the lines of a case are solved: the finite-element model with the case file's water
/// density ([constants]) and the current profile of its sea state on the lines with ICURLI = 1.
/// Throws InputError as mooring::LineCurrent for a profile that does not check.
[[nodiscard]] mooring::LineSolveOptions line_solve_options(const io::CaseFile& file,
                                                           const env::SeaState& sea_state);
[[nodiscard]] mooring::LineSolveOptions line_solve_options(const Case& c);

} // namespace hawser::analysis
