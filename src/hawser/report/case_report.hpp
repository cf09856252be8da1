#pragma once
// Reports on a case and the files it names, which no analysis table holds: what `hawser check`
// found (one line per fact, warning and problem) and what `hawser convert` wrote. Nothing is
// printed here.
//
// Writers of `hawser check`: check_report (stdout), check_diagnostics (stderr), with the facts
// from the *_fact functions; of `hawser convert`: conversion_summary.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/env/sea_state.hpp"
#include "hawser/env/spectrum_summary.hpp"
#include "hawser/io/vessel_merge.hpp"
#include "hawser/mooring/system.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::report {

/// What `hawser check` found, one line of text each.
struct CheckFindings {
    std::vector<std::string> problems;
    std::vector<std::string> warnings;
    std::vector<std::string> facts;
};

/// "model: 3-DOF, g = 9.81 m/s^2, water density = 1025 kg/m^3".
[[nodiscard]] std::string model_fact(int dof, double gravity, double water_density);
/// "mooring system: 12 lines, 5 line characteristics, 2 buoy types, 4 thrusters".
[[nodiscard]] std::string mooring_fact(const mooring::MooringSystem& system);
/// "lines initialised: 11 of 12".
[[nodiscard]] std::string lines_fact(std::size_t initialised, std::size_t lines);
/// "vessel: <file>: mass 52000 t, added mass, ..." (the data blocks the vessel holds).
[[nodiscard]] std::string vessel_fact(std::string_view file, const vessel::Vessel& vessel);
/// "vessel: none (line and positioning-system statics only)".
[[nodiscard]] std::string no_vessel_fact();
/// "environment: <line> -> waves Hm0 10.01 m Tz 10.88 s; wind U10 ...; current ... m/s".
[[nodiscard]] std::string environment_fact(std::string_view environment,
                                           const env::SeaState& sea_state,
                                           const env::SpectrumSummary& summary);
/// "environment: none (calm sea)".
[[nodiscard]] std::string no_environment_fact();

/// For stdout: the facts, then "<file>: no problems found" or "<file>: N problem(s) found".
[[nodiscard]] std::string check_report(std::string_view file, const CheckFindings& findings);
/// For stderr: the warnings, then the problems.
[[nodiscard]] std::string check_diagnostics(const CheckFindings& findings);

/// "wrote <output>: a, b from f1; c from f2": each block of `vessel` with the file it was taken
/// from (`source_of`), files in the order of their first block.
[[nodiscard]] std::string
conversion_summary(std::string_view output,
                   const vessel::Vessel& vessel,
                   const std::map<io::VesselBlock, std::string>& source_of);

} // namespace hawser::report
