// One line of a case on its own: hawser.line_dynamics (its wave-frequency dynamics, manual
// 2.6.3) and hawser.characteristics (its tabulated characteristic, manual 2.6.1.3, 3.6.1). Each
// releases the GIL while it computes.

#include "hawser/analysis/line_dynamics.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/analysis/lines.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/line_transfer_file.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/line_dynamics_report.hpp"
#include "hawser/report/line_report.hpp"

namespace hawser::python {

namespace {

/// Most frequencies of a transfer function: as the command line's --transfer-function (each is
/// four harmonic solves of the line, some 0.1 ms each for 50 bars).
constexpr int line_dynamics_max_frequencies = 10'000;

struct PyLineDynamics {
    analysis::LineDynamicsAnswer analysis;
};

struct PyCharacteristic {
    analysis::CharacteristicAnalysis analysis;
};

linedyn::MotionComponent line_dynamics_component(const std::string& text) {
    if (text == "inline") return linedyn::MotionComponent::inline_motion;
    if (text == "transverse") return linedyn::MotionComponent::transverse;
    if (text == "vertical") return linedyn::MotionComponent::vertical;
    throw invalid_value("harmonic",
                        "expects 'inline', 'transverse' or 'vertical', not '" + text + "'");
}

/// COUNT frequencies from FROM to TO inclusive [rad/s], as the command line spaces them.
std::vector<double> line_dynamics_grid(double from, double to, int count) {
    if (!(from > 0.0) || !std::isfinite(from) || !(to >= from) || !std::isfinite(to))
        throw invalid_value("transfer_function", "needs 0 < from <= to [rad/s]");
    if (count < 1 || count > line_dynamics_max_frequencies || (count == 1 && to != from))
        throw invalid_value("transfer_function",
                            "count must be from 1 to " +
                                std::to_string(line_dynamics_max_frequencies) +
                                " (1 only when from = to)");
    std::vector<double> w;
    for (int k = 0; k < count; ++k)
        w.push_back(count == 1 ? from : from + (to - from) * k / (count - 1));
    return w;
}

py::array_t<double> line_dynamics_rows(const std::array<std::vector<double>, 3>& curves,
                                       std::size_t count) {
    std::vector<std::vector<double>> rows(curves.begin(), curves.end());
    return to_array(rows, count);
}

/// The Appendix C file of a FEM transfer function at 1 to 8 frequencies (the command line's
/// --write-table); InputError at "write_table" for anything else.
std::string line_dynamics_table_text(const analysis::LineDynamicsAnswer& a) {
    if (a.method != analysis::LineDynamicsMethod::fem || a.omega.empty())
        throw invalid_value("write_table",
                            "needs transfer_function=(from, to, count) with method 'fem'");
    if (!a.has_table)
        throw invalid_value("write_table",
                            "the Appendix C file holds 1 to 8 frequencies: give count <= 8");
    return io::write_line_transfer_table(a.table);
}

void bind_line_dynamics_result(py::module_& m) {
    py::class_<PyLineDynamics> cls(m,
                                   "LineDynamics",
                                   "The wave-frequency dynamics of one line at its initial "
                                   "position (manual 2.6.3), in the line's axes (anchor at the "
                                   "origin, x towards the fairlead, z up).");
    add_status(cls);
    const auto nodes = [](const PyLineDynamics& r) -> const auto& {
        return r.analysis.nodes;
    };
    cls.def_property_readonly(
           "line", [](const PyLineDynamics& r) { return r.analysis.line; }, "the line number")
        .def_property_readonly(
            "method",
            [](const PyLineDynamics& r) { return std::string(to_string(r.analysis.method)); },
            "'fem' or 'sam'")
        .def_property_readonly(
            "mean_fairlead_tension",
            [](const PyLineDynamics& r) { return r.analysis.mean_fairlead_tension; },
            "[N]")
        .def_property_readonly(
            "fairlead_tension_amplitude",
            [](const PyLineDynamics& r) { return r.analysis.fairlead_tension_amplitude; },
            "harmonic motion: the dynamic tension amplitude at the fairlead [N]")
        .def_property_readonly(
            "anchor_tension_amplitude",
            [](const PyLineDynamics& r) { return r.analysis.anchor_tension_amplitude; },
            "harmonic motion: ... at the anchor [N]")
        .def_property_readonly(
            "iterations",
            [](const PyLineDynamics& r) { return r.analysis.iterations; },
            "of the drag linearisation")
        .def_property_readonly(
            "arc_length",
            [=](const PyLineDynamics& r) {
                std::vector<double> s;
                for (const auto& n : nodes(r))
                    s.push_back(n.arc_length);
                return to_array(s);
            },
            "harmonic motion: unstretched arc length of each node from the anchor [m]")
        .def_property_readonly(
            "positions",
            [=](const PyLineDynamics& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& n : nodes(r))
                    rows.emplace_back(n.position.data(), n.position.data() + 3);
                return to_array(rows, 3);
            },
            "harmonic motion: node positions (x, y, z), nodes x 3 [m]")
        .def_property_readonly(
            "mean_tension",
            [=](const PyLineDynamics& r) {
                std::vector<double> t;
                for (const auto& n : nodes(r))
                    t.push_back(n.mean_tension);
                return to_array(t);
            },
            "harmonic motion: mean tension per node [N]")
        .def_property_readonly(
            "tension_amplitude",
            [=](const PyLineDynamics& r) {
                std::vector<double> t;
                for (const auto& n : nodes(r))
                    t.push_back(n.tension_amplitude);
                return to_array(t);
            },
            "harmonic motion: dynamic tension amplitude per node [N]")
        .def_property_readonly(
            "omega",
            [](const PyLineDynamics& r) { return to_array(r.analysis.omega); },
            "transfer functions: the frequencies [rad/s]")
        .def_property_readonly(
            "fairlead",
            [](const PyLineDynamics& r) {
                return line_dynamics_rows(r.analysis.fairlead, r.analysis.omega.size());
            },
            "transfer functions: |dT| at the fairlead per unit fairlead motion, rows inline, "
            "transverse, vertical, one column per frequency [N/m]")
        .def_property_readonly(
            "anchor",
            [](const PyLineDynamics& r) {
                return line_dynamics_rows(r.analysis.anchor, r.analysis.omega.size());
            },
            "transfer functions: the same at the anchor [N/m]")
        .def_property_readonly(
            "has_table",
            [](const PyLineDynamics& r) { return r.analysis.has_table; },
            "FEM transfer functions at 1 to 8 frequencies: the Appendix C table exists")
        .def(
            "table_text",
            [](const PyLineDynamics& r) { return line_dynamics_table_text(r.analysis); },
            "The transfer function along the top tangent as the text of a line transfer "
            "function file (Appendix C, docs/user/line-transfer-file.md): the file "
            "`write_table` writes. InputError unless FEM transfer functions at 1 to 8 "
            "frequencies.")
        .def(
            "write_table",
            [](const PyLineDynamics& r, const std::filesystem::path& path) {
                const std::string text = line_dynamics_table_text(r.analysis);
                py::gil_scoped_release release;
                std::ofstream file(path);
                file << text;
                if (!file)
                    throw InputError(SourceLocation(path.string(), 0, 0, "write_table"),
                                     "cannot write the line transfer function file");
            },
            py::arg("path"),
            "Writes `table_text()` to `path`: the file of `hawser line-dynamics "
            "--transfer-function FROM:TO:COUNT --write-table FILE` (tension per unit fairlead "
            "motion along the top tangent [N/m] at COUNT <= 8 frequencies [rad/s], in the "
            "file's units). InputError as table_text, or when the file cannot be written.")
        .def(
            "to_dict",
            [](const PyLineDynamics& r) {
                return to_python(report::line_dynamics_json(r.analysis));
            },
            "the command line's `line-dynamics --json` (SI)");
}

void bind_line_dynamics_call(py::module_& m) {
    m.def(
        "line_dynamics",
        [](const PyCase& c,
           int line,
           const std::string& method,
           std::optional<std::tuple<std::string, double, double>> harmonic,
           std::optional<std::tuple<double, double, int>> transfer_function,
           std::optional<double> amplitude) {
            analysis::LineDynamicsRequest request;
            request.line = line;
            if (method == "fem")
                request.method = analysis::LineDynamicsMethod::fem;
            else if (method == "sam")
                request.method = analysis::LineDynamicsMethod::sam;
            else
                throw invalid_value("method", "expects 'fem' or 'sam', not '" + method + "'");
            if (harmonic.has_value() == transfer_function.has_value())
                throw invalid_value("harmonic",
                                    "give harmonic=(component, amplitude [m], period [s]) or "
                                    "transfer_function=(from, to [rad/s], count)");
            if (transfer_function) {
                const auto& [from, to, count] = *transfer_function;
                request.omega = line_dynamics_grid(from, to, count);
                if (amplitude) request.amplitude = *amplitude;
            } else {
                if (amplitude)
                    throw invalid_value("amplitude",
                                        "goes with transfer_function; a harmonic motion gives "
                                        "its own");
                const auto& [component, motion_amplitude, period] = *harmonic;
                request.component = line_dynamics_component(component);
                request.amplitude = motion_amplitude;
                request.period = period;
            }
            return PyLineDynamics{analysis::line_dynamics(c.loaded, request)};
        },
        py::arg("case"),
        py::arg("line"),
        py::kw_only(),
        py::arg("method") = "fem",
        py::arg("harmonic") = py::none(),
        py::arg("transfer_function") = py::none(),
        py::arg("amplitude") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The wave-frequency dynamics of line `line` of the case at its initial position (hawser "
        "line-dynamics): method 'fem' (any line with a make-up) or 'sam'; either harmonic = "
        "(component 'inline'|'transverse'|'vertical', amplitude [m], period [s]) or "
        "transfer_function = (from, to [rad/s], count): the tension per unit fairlead motion at "
        "count frequencies, the drag linearised at `amplitude` [m] (default 1). InputError for a "
        "line the case lacks; NotApplicable for a direct-table line, or SAM on a line with "
        "buoys or clump weights.");
}

py::array_t<double> characteristic_rows(const std::vector<line::CharacteristicPoint>& rows) {
    std::vector<std::vector<double>> table;
    for (const auto& p : rows)
        table.push_back({p.horizontal_distance,
                         p.tension,
                         p.horizontal,
                         p.transverse,
                         p.vertical,
                         p.suspended_length,
                         p.anchor_tension});
    constexpr std::size_t characteristic_columns = 7;
    return to_array(table, characteristic_columns);
}

PyCharacteristic characteristic_of(const analysis::Case& c, int line) {
    return PyCharacteristic{analysis::characteristics(c, line)};
}

void bind_characteristics(py::module_& m) {
    py::class_<PyCharacteristic> cls(m,
                                     "Characteristic",
                                     "The tabulated characteristic of a line (manual 2.6.1.3, "
                                     "3.6.1): computed from its make-up, or as given.");
    add_status(cls);
    cls.def_property_readonly(
           "line", [](const PyCharacteristic& r) { return r.analysis.line; }, "the line number")
        .def_property_readonly(
            "characteristic",
            [](const PyCharacteristic& r) { return r.analysis.characteristic; },
            "its characteristic's number (ICHAR)")
        .def_property_readonly(
            "given",
            [](const PyCharacteristic& r) { return r.analysis.is_given(); },
            "a direct table (LINPTY 1), not computed")
        .def_property_readonly(
            "least_tension",
            [](const PyCharacteristic& r) { return r.analysis.table.least_tension; },
            "the least fairlead tension of the first level [N]")
        .def_property_readonly(
            "columns",
            [](const PyCharacteristic&) {
                return std::vector<std::string>{"horizontal_distance",
                                                "tension",
                                                "horizontal",
                                                "transverse",
                                                "vertical",
                                                "suspended_length",
                                                "anchor_tension"};
            },
            "the columns of each level's rows: [m, N, N, N, N, m, N]")
        .def_property_readonly(
            "levels",
            [](const PyCharacteristic& r) {
                py::list levels;
                for (const auto& level : r.analysis.table.levels) {
                    py::dict d;
                    d["fairlead_depth"] = level.fairlead_depth;
                    d["anchor_depth"] = level.anchor_depth;
                    d["rows"] = characteristic_rows(level.rows);
                    levels.append(d);
                }
                return levels;
            },
            "one or two vertical levels: fairlead_depth, anchor_depth [m] and rows (points x 7, "
            "`columns`); a direct table is one level")
        .def(
            "to_dict",
            [](const PyCharacteristic& r) -> py::object {
                const auto& a = r.analysis;
                if (!a.ok()) return py::none();
                if (a.is_given())
                    return to_python(report::characteristic_json(
                        a.characteristic, a.given, a.table.levels.front().fairlead_depth));
                return to_python(report::characteristic_json(a.characteristic, a.table));
            },
            "the command line's `characteristics --json` (SI); None when a row did not solve "
            "(the command line then writes no JSON)")
        .def(
            "to_csv",
            [](const PyCharacteristic& r) -> py::object {
                const auto& a = r.analysis;
                if (!a.ok()) return py::none();
                return py::str(a.is_given() ? report::characteristic_csv(a.given)
                                            : report::characteristic_csv(a.table));
            },
            "the command line's `characteristics --csv` (its units); None when to_dict() is");
    m.def(
        "characteristics",
        [](const PyCase& c, int line) { return characteristic_of(c.loaded, line); },
        py::arg("case"),
        py::kw_only(),
        py::arg("line"),
        py::call_guard<py::gil_scoped_release>(),
        "The characteristic of line `line` of the case (hawser characteristics). InputError for "
        "a line the case lacks.");
    m.def(
        "characteristics",
        [](const std::filesystem::path& path, int line) {
            return characteristic_of(analysis::Case::load(path), line);
        },
        py::arg("path"),
        py::kw_only(),
        py::arg("line"),
        py::call_guard<py::gil_scoped_release>(),
        "The same of a mooring file or a case file read from `path`.");
}

} // namespace

void bind_line_dynamics(py::module_& m) {
    bind_line_dynamics_result(m);
    bind_line_dynamics_call(m);
    bind_characteristics(m);
}

} // namespace hawser::python
