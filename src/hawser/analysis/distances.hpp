#pragma once
// Distances between the mooring lines and the curves of a case (manual 3.4.1.3, 3.4.4 items 8
// and 9; docs/user/distances.md): every intact line as it hangs and every curve at the vessel's
// position (the mooring file's, or the equilibrium in the case's sea state), the least distance
// between each pair of lines and between each line and each curve, and the lines as curves for
// STORE LINE GEOMETRY ON FILE.

#include <string>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"
#include "hawser/core/dof.hpp"
#include "hawser/core/vec.hpp"
#include "hawser/mooring/distances.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::analysis {

struct DistanceRequest {
    SystemVariant system;
    /// At the equilibrium in the case's sea state (else at the mooring file's position).
    bool at_equilibrium = false;
    mooring::DistanceKind kind = mooring::DistanceKind::absolute;
    /// The curves; null: the mooring file's CURVE DATA (Case::mooring().curves). Not owned.
    const std::vector<mooring::Curve>* curves = nullptr;
};

/// One line of the system at the pose.
struct LineGeometry {
    int number = 0;
    mooring::Polyline polyline; ///< anchor to fairlead; empty when the line has no shape
    std::string missing;        ///< why it has none ("broken", "direct characteristic table")
};

/// One curve at the pose.
struct CurveGeometry {
    int number = 0; ///< 1-based, in the order of the curves
    std::string description;
    bool global = true; ///< GLOBAL (else LOCAL: moved with the vessel)
    mooring::Polyline polyline;
};

/// A line (by its number) or a curve (by its 1-based place in the curves).
struct DistanceObject {
    bool curve = false;
    int number = 0;
};

/// The least distance of two objects.
struct DistancePair {
    DistanceObject first, second;
    mooring::PolylineClosest closest;
};

struct DistanceAnalysis : AnalysisStatus {
    DofModel dof;
    Vec6 pose = Vec6::Zero(); ///< where the vessel is (global, SI)
    bool at_equilibrium = false;
    mooring::DistanceKind kind = mooring::DistanceKind::absolute;
    std::vector<LineGeometry> lines;       ///< every line of the system, in file order
    std::vector<CurveGeometry> curves;     ///< every curve, in order
    std::vector<DistancePair> line_pairs;  ///< lines i < j with a shape, in file order
    std::vector<DistancePair> line_curves; ///< each line with a shape against each curve
};

/// The geometry and the least distances of `request.kind` at the vessel's position: the mooring
/// file's (the lines as placed there, in the case's current), or with request.at_equilibrium the
/// equilibrium in the case's sea state (its status and message when it fails, and no geometry).
/// Throws as Case::positioning.
[[nodiscard]] DistanceAnalysis distances(const Case& c, const DistanceRequest& request = {});

/// The polyline of `object` in `a`; null when there is no such line or curve, or the line has no
/// shape.
[[nodiscard]] const mooring::Polyline* find_geometry(const DistanceAnalysis& a,
                                                     const DistanceObject& object);

/// The least distance of `kind` between two objects of `a`; not found when either has no
/// polyline.
[[nodiscard]] DistancePair object_distance(const DistanceAnalysis& a,
                                           const DistanceObject& first,
                                           const DistanceObject& second,
                                           mooring::DistanceKind kind);

/// The lines `lines` (numbers; empty: every line with a shape) of `a` as GLOBAL curves of CURVE
/// DATA, anchor to fairlead, each described by its line number and the vessel's position (STORE
/// LINE GEOMETRY ON FILE, formats.md section 10). InputError (field "line numbers") for a line
/// that is not in the system or has no shape.
[[nodiscard]] std::vector<mooring::Curve> line_geometry_curves(const DistanceAnalysis& a,
                                                               const std::vector<int>& lines = {});

} // namespace hawser::analysis
