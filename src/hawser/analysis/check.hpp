#pragma once
// `check`: a case file and everything it references read part by part, so that every problem is
// found (not only the first), with what was read.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hawser/env/spectrum_summary.hpp"
#include "hawser/io/case_file.hpp"

namespace hawser::analysis {

struct MooringFacts {
    std::size_t lines = 0;
    std::size_t characteristics = 0;
    std::size_t buoys = 0;
    std::size_t thrusters = 0;
    std::size_t lines_initialised = 0; ///< lines that solve at their initial position
};

struct VesselFacts {
    std::filesystem::path file;
    std::optional<double> mass;      ///< M11 [kg]
    std::vector<std::string> blocks; ///< "added mass", "RAOs 40 frequencies x 13 directions", ...
};

struct EnvironmentFacts {
    std::string line; ///< the case's environment line as written
    env::SpectrumSummary summary;
    double current_speed = 0.0; ///< [m/s]
};

struct CaseCheck {
    io::CaseFile file;
    std::optional<MooringFacts> mooring;         ///< none when the mooring file cannot be read
    std::optional<VesselFacts> vessel;           ///< none without a vessel or when it fails
    std::optional<EnvironmentFacts> environment; ///< none without an environment or when it fails
    std::vector<std::string> problems;           ///< every error found, located
    std::vector<std::string> warnings;           ///< of every reader, located
    [[nodiscard]] bool ok() const noexcept { return problems.empty(); }
};

/// Reads the case file (InputError when it cannot be read at all: nothing else can be checked)
/// and then each part on its own, collecting every problem.
[[nodiscard]] CaseCheck check_case(const std::filesystem::path& path);

} // namespace hawser::analysis
