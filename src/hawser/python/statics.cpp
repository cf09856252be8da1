// The mooring-system statics (manual 3.7): hawser.equilibrium, stiffness, restoring and
// transient. Each releases the GIL while it computes.

#include "hawser/analysis/statics.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/core/error.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/positioning_report.hpp"
#include "hawser/report/transient_report.hpp"

namespace hawser::python {

namespace {

struct PyEquilibrium {
    analysis::EquilibriumAnalysis analysis;
};

struct PyStiffness {
    analysis::StiffnessAnalysis analysis;
};

/// A restoring curve and the lines of the system it was computed on (its JSON names them).
struct PyRestoring {
    analysis::RestoringAnalysis analysis;
    std::vector<mooring::LineState> lines;
};

/// A transient, its options (its JSON names them) and the case it ran on (whose system the
/// final position's case takes).
struct PyTransient {
    analysis::TransientAnalysis analysis;
    mooring::TransientOptions options;
    PyCase ran_on;
};

Eigen::MatrixXd dof_matrix(const Mat6& full, DofModel dof) {
    const auto ix = dof.components();
    const auto n = static_cast<Eigen::Index>(ix.size());
    Eigen::MatrixXd k(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            k(i, j) = full(ix[static_cast<std::size_t>(i)], ix[static_cast<std::size_t>(j)]);
    return k;
}

py::array_t<double> line_tensions(const mooring::Equilibrium& e) {
    std::vector<double> t;
    for (const auto& l : e.forces.mooring.lines)
        t.push_back(l.intact ? l.solution.fairlead_tension : 0.0);
    return to_array(t);
}

std::vector<int> line_numbers(const mooring::Equilibrium& e) {
    std::vector<int> n;
    for (const auto& l : e.forces.mooring.lines)
        n.push_back(l.number);
    return n;
}

void bind_equilibrium(py::module_& m) {
    py::class_<PyEquilibrium> cls(
        m, "Equilibrium", "The equilibrium of the moored vessel in a sea state (manual 3.7.5).");
    add_status(cls);
    cls.def_property_readonly(
           "pose",
           [](const PyEquilibrium& r) { return Vec6(r.analysis.equilibrium.solution.pose); },
           "(x1 north, x2 east, x3 down, roll, pitch, heading), global [m, rad]")
        .def_property_readonly(
            "offset",
            [](const PyEquilibrium& r) { return Vec2(r.analysis.equilibrium.offset); },
            "(north, east) from the initial position [m]")
        .def_property_readonly(
            "offset_distance",
            [](const PyEquilibrium& r) { return r.analysis.equilibrium.offset_distance; },
            "[m]")
        .def_property_readonly(
            "offset_direction",
            [](const PyEquilibrium& r) { return r.analysis.equilibrium.offset_direction; },
            "global, from north clockwise, in [0, 2 pi) [rad]")
        .def_property_readonly(
            "residual",
            [](const PyEquilibrium& r) { return Vec6(r.analysis.equilibrium.solution.residual); },
            "the force left at the pose, vessel axes [N, N m]")
        .def_property_readonly(
            "iterations",
            [](const PyEquilibrium& r) { return r.analysis.equilibrium.solution.iterations; },
            "of the equilibrium solver")
        .def_property_readonly(
            "mooring_force",
            [](const PyEquilibrium& r) {
                return Vec6(r.analysis.equilibrium.forces.mooring.force);
            },
            "of the lines on the vessel, vessel axes [N, N m]")
        .def_property_readonly(
            "line_numbers",
            [](const PyEquilibrium& r) { return line_numbers(r.analysis.equilibrium); },
            "the order of line_tensions")
        .def_property_readonly(
            "line_tensions",
            [](const PyEquilibrium& r) { return line_tensions(r.analysis.equilibrium); },
            "fairlead tension of each line, 0 for a broken one [N]")
        .def(
            "to_dict",
            [](const PyEquilibrium& r) {
                return to_python(report::equilibrium_json(
                    r.analysis.equilibrium, r.analysis.dof, r.analysis.reference_point));
            },
            "the command line's `equilibrium --json` (SI)");
    m.def(
        "equilibrium",
        [](const PyCase& c, std::optional<Vec3> reference_point) {
            analysis::EquilibriumRequest request;
            request.system = c.variant;
            request.reference_point = reference_point;
            return PyEquilibrium{analysis::equilibrium(c.loaded, request)};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("reference_point") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The equilibrium of the case in its sea state. reference_point: vessel axes [m] whose "
        "offset and force are reported (default: the ATA's reference point).");
}

void bind_stiffness(py::module_& m) {
    py::class_<PyStiffness> cls(
        m, "Stiffness", "The positioning system's stiffness (lines and ATA), manual 3.7.2.");
    add_status(cls);
    cls.def_property_readonly(
           "matrix",
           [](const PyStiffness& r) { return dof_matrix(r.analysis.stiffness, r.analysis.dof); },
           "n x n in the order of `order` (3 or 6 DOF) [N/m, N/rad, N m/m, N m/rad]")
        .def_property_readonly(
            "full",
            [](const PyStiffness& r) { return Mat6(r.analysis.stiffness); },
            "6 x 6 (zero outside the DOF model's entries)")
        .def_property_readonly(
            "order",
            [](const PyStiffness& r) {
                return to_python(report::force_order_json(r.analysis.dof));
            },
            "the components: ['surge', 'sway', 'yaw'] or all six")
        .def_property_readonly(
            "axes",
            [](const PyStiffness& r) {
                return r.analysis.axes == mooring::StiffnessAxes::global ? "global" : "vessel";
            },
            "'vessel' or 'global'")
        .def_property_readonly(
            "pose", [](const PyStiffness& r) { return Vec6(r.analysis.pose); }, "[m, rad]")
        .def(
            "to_dict",
            [](const PyStiffness& r) {
                return to_python(report::stiffness_json(r.analysis.stiffness, r.analysis.dof));
            },
            "the command line's `stiffness --json` (SI)");
    m.def(
        "stiffness",
        [](const PyCase& c, const std::string& axes) {
            if (axes != "vessel" && axes != "global")
                throw invalid_value("axes", "expects 'vessel' or 'global', not '" + axes + "'");
            analysis::StiffnessRequest request;
            request.system = c.variant;
            request.axes =
                axes == "global" ? mooring::StiffnessAxes::global : mooring::StiffnessAxes::vessel;
            return PyStiffness{analysis::stiffness(c.loaded, request)};
        },
        py::arg("case"),
        py::arg("axes") = "vessel",
        py::call_guard<py::gil_scoped_release>(),
        "The positioning system's stiffness at the mooring file's position. axes 'vessel': "
        "-dF/d(body translation, rotation), force in vessel axes; 'global': the same in "
        "inertial axes, the form of published mooring matrices.");
}

void bind_restoring(py::module_& m) {
    py::class_<PyRestoring> cls(
        m, "Restoring", "A restoring curve of the positioning system (manual 3.7.1).");
    add_status(cls);
    const auto points = [](const PyRestoring& r) -> const auto& {
        return r.analysis.points;
    };
    cls.def_property_readonly(
           "offsets",
           [=](const PyRestoring& r) {
               std::vector<double> x;
               for (const auto& p : points(r))
                   x.push_back(p.offset);
               return to_array(x);
           },
           "[m] along `direction`, or heading rotations [rad] of a yaw curve")
        .def_property_readonly(
            "direction",
            [](const PyRestoring& r) { return r.analysis.direction; },
            "global, from north clockwise [rad]")
        .def_property_readonly(
            "yaw", [](const PyRestoring& r) { return r.analysis.yaw; }, "a yaw curve")
        .def_property_readonly(
            "force",
            [=](const PyRestoring& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& p : points(r))
                    rows.emplace_back(p.force.data(), p.force.data() + 6);
                return to_array(rows, 6);
            },
            "lines + thrusters, vessel axes, one row of six per point [N, N m]")
        .def_property_readonly(
            "poses",
            [=](const PyRestoring& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& p : points(r))
                    rows.emplace_back(p.pose.data(), p.pose.data() + 6);
                return to_array(rows, 6);
            },
            "global [m, rad], one row per point")
        .def_property_readonly(
            "line_numbers",
            [](const PyRestoring& r) { return r.analysis.line_numbers; },
            "the order of the columns of `tensions`")
        .def_property_readonly(
            "tensions",
            [=](const PyRestoring& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& p : points(r))
                    rows.push_back(p.tensions);
                return to_array(rows, r.analysis.line_numbers.size());
            },
            "fairlead tension per point and line, 0 broken or failed [N]")
        .def_property_readonly(
            "ok",
            [=](const PyRestoring& r) {
                std::vector<bool> ok;
                for (const auto& p : points(r))
                    ok.push_back(p.ok);
                return ok;
            },
            "per point: every intact line solved")
        .def_property_readonly(
            "failed_points",
            [](const PyRestoring& r) { return r.analysis.failed_points; },
            "points where an intact line did not solve")
        .def(
            "to_dict",
            [](const PyRestoring& r) {
                const auto& a = r.analysis;
                return to_python(a.yaw ? report::yaw_restoring_json(a.points, r.lines)
                                       : report::restoring_json(a.direction, a.points, r.lines));
            },
            "the command line's `restoring --json` (SI)")
        .def(
            "to_csv",
            [](const PyRestoring& r) {
                const auto& a = r.analysis;
                return a.yaw ? report::yaw_restoring_csv(a.points, r.lines)
                             : report::restoring_csv(a.points, r.lines);
            },
            "the command line's `restoring --csv` (SI)");
    m.def(
        "restoring",
        [](const PyCase& c, double direction, const std::vector<double>& offsets, bool yaw) {
            analysis::RestoringRequest request;
            request.system = c.variant;
            request.direction = direction;
            request.offsets = offsets;
            request.yaw = yaw;
            return PyRestoring{analysis::restoring(c.loaded, request),
                               c.loaded.positioning().lines};
        },
        py::arg("case"),
        py::arg("direction") = 0.0,
        py::arg("offsets") = std::vector<double>{},
        py::kw_only(),
        py::arg("yaw") = false,
        py::call_guard<py::gil_scoped_release>(),
        "The restoring force of the positioning system with the vessel moved from the mooring "
        "file's position by each of `offsets` [m] along the global `direction` (from north "
        "clockwise [rad]), heading unchanged; with yaw=True the offsets are heading rotations "
        "[rad] and the moment is the curve's.");
}

mooring::TimeIntegrationOptions integration(double time_step, double duration, bool rk4) {
    mooring::TimeIntegrationOptions o;
    o.time_step = time_step;
    o.duration = duration;
    o.integrator = rk4 ? mooring::Integrator::runge_kutta_4 : mooring::Integrator::modified_euler;
    return o;
}

py::array_t<double> rows6(const std::vector<Vec6>& v) {
    std::vector<std::vector<double>> rows;
    for (const auto& p : v)
        rows.emplace_back(p.data(), p.data() + 6);
    return to_array(rows, 6);
}

void bind_transient(py::module_& m) {
    py::class_<PyTransient> cls(
        m,
        "Transient",
        "The transient motion after lines break at the intact equilibrium (manual 3.7.10).");
    add_status(cls);
    const auto run = [](const PyTransient& r) -> const mooring::TransientResult& {
        return r.analysis.transient;
    };
    cls.def_property_readonly(
           "time", [=](const PyTransient& r) { return to_array(run(r).time); }, "[s]")
        .def_property_readonly(
            "pose",
            [=](const PyTransient& r) { return rows6(run(r).pose); },
            "global pose per step (x1, x2, x3, roll, pitch, heading) [m, rad]")
        .def_property_readonly(
            "point",
            [=](const PyTransient& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& p : run(r).point)
                    rows.emplace_back(p.data(), p.data() + 3);
                return to_array(rows, 3);
            },
            "global position of the followed point per step [m]")
        .def_property_readonly(
            "line_numbers",
            [=](const PyTransient& r) { return run(r).line_numbers; },
            "the order of the rows of `tensions`")
        .def_property_readonly(
            "tensions",
            [=](const PyTransient& r) { return to_array(run(r).tensions, run(r).time.size()); },
            "fairlead tension per line (rows) and step (columns), 0 broken [N]")
        .def_property_readonly(
            "max_tension",
            [=](const PyTransient& r) {
                const auto& e = run(r).max_tension;
                return py::make_tuple(e.value, e.time, e.line);
            },
            "(tension [N], time [s], line) of the largest fairlead tension")
        .def_property_readonly(
            "final_pose",
            [=](const PyTransient& r) { return Vec6(run(r).final_pose); },
            "where the vessel is at the end of the run [m, rad]")
        .def_property_readonly(
            "intact_pose",
            [](const PyTransient& r) { return Vec6(r.analysis.intact.solution.pose); },
            "the intact equilibrium where the lines break [m, rad]")
        .def(
            "to_dict",
            [=](const PyTransient& r) -> py::object {
                if (!r.analysis.intact.ok()) return py::none();
                nlohmann::json j = report::transient_json(run(r), r.options);
                const auto& maximum = r.analysis.tension_maximum;
                j["max_tension_with_motion"] =
                    maximum ? report::transient_tension_json(*maximum) : nlohmann::json();
                return to_python(j);
            },
            "the command line's `transient --json` (SI); None when the intact equilibrium "
            "failed (the command line then writes no JSON)")
        .def(
            "to_csv",
            [=](const PyTransient& r) -> py::object {
                if (!r.analysis.intact.ok()) return py::none();
                return py::str(report::transient_csv(run(r)));
            },
            "the command line's `transient --csv` (the time series and the point's trajectory, "
            "SI); None when to_dict() is")
        .def(
            "final_case",
            [](const PyTransient& r) {
                return case_with_mooring(r.ran_on, r.analysis.final_system);
            },
            "The case with the vessel remaining in its last position (manual 3.7.10; the "
            "command line's --keep-final): the lines placed there, the broken ones INTACT = 0; "
            "None when the run has no final position (the intact equilibrium failed).")
        .def(
            "write_final",
            [](const PyTransient& r, const std::filesystem::path& path) {
                write_mooring_system(r.analysis.final_system,
                                     path,
                                     "transient: the run has no final position to write (the "
                                     "intact equilibrium failed)");
            },
            py::arg("path"),
            "Writes the system at the final position as a mooring file (.mim) to `path`: the file "
            "of `hawser transient --keep-final FILE`. NotApplicable when final_case() is None; "
            "InputError when the file cannot be written.");
    m.def(
        "transient",
        [](const PyCase& c,
           const std::vector<int>& broken,
           double time_step,
           double duration,
           bool rk4,
           std::optional<Vec3> point,
           double direction,
           std::optional<Vec3> fixed_point,
           bool tension_with_motion) {
            analysis::TransientRequest request;
            request.system = c.variant;
            mooring::TransientOptions& o = request.transient;
            o.broken_lines = broken;
            o.integration = integration(time_step, duration, rk4);
            o.point = point.value_or(Vec3::Zero());
            o.offset_direction = direction;
            o.fixed_point = fixed_point;
            request.tension_with_motion = tension_with_motion;
            (void)mooring::step_count(o.integration); // refuses a bad run before it starts
            return PyTransient{analysis::transient(c.loaded, request), o, c};
        },
        py::arg("case"),
        py::arg("broken"),
        py::kw_only(),
        py::arg("time_step") = mooring::TimeIntegrationOptions{}.time_step,
        py::arg("duration") = mooring::TimeIntegrationOptions{}.duration,
        py::arg("rk4") = false,
        py::arg("point") = py::none(),
        py::arg("direction") = 0.0,
        py::arg("fixed_point") = py::none(),
        py::arg("tension_with_motion") = true,
        py::call_guard<py::gil_scoped_release>(),
        "The motion after the lines `broken` break at t = 0 with the vessel at rest in its "
        "intact equilibrium: time_step and duration [s], rk4 (else modified Euler), the "
        "followed point (vessel axes [m]), the direction of its offset (global, from north "
        "[rad]), a fixed point (global [m]); with tension_with_motion the largest tension with "
        "the significant WF and LF motion added. Raises InputError for a case without vessel "
        "mass.");
}

} // namespace

void bind_statics(py::module_& m) {
    bind_equilibrium(m);
    bind_stiffness(m);
    bind_restoring(m);
    bind_transient(m);
}

} // namespace hawser::python
