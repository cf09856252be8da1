#pragma once
// What the mooring-statics commands share: the case read and its static system built, with lines
// broken on request, and the reference point.

#include <optional>
#include <string>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/io/case_loader.hpp"
#include "hawser/mooring/static_equilibrium.hpp"

namespace hawser::cli {

struct LoadedSystem {
    io::LoadedCase c;
    mooring::StaticSystem system;
};

/// Reads `case_file` (its warnings to stderr), builds the static system, switches the ATA off on
/// request and breaks the lines `broken` (InputError naming a line that does not exist).
[[nodiscard]] LoadedSystem
load_system(const std::string& case_file, bool ata_off, const std::vector<int>& broken = {});

/// The reference point of the manual's 3.4.3.8 for a case: `given` (x, y, z in vessel axes)
/// when there is one, else the ATA's reference point (VREFX1, VREFX2, 0) when the mooring file
/// has ATA data, else none.
[[nodiscard]] std::optional<Vec3> reference_point(const LoadedSystem& l,
                                                  const std::optional<Vec3>& given);

} // namespace hawser::cli
