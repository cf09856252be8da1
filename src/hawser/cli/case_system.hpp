#pragma once
// What the mooring-statics commands share: the case read and its static system built, with lines
// broken on request, and the checks of the comma-separated vector options.

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/io/case_loader.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::cli {

struct LoadedSystem {
    io::LoadedCase c;
    mooring::PositioningSystem system;
    mooring::SeaStateLoads loads;
};

/// Reads `case_file` (its warnings to stderr), builds the static system, switches the ATA off on
/// request and breaks the lines `broken` (InputError naming a line that does not exist).
[[nodiscard]] LoadedSystem
load_system(const std::string& case_file, bool ata_off, const std::vector<int>& broken = {});

/// `values` of option `option` when their count is one of `counts`; InputError otherwise.
const std::vector<double>& expect_count(std::string_view option,
                                        const std::vector<double>& values,
                                        std::initializer_list<std::size_t> counts);

/// The reference point of the manual's 3.4.3.8 for a case: `option` (x, y, z in vessel axes)
/// when given, else the ATA's reference point (VREFX1, VREFX2, 0) when the mooring file has ATA
/// data, else none.
[[nodiscard]] std::optional<Vec3> reference_point(const LoadedSystem& l,
                                                  const std::vector<double>& option);

} // namespace hawser::cli
