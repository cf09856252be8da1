#pragma once
// WAMIT result files (formats.md section 6): the main output `.out` and the numeric files that
// share its stem (`.1` added mass and damping, `.3` exciting force, `.4` motion RAOs, `.8` and `.9`
// mean drift, `.hst` hydrostatics, `.mmx` mass and external matrices, `.frc` force control file).
// WAMIT speaks non-dimensional numbers in its body axes (x forward, y port, z up) with headings
// as propagation directions counter-clockwise from +x; the model is SI in hawser's axes (x1
// forward, x2 starboard, x3 down) with going-to directions from x1 towards x2. What is read from
// which file, and every conversion, is in docs/user/wamit.md.

#include <filesystem>
#include <optional>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/io/tokenizer.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::io {

/// Where the motion transfer functions come from.
enum class WamitRaoSource {
    automatic, ///< the `.4` file when present, else computed as for `computed` when possible
    rao_file,  ///< the `.4` file; an error when it is absent
    computed,  ///< solved from `.1`, `.3` (or `.2`), the hydrostatics and the mass; an error when
               ///< one of them is missing
};

/// Where the mean wave-drift coefficients come from.
enum class WamitDriftSource {
    automatic, ///< `.8` (momentum conservation) when present, else `.9` (pressure integration)
    momentum,  ///< `.8`; an error when it is absent
    pressure,  ///< `.9`; an error when it is absent
};

/// Data that the WAMIT files may lack, and the choices among them. Matrices are about the vessel
/// origin, in hawser's axes and SI; when given they replace what the files say.
struct WamitOptions {
    /// Water density [kg/m^3]; default: the `.out`'s "Water density", else the `.frc`'s RHO, else
    /// constants::sea_water_density.
    std::optional<double> density;
    /// Structural mass [kg, kg·m, kg·m^2]; default: `.mmx`, else `.frc` (alternative form 2),
    /// else the freely floating body of the `.out` (alternative form 1: ρ∇, centre of gravity,
    /// radii of gyration).
    std::optional<Mat6> mass;
    /// External stiffness used in the RAO computation only (e.g. a mooring or the gravity term a
    /// `.hst` leaves out) [N/m, N, N·m/rad]; default: `.mmx`, else `.frc` form 2, else zero.
    std::optional<Mat6> external_stiffness;
    /// External linear damping used in the RAO computation only [N·s/m, N·s, N·m·s/rad];
    /// default: `.mmx`, else `.frc` form 2, else zero.
    std::optional<Mat6> external_damping;
    WamitRaoSource raos = WamitRaoSource::automatic;
    WamitDriftSource drift = WamitDriftSource::automatic;
};

/// Reads the WAMIT result set whose main output is `out_file` (the other files are found by
/// replacing its extension). Fills name, mass (when the files or `options` give it), added mass
/// (zero frequency, else the lowest frequency), hydrostatic stiffness (`.hst`, else the `.out`),
/// motion transfer functions and mean drift coefficients, with the symmetry inferred from the
/// headings. Throws InputError (file, line, column, what was expected) for a missing or malformed
/// `.out` and for any malformed file it reads; a missing optional file, and every fallback taken,
/// is reported in `warnings` (when given). Throws InputError at "WamitOptions::density" for a
/// non-positive `options.density`.
[[nodiscard]] vessel::Vessel read_wamit(const std::filesystem::path& out_file,
                                        const WamitOptions& options = {},
                                        std::vector<Diagnostic>* warnings = nullptr);

} // namespace hawser::io
