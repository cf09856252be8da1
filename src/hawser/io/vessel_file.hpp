#pragma once
// A vessel file of any of the formats hawser reads, chosen by its extension (case-insensitive):
// `.mos` MOSSI (io/mossi.hpp), `.out` the main output of a WAMIT run whose other files lie beside
// it (io/wamit.hpp), `.sif` a SESAM interface file (io/sesam.hpp; the binary `.sin` and `.siu`
// go to the SESAM reader too, which refuses them with its own message). docs/user/vessel-files.md
// describes the dispatch and what each reader takes from its files.

#include <array>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "hawser/core/constants.hpp"
#include "hawser/io/case_file.hpp"
#include "hawser/io/mossi.hpp"
#include "hawser/io/sesam.hpp"
#include "hawser/io/tokenizer.hpp"
#include "hawser/io/wamit.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::io {

/// The formats of vessel files.
enum class VesselFormat {
    mossi, ///< MOSSI vessel description file
    wamit, ///< WAMIT result set, named by its `.out`
    sesam, ///< SESAM interface file
};

/// One extension that names a format.
struct VesselExtension {
    std::string_view extension; ///< lower case, with the dot
    VesselFormat format;
};

/// The extensions read_vessel_file recognises, in the order its messages list them. `.sin` and
/// `.siu` are the binary SESAM forms, recognised so that the SESAM reader can refuse them.
inline constexpr std::array<VesselExtension, 5> vessel_extensions{{
    {".mos", VesselFormat::mossi},
    {".out", VesselFormat::wamit},
    {".sif", VesselFormat::sesam},
    {".sin", VesselFormat::sesam},
    {".siu", VesselFormat::sesam},
}};

/// The format named by the extension of `path` (case-insensitive); nullopt for any other.
[[nodiscard]] std::optional<VesselFormat> vessel_format(const std::filesystem::path& path);

/// "MOSSI", "WAMIT" or "SESAM".
[[nodiscard]] std::string_view format_name(VesselFormat format);

/// How a vessel file is read. The two constants are given once, here, for whichever reader the
/// extension chooses: read_vessel_file overwrites `mossi.gravity` with `gravity` and
/// `wamit.density` with `water_density`. The other fields of each reader's options apply only when
/// that reader is chosen.
struct VesselFileOptions {
    /// Acceleration of gravity [m/s^2]: the wave number that de-normalises MOSSI rotational RAOs.
    /// WAMIT and SESAM files carry their own g (WAMIT's `.out`, SESAM's WGLOBDEF).
    double gravity = constants::standard_gravity;
    /// Water density [kg/m^3] that makes WAMIT's non-dimensional coefficients dimensional;
    /// nullopt: the density the `.out` prints (else the `.frc`'s, else sea water). A MOSSI file
    /// is in SI and a SESAM file's density is part of its units, so neither uses it.
    std::optional<double> water_density;
    MossiOptions mossi;
    WamitOptions wamit;
    SesamOptions sesam;
};

/// The options for the vessel file of a case: its constants, and the 6-DOF MOSSI rules when the
/// case chooses the 6-DOF model (MossiOptions::dof).
[[nodiscard]] VesselFileOptions vessel_file_options(const CaseFile& case_file);

/// Reads the vessel file `path` with the reader its extension names (vessel_format). Throws
/// InputError naming the file and the accepted extensions when the extension is none of them;
/// otherwise whatever the chosen reader throws. The reader's warnings are appended to `warnings`
/// (when given) as it reports them.
[[nodiscard]] vessel::Vessel read_vessel_file(const std::filesystem::path& path,
                                              const VesselFileOptions& options = {},
                                              std::vector<Diagnostic>* warnings = nullptr);

} // namespace hawser::io
