#pragma once
// The mooring system file ("MIMOSA file", formats.md section 2, manual Appendix A): reader and
// writer. The file speaks kN, kN/m, kN/m^2, tonnes and degrees; the model is SI. The column
// table of the format as hawser reads it is docs/user/mooring-file.md.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/io/tokenizer.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::io {

/// Limits of the mooring system file (formats.md 2.10).
namespace mooring_limits {
inline constexpr int max_lines = 100;                  ///< MLIN, largest line number (A-01)
inline constexpr int min_table_points = 3;             ///< NPOCHA
inline constexpr int max_table_points = 40;            ///< NPOCHA
inline constexpr int default_table_points = 40;        ///< NPOCHA when omitted
inline constexpr int max_vertical_levels = 2;          ///< NVL
inline constexpr int max_segments_in_system = 200;     ///< sum of NSEG over all characteristics
inline constexpr int max_elements_per_segment = 10000; ///< NEL (hawser's guard, not MIMOSA's)
inline constexpr int max_stress_strain_points = 10;    ///< NEA
inline constexpr int max_buoys = 20;                   ///< BUOY DATA groups
inline constexpr int max_buoy_force_points = 6;        ///< NFZ
inline constexpr int max_thrusters = 50;               ///< NTHRUS
/// CURVE DATA groups: hawser's guard, one per line of the largest system (D-215) ...
inline constexpr int max_curves = 100;
/// ... where the manual's MIMOSA reads 10: a file with more is hawser's alone.
inline constexpr int mimosa_max_curves = 10;
inline constexpr int min_curve_nodes = 2;                ///< NNOD
inline constexpr int max_curve_nodes = 500;              ///< NNOD
inline constexpr double default_max_tension_kN = 6000.0; ///< TMAX when omitted [kN]
inline constexpr double max_seabed_slope_deg = 90.0;     ///< |ANBOT| must stay below this [deg]
} // namespace mooring_limits

/// The data group identifiers, in the order the writer emits them (FF-12, M-2).
inline constexpr std::array<std::string_view, 8> mooring_group_identifiers = {
    "VESSEL POSITION",
    "LINE DATA",
    "LINE CHARACTERISTICS DATA",
    "BUOY DATA",
    "CURVE DATA",
    "THRUSTER DATA",
    "AUTOMATIC THRUSTER ASSISTANCE DATA",
    "END",
};

/// The field names of each record, as formats.md section 2 gives them (used in messages and in
/// the writer's comment lines).
namespace mooring_fields {
template <std::size_t N> using Names = std::array<std::string_view, N>;
inline constexpr Names<4> vessel_position = {"XG1VES", "XG2VES", "XG3VES", "XG6VES"}; // VP-2
inline constexpr Names<5> line = {"ILINE", "LICHAR", "INILIN", "IWIRUN", "INTACT"};   // LD-1
inline constexpr Names<3> fairlead = {"TPX1", "TPX2", "BRKSTR"};                      // LD-2
inline constexpr Names<3> by_tension = {"ALFA", "TENS", "XWINCH"};                    // LD-3, 1
inline constexpr Names<3> by_distance = {"ALFA", "XHOR", "XWINCH"};                   // LD-3, 2
inline constexpr Names<3> by_anchor = {"X1GANC", "X2GANC", "XWINCH"};                 // LD-3, 3
inline constexpr Names<1> characteristic = {"LICHAR"};                                // LC-1
inline constexpr Names<3> characteristic_type = {"LINPTY", "NPOCHA", "NVL"};          // LC-2
inline constexpr Names<7> table = {"XLLC", "TENSLC", "TXLC", "TYLC", "TZLC", "SUSPLC", "TENALC"};
inline constexpr Names<5> table_five = {"XLLC", "TENSLC", "HTENLC", "SUSPLC", "TENALC"};
inline constexpr Names<3> make_up = {"NSEG", "IBOTCO", "ICURLI"};               // LC-4
inline constexpr Names<5> seabed = {"ANBOT", "TPX3", "X3GANC", "TMAX", "FRIC"}; // LC-5
inline constexpr Names<8> segment_a = {
    "ISEG", "IELTYP", "NEL", "IBUOY", "SLENG", "NEA", "BRKSTR", "ISTRAIN"}; // LC-6
inline constexpr Names<8> segment_b = {
    "ISEG", "DIA", "EMOD", "EMFACT", "UWIW", "WATFAC", "CDN", "CDL"};        // LC-7
inline constexpr Names<2> stress_strain = {"STRESS", "STRAIN"};              // LC-8
inline constexpr Names<3> buoy = {"IBUOY", "NFZ", "IBDTYP"};                 // BD-1
inline constexpr Names<2> buoy_force = {"ZBUOY", "FBUOY"};                   // BD-2
inline constexpr Names<5> buoy_drag = {"CDH", "CDV", "BMASS", "CMH", "CMV"}; // BD-3
inline constexpr Names<1> thruster_count = {"NTHRUS"};                       // TD-2
inline constexpr Names<8> thruster = {
    "ITHRUS", "TTPX1", "TTPX2", "TFORCE", "TDIR", "ITHRTY", "FTMAX", "ITHRDP"}; // TD-3
// AT-2..4, one row per record.
inline constexpr std::array<Names<3>, 3> stiffness = {{
    {"ATASTIF(1,1)", "ATASTIF(1,2)", "ATASTIF(1,3)"},
    {"ATASTIF(2,1)", "ATASTIF(2,2)", "ATASTIF(2,3)"},
    {"ATASTIF(3,1)", "ATASTIF(3,2)", "ATASTIF(3,3)"},
}};
// AT-5..7, one row per record.
inline constexpr std::array<Names<3>, 3> damping = {{
    {"ATADAMP(1,1)", "ATADAMP(1,2)", "ATADAMP(1,3)"},
    {"ATADAMP(2,1)", "ATADAMP(2,2)", "ATADAMP(2,3)"},
    {"ATADAMP(3,1)", "ATADAMP(3,2)", "ATADAMP(3,3)"},
}};
inline constexpr Names<3> target = {"TARGX1", "TARGX2", "TARGX6"};         // AT-8
inline constexpr Names<2> reference_point = {"VREFX1", "VREFX2"};          // AT-9
inline constexpr Names<3> constant_force = {"ATACF1", "ATACF2", "ATACF6"}; // AT-10
inline constexpr Names<3> mask = {"MASK1", "MASK2", "MASK6"};              // AT-11
inline constexpr Names<1> heading_priority = {"IHPRTY"};                   // AT-12
inline constexpr Names<2> curve = {"NNOD", "CHCOOR"};                      // CD-2
inline constexpr Names<4> node = {"INOD", "CURVX1", "CURVX2", "CURVX3"};   // CD-3
} // namespace mooring_fields

/// TZLC of a row of the older 5-column direct table: sqrt(max(0, TENSLC^2 - HTENLC^2)) [N]
/// (formats.md 2.4). The writer uses it to decide whether a table can go back to 5 columns.
[[nodiscard]] double five_column_vertical_tension(double tension, double horizontal);

/// Reads a mooring system file with full syntax checking (formats.md M-5). Throws InputError
/// naming file, line, column, record and field at the first error; warnings (text after column
/// 80, a missing END, defaulted AT-11/AT-12, ...) are appended to `warnings` when it is given.
/// Groups absent from the file are absent (empty optional or vector) in the result.
[[nodiscard]] mooring::MooringSystem read_mooring_file(const std::filesystem::path& path,
                                                       std::vector<Diagnostic>* warnings = nullptr);

/// As read_mooring_file, from text in memory; `file_name` is used in messages only.
[[nodiscard]] mooring::MooringSystem read_mooring_text(std::string_view text,
                                                       std::string file_name,
                                                       std::vector<Diagnostic>* warnings = nullptr);

/// Which groups the writer emits (dialogue items MOORING SYSTEM TO FILE and THRUSTER DATA TO
/// FILE, formats.md 2.11). Groups absent from the model are never written.
struct MooringWriteOptions {
    bool mooring = true;   ///< VESSEL POSITION, LINE DATA, LINE CHARACTERISTICS DATA, BUOY DATA,
                           ///< CURVE DATA
    bool thrusters = true; ///< THRUSTER DATA, AUTOMATIC THRUSTER ASSISTANCE DATA
};

/// Writes the model as a mooring system file: full identifiers, a comment naming the fields
/// before each record type, every optional item explicit (except those the model remembers as
/// absent: LD-2 BRKSTR, ISTRAIN, AT-11/AT-12), direct tables in 7 columns (5 when they were read
/// in 5 and still match), block-form segments, END. Reading the text back gives the same model.
/// Warnings (a description that had to change, a record shortened to fit 80 columns) go to
/// `warnings`. Throws InputError for a number of the model that is not finite, located at the
/// line of the output it would go to (file "<output>") and the field the comment before it names.
[[nodiscard]] std::string write_mooring_file(const mooring::MooringSystem& system,
                                             const MooringWriteOptions& options = {},
                                             std::vector<Diagnostic>* warnings = nullptr);

/// As above, into `path`. Throws InputError when the file cannot be written.
void write_mooring_file(const mooring::MooringSystem& system,
                        const std::filesystem::path& path,
                        const MooringWriteOptions& options = {},
                        std::vector<Diagnostic>* warnings = nullptr);

} // namespace hawser::io
