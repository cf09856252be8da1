// hawser.distances: the least distances between the mooring lines and between each line and each
// curve (manual 3.4.1.3, 3.4.4 items 8 and 9; docs/user/distances.md) at the mooring file's
// position or at the equilibrium, and the lines as CURVE DATA. The GIL is released while it
// computes.

#include "hawser/analysis/distances.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/core/error.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/distances_report.hpp"

namespace hawser::python {

namespace {

struct PyDistances {
    analysis::DistanceAnalysis analysis;
};

mooring::DistanceKind kind_of(const std::string& kind) {
    if (const auto k = mooring::distance_kind(kind)) return *k;
    throw invalid_value("kind",
                        "expects 'absolute', 'horizontal' or 'vertical', not '" + kind + "'");
}

py::dict object_of(const analysis::DistanceObject& o) {
    py::dict d;
    d["kind"] = o.curve ? "curve" : "line";
    d["number"] = o.number;
    return d;
}

py::dict point_of(const mooring::PolylinePoint& p) {
    py::dict d;
    d["point"] = Vec3(p.point);
    d["segment"] = p.segment;
    d["along"] = p.along;
    return d;
}

py::list pairs_of(const std::vector<analysis::DistancePair>& pairs) {
    py::list out;
    for (const analysis::DistancePair& p : pairs) {
        py::dict d;
        d["first"] = object_of(p.first);
        d["second"] = object_of(p.second);
        d["found"] = p.closest.found;
        d["distance"] = p.closest.found ? p.closest.distance : std::nan("");
        d["first_point"] = p.closest.found ? py::object(point_of(p.closest.first)) : py::none();
        d["second_point"] = p.closest.found ? py::object(point_of(p.closest.second)) : py::none();
        out.append(d);
    }
    return out;
}

/// The numbers of the lines with a shape, in file order.
std::vector<int> shaped_lines(const analysis::DistanceAnalysis& a) {
    std::vector<int> numbers;
    for (const auto& l : a.lines)
        if (!l.polyline.nodes.empty()) numbers.push_back(l.number);
    return numbers;
}

/// The least distances between the lines with a shape as a symmetric matrix, NaN on the
/// diagonal and where a pair has none (vertical distances of lines that never cross in plan).
py::array_t<double> line_matrix(const analysis::DistanceAnalysis& a) {
    const std::vector<int> numbers = shaped_lines(a);
    const std::size_t n = numbers.size();
    std::vector<std::vector<double>> rows(n, std::vector<double>(n, std::nan("")));
    const auto index = [&](int number) {
        for (std::size_t i = 0; i < n; ++i)
            if (numbers[i] == number) return i;
        return n;
    };
    for (const auto& p : a.line_pairs) {
        const std::size_t i = index(p.first.number), j = index(p.second.number);
        if (i == n || j == n || !p.closest.found) continue;
        rows[i][j] = rows[j][i] = p.closest.distance;
    }
    return to_array(rows, n);
}

} // namespace

void bind_distances(py::module_& m) {
    py::class_<PyDistances> cls(m,
                                "Distances",
                                "The least distances between the lines and between lines and "
                                "curves at the vessel's position (manual 3.4.4 items 8 and 9).");
    add_status(cls);
    cls.def_property_readonly(
           "pose",
           [](const PyDistances& r) { return Vec6(r.analysis.pose); },
           "where the vessel is: x1 north, x2 east, x3 up [m], roll, pitch, heading [rad]")
        .def_property_readonly(
            "at_equilibrium",
            [](const PyDistances& r) { return r.analysis.at_equilibrium; },
            "at the equilibrium in the case's sea state (else at the mooring file's position)")
        .def_property_readonly(
            "line_numbers",
            [](const PyDistances& r) { return shaped_lines(r.analysis); },
            "the lines with a shape, the order of `matrix`")
        .def_property_readonly(
            "missing",
            [](const PyDistances& r) {
                py::dict d;
                for (const auto& l : r.analysis.lines)
                    if (l.polyline.nodes.empty()) d[py::int_(l.number)] = l.missing;
                return d;
            },
            "line number -> why it has no shape (broken, a direct characteristic table)")
        .def_property_readonly(
            "matrix",
            [](const PyDistances& r) { return line_matrix(r.analysis); },
            "least distance between each two lines of `line_numbers` [m]; NaN on the diagonal "
            "and where a pair has none")
        .def_property_readonly(
            "line_pairs",
            [](const PyDistances& r) { return pairs_of(r.analysis.line_pairs); },
            "each pair of lines: first and second ({'kind', 'number'}), found, distance [m], "
            "first_point and second_point ({'point' global [m], 'segment', 'along' [m]} or None)")
        .def_property_readonly(
            "line_curves",
            [](const PyDistances& r) { return pairs_of(r.analysis.line_curves); },
            "each line against each curve, as line_pairs")
        .def_property_readonly(
            "lines",
            [](const PyDistances& r) {
                py::dict d;
                for (const auto& l : r.analysis.lines) {
                    std::vector<std::vector<double>> nodes;
                    for (const Vec3& p : l.polyline.nodes)
                        nodes.push_back({p.x(), p.y(), p.z()});
                    d[py::int_(l.number)] = to_array(nodes, 3);
                }
                return d;
            },
            "line number -> its shape, anchor to fairlead, n x 3 global [m] (0 x 3 without one)")
        .def(
            "write_geometry",
            [](const PyDistances& r,
               const std::filesystem::path& file,
               const std::vector<int>& lines) {
                mooring::MooringSystem system;
                system.curves = analysis::line_geometry_curves(r.analysis, lines);
                py::gil_scoped_release release;
                io::write_mooring_file(system, file);
            },
            py::arg("file"),
            py::arg("lines") = std::vector<int>{},
            "writes the lines (numbers; empty: every line with a shape, at most 10) as GLOBAL "
            "CURVE DATA groups, as `hawser distances --write-geometry` (STORE LINE GEOMETRY ON "
            "FILE)")
        .def(
            "to_dict",
            [](const PyDistances& r) { return to_python(report::distances_json(r.analysis)); },
            "exactly the JSON of `hawser distances --json`");

    m.def(
        "distances",
        [](const PyCase& c,
           bool at_equilibrium,
           const std::string& kind,
           const std::optional<std::filesystem::path>& curves) {
            analysis::DistanceRequest request;
            request.system = c.variant;
            request.at_equilibrium = at_equilibrium;
            request.kind = kind_of(kind);
            std::vector<mooring::Curve> read;
            if (curves) {
                read = io::read_mooring_file(*curves).curves;
                request.curves = &read;
            }
            return PyDistances{analysis::distances(c.loaded, request)};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("at_equilibrium") = false,
        py::arg("kind") = "absolute",
        py::arg("curves") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The least distances (hawser distances): between every two lines and between each line "
        "and each curve, at the mooring file's position or with at_equilibrium at the "
        "equilibrium; kind 'absolute', 'horizontal' or 'vertical'; curves: a mooring file whose "
        "CURVE DATA replace the case's. Returns Distances.");
}

} // namespace hawser::python
