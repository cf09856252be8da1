// The vessel in a sea state: hawser.motion (manual 3.5.1) and hawser.tension (manual 3.7.6,
// 3.7.7). Each releases the GIL while it computes.

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/motion_report.hpp"
#include "hawser/report/tension_report.hpp"

namespace hawser::python {

namespace {

/// A motion and the case's wave-drift damping label, which its JSON names.
struct PyMotion {
    analysis::MotionAnalysis analysis;
    std::string wave_drift_damping;
};

struct PyTension {
    analysis::TensionAnalysis analysis;
};

/// Marks a component a part of the motion lacks (LF heave in 3 DOF, a part not asked for).
constexpr double absent = std::numeric_limits<double>::quiet_NaN();

/// One statistic of each of the six components at the origin; NaN where it is absent.
template <class Pick> Vec6 per_component(const response::MotionResult& motion, Pick pick) {
    Vec6 v;
    for (std::size_t j = 0; j < motion.components.size(); ++j)
        v(static_cast<Eigen::Index>(j)) = pick(motion.components[j]).value_or(absent);
    return v;
}

py::dict spectra_dict(const analysis::MotionSpectra& s) {
    py::dict d;
    d["wf_omega"] = to_array(s.wf_omega);
    d["wf"] = to_array(s.wf, s.wf_omega.size());
    d["lf_omega"] = to_array(s.lf_omega);
    d["lf_dofs"] = s.lf_dofs;
    d["lf_wave"] = to_array(s.lf_wave, s.lf_omega.size());
    d["lf_wind"] = to_array(s.lf_wind, s.lf_omega.size());
    return d;
}

response::MotionOptions motion_options(const PyCase& c,
                                       std::optional<bool> wf,
                                       std::optional<bool> lf,
                                       std::optional<Vec3> point,
                                       std::optional<double> direction) {
    response::MotionOptions o = c.loaded.file().motion_options;
    if (wf) o.wf = *wf;
    if (lf) o.lf = *lf;
    if (point) {
        o.point = *point;
        o.direction.reset(); // the case's direction belonged to its point
    }
    if (direction) {
        if (!o.point)
            throw invalid_value("direction", "needs a point (point= or [motion] point_m)");
        o.direction = *direction;
    }
    return o;
}

void bind_motion(py::module_& m) {
    py::class_<PyMotion> cls(m,
                             "Motion",
                             "The vessel's WF and LF motion statistics about its equilibrium "
                             "(manual 3.5.1). Components in the order surge, sway, heave, roll, "
                             "pitch, yaw [m, rad]; NaN where a part is absent.");
    add_status(cls);
    const auto result = [](const PyMotion& r) -> const response::MotionResult& {
        return r.analysis.motion;
    };
    cls.def_property_readonly(
           "mean_pose",
           [](const PyMotion& r) { return Vec6(r.analysis.equilibrium.solution.pose); },
           "the equilibrium the motion is about, global [m, rad]")
        .def_property_readonly(
            "wf_std",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.wf ? std::optional(c.wf->position.sigma) : std::nullopt;
                });
            },
            "WF standard deviation per component [m, rad]")
        .def_property_readonly(
            "wf_max",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.wf ? std::optional(c.wf->position.extreme.value) : std::nullopt;
                });
            },
            "WF maximum per component, the statistic of the options [m, rad]")
        .def_property_readonly(
            "wf_velocity_std",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.wf ? std::optional(c.wf->velocity.sigma) : std::nullopt;
                });
            },
            "WF velocity standard deviation per component (the command line's --velocity) "
            "[m/s, rad/s]")
        .def_property_readonly(
            "wf_velocity_max",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.wf ? std::optional(c.wf->velocity.extreme.value) : std::nullopt;
                });
            },
            "WF velocity maximum per component, the statistic of the options [m/s, rad/s]")
        .def_property_readonly(
            "wf_acceleration_std",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.wf ? std::optional(c.wf->acceleration.sigma) : std::nullopt;
                });
            },
            "WF acceleration standard deviation per component (the command line's "
            "--acceleration) [m/s^2, rad/s^2]")
        .def_property_readonly(
            "wf_acceleration_max",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.wf ? std::optional(c.wf->acceleration.extreme.value) : std::nullopt;
                });
            },
            "WF acceleration maximum per component [m/s^2, rad/s^2]")
        .def_property_readonly(
            "lf_std",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.lf ? std::optional(c.lf->sigma) : std::nullopt;
                });
            },
            "LF standard deviation per component [m, rad]")
        .def_property_readonly(
            "lf_max",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) {
                    return c.lf ? std::optional(c.lf->max) : std::nullopt;
                });
            },
            "LF maximum per component (2.63) [m, rad]")
        .def_property_readonly(
            "total_max",
            [=](const PyMotion& r) {
                return per_component(result(r), [](const auto& c) { return c.total_max; });
            },
            "WF + LF maximum per component (2.64) [m, rad]")
        .def_property_readonly(
            "lf_failed",
            [](const PyMotion& r) { return r.analysis.lf_failed; },
            "the LF analysis was asked for and did not converge")
        .def(
            "spectra",
            [=](const PyMotion& r) { return spectra_dict(analysis::motion_spectra(result(r))); },
            "The spectra behind the statistics: wf_omega [rad/s] and wf (6 x n, surge ... yaw, "
            "[m^2 s/rad, rad^2 s/rad]); lf_omega [rad/s], lf_dofs (the LF model's components) "
            "and lf_wave, lf_wind (one row per LF DOF: driven by wave drift, by wind gusts). "
            "Empty arrays for a part the motion lacks.")
        .def(
            "matrices",
            [=](const PyMotion& r) -> py::object {
                if (!r.analysis.equilibrium.ok() || !result(r).lf) return py::none();
                report::MotionReportOptions shown;
                shown.matrices = true;
                const auto j = report::motion_json(result(r), shown, &r.analysis.equilibrium);
                return j.contains("matrices") ? to_python(j["matrices"]) : py::none();
            },
            "The LF model matrices (the command line's --matrices): {'dofs', 'M' [kg, kg m^2], "
            "'C' (damping) [N s/m, N m s/rad], 'K' (stiffness) [N/m, N m/rad], 'parts' (what "
            "each is made of), 'eigenvectors'}, the entry 'matrices' of to_dict(matrices=True); "
            "None without an LF analysis")
        .def(
            "to_dict",
            [=](const PyMotion& r, bool matrices) -> py::object {
                if (!r.analysis.equilibrium.ok()) return py::none();
                report::MotionReportOptions shown;
                shown.wave_drift_damping = r.wave_drift_damping;
                shown.matrices = matrices;
                return to_python(report::motion_json(result(r), shown, &r.analysis.equilibrium));
            },
            py::kw_only(),
            py::arg("matrices") = false,
            "the command line's `motion --json` (SI), with matrices=True that of `motion --json "
            "--matrices`; None when the equilibrium failed (the command line then writes no "
            "JSON). The velocity and acceleration statistics are in it either way (--velocity "
            "and --acceleration add tables to the text report only).");
    m.def(
        "motion",
        [](const PyCase& c,
           std::optional<bool> wf,
           std::optional<bool> lf,
           std::optional<Vec3> point,
           std::optional<double> direction) {
            analysis::MotionRequest request;
            request.system = c.variant;
            request.options = motion_options(c, wf, lf, point, direction);
            return PyMotion{analysis::motion(c.loaded, request),
                            report::wave_drift_damping_label(c.loaded.file().force_options)};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("wf") = py::none(),
        py::arg("lf") = py::none(),
        py::arg("point") = py::none(),
        py::arg("direction") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The motion of the case's vessel in its sea state about the equilibrium, with the case "
        "file's [statistics] and [motion] options; wf, lf switch the parts, point (vessel axes "
        "[m]) and direction (vessel axes, from x1 towards x2 [rad]) replace the case's. Raises "
        "InputError for a case without vessel, RAOs (WF) or mass (LF).");
}

std::vector<double> per_line(const tension::TensionResult& t,
                             double (*pick)(const tension::LineTension&)) {
    std::vector<double> v;
    for (const auto& l : t.lines)
        v.push_back(pick(l));
    return v;
}

void bind_tension(py::module_& m) {
    py::class_<PyTension> cls(m,
                              "Tension",
                              "Every intact line's maximum and minimum tension, segment "
                              "tensions and anchor load in the sea state (manual 3.7.6) [N].");
    add_status(cls);
    const auto result = [](const PyTension& r) -> const tension::TensionResult& {
        return r.analysis.tension;
    };
    cls.def_property_readonly(
           "line_numbers",
           [=](const PyTension& r) {
               std::vector<int> n;
               for (const auto& l : result(r).lines)
                   n.push_back(l.line);
               return n;
           },
           "the order of the per-line arrays")
        .def_property_readonly(
            "static",
            [=](const PyTension& r) {
                return to_array(per_line(
                    result(r), [](const tension::LineTension& l) { return l.max.static_tension; }));
            },
            "fairlead tension at the mean position [N]")
        .def_property_readonly(
            "max_total",
            [=](const PyTension& r) {
                return to_array(
                    per_line(result(r), [](const tension::LineTension& l) { return l.max.total; }));
            },
            "largest fairlead tension: static + LF + WF [N]")
        .def_property_readonly(
            "min_total",
            [=](const PyTension& r) {
                return to_array(
                    per_line(result(r), [](const tension::LineTension& l) { return l.min.total; }));
            },
            "least fairlead tension (at least 0) [N]")
        .def_property_readonly(
            "safety_factor",
            [=](const PyTension& r) {
                return to_array(per_line(result(r), [](const tension::LineTension& l) {
                    return l.safety_factor.value_or(absent);
                }));
            },
            "breaking strength / largest tension, NaN when unknown [-]")
        .def_property_readonly(
            "mean_pose",
            [](const PyTension& r) { return Vec6(r.analysis.equilibrium.solution.pose); },
            "the equilibrium [m, rad]")
        .def(
            "to_dict",
            [=](const PyTension& r) -> py::object {
                if (!r.analysis.equilibrium.ok() || (result(r).lines.empty() && !r.analysis.ok()))
                    return py::none();
                return to_python(report::tension_json(result(r)));
            },
            "the command line's `tension --json` (SI); None when the equilibrium or the LF "
            "motion failed (the command line then writes no JSON)")
        .def(
            "to_csv",
            [=](const PyTension& r) -> py::object {
                if (!r.analysis.equilibrium.ok() || (result(r).lines.empty() && !r.analysis.ok()))
                    return py::none();
                return py::str(report::tension_csv(result(r)));
            },
            "the command line's `tension --csv` (one row per line and place, tensions in kN); "
            "None when to_dict() is");
    m.def(
        "tension",
        [](const PyCase& c, std::optional<std::string> method, std::optional<int> line) {
            analysis::TensionRequest request;
            request.system = c.variant;
            tension::TensionOptions options = c.loaded.file().tension_options;
            if (method) {
                const auto chosen = tension::tension_method(*method);
                if (!chosen)
                    throw invalid_value("method",
                                        "expects quasi-static, sam, external or fem, not '" +
                                            *method + "'");
                // The method asked for is every line's: the case file's per-line choices go.
                options.method = *chosen;
                options.line_methods.clear();
            }
            request.tension = options;
            PyTension r{analysis::tension(c.loaded, request)};
            auto& lines = r.analysis.tension.lines;
            const bool answered =
                r.analysis.equilibrium.ok() && !(lines.empty() && !r.analysis.ok());
            if (line && answered) {
                // As the command line's --line: the other lines' rows go.
                std::erase_if(lines, [&](const auto& t) { return t.line != *line; });
                if (lines.empty())
                    throw invalid_value("line",
                                        "no intact line " + std::to_string(*line) + " in the case");
            }
            return r;
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("method") = py::none(),
        py::arg("line") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The line tensions of the case in its sea state: the equilibrium, the motion about it "
        "and every intact line's tensions. method: 'quasi-static', 'sam' or 'external' for every "
        "line (default: the case file's [tension]); line: only that line's results (the command "
        "line's --line), InputError when the case has no such intact line.");
}

} // namespace

void bind_dynamics(py::module_& m) {
    bind_motion(m);
    bind_tension(m);
}

} // namespace hawser::python
