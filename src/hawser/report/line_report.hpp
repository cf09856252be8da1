#pragma once
// Result tables of single-line computations (dialogue.md §8.1 COMPUTATION OF LINE DATA, §8.10
// line characteristic table) and their CSV and JSON forms. The structs are SI; the text is in
// kN, m and degrees, the CSV in the units its header names, the JSON in SI. Nothing is printed
// here.
//
// Writers of each result: the lines of `hawser line`: lines_report (text), lines_json; a
// computed characteristic and a direct one: characteristic_table (text), characteristic_csv,
// characteristic_json; a line profile: line_profile_csv.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::report {

/// One line solved by `hawser line`.
struct SolvedLine {
    int number = 0; ///< ILINE
    line::LineSolution solution;
    bool table = false; ///< a direct characteristic (LINPTY 1), else solved by CAT
};

/// The block " * COMPUTATION OF LINE DATA (<method> - analysis) *" of dialogue.md §8.1: tensions
/// in kN, lengths in m, the top angle from vertical in degrees (F8.2, colon in column 48), then
/// one "Tension at connection between segments i and i+1" line per segment joint, anchor side
/// first. A slack line gets a closing line that quotes the solver's message; a solution that did
/// not converge prints a failure line with the message instead of the values.
[[nodiscard]] std::string line_data_block(int line_number,
                                          const line::LineSolution& solution,
                                          std::string_view method = "CAT");

/// line_data_block of every line ("table" or "CAT"), each followed by a blank line.
[[nodiscard]] std::string lines_report(const std::vector<SolvedLine>& lines);

/// {"lines": [line_solution_json of every line]}.
[[nodiscard]] nlohmann::json lines_json(const std::vector<SolvedLine>& lines);

/// One line's solution: `line`, the fairlead and anchor tensions and components, the distances,
/// lengths and projections, `top_angle_from_vertical`, `joint_tensions` (anchor side first),
/// `regime`, `stiffness` ([[dH/dx, dH/dz], [dV/dx, dV/dz]] in N/m), `iterations`, `residual` (m)
/// and `method`. All values SI.
[[nodiscard]] nlohmann::json line_solution_json(int line, const line::LineSolution& solution);

/// The table " * LINE CHARACTERISTIC NO.  n *" of dialogue.md §8.10, one table per vertical level,
/// each preceded by the level's fairlead and anchor depths (and its number when there are two
/// levels), after a line naming the model that made it (characteristic_model_text). A failed
/// computation prints the levels and rows it finished, then a failure line.
[[nodiscard]] std::string characteristic_table(int characteristic_number,
                                               const line::ComputedCharacteristic& characteristic);

/// The same table for a directly given characteristic (LINPTY 1): the model line and the rows.
[[nodiscard]] std::string characteristic_table(int characteristic_number,
                                               const std::vector<line::CharacteristicPoint>& rows);

/// CSV with the header
/// `level,horizontal_distance_m,tension_kN,horizontal_kN,transverse_kN,vertical_kN,suspended_length_m,anchor_tension_kN,model`
/// and one row per point (level 1-based), numbers `%.9g`, the model's name
/// (line::characteristic_model_name: given_table, catenary, finite_element) in every row.
[[nodiscard]] std::string characteristic_csv(const line::ComputedCharacteristic& characteristic);

/// The same for a direct table; every row is level 1.
[[nodiscard]] std::string characteristic_csv(const std::vector<line::CharacteristicPoint>& rows);

/// A computed characteristic: `characteristic` (its number), `model`
/// (line::characteristic_model_name), `converged` (false: the rows solved before a failure,
/// and `failure`, the message), `least_tension` and `levels`, each
/// with `fairlead_depth`, `anchor_depth` and `rows` of the seven CharacteristicPoint quantities
/// (`horizontal_distance`, `tension`, `horizontal`, `transverse`, `vertical`, `suspended_length`,
/// `anchor_tension`). All values SI.
[[nodiscard]] nlohmann::json
characteristic_json(int number, const line::ComputedCharacteristic& characteristic);

/// The same for a direct table: one level, at `fairlead_depth` for both depths, least tension 0,
/// model "given_table".
[[nodiscard]] nlohmann::json characteristic_json(int number,
                                                 const std::vector<line::CharacteristicPoint>& rows,
                                                 double fairlead_depth);

/// CSV `arc_length_m,x_m,depth_m,tension_kN,segment`, one row per profile node, numbers `%.9g`.
[[nodiscard]] std::string line_profile_csv(const std::vector<line::ProfilePoint>& profile);

} // namespace hawser::report
