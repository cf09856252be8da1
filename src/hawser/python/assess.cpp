// The design assessment and the worst environment (docs/user/assess.md): hawser.assess and
// hawser.worst_environment. Each releases the GIL while it computes; the conditions and the
// environments run in parallel inside (oneTBB), as on the command line.

#include "hawser/analysis/assess.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "hawser/analysis/worst_environment.hpp"
#include "hawser/core/error.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/assess_report.hpp"

namespace hawser::python {

namespace {

constexpr double assess_absent = std::numeric_limits<double>::quiet_NaN();

struct PyAssessment {
    analysis::AssessAnalysis analysis;
};

struct PyWorstEnvironment {
    analysis::WorstEnvironmentAnalysis analysis;
};

// The assessment and the sweep turn the case's own system: a case with lines broken or the ATA
// switched off in Python would be assessed as loaded, so it is refused rather than answered.
void require_as_loaded(const PyCase& c, const char* analysis_name) {
    if (!c.variant.is_as_loaded())
        throw NotApplicable(std::string(analysis_name) +
                            " removes and breaks the lines itself: call it on the case as loaded "
                            "(without with_broken_lines or with_ata(False))");
}

template <class Item, class Value>
py::array_t<double> column(const std::vector<Item>& items, Value value) {
    std::vector<double> v;
    v.reserve(items.size());
    for (const auto& item : items)
        v.push_back(value(item));
    return to_array(v);
}

std::optional<std::size_t> index_or_none(const std::optional<std::size_t>& i) {
    return i;
}

void bind_assessment(py::module_& m) {
    py::class_<PyAssessment> cls(m,
                                 "Assessment",
                                 "The design assessment: every (heading, condition) with its "
                                 "lines checked against DNV-OS-E301 or API RP 2SK.");
    add_status(cls);
    const auto conditions = [](const PyAssessment& r) -> const auto& {
        return r.analysis.conditions;
    };
    cls.def_property_readonly(
           "passed",
           [](const PyAssessment& r) { return r.analysis.pass; },
           "every condition passed")
        .def_property_readonly(
            "condition_kinds",
            [=](const PyAssessment& r) {
                std::vector<std::string> kinds;
                for (const auto& c : conditions(r))
                    kinds.emplace_back(assess::to_string(c.condition));
                return kinds;
            },
            "'intact', 'damaged' or 'transient', per condition")
        .def_property_readonly(
            "broken_lines",
            [=](const PyAssessment& r) {
                std::vector<std::optional<int>> lines;
                for (const auto& c : conditions(r))
                    lines.push_back(c.broken_line);
                return lines;
            },
            "the removed or breaking line per condition (None: intact)")
        .def_property_readonly(
            "headings",
            [=](const PyAssessment& r) {
                return column(conditions(r), [](const auto& c) { return c.heading; });
            },
            "wave propagation direction per condition, global [rad]")
        .def_property_readonly(
            "utilisation",
            [=](const PyAssessment& r) {
                return column(conditions(r), [](const auto& c) { return c.utilisation; });
            },
            "the largest utilisation of each condition's lines [-]")
        .def_property_readonly(
            "offset",
            [=](const PyAssessment& r) {
                return column(conditions(r),
                              [](const auto& c) { return c.offset.value_or(assess_absent); });
            },
            "each condition's offset, NaN when not found [m]")
        .def_property_readonly(
            "condition_passed",
            [=](const PyAssessment& r) {
                std::vector<bool> pass;
                for (const auto& c : conditions(r))
                    pass.push_back(c.pass);
                return pass;
            },
            "each condition answered and passed every check")
        .def_property_readonly(
            "governing",
            [](const PyAssessment& r) -> py::object {
                if (!r.analysis.governing) return py::none();
                const auto& g = *r.analysis.governing;
                py::dict d;
                d["condition"] = g.condition;
                d["line"] = g.line;
                d["utilisation"] = g.utilisation;
                return d;
            },
            "the largest utilisation of all: {'condition': index, 'line', 'utilisation'}; None "
            "when no condition answered")
        .def(
            "to_dict",
            [](const PyAssessment& r) { return to_python(report::assess_json(r.analysis)); },
            "the command line's `assess --json` (SI)")
        .def(
            "to_csv",
            [](const PyAssessment& r) { return report::assess_csv(r.analysis); },
            "the command line's `assess --csv`");
    m.def(
        "assess",
        [](const PyCase& c,
           std::optional<std::string> code,
           std::optional<int> consequence_class,
           std::optional<std::vector<double>> headings,
           std::optional<std::string> method,
           bool damaged,
           bool transient,
           int threads) {
            require_as_loaded(c, "assess");
            analysis::AssessRequest request;
            if (code) {
                request.code = assess::design_code(*code);
                if (!request.code)
                    throw invalid_value("code",
                                        "expects dnv-os-e301 or api-rp-2sk, not '" + *code + "'");
            }
            request.consequence_class = consequence_class;
            if (headings) request.headings = *headings;
            if (method) {
                const auto chosen = tension::tension_method(*method);
                if (!chosen)
                    throw invalid_value("method",
                                        "expects quasi-static, sam, external or fem, not '" +
                                            *method + "'");
                auto options = c.loaded.file().tension_options;
                // The method asked for is every line's: the case file's per-line choices go.
                options.method = *chosen;
                options.line_methods.clear();
                request.tension = options;
            }
            request.damaged = damaged;
            request.transient = transient;
            if (threads < 0) throw invalid_value("threads", "expects 0 (all) or a positive count");
            request.threads = threads;
            return PyAssessment{analysis::assess(c.loaded, request)};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("code") = py::none(),
        py::arg("consequence_class") = py::none(),
        py::arg("headings") = py::none(),
        py::arg("method") = py::none(),
        py::arg("damaged") = true,
        py::arg("transient") = true,
        py::arg("threads") = 0,
        py::call_guard<py::gil_scoped_release>(),
        "The design assessment of the case (hawser assess): at each heading (wave propagation "
        "directions, global [rad]; default the case's own) the intact system, every "
        "one-line-damaged system and the transient after each break, checked against code "
        "('dnv-os-e301' or 'api-rp-2sk', default the case file's [assessment]). Raises "
        "NotApplicable for a case with lines broken or the ATA off in Python.");
}

void bind_worst_environment(py::module_& m) {
    py::class_<PyWorstEnvironment> cls(m,
                                       "WorstEnvironment",
                                       "The worst-environment sweep (manual 3.5 item 4): per "
                                       "environment the force, the offset and a line's tension.");
    add_status(cls);
    const auto envs = [](const PyWorstEnvironment& r) -> const auto& {
        return r.analysis.headings;
    };
    cls.def_property_readonly(
           "headings",
           [=](const PyWorstEnvironment& r) {
               return column(envs(r), [](const auto& h) { return h.heading; });
           },
           "wave propagation direction per environment, global [rad]")
        .def_property_readonly(
            "wind_offsets",
            [=](const PyWorstEnvironment& r) {
                return column(envs(r),
                              [](const auto& h) { return h.wind_offset.value_or(assess_absent); });
            },
            "the wind's direction from the waves', NaN where the case's [rad]")
        .def_property_readonly(
            "current_offsets",
            [=](const PyWorstEnvironment& r) {
                return column(envs(r), [](const auto& h) {
                    return h.current_offset.value_or(assess_absent);
                });
            },
            "the current's direction from the waves', NaN where the case's [rad]")
        .def_property_readonly(
            "force",
            [=](const PyWorstEnvironment& r) {
                return column(envs(r),
                              [](const auto& h) { return h.ok() ? h.force : assess_absent; });
            },
            "horizontal environmental force at the equilibrium, NaN without answer [N]")
        .def_property_readonly(
            "offset",
            [=](const PyWorstEnvironment& r) {
                return column(envs(r),
                              [](const auto& h) { return h.offset.value_or(assess_absent); });
            },
            "the equilibrium's offset from the file's position, NaN without answer [m]")
        .def_property_readonly(
            "line_tension",
            [=](const PyWorstEnvironment& r) {
                return column(envs(r),
                              [](const auto& h) { return h.line_tension.value_or(assess_absent); });
            },
            "the chosen line's largest tension, NaN when not asked or without answer [N]")
        .def_property_readonly(
            "worst_force",
            [](const PyWorstEnvironment& r) { return index_or_none(r.analysis.worst_force); },
            "index of the largest force (None: no environment answered)")
        .def_property_readonly(
            "worst_offset",
            [](const PyWorstEnvironment& r) { return index_or_none(r.analysis.worst_offset); },
            "index of the largest offset")
        .def_property_readonly(
            "worst_line_tension",
            [](const PyWorstEnvironment& r) {
                return index_or_none(r.analysis.worst_line_tension);
            },
            "index of the largest line tension (None when no line was asked)")
        .def(
            "to_dict",
            [](const PyWorstEnvironment& r) {
                return to_python(report::worst_environment_json(r.analysis));
            },
            "the command line's `worst-environment --json` (SI)");
    m.def(
        "worst_environment",
        [](const PyCase& c,
           std::optional<std::vector<double>> headings,
           std::optional<std::vector<double>> wind_offsets,
           std::optional<std::vector<double>> current_offsets,
           std::optional<int> line,
           int threads) {
            require_as_loaded(c, "worst_environment");
            analysis::WorstEnvironmentRequest request;
            if (headings) request.headings = *headings;
            if (wind_offsets) request.wind_offsets = *wind_offsets;
            if (current_offsets) request.current_offsets = *current_offsets;
            request.line = line;
            if (threads < 0) throw invalid_value("threads", "expects 0 (all) or a positive count");
            request.threads = threads;
            return PyWorstEnvironment{analysis::worst_environment(c.loaded, request)};
        },
        py::arg("case"),
        py::kw_only(),
        py::arg("headings") = py::none(),
        py::arg("wind_offsets") = py::none(),
        py::arg("current_offsets") = py::none(),
        py::arg("line") = py::none(),
        py::arg("threads") = 0,
        py::call_guard<py::gil_scoped_release>(),
        "The worst environment (hawser worst-environment): the sea state turned to each heading "
        "(global [rad], default a full turn every 15 degrees) and, when given, the wind's and "
        "the current's directions from the waves' searched too (clockwise [rad]); line: also "
        "that line's largest tension.");
}

} // namespace

void bind_assess(py::module_& m) {
    bind_assessment(m);
    bind_worst_environment(m);
}

} // namespace hawser::python
