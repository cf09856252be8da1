// Single lines: hawser.solve_line for a make-up and its ends outside any case, and
// hawser.line_data for the lines of a case (manual 3.6.2).

#include "hawser/analysis/lines.hpp"

#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "hawser/python/bindings.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/line_report.hpp"

namespace hawser::python {

namespace {

/// One line's answer as Python holds it.
struct PyLine {
    analysis::LineAnswer analysis;
};

/// The buoy or clump weight of a segment's lower end: a constant force, or (depth, force)
/// pairs, positive down [m, N].
std::optional<line::Buoy> point_load(const py::object& load) {
    if (load.is_none()) return std::nullopt;
    line::Buoy buoy;
    buoy.number = 1;
    if (py::isinstance<py::float_>(load) || py::isinstance<py::int_>(load)) {
        buoy.force.push_back({0.0, load.cast<double>()});
    } else {
        for (const auto& pair : load.cast<std::vector<std::pair<double, double>>>())
            buoy.force.push_back({pair.first, pair.second});
    }
    if (buoy.force.empty())
        throw invalid_value("Segment.point_load", "expects a force or (depth, force) pairs");
    return buoy;
}

line::CatenarySegment make_segment(double length,
                                   double weight,
                                   double axial_stiffness,
                                   double breaking_strength,
                                   int elements,
                                   const py::object& load) {
    if (!(length > 0.0)) throw invalid_value("Segment.length", "expects a length > 0 [m]");
    if (!(axial_stiffness > 0.0))
        throw invalid_value("Segment.axial_stiffness", "expects EA > 0 [N]");
    if (elements < 1) throw invalid_value("Segment.elements", "expects at least 1");
    line::CatenarySegment s;
    s.length = length;
    s.w = weight;
    s.elasticity = line::Elasticity::linear(axial_stiffness);
    s.breaking_strength = breaking_strength;
    s.elements = elements;
    s.load = point_load(load);
    return s;
}

py::dict profile_dict(const std::vector<line::ProfilePoint>& profile) {
    std::vector<double> s, x, depth, tension, segment;
    for (const auto& p : profile) {
        s.push_back(p.arc_length);
        x.push_back(p.x);
        depth.push_back(p.depth);
        tension.push_back(p.tension);
        segment.push_back(p.segment);
    }
    py::dict d;
    d["arc_length"] = to_array(s);
    d["x"] = to_array(x);
    d["depth"] = to_array(depth);
    d["tension"] = to_array(tension);
    d["segment"] = to_array(segment).attr("astype")("int64");
    return d;
}

std::vector<double> values(const line::SegmentValues& v) {
    return {v.begin(), v.end()};
}

void bind_line_result(py::module_& m) {
    py::class_<PyLine> cls(m,
                           "LineResult",
                           "One line solved by the CAT method (or interpolated in its table), "
                           "SI: tensions [N], lengths [m], angles [rad], stiffness [N/m].");
    add_status(cls);
    const auto solution = [](const PyLine& l) -> const line::LineSolution& {
        return l.analysis.solution;
    };
    cls.def_property_readonly(
           "number", [](const PyLine& l) { return l.analysis.number; }, "line number (0: none)")
        .def_property_readonly(
            "fairlead_tension",
            [=](const PyLine& l) { return solution(l).fairlead_tension; },
            "[N]")
        .def_property_readonly(
            "fairlead_horizontal",
            [=](const PyLine& l) { return solution(l).fairlead_horizontal; },
            "H at the fairlead [N]")
        .def_property_readonly(
            "fairlead_vertical",
            [=](const PyLine& l) { return solution(l).fairlead_vertical; },
            "V at the fairlead, upwards pull on the line [N]")
        .def_property_readonly(
            "anchor_tension", [=](const PyLine& l) { return solution(l).anchor_tension; }, "[N]")
        .def_property_readonly(
            "anchor_horizontal",
            [=](const PyLine& l) { return solution(l).anchor_horizontal; },
            "[N]")
        .def_property_readonly(
            "anchor_vertical",
            [=](const PyLine& l) { return solution(l).anchor_vertical; },
            "upwards pull on the anchor [N]")
        .def_property_readonly(
            "horizontal_distance",
            [=](const PyLine& l) { return solution(l).horizontal_distance; },
            "anchor to fairlead [m]")
        .def_property_readonly(
            "vertical_span",
            [=](const PyLine& l) { return solution(l).vertical_span; },
            "fairlead above anchor [m]")
        .def_property_readonly(
            "length_on_seabed",
            [=](const PyLine& l) { return solution(l).length_on_seabed; },
            "stretched [m]")
        .def_property_readonly(
            "suspended_length",
            [=](const PyLine& l) { return solution(l).suspended_length; },
            "stretched, fairlead to touchdown [m]")
        .def_property_readonly(
            "top_angle_from_vertical",
            [=](const PyLine& l) { return solution(l).top_angle_from_vertical; },
            "[rad]")
        .def_property_readonly(
            "joint_tensions",
            [=](const PyLine& l) { return to_array(values(solution(l).joint_tensions)); },
            "at the segment joints, anchor side first, just above the joint [N]")
        .def_property_readonly(
            "segment_max_tensions",
            [=](const PyLine& l) { return to_array(values(solution(l).segment_max_tensions)); },
            "largest tension of each segment, anchor first [N]")
        .def_property_readonly(
            "stiffness",
            [=](const PyLine& l) { return Mat2(solution(l).stiffness); },
            "[[dH/dx, dH/dz], [dV/dx, dV/dz]] at the fairlead, x the horizontal distance and z "
            "the vertical span [N/m]")
        .def_property_readonly(
            "regime",
            [=](const PyLine& l) { return std::string(report::to_string(solution(l).regime)); },
            "'fully_suspended', 'touchdown' or 'slack'")
        .def_property_readonly(
            "method",
            [=](const PyLine& l) { return std::string(report::to_string(solution(l).method)); },
            "'newton', 'bracketing', 'tension_given' or 'table'")
        .def_property_readonly(
            "iterations", [=](const PyLine& l) { return solution(l).iterations; }, "")
        .def_property_readonly(
            "residual",
            [=](const PyLine& l) { return solution(l).residual; },
            "anchor closure error [m]")
        .def_property_readonly(
            "profile",
            [](const PyLine& l) -> py::object {
                if (l.analysis.profile.empty()) return py::none();
                return profile_dict(l.analysis.profile);
            },
            "None unless asked for; else arrays from the anchor to the fairlead: arc_length "
            "(unstretched) [m], x (from the anchor) [m], depth (global, down) [m], tension [N], "
            "segment (1-based)")
        .def(
            "to_dict",
            [=](const PyLine& l) {
                return to_python(report::line_solution_json(l.analysis.number, solution(l)));
            },
            "one line of the command line's `line --json` (SI)");
}

/// A line's make-up and the depths of its ends, built once: what a loop over positions of one
/// line solves again and again.
struct PyLineModel {
    line::LineModel model;
    double fairlead_depth = 0.0; ///< [m]
    double anchor_depth = 0.0;   ///< [m]
};

PyLineModel make_line(const std::vector<line::CatenarySegment>& segments,
                      double fairlead_depth,
                      double anchor_depth,
                      double seabed_slope,
                      double friction,
                      bool seabed_contact) {
    PyLineModel l;
    l.model.segments = segments;
    l.model.seabed_slope = seabed_slope;
    l.model.friction = friction;
    l.model.seabed_contact = seabed_contact;
    l.fairlead_depth = fairlead_depth;
    l.anchor_depth = anchor_depth;
    return l;
}

PyLine solve_at(const PyLineModel& l,
                std::optional<double> horizontal_distance,
                std::optional<double> fairlead_tension,
                bool profile) {
    if (horizontal_distance.has_value() == fairlead_tension.has_value())
        throw invalid_value("solve_line",
                            "give either horizontal_distance or fairlead_tension, not both");
    analysis::SingleLineRequest request;
    request.ends = {horizontal_distance.value_or(0.0), l.fairlead_depth, l.anchor_depth};
    request.tension = fairlead_tension;
    request.profile = profile;
    return {analysis::solve_line(l.model, request)};
}

/// The fast path of a loop: one distance, positional.
PyLine solve_distance(const PyLineModel& l, double horizontal_distance) {
    analysis::SingleLineRequest request;
    request.ends = {horizontal_distance, l.fairlead_depth, l.anchor_depth};
    return {analysis::solve_line(l.model, request)};
}

PyLine solve_single_line(const std::vector<line::CatenarySegment>& segments,
                         double fairlead_depth,
                         double anchor_depth,
                         std::optional<double> horizontal_distance,
                         std::optional<double> fairlead_tension,
                         double seabed_slope,
                         double friction,
                         bool seabed_contact,
                         bool profile) {
    return solve_at(
        make_line(segments, fairlead_depth, anchor_depth, seabed_slope, friction, seabed_contact),
        horizontal_distance,
        fairlead_tension,
        profile);
}

void bind_line_model(py::module_& m) {
    py::class_<PyLineModel>(m,
                            "Line",
                            "A line's make-up and the depths of its ends, built once, to be "
                            "solved at many positions (solve_line builds one per call).")
        .def(py::init(&make_line),
             py::arg("segments"),
             py::kw_only(),
             py::arg("fairlead_depth"),
             py::arg("anchor_depth"),
             py::arg("seabed_slope") = 0.0,
             py::arg("friction") = 0.0,
             py::arg("seabed_contact") = true,
             "segments anchor first; fairlead_depth and anchor_depth global, positive down [m]; "
             "seabed_slope [rad] (positive: down towards the anchor); friction [-]")
        .def("solve",
             &solve_distance,
             py::arg("horizontal_distance"),
             py::call_guard<py::gil_scoped_release>(),
             "The line at the horizontal distance between its ends [m]: a LineResult.")
        .def("solve_at",
             &solve_at,
             py::kw_only(),
             py::arg("horizontal_distance") = py::none(),
             py::arg("fairlead_tension") = py::none(),
             py::arg("profile") = false,
             py::call_guard<py::gil_scoped_release>(),
             "As solve_line: at the horizontal_distance [m] or the fairlead_tension [N], with "
             "the profile when asked.");
}

} // namespace

void bind_lines(py::module_& m) {
    py::class_<line::CatenarySegment>(
        m, "Segment", "One homogeneous segment of a line, numbered from the anchor.")
        .def(py::init(&make_segment),
             py::arg("length"),
             py::arg("weight"),
             py::arg("axial_stiffness"),
             py::arg("breaking_strength") = 0.0,
             py::arg("elements") = 10,
             py::arg("point_load") = py::none(),
             "length unstretched [m], weight submerged per unit length [N/m], axial_stiffness EA "
             "[N], breaking_strength [N], elements of the profile; point_load at the lower end: a "
             "force [N] positive down (a clump weight; a buoy is negative) or (depth [m], force "
             "[N]) pairs")
        .def_readonly("length", &line::CatenarySegment::length, "[m]")
        .def_readonly("weight", &line::CatenarySegment::w, "[N/m]")
        .def_readonly("breaking_strength", &line::CatenarySegment::breaking_strength, "[N]");
    bind_line_result(m);
    bind_line_model(m);
    m.def("solve_line",
          &solve_single_line,
          py::arg("segments"),
          py::kw_only(),
          py::arg("fairlead_depth"),
          py::arg("anchor_depth"),
          py::arg("horizontal_distance") = py::none(),
          py::arg("fairlead_tension") = py::none(),
          py::arg("seabed_slope") = 0.0,
          py::arg("friction") = 0.0,
          py::arg("seabed_contact") = true,
          py::arg("profile") = false,
          py::call_guard<py::gil_scoped_release>(),
          "One line by the CAT method, given its segments (anchor first) and its ends: "
          "fairlead_depth and anchor_depth (global, positive down) [m] and either the "
          "horizontal_distance between the ends [m] or the fairlead_tension [N]. seabed_slope "
          "[rad] (positive: down towards the anchor), friction (longitudinal, seabed) [-]. "
          "Returns a LineResult; a line that does not solve has converged False and the "
          "solver's message.");
    m.def(
        "line_data",
        [](const PyCase& c,
           std::optional<int> line,
           std::optional<double> tension,
           std::optional<double> distance,
           bool profile) {
            analysis::LineRequest request;
            request.line = line;
            request.tension = tension;
            request.distance = distance;
            request.profile = profile;
            std::vector<PyLine> lines;
            for (auto& a : analysis::line_data(c.loaded, request).lines)
                lines.push_back({std::move(a)});
            return lines;
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("line") = py::none(),
        py::arg("tension") = py::none(),
        py::arg("distance") = py::none(),
        py::arg("profile") = false,
        py::call_guard<py::gil_scoped_release>(),
        "The lines of a case (all, or `line`) at their initial position, or at the fairlead "
        "`tension` [N] or the horizontal `distance` [m]: a list of LineResult. NotApplicable for "
        "the profile of a direct-table line.");
}

} // namespace hawser::python
