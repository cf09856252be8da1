#pragma once
// `convert`: a vessel read from any format hawser reads, with the data blocks of other vessel
// files merged in, ready to be written as a MOSSI file (docs/user/vessel-files.md).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/io/tokenizer.hpp"
#include "hawser/io/vessel_merge.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::analysis {

struct ConvertRequest {
    std::filesystem::path vessel;              ///< MOSSI, WAMIT .out or SESAM .SIF
    std::vector<std::filesystem::path> merges; ///< files whose blocks are added, in order
    bool replace = false; ///< a block both hold is taken from the merge file (else InputError)
    double gravity = constants::standard_gravity; ///< [m/s^2]
    std::optional<double> water_density;          ///< [kg/m^3]; WAMIT's own when absent
};

struct ConvertAnalysis {
    vessel::Vessel vessel;
    std::map<io::VesselBlock, std::filesystem::path> source_of; ///< the file of each block
    std::vector<io::Diagnostic> warnings;                       ///< of every reader, in order
};

/// Reads and merges. InputError (located) for a file that cannot be read or a block two files
/// hold without `replace`.
[[nodiscard]] ConvertAnalysis convert_vessel(const ConvertRequest& request);

} // namespace hawser::analysis
