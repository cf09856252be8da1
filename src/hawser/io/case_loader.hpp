#pragma once
// Everything a case references, read: the mooring system, the vessel (when the case names one)
// and the sea state. For commands that need the whole case; `hawser check` reads the parts one
// by one so that it can report every problem.

#include <filesystem>
#include <optional>
#include <vector>

#include "hawser/env/sea_state.hpp"
#include "hawser/io/case_file.hpp"
#include "hawser/io/tokenizer.hpp"
#include "hawser/mooring/system.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::io {

struct LoadedCase {
    CaseFile file;
    mooring::MooringSystem mooring;
    std::optional<vessel::Vessel> vessel;
    env::SeaState sea_state;
    std::vector<Diagnostic> warnings; ///< of every reader, in reading order
};

/// Reads the case file and everything it names. Throws the first InputError met.
[[nodiscard]] LoadedCase load_case(const std::filesystem::path& path);
/// The same for a case file already read (from text by read_case_text).
[[nodiscard]] LoadedCase load_case_parts(CaseFile file);

} // namespace hawser::io
