#include "hawser/analysis/case.hpp"

#include <optional>
#include <string>
#include <utility>

#include "hawser/io/mooring_file.hpp"

namespace hawser::analysis {

struct Case::State {
    io::LoadedCase parts;
    /// Absent when a line does not solve at its initial position: the analyses of single lines
    /// still run, the others throw `positioning_failure`.
    std::optional<mooring::PositioningSystem> positioning;
    std::optional<ConvergenceError> positioning_failure;
    mooring::SeaStateLoads loads;
};

namespace {

bool is_case_file(const std::filesystem::path& path) {
    return path.extension() == ".toml";
}

/// A mooring file alone: the case of the line and positioning-system statics.
io::LoadedCase mooring_only(const std::filesystem::path& path) {
    io::LoadedCase c;
    c.file.path = path;
    c.file.mooring = path;
    c.mooring = io::read_mooring_file(path, &c.warnings);
    return c;
}

} // namespace

Case Case::load(const std::filesystem::path& path) {
    return from_parts(is_case_file(path) ? io::load_case(path) : mooring_only(path));
}

Case Case::from_parts(io::LoadedCase parts) {
    auto state = std::make_shared<State>();
    state->parts = std::move(parts);
    const io::LoadedCase& c = state->parts;
    try {
        state->positioning =
            mooring::make_positioning_system(c.mooring,
                                             c.vessel ? &*c.vessel : nullptr,
                                             c.file.force_options,
                                             line_solve_options(c.file, c.sea_state));
        state->loads = mooring::SeaStateLoads(*state->positioning, c.sea_state);
    } catch (const InputError& e) {
        // A library argument error here is a problem of the case's data: located at the case.
        if (!e.where().file.empty()) throw;
        throw InputError(SourceLocation(c.file.path.string(), 0, 0, e.where().field), e.what());
    } catch (const ConvergenceError& e) {
        state->positioning.reset();
        state->positioning_failure = e;
    }
    return Case(std::move(state));
}

Case Case::from_text(std::string_view text, const std::filesystem::path& path) {
    return from_parts(io::load_case_parts(io::read_case_text(text, path)));
}

Case Case::with_environment(std::string_view line) const {
    auto state = std::make_shared<State>(*state_);
    io::CaseFile& file = state->parts.file;
    file.environment = std::string(line);
    // Messages name the line itself: read_case_environment counts columns after this one.
    file.environment_at = SourceLocation("environment", 1, 0, "environment");
    state->parts.sea_state = io::read_case_environment(file);
    if (state->positioning)
        state->loads = mooring::SeaStateLoads(*state->positioning, state->parts.sea_state);
    return Case(std::move(state));
}

Case Case::with_sea_state(env::SeaState sea_state) const {
    env::validate(sea_state);
    auto state = std::make_shared<State>(*state_);
    state->parts.sea_state = std::move(sea_state);
    if (state->positioning)
        state->loads = mooring::SeaStateLoads(*state->positioning, state->parts.sea_state);
    return Case(std::move(state));
}

Case Case::with_mooring(mooring::MooringSystem mooring) const {
    io::LoadedCase parts = state_->parts;
    parts.mooring = std::move(mooring);
    return from_parts(std::move(parts));
}

mooring::LineSolveOptions line_solve_options(const io::CaseFile& file,
                                             const env::SeaState& sea_state) {
    mooring::LineSolveOptions lines;
    lines.fem.water_density = file.constants.water_density;
    lines.current = mooring::make_line_current(sea_state.current);
    return lines;
}

mooring::LineSolveOptions line_solve_options(const Case& c) {
    return line_solve_options(c.file(), c.sea_state());
}

const io::CaseFile& Case::file() const noexcept {
    return state_->parts.file;
}
const mooring::MooringSystem& Case::mooring() const noexcept {
    return state_->parts.mooring;
}
const vessel::Vessel* Case::vessel() const noexcept {
    return state_->parts.vessel ? &*state_->parts.vessel : nullptr;
}
DofModel Case::dof() const noexcept {
    return state_->parts.file.force_options.dof;
}
bool Case::has_positioning() const noexcept {
    return state_->positioning.has_value();
}
const mooring::PositioningSystem& Case::positioning() const {
    if (!state_->positioning) throw *state_->positioning_failure;
    return *state_->positioning;
}
const env::SeaState& Case::sea_state() const noexcept {
    return state_->parts.sea_state;
}
const mooring::SeaStateLoads& Case::loads() const {
    (void)positioning(); // the same failure when there is no positioning system
    return state_->loads;
}
mooring::SeaStateLoads Case::loads_for(env::SeaState sea_state) const {
    return {positioning(), std::move(sea_state)};
}
const std::vector<io::Diagnostic>& Case::warnings() const noexcept {
    return state_->parts.warnings;
}

} // namespace hawser::analysis
