#pragma once
// The tables and the JSON of the distance calculations (analysis/distances.hpp; manual 3.4.4
// item 9, docs/user/distances.md): the vessel's position, the least-distance matrix of the
// lines, each pair's closest points, the lines against the curves, and one pair's block of
// DISTANCE CALCULATIONS.

#include <string>

#include <nlohmann/json.hpp>

#include "hawser/analysis/distances.hpp"

namespace hawser::report {

/// The position block, the lines' least-distance matrix (blocks of ten columns, "-" on the
/// diagonal, blank for a line without a shape), the closest points of every pair of lines,
/// the curves and the table of each line against each curve; a line without a shape is listed
/// with the reason. Distances, coordinates (north, east, depth) and arc lengths in m.
[[nodiscard]] std::string distances_report(const analysis::DistanceAnalysis& a);

/// One pair's block (DISTANCE CALCULATIONS, dialogue.md 5.6 item 9): the two objects, "Minimum
/// <kind> distance ... : <d> m" and the two closest points; "not found" for a vertical distance
/// of objects that do not cross in plan.
[[nodiscard]] std::string distance_pair_block(const analysis::DistanceAnalysis& a,
                                              const analysis::DistancePair& pair);

/// The analysis as JSON, SI (m, rad): the pose, every line's and curve's nodes, every pair.
[[nodiscard]] nlohmann::json distances_json(const analysis::DistanceAnalysis& a);

/// The note on a line geometry file of `curves` curves: "" up to the 10 CURVE DATA groups
/// MIMOSA reads, else that only hawser reads the file whole (decisions D-215).
[[nodiscard]] std::string geometry_file_note(std::size_t curves);

} // namespace hawser::report
