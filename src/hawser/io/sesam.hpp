#pragma once
// SESAM interface files (formats.md section 7, manual Appendix E): the results of a WADAM run read
// into the vessel model. Only the formatted form (.SIF) is read; the binary forms (.SIN, .SIU) are
// recognised and refused. The file speaks WADAM's conventions (z up, y to port, headings
// are propagation directions from x towards y) and its own consistent units, found from g and rho
// of the WGLOBDEF record; the model is SI with hawser's axes and going-to directions. The records
// read, the conversions and what is uncertain about them are in docs/user/sesam.md.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/io/tokenizer.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::io {

/// Limits and tolerances of the SESAM reader.
namespace sesam_limits {
inline constexpr std::size_t name_width = 8;         ///< columns 1-8 hold the record name
inline constexpr std::size_t field_width = 16;       ///< each number field is 16 columns wide
inline constexpr std::size_t fields_per_line = 4;    ///< number fields per line, columns 9-72
inline constexpr double gravity_tolerance = 0.02;    ///< relative, g * length unit vs standard g
inline constexpr double density_tolerance = 0.05;    ///< relative, rho in SI vs sea water
inline constexpr int max_decimal_mass_exponent = 12; ///< largest |n| of an inferred 10^n kg unit
inline constexpr double direction_tolerance = 1e-4;  ///< headings closer than this are equal [rad]
/// Appendix E1.1.2: the smallest frequency should have a period of at least this [s].
inline constexpr double recommended_added_mass_period = 35.0;
inline constexpr double max_integer = 1e9; ///< largest magnitude of an integer field
} // namespace sesam_limits

/// The three forms of a SESAM interface file, told apart by the extension (formats.md 7.1).
enum class SesamForm {
    formatted,     ///< .SIF, read
    direct_access, ///< .SIN, binary: refused
    sequential,    ///< .SIU, binary (unformatted sequential): refused
};

/// The SESAM form named by the extension of `path` (case-insensitive); nullopt for any other
/// extension (then the file is not a SESAM file, e.g. a MOSSI file).
[[nodiscard]] std::optional<SesamForm> sesam_form(const std::filesystem::path& path);

/// Which mean wave-drift record is read (docs/user/sesam.md, "Wave drift").
enum class SesamDriftSource {
    automatic,     ///< W2HDRIFT when the file has it, else W2MDRIFT
    horizontal,    ///< W2HDRIFT: surge, sway and yaw, the components Appendix E1.1.4 names
    six_component, ///< W2MDRIFT: all six components
};

/// What the reader does when g and rho of WGLOBDEF match no unit of the manual's table
/// (formats.md 7.4).
enum class SesamUnknownUnits {
    /// When g gives the length unit and rho is sea water in a mass unit 10^n kg, use that mass
    /// unit and convert (with a warning); otherwise no conversion (with a warning).
    infer_decimal_mass,
    assume_si, ///< no conversion, data taken as SI (with a warning): what MIMOSA does
    refuse,    ///< throw InputError
};

/// Choices of the SESAM reader.
struct SesamOptions {
    int body = 1; ///< external body number (WBODCON) whose data are read
    /// Symmetry of the motion transfer functions (Appendix E1.1.3); nullopt = inferred from the
    /// headings on the file. A forced option must match the headings, else InputError.
    std::optional<vessel::Symmetry> symmetry;
    SesamDriftSource drift = SesamDriftSource::automatic;
    SesamUnknownUnits unknown_units = SesamUnknownUnits::infer_decimal_mass;
};

/// Length and mass units of a SESAM file, found from its g and rho (formats.md 7.4).
struct SesamUnits {
    double length = 1.0;     ///< SI value of one length unit of the file [m]
    double mass = 1.0;       ///< SI value of one mass unit of the file [kg]
    std::string length_name; ///< "m", "cm", "mm", "ft", "in"; empty when g matches none
    std::string mass_name;   ///< "kg", "tonne", "long ton", "lb", "kips", "slug", "1e+06 kg"; empty
                             ///< when rho matches none (or the length is unknown)
    bool decimal_mass = false; ///< the mass unit is an inferred 10^n kg, not one of the table

    /// Both units were found (from the table or, for the mass, as 10^n kg).
    [[nodiscard]] bool recognised() const { return !length_name.empty() && !mass_name.empty(); }
};

/// The units for which `gravity` is standard gravity within 2 % (length) and `density` is sea
/// water within 5 % (mass). Tonne and long ton both fit a density: ft and in take the long ton,
/// m, cm and mm the tonne (manual E1.3). When no mass unit of the table fits, a mass unit 10^n kg
/// that fits is returned with `decimal_mass` set; the reader decides whether to use it.
[[nodiscard]] SesamUnits detect_sesam_units(double gravity, double density);

/// Reads a SESAM interface file (formats.md section 7). The extension decides the form: .SIF is
/// read, .SIN and .SIU are refused with "binary SESAM files not supported, convert to SIF", any
/// other extension is refused. Fills mass, added mass (at the smallest frequency), motion transfer
/// functions, mean drift coefficients and their water depth; throws InputError naming file,
/// line, column, record and field at the first error. Warnings (units not in the table, a short
/// longest period, records that are recognised but not read, ...) go to `warnings` when given.
[[nodiscard]] vessel::Vessel read_sesam_file(const std::filesystem::path& path,
                                             const SesamOptions& options = {},
                                             std::vector<Diagnostic>* warnings = nullptr);

/// As read_sesam_file, from the text of a formatted SIF file in memory; `file_name` is used in
/// messages and for the vessel's name only.
[[nodiscard]] vessel::Vessel read_sesam_text(std::string_view text,
                                             std::string file_name,
                                             const SesamOptions& options = {},
                                             std::vector<Diagnostic>* warnings = nullptr);

} // namespace hawser::io
