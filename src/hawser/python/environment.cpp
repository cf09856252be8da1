// The environment of a case and the case itself checked: hawser.spectrum (the spectra and their
// moments, manual 3.4.2), hawser.forces (the static external forces, 3.7.3) and hawser.check
// (every problem of a case file and what it names). Each releases the GIL while it computes.

#include "hawser/analysis/environment.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/analysis/check.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/environment_line.hpp"
#include "hawser/io/frequency_grid.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/check_report.hpp"
#include "hawser/report/environment_report.hpp"
#include "hawser/report/forces_report.hpp"
#include "hawser/report/json.hpp"

namespace hawser::python {

namespace {

/// The command line's default grids of `spectrum` (cli/cmd_spectrum.cpp), read by the same
/// reader so that the values are the same to the last bit: the wave-frequency range of
/// moored-vessel analyses [rad/s], and the gust range up to the ISO spectrum's cut-off [Hz].
constexpr std::string_view spectrum_default_omega = "0.02:2.0:0.02";
constexpr std::string_view spectrum_default_frequency = "0.001:0.5:0.001";

struct PySpectrum {
    analysis::SpectrumAnalysis analysis;
};

struct PyForces {
    analysis::ForcesAnalysis analysis;
    report::ExternalForces table;
};

struct PyCheck {
    analysis::CaseCheck check;
};

/// A grid given in Python: at most as many points as the command line's, finite, > 0.
std::vector<double> spectrum_grid(const std::optional<std::vector<double>>& given,
                                  std::string_view fallback,
                                  const char* field) {
    if (!given) return io::parse_grid(field, fallback, io::grid_limits::spectrum);
    if (given->empty() || given->size() > io::grid_limits::spectrum.points)
        throw invalid_value(
            field, "expects 1 to " + std::to_string(io::grid_limits::spectrum.points) + " values");
    for (double v : *given)
        if (!(v > 0.0) || !std::isfinite(v)) throw invalid_value(field, "expects values > 0");
    return *given;
}

py::object wave_system(const std::optional<env::WaveSystemSummary>& s) {
    if (!s) return py::none();
    py::dict d;
    d["density"] = to_array(s->density);
    d["m0"] = s->m0;
    d["m1"] = s->m1;
    d["m2"] = s->m2;
    d["Tz"] = s->Tz;
    d["Tm01"] = s->Tm01;
    d["Hm0"] = s->Hm0;
    d["peak_omega"] = s->peak ? py::object(py::float_(s->peak->omega)) : py::object(py::none());
    return d;
}

void bind_spectrum(py::module_& m) {
    py::class_<PySpectrum> cls(m,
                               "Spectrum",
                               "The wave, swell and wind spectra of a sea state and their "
                               "moments (manual 3.4.2, LIST SPECTRA).");
    add_status(cls);
    cls.def_property_readonly(
           "omega",
           [](const PySpectrum& r) { return to_array(r.analysis.summary.omega); },
           "the wave grid [rad/s]")
        .def_property_readonly(
            "frequencies",
            [](const PySpectrum& r) { return to_array(r.analysis.summary.frequencies_hz); },
            "the wind grid [Hz]")
        .def_property_readonly(
            "waves",
            [](const PySpectrum& r) { return wave_system(r.analysis.summary.waves); },
            "None without waves; else density S(omega) on `omega` [m^2 s/rad], m0 [m^2], m1 "
            "[m^2 rad/s], m2 [m^2 rad^2/s^2], Tz, Tm01 [s], Hm0 [m], peak_omega [rad/s]")
        .def_property_readonly(
            "swell",
            [](const PySpectrum& r) { return wave_system(r.analysis.summary.swell); },
            "the same for the swell")
        .def_property_readonly(
            "wind",
            [](const PySpectrum& r) -> py::object {
                const auto& w = r.analysis.summary.wind;
                if (!w) return py::none();
                py::dict d;
                d["density"] = to_array(w->density_hz);
                d["U10"] = w->U10;
                d["speed"] = w->speed;
                d["reference_height"] = w->reference_height;
                d["variance"] = w->variance;
                return d;
            },
            "None without a wind spectrum; else density S(f) on `frequencies` [(m/s)^2/Hz], "
            "U10, speed (at the reference height) [m/s], reference_height [m], variance "
            "[(m/s)^2]")
        .def(
            "to_dict",
            [](const PySpectrum& r) {
                return to_python(report::spectrum_json(r.analysis.summary));
            },
            "the command line's `spectrum --json` (SI)")
        .def(
            "to_csv",
            [](const PySpectrum& r) { return report::spectrum_csv(r.analysis.summary); },
            "the command line's `spectrum --csv` (the tables, SI)");
    m.def(
        "spectrum",
        [](const std::optional<PyCase>& c,
           const std::optional<std::string>& environment,
           const std::optional<std::vector<double>>& omega,
           const std::optional<std::vector<double>>& frequencies) {
            if (c.has_value() == environment.has_value())
                throw invalid_value("environment", "give a case or an environment line");
            env::SeaState sea_state;
            if (c) {
                if (!c->loaded.file().environment)
                    throw invalid_value("case", "the case has no environment; give one");
                sea_state = c->loaded.sea_state();
            } else {
                io::EnvironmentLineOptions options;
                options.label = "environment";
                sea_state = io::read_environment_groups(
                    *environment, env::SeaState{}, SourceLocation{"environment", 1, 1}, options);
            }
            return PySpectrum{analysis::spectrum(
                sea_state,
                {spectrum_grid(omega, spectrum_default_omega, "omega"),
                 spectrum_grid(frequencies, spectrum_default_frequency, "frequencies")})};
        },
        py::arg("case") = py::none(),
        py::kw_only(),
        py::arg("environment") = py::none(),
        py::arg("omega") = py::none(),
        py::arg("frequencies") = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The spectra of the case's sea state, or of `environment` (an LTS keyword line, 'WA JO "
        "10 14'), and their moments (hawser spectrum): waves and swell on `omega` [rad/s] "
        "(default 0.02 to 2 every 0.02), the wind on `frequencies` [Hz] (default 0.001 to 0.5 "
        "every 0.001).");
}

void bind_forces(py::module_& m) {
    py::class_<PyForces> cls(m,
                             "Forces",
                             "The static external forces on the vessel at the mooring file's "
                             "position (manual 3.7.3), vessel axes.");
    add_status(cls);
    cls.def_property_readonly(
           "order",
           [](const PyForces& r) { return to_python(report::force_order_json(r.table.dof)); },
           "the components of each force: ['surge', 'sway', 'yaw'] or all six")
        .def_property_readonly(
            "pose",
            [](const PyForces& r) { return Vec6(r.table.pose); },
            "the mooring file's vessel position, global [m, rad]")
        .def_property_readonly(
            "sources",
            [](const PyForces& r) {
                py::dict d;
                for (const auto& row : r.table.rows)
                    if (row.present) d[py::str(row.key)] = Vec6(row.force);
                return d;
            },
            "per source present ('wind', 'current', 'wave_drift', 'fixed', 'thrusters') its "
            "force, all six components, vessel axes [N, N m]")
        .def_property_readonly(
            "total",
            [](const PyForces& r) { return Vec6(r.table.total()); },
            "the sum of the sources, six components [N, N m]")
        .def_property_readonly(
            "direction",
            [](const PyForces& r) { return r.table.direction(); },
            "global direction towards which the horizontal total acts, from north [rad]")
        .def(
            "to_dict",
            [](const PyForces& r) { return to_python(report::external_forces_json(r.table)); },
            "the command line's `forces --json` (SI)");
    m.def(
        "forces",
        [](const PyCase& c) {
            // The thrust is that of the case's own positioning system.
            if (!c.variant.is_as_loaded())
                throw NotApplicable("forces: the thrust is the case's as loaded: call it without "
                                    "with_broken_lines or with_ata(False)");
            auto r = analysis::forces(c.loaded);
            auto table = report::external_forces(r.environment, r.pose, r.dof, r.thrust);
            return PyForces{std::move(r), std::move(table)};
        },
        py::arg("case"),
        py::call_guard<py::gil_scoped_release>(),
        "The static external forces of the case's sea state on its vessel at the mooring file's "
        "position, and the thrusters' (hawser forces). Without a vessel only the fixed force "
        "acts (a warning says so).");
}

void bind_check(py::module_& m) {
    py::class_<PyCheck>(m,
                        "Check",
                        "A case file and everything it names read part by part: every problem, "
                        "not only the first.")
        .def_property_readonly(
            "ok", [](const PyCheck& r) { return r.check.ok(); }, "no problem found")
        .def_property_readonly(
            "problems",
            [](const PyCheck& r) { return r.check.problems; },
            "every error found, located ('file:line:column: error: ...')")
        .def_property_readonly(
            "warnings", [](const PyCheck& r) { return r.check.warnings; }, "of every reader")
        .def_property_readonly(
            "lines",
            [](const PyCheck& r) -> py::object {
                if (!r.check.mooring) return py::none();
                return py::int_(r.check.mooring->lines);
            },
            "the mooring file's lines; None when it could not be read")
        .def_property_readonly(
            "lines_initialised",
            [](const PyCheck& r) -> py::object {
                if (!r.check.mooring) return py::none();
                return py::int_(r.check.mooring->lines_initialised);
            },
            "the lines that solve at their initial position")
        .def_property_readonly(
            "vessel_mass",
            [](const PyCheck& r) -> py::object {
                if (!r.check.vessel || !r.check.vessel->mass) return py::none();
                return py::float_(*r.check.vessel->mass);
            },
            "M11 [kg]; None without a vessel or its mass")
        .def(
            "report",
            [](const PyCheck& r) { return report::check_report(r.check); },
            "the command line's `check` output (its standard output)")
        .def(
            "diagnostics",
            [](const PyCheck& r) { return report::check_diagnostics(r.check); },
            "the warnings and the problems, one a line (the command line's error stream)");
    m.def(
        "check",
        [](const std::filesystem::path& path) { return PyCheck{analysis::check_case(path)}; },
        py::arg("path"),
        py::call_guard<py::gil_scoped_release>(),
        "Checks the case file `path` and everything it names (hawser check), collecting every "
        "problem. InputError only when the case file itself cannot be read.");
    m.def(
        "check",
        [](const PyCase& c) { return PyCheck{analysis::check_case(c.loaded.file().path)}; },
        py::arg("case"),
        py::call_guard<py::gil_scoped_release>(),
        "The same of the file a case was loaded from.");
}

} // namespace

void bind_environment(py::module_& m) {
    bind_spectrum(m);
    bind_forces(m);
    bind_check(m);
}

} // namespace hawser::python
