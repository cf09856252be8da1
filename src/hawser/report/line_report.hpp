#pragma once
// Result tables of single-line computations (dialogue.md §8.1 COMPUTATION OF LINE DATA, §8.10
// line characteristic table) and their CSV forms. The structs are SI; the text is in kN, m and
// degrees, the CSV in the units its header names. Nothing is printed here.

#include <string>
#include <string_view>
#include <vector>

#include "hawser/line/catenary.hpp"
#include "hawser/line/characteristic.hpp"
#include "hawser/line/line_type.hpp"

namespace hawser::report {

/// The block " * COMPUTATION OF LINE DATA (<method> - analysis) *" of dialogue.md §8.1: tensions
/// in kN, lengths in m, the top angle from vertical in degrees (F8.2, colon in column 48), then
/// one "Tension at connection between segments i and i+1" line per segment joint, anchor side
/// first. A slack line gets a closing line that quotes the solver's message; a solution that did
/// not converge prints a failure line with the message instead of the values.
[[nodiscard]] std::string line_data_block(int line_number,
                                          const line::LineSolution& solution,
                                          std::string_view method = "CAT");

/// The table " * LINE CHARACTERISTIC NO.  n *" of dialogue.md §8.10, one table per vertical level,
/// each preceded by the level's fairlead and anchor depths (and its number when there are two
/// levels). A failed computation prints the levels it finished, then a failure line.
[[nodiscard]] std::string characteristic_table(int characteristic_number,
                                               const line::ComputedCharacteristic& characteristic);

/// The same table for a directly given characteristic (LINPTY 1): the rows only.
[[nodiscard]] std::string characteristic_table(int characteristic_number,
                                               const std::vector<line::CharacteristicPoint>& rows);

/// CSV with the header
/// `level,horizontal_distance_m,tension_kN,horizontal_kN,transverse_kN,vertical_kN,suspended_length_m,anchor_tension_kN`
/// and one row per point (level 1-based), numbers `%.9g`.
[[nodiscard]] std::string characteristic_csv(const line::ComputedCharacteristic& characteristic);

/// The same for a direct table; every row is level 1.
[[nodiscard]] std::string characteristic_csv(const std::vector<line::CharacteristicPoint>& rows);

/// CSV `arc_length_m,x_m,depth_m,tension_kN,segment`, one row per profile node, numbers `%.9g`.
[[nodiscard]] std::string line_profile_csv(const std::vector<line::ProfilePoint>& profile);

} // namespace hawser::report
