#pragma once
// The MOSSI vessel description file (formats.md section 3, manual Appendix B, extended
// version-6 format): reader and writer. The file speaks SI with angles and phases in degrees,
// "coming from" directions for waves and wind, and rotational motion transfer functions per unit
// wave slope; the model (vessel/vessel.hpp) holds going-to directions in radians and rotational
// RAOs per metre of wave amplitude. The column table as hawser reads it is docs/user/mossi-file.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/core/dof.hpp"
#include "hawser/io/tokenizer.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::io {

/// How a MOSSI file is read: what the caller needs from it (SYSTEM READ item) and the constants
/// of the conversions.
struct MossiOptions {
    /// The file must hold structural mass data (11101..): SYSTEM READ items MASS and ALL DATA
    /// (MO-11, A-07). Without it a file without mass data is read.
    bool require_mass = false;
    /// The model: in 6-DOF mass and added mass given must be 6x6, the hydrostatic
    /// stiffness (12101..12103) is required together with the mass (require_mass), and
    /// coefficient blocks given in 3-DOF form are accepted with a warning (components 3-5 zero).
    DofModel dof;
    /// Acceleration of gravity for the wave number that de-normalises the rotational RAOs
    /// [m/s^2]. The writer must use the same value for the RAOs to read back unchanged.
    double gravity = constants::standard_gravity;
};

/// Reads a MOSSI file with full syntax checking. Throws InputError naming file, line, column,
/// record and field at the first error (identifier out of sequence, wrong number of values, a
/// bad number, a rule of formats.md 3 broken, the pre-version-6 format); nothing of a file with
/// an error is returned. Warnings (text after column 80, ignored items, identifiers hawser does
/// not use, 3-DOF blocks for the 6-DOF model) are appended to `warnings` when given. Data absent
/// from the file are absent (empty optional or table) in the result. Throws InputError at
/// "MossiOptions::gravity" for a gravity that is not positive and finite.
[[nodiscard]] vessel::Vessel read_mossi_file(const std::filesystem::path& path,
                                             std::vector<Diagnostic>* warnings = nullptr,
                                             const MossiOptions& options = {});

/// As read_mossi_file, from text in memory; `file_name` is used in messages and as the vessel's
/// name.
[[nodiscard]] vessel::Vessel read_mossi_text(std::string_view text,
                                             std::string file_name,
                                             std::vector<Diagnostic>* warnings = nullptr,
                                             const MossiOptions& options = {});

/// How a MOSSI file is written.
struct MossiWriteOptions {
    /// Gravity for the wave number that normalises the rotational RAOs [m/s^2]; the value the
    /// data were read with.
    double gravity = constants::standard_gravity;
};

/// Writes the model as an extended-format MOSSI file (formats.md 3.8): the description texts on
/// their text lines, 6-DOF forms where the model holds 6-DOF data (3-DOF forms otherwise),
/// directions back in the file conventions and increasing, rotational RAOs per unit wave slope
/// with the stored water depth, numbers that read back to the same doubles, lines of at most 80
/// columns. Reading the text back gives the same model. Warnings (numbers shortened to fit 80
/// columns or not exactly representable, data mirrored to the full circle because their
/// directions cannot carry their symmetry, texts cut) go to `warnings`. Throws InputError for a
/// model that cannot be written: at the member ("MossiWriteOptions::gravity",
/// "MotionTransferFunctions::frequencies", ...) for an inconsistent table, a count above 99 or a
/// bad option, and at the line of the output (file "<output>", or the path) with the field of
/// the record for a number that is not finite.
[[nodiscard]] std::string write_mossi_file(const vessel::Vessel& vessel,
                                           const MossiWriteOptions& options = {},
                                           std::vector<Diagnostic>* warnings = nullptr);

/// As above, into `path`. Throws InputError when the file cannot be written.
void write_mossi_file(const vessel::Vessel& vessel,
                      const std::filesystem::path& path,
                      const MossiWriteOptions& options = {},
                      std::vector<Diagnostic>* warnings = nullptr);

} // namespace hawser::io
