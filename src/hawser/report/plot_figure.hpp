#pragma once
// The figures of hawser's plots (manual 3.1.3, 3.4.4 items 4 and 5, 3.6.1, 3.6.2, 3.7.1, 3.7.10):
// a pure data layer. Each builder takes analysis results (SI) and returns a PlotFigure whose
// numbers are in the units its axes name (m, kN, kN m, s, deg, rad/s), ready for a renderer
// (report/plot_render.hpp) or for figure_json. No builder draws, prints or computes physics
// beyond placing a solved line's profile in space.
//
// A caller (the command line, the menu program) builds a figure, may set its identification
// lines, and renders it:
//
//     auto figure = report::layout_figure(c.positioning(), c.mooring().curves);
//     figure.identification = {"Semisubmersible at 400 m", "case.toml"};
//     report::render(figure, "layout.svg");

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/env/spectrum_summary.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/system.hpp"

namespace hawser::report {

/// How a series' points are joined.
enum class PlotLine { solid, dashed, dotted, none };
/// The mark drawn at each point of a series.
enum class PlotMarker { none, circle, cross, square, triangle };

/// The look of a series.
struct SeriesStyle {
    PlotLine line = PlotLine::solid;
    PlotMarker marker = PlotMarker::none;
    /// Index into the renderer's palette (0 black, 1..10 the series colours, 11 grey); -1 =
    /// the next series colour of its panel.
    int color = -1;
    double width = 1.0; ///< relative line width (1 = the renderer's normal width)
};

/// One curve (or set of points) of a panel.
struct PlotSeries {
    std::string name;      ///< legend entry; an empty name keeps the series out of the legend
    std::vector<double> x; ///< in the panel's x-axis unit
    std::vector<double> y; ///< in the panel's y-axis unit; same length as x
    SeriesStyle style;
};

/// An axis: what it shows and in which unit ("Offset", "m": drawn as "Offset (m)").
struct PlotAxis {
    std::string label;
    std::string unit;
};

/// One diagram of a figure.
struct PlotPanel {
    std::string title;
    PlotAxis x;
    PlotAxis y;
    std::vector<PlotSeries> series;
    /// The same length per unit on both axes (the plan of the mooring system, tracks).
    bool equal_scale = false;
};

/// A figure: a title, up to two identification lines (the run's, dialogue.md 7) and one or more
/// panels drawn side by side or in a grid.
struct PlotFigure {
    std::string title;
    std::vector<std::string> identification;
    std::vector<PlotPanel> panels;
};

/// The axis label as drawn: "label (unit)", or the label alone without a unit.
[[nodiscard]] std::string axis_text(const PlotAxis& axis);

/// The figure's data as JSON: {"title", "identification", "panels": [{"title", "x": {"label",
/// "unit"}, "y": {...}, "equal_scale", "series": [{"name", "x": [...], "y": [...], "line",
/// "marker"}]}]}, the numbers in the axes' units.
[[nodiscard]] nlohmann::json figure_json(const PlotFigure& figure);

// The mooring system (manual 3.4.4, DRAW HORIZONTAL/VERTICAL PROJECTION OF VESSEL) ---------------

struct LayoutOptions {
    bool include_curves = true; ///< the mooring file's curves (deck outline, pipelines)
    /// The vertical projection's plane: its horizontal axis points this way, global, from north
    /// clockwise [rad] (the manual's "Direction of projection plane", default 0).
    double vertical_direction = 0.0;
};

/// The horizontal projection (plan, east to the right, north up): every intact line as it hangs
/// from its anchor to its fairlead (a direct-table line straight, dashed; a finite-element
/// line, LINPTY 3, as the nodes of its static solution, out of its vertical plane under a
/// current; a catenary line as its catenary profile), the anchors, the
/// fairleads, the vessel origin and heading, and with options.include_curves the curves (local
/// ones placed at the vessel's pose). Lines at system.lines' placement (the initial pose).
[[nodiscard]] PlotFigure horizontal_projection_figure(const mooring::PositioningSystem& system,
                                                      const std::vector<mooring::Curve>& curves,
                                                      const LayoutOptions& options = {});

/// The vertical projection: every line projected onto the vertical plane of
/// options.vertical_direction (horizontal: position along that direction [m]; vertical: height
/// above still water [m]), the seabed at the anchors' depths, the anchors and fairleads, and the
/// curves as asked. Direct-table lines have no known anchor depth and are left out.
[[nodiscard]] PlotFigure vertical_projection_figure(const mooring::PositioningSystem& system,
                                                    const std::vector<mooring::Curve>& curves,
                                                    const LayoutOptions& options = {});

/// Both projections, plan first, as one figure of two panels.
[[nodiscard]] PlotFigure layout_figure(const mooring::PositioningSystem& system,
                                       const std::vector<mooring::Curve>& curves,
                                       const LayoutOptions& options = {});

// Lines (manual 3.6.1, 3.6.2) ---------------------------------------------------------------------

/// Every intact line's profile in its own vertical plane: horizontal distance from the anchor
/// [m] against height above still water [m], and the seabed under each distinct (anchor depth,
/// slope). A finite-element line (LINPTY 3) is its static solution's nodes, anchor first: each
/// node's distance along the line's vertical plane (LineState::plane) against its height; a
/// catenary line its catenary profile. `only` > 0 keeps line `only` alone. Direct-table lines
/// have no profile and are left out.
[[nodiscard]] PlotFigure profiles_figure(const mooring::PositioningSystem& system, int only = 0);

/// Line `line`'s profile as solved on its own (analysis::line_data with `profile`, at a given
/// tension or distance): horizontal distance from the anchor [m] against height above still
/// water [m], anchor to fairlead.
[[nodiscard]] PlotFigure line_profile_figure(int line,
                                             const std::vector<line::ProfilePoint>& profile);

/// A line's characteristic: its horizontal force, vertical force and tension at the fairlead
/// [kN] against the horizontal distance to the anchor [m], per vertical level.
[[nodiscard]] PlotFigure characteristic_figure(const analysis::CharacteristicAnalysis& table);

// Mooring-system statics (manual 3.7.1, 3.7.10) ---------------------------------------------------

/// A restoring curve: the force of lines and thrusters, surge and sway in vessel axes and its
/// component along the offset [kN] (a yaw curve: the yaw moment [kN m]) against the offset [m]
/// (rotation [deg]), and every line's fairlead tension [kN]. Points where an intact line did not
/// solve are left out.
[[nodiscard]] PlotFigure restoring_figure(const analysis::RestoringAnalysis& restoring);

/// The transient after lines break: the followed point's track in the north-east plane [m], the
/// fairlead tensions of the lines that stay intact [kN] and the point's north, east offsets from
/// its start [m] against time [s].
[[nodiscard]] PlotFigure transient_figure(const mooring::TransientResult& transient);

/// transient_figure's track panel alone: the followed point in the north-east plane [m].
[[nodiscard]] PlotFigure transient_track_figure(const mooring::TransientResult& transient);

/// transient_figure's offsets panel alone: the point's north, east offsets [m] against time [s].
[[nodiscard]] PlotFigure transient_offsets_figure(const mooring::TransientResult& transient);

/// transient_figure's tension panel with line `line`'s fairlead tension [kN] alone (no series
/// when the line is broken or not in the run).
[[nodiscard]] PlotFigure transient_tension_figure(const mooring::TransientResult& transient,
                                                  int line);

// Spectra
// ------------------------------------------------------------------------------------------

/// The wave spectra of a sea state (wind sea, swell) [m^2 s/rad] against angular frequency
/// [rad/s]; with `motion` (may be null) also the vessel's WF motion spectra (translations
/// [m^2 s/rad], rotations [deg^2 s/rad]) and LF spectra (wave drift plus wind, the LF model's
/// translations and yaw).
[[nodiscard]] PlotFigure spectrum_figure(const env::SpectrumSummary& sea,
                                         const analysis::MotionSpectra* motion);

} // namespace hawser::report
