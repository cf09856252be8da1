// The winched positioning system (manual 3.7.4, 3.7.8, 3.7.9): hawser.optimise (the optimum line
// tensions, or the optimum forces of lines and thrusters) and hawser.move (the vessel moved with
// the winches locked, running, or its position reset). Each releases the GIL while it computes.

#include "hawser/analysis/optimise.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/core/error.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/move_report.hpp"
#include "hawser/report/optimise_report.hpp"

namespace hawser::python {

namespace {

/// An optimisation and the case it optimised, so that the optimised system can be made a case.
struct PyOptimisation {
    analysis::OptimiseAnalysis analysis;
    PyCase optimised_from;
};

/// A move and the case it moved, so that the moved system can be made a case.
struct PyMove {
    analysis::MoveAnalysis analysis;
    PyCase moved_from;
};

/// One column of `rows` as a 1-D array.
template <class Row, class Value>
py::array_t<double> optimise_column(const std::vector<Row>& rows, Value value) {
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& row : rows)
        v.push_back(value(row));
    return to_array(v);
}

/// A tension limit [N]: positive and finite.
double tension_limit(const char* field, double value) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw invalid_value(field, "the tension must be positive [N]");
    return value;
}

void bind_optimisation(py::module_& m) {
    py::class_<PyOptimisation> cls(m,
                                   "Optimisation",
                                   "The optimum horizontal line tensions (minimax, manual 3.7.8) "
                                   "or forces of lines and thrusters (least squares, 3.7.9), the "
                                   "winch runs that realise them and the new equilibrium.");
    add_status(cls);
    const auto rows = [](const PyOptimisation& r) -> const auto& {
        return r.analysis.lines;
    };
    cls.def_property_readonly(
           "method",
           [](const PyOptimisation& r) { return std::string(to_string(r.analysis.method)); },
           "'minimax' or 'least-squares'")
        .def_property_readonly(
            "pose",
            [](const PyOptimisation& r) { return Vec6(r.analysis.pose); },
            "where the tensions were optimised, global [m, rad]")
        .def_property_readonly(
            "offset",
            [](const PyOptimisation& r) { return Vec2(r.analysis.offset); },
            "the assumed dynamic offset (north, east) [m]")
        .def_property_readonly(
            "required",
            [](const PyOptimisation& r) { return Vec3(r.analysis.required); },
            "the planar force the positioning system gives there (surge, sway, yaw) [N, N m]")
        .def_property_readonly(
            "line_numbers",
            [=](const PyOptimisation& r) {
                std::vector<int> n;
                for (const auto& l : rows(r))
                    n.push_back(l.number);
                return n;
            },
            "the order of the per-line arrays")
        .def_property_readonly(
            "free",
            [=](const PyOptimisation& r) {
                std::vector<bool> f;
                for (const auto& l : rows(r))
                    f.push_back(l.free);
                return f;
            },
            "per line: winched by the optimisation")
        .def_property_readonly(
            "initial",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.initial; });
            },
            "horizontal tension at the position, per line [N]")
        .def_property_readonly(
            "optimum",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.optimum; });
            },
            "the optimum horizontal tension, per line [N]")
        .def_property_readonly(
            "lower",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.lower; });
            },
            "lower limit of the horizontal tension, per line [N]")
        .def_property_readonly(
            "upper",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.upper; });
            },
            "upper limit of the horizontal tension, per line [N]")
        .def_property_readonly(
            "winch_change",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.winch_change; });
            },
            "line hauled in by the optimisation (negative: paid out), per line [m]")
        .def_property_readonly(
            "winch_run",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.winch_run; });
            },
            "line hauled in in all, after the change, per line [m]")
        .def_property_readonly(
            "final_tension",
            [=](const PyOptimisation& r) {
                return optimise_column(rows(r), [](const auto& l) { return l.final_tension; });
            },
            "fairlead tension at the equilibrium of the winched system, per line [N]")
        .def_property_readonly(
            "largest_before",
            [](const PyOptimisation& r) { return r.analysis.largest_before; },
            "the largest horizontal tension before the optimum (at the offset position) [N]")
        .def_property_readonly(
            "largest_after",
            [](const PyOptimisation& r) { return r.analysis.largest_after; },
            "... and with the optimum [N]")
        .def_property_readonly(
            "largest_final",
            [](const PyOptimisation& r) { return r.analysis.largest_final; },
            "... and at the equilibrium of the winched system [N]")
        .def_property_readonly(
            "equilibrium_shift",
            [](const PyOptimisation& r) { return r.analysis.equilibrium_shift; },
            "distance of that equilibrium from the optimised position [m]")
        .def_property_readonly(
            "equilibrium_pose",
            [](const PyOptimisation& r) -> py::object {
                if (!r.analysis.equilibrium) return py::none();
                return py::cast(Vec6(r.analysis.equilibrium->solution.pose));
            },
            "the equilibrium of the winched system, global [m, rad]; None when not reached")
        .def_property_readonly(
            "thrusters",
            [](const PyOptimisation& r) {
                py::list list;
                for (const auto& t : r.analysis.thrusters) {
                    py::dict d;
                    d["thruster"] = t.number;
                    d["azimuth"] = t.azimuth;
                    d["initial"] = Vec2(t.initial);
                    d["optimum"] = Vec2(t.optimum);
                    d["capacity"] = t.capacity;
                    list.append(d);
                }
                return list;
            },
            "least squares: per manual thruster its number, azimuth (bool), initial and optimum "
            "force (vessel axes) [N] and capacity [N]")
        .def(
            "optimised_case",
            [](const PyOptimisation& r) {
                return case_with_mooring(r.optimised_from, r.analysis.optimised_system);
            },
            "The case with the optimum accepted (the command line's --write-mooring): the lines "
            "winched, the manual thrusters set, the vessel at the winched system's equilibrium; "
            "None when that equilibrium was not found.")
        .def(
            "write_mooring",
            [](const PyOptimisation& r, const std::filesystem::path& path) {
                write_mooring_system(r.analysis.optimised_system,
                                     path,
                                     "optimise: the winched system has no equilibrium, so there "
                                     "is no optimised system to write");
            },
            py::arg("path"),
            "Writes the optimised system as a mooring file (.mim) to `path`: the file of `hawser "
            "optimise --write-mooring FILE`. NotApplicable when optimised_case() is None; "
            "InputError when the file cannot be written.")
        .def(
            "to_dict",
            [](const PyOptimisation& r) { return to_python(report::optimise_json(r.analysis)); },
            "the command line's `optimise --json` (SI)");
    m.def(
        "optimise",
        [](const PyCase& c,
           const std::string& method,
           std::optional<Vec2> offset,
           const std::vector<int>& fixed,
           std::optional<double> min_tension,
           std::optional<double> max_tension,
           std::optional<double> weight,
           bool thrusters,
           bool at_file_position) {
            analysis::OptimiseRequest request;
            request.system = c.variant;
            if (method == "minimax")
                request.method = analysis::OptimiseMethod::minimax;
            else if (method == "least-squares")
                request.method = analysis::OptimiseMethod::least_squares;
            else
                throw invalid_value("method",
                                    "expects 'minimax' or 'least-squares', not '" + method + "'");
            if (offset) request.offset = *offset;
            request.limits.fixed = fixed;
            if (min_tension)
                request.limits.min_tension = tension_limit("min_tension", *min_tension);
            if (max_tension)
                request.limits.max_tension = tension_limit("max_tension", *max_tension);
            if (min_tension && max_tension && !(*min_tension < *max_tension))
                throw invalid_value("min_tension", "the lower limit must be below max_tension");
            if (weight) {
                if (!(*weight > 0.0) || !std::isfinite(*weight))
                    throw invalid_value("weight", "the weight parameter c must be positive");
                request.weight_factor = *weight;
            }
            request.include_thrusters = thrusters;
            request.at_equilibrium = !at_file_position;
            auto r = analysis::optimise(c.loaded, request);
            // The command line writes no JSON for these: the optimisation does not apply to the
            // case (6-DOF, no line that may be winched).
            if (r.status == SolveStatus::invalid_input && r.lines.empty())
                throw NotApplicable("optimise: " + r.message);
            return PyOptimisation{std::move(r), c};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("method") = "minimax",
        py::arg("offset") = py::none(),
        py::arg("fixed") = std::vector<int>{},
        py::arg("min_tension") = py::none(),
        py::arg("max_tension") = py::none(),
        py::arg("weight") = py::none(),
        py::arg("thrusters") = true,
        py::arg("at_file_position") = false,
        py::call_guard<py::gil_scoped_release>(),
        "The tension optimisation (hawser optimise): method 'minimax' (the largest horizontal "
        "tension as small as possible, the position made an equilibrium) or 'least-squares' "
        "(lines and manual thrusters, the resultant kept); offset (north, east) [m]: the assumed "
        "dynamic offset (minimax); fixed: line numbers whose tension stays; min_tension, "
        "max_tension: fairlead tension limits of every free line [N] (default half the present "
        "tension, the breaking strength); weight: least squares' parameter c [-] (default 1); "
        "thrusters: least squares with the manual thrusters; at_file_position: optimise at the "
        "mooring file's position instead of the equilibrium. NotApplicable for a 6-DOF case or "
        "one without a line that may be winched.");
}

/// A target of move: (x1, x2, heading) or the six components, global [m, rad].
Vec6 move_target(const std::vector<double>& values, const char* field, bool& planar) {
    constexpr std::size_t planar_count = 3;
    constexpr std::size_t full_count = 6;
    Vec6 p = Vec6::Zero();
    planar = values.size() == planar_count;
    if (planar)
        p << values[0], values[1], 0.0, 0.0, 0.0, values[2];
    else if (values.size() == full_count)
        for (std::size_t i = 0; i < full_count; ++i)
            p(static_cast<Eigen::Index>(i)) = values[i];
    else
        throw invalid_value(field, "expects (x1, x2, heading) or six values [m, rad]");
    for (double v : values)
        if (!std::isfinite(v)) throw invalid_value(field, "expects finite values");
    return p;
}

void bind_move(py::module_& m) {
    py::class_<PyMove> cls(m,
                           "Move",
                           "The vessel moved with the winches locked or running, or its position "
                           "reset (manual 3.7.4, 3.4.3.9).");
    add_status(cls);
    const auto moves = [](const PyMove& r) -> const auto& {
        return r.analysis.move.moves;
    };
    cls.def_property_readonly(
           "mode",
           [](const PyMove& r) { return std::string(to_string(r.analysis.move.mode)); },
           "'winches locked', 'winches running' or 'reset'")
        .def_property_readonly(
            "pose_before",
            [](const PyMove& r) { return Vec6(r.analysis.move.pose_before); },
            "global [m, rad]")
        .def_property_readonly(
            "pose_after",
            [](const PyMove& r) { return Vec6(r.analysis.move.pose_after); },
            "global [m, rad]")
        .def_property_readonly(
            "force_before",
            [](const PyMove& r) { return Vec6(r.analysis.move.force_before.force); },
            "the lines' force at pose_before, vessel axes [N, N m]")
        .def_property_readonly(
            "force_after",
            [](const PyMove& r) { return Vec6(r.analysis.move.force_after.force); },
            "the moved lines' force at pose_after, vessel axes [N, N m]")
        .def_property_readonly(
            "line_numbers",
            [=](const PyMove& r) {
                std::vector<int> n;
                for (const auto& l : moves(r))
                    n.push_back(l.number);
                return n;
            },
            "the order of the per-line arrays")
        .def_property_readonly(
            "tension_before",
            [=](const PyMove& r) {
                return optimise_column(moves(r), [](const auto& l) { return l.tension_before; });
            },
            "fairlead tension per line, 0 broken [N]")
        .def_property_readonly(
            "tension_after",
            [=](const PyMove& r) {
                return optimise_column(moves(r), [](const auto& l) { return l.tension_after; });
            },
            "fairlead tension per line after the move, 0 broken or failed [N]")
        .def_property_readonly(
            "winch_change",
            [=](const PyMove& r) {
                return optimise_column(moves(r), [](const auto& l) { return l.winch_change; });
            },
            "line hauled in by the move (negative: paid out) [m]")
        .def_property_readonly(
            "winch_run",
            [=](const PyMove& r) {
                return optimise_column(moves(r), [](const auto& l) { return l.winch_run; });
            },
            "line hauled in in all, after the move [m]")
        .def_property_readonly(
            "equilibrium_pose",
            [](const PyMove& r) -> py::object {
                if (!r.analysis.equilibrium) return py::none();
                return py::cast(Vec6(r.analysis.equilibrium->solution.pose));
            },
            "the equilibrium of the moved system when asked for, global [m, rad]; else None")
        .def(
            "moved_case",
            [](const PyMove& r) {
                return case_with_mooring(r.moved_from, r.analysis.moved_system);
            },
            "The case with the moved system (the command line's --write-mooring): at the "
            "equilibrium when it was asked for, else where the move put the vessel; None when "
            "nothing moved.")
        .def(
            "write_mooring",
            [](const PyMove& r, const std::filesystem::path& path) {
                write_mooring_system(r.analysis.moved_system,
                                     path,
                                     "move: nothing moved, so there is no moved system to write");
            },
            py::arg("path"),
            "Writes the moved system as a mooring file (.mim) to `path`: the file of `hawser move "
            "--write-mooring FILE`, the state the next analysis starts from. NotApplicable when "
            "nothing moved (moved_case() is None); InputError when the file cannot be written.")
        .def(
            "to_dict",
            [](const PyMove& r) -> py::object {
                const auto& a = r.analysis;
                if (a.start && !a.start->ok()) return py::none();
                return to_python(report::move_json(a.move, a.dof, a.equilibrium));
            },
            "the command line's `move --json` (SI); None when the start equilibrium failed (the "
            "command line then writes no JSON)");
    m.def(
        "move",
        [](const PyCase& c,
           std::optional<std::vector<double>> to,
           std::optional<std::vector<double>> by,
           const std::string& how,
           bool from_equilibrium,
           bool equilibrium) {
            if (to.has_value() == by.has_value())
                throw invalid_value("move", "give the new position with to= or the move with by=");
            analysis::MoveRequest request;
            request.system = c.variant;
            request.relative = by.has_value();
            request.target = to ? move_target(*to, "to", request.planar_target)
                                : move_target(*by, "by", request.planar_target);
            if (how == "locked")
                request.how = analysis::MoveHow::winches_locked;
            else if (how == "winches")
                request.how = analysis::MoveHow::winches_running;
            else if (how == "reset")
                request.how = analysis::MoveHow::reset;
            else
                throw invalid_value("how",
                                    "expects 'locked', 'winches' or 'reset', not '" + how + "'");
            if (request.how == analysis::MoveHow::winches_running && !request.planar_target)
                throw invalid_value(to ? "to" : "by",
                                    "a winch move changes x1, x2 and the heading only (3-DOF, "
                                    "manual 3.7.4); give three values");
            request.from_equilibrium = from_equilibrium;
            request.equilibrium_after = equilibrium;
            auto r = analysis::move(c.loaded, request);
            if (!(r.start && !r.start->ok()) && r.move.status == SolveStatus::invalid_input)
                throw NotApplicable("move: " + r.move.message);
            return PyMove{std::move(r), c};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("to") = py::none(),
        py::arg("by") = py::none(),
        py::arg("how") = "locked",
        py::arg("from_equilibrium") = false,
        py::arg("equilibrium") = false,
        py::call_guard<py::gil_scoped_release>(),
        "A move of the vessel (hawser move): to the pose `to` or by the increment `by`, each "
        "(x1 north, x2 east, heading) or all six (x1, x2, x3, roll, pitch, heading), global [m, "
        "rad]; how 'locked' (winches locked: the lines keep their lengths), 'winches' (the "
        "winches run: 3-DOF, three values) or 'reset' (lines re-placed by their INILIN); "
        "from_equilibrium: start from the case's equilibrium instead of the mooring file's "
        "position; equilibrium: then solve the equilibrium of the moved system. NotApplicable "
        "for a move the mode cannot make (a winch run longer than the top segment).");
}

} // namespace

void bind_optimise(py::module_& m) {
    bind_optimisation(m);
    bind_move(m);
}

} // namespace hawser::python
