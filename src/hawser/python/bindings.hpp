#pragma once
// What the sources of the Python module share: the case as Python holds it, the conversions of
// results into Python objects, and one registration function per part of the module.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/status.hpp"

namespace hawser::python {

namespace py = pybind11;

/// A case as Python sees it: the loaded case (immutable, shared by copies) and the variant of
/// its positioning system every analysis of it runs on.
struct PyCase {
    analysis::Case loaded;
    analysis::SystemVariant variant;
};

/// The JSON document `j` as Python objects (dict, list, float, int, str, bool, None).
[[nodiscard]] py::object to_python(const nlohmann::json& j);

/// A copy of `values` as a 1-D array.
[[nodiscard]] py::array_t<double> to_array(const std::vector<double>& values);

/// A copy of `rows` (each of `columns` values) as a 2-D array rows x columns.
[[nodiscard]] py::array_t<double> to_array(const std::vector<std::vector<double>>& rows,
                                           std::size_t columns);

/// Adds `status`, `converged`, `message` and `warnings` to a result class, whose `analysis` is
/// the analysis layer's result.
template <class Result> void add_status(py::class_<Result>& cls) {
    cls.def_property_readonly(
           "status",
           [](const Result& r) { return std::string(to_string(r.analysis.status)); },
           "how the analysis ended: 'converged' or the status of the solver that stopped it")
        .def_property_readonly(
            "converged", [](const Result& r) { return r.analysis.ok(); }, "the analysis answered")
        .def_property_readonly(
            "message", [](const Result& r) { return r.analysis.message; }, "what happened")
        .def_property_readonly(
            "warnings", [](const Result& r) { return r.analysis.warnings; }, "met on the way");
}

/// `c` with `system` as its mooring (the state an analysis left: a move, a transient's last
/// position, an accepted optimum), built with the GIL released; None without a system.
[[nodiscard]] py::object case_with_mooring(const PyCase& c,
                                           const std::optional<mooring::MooringSystem>& system);
/// Writes `system` as a mooring file to `path` with the GIL released; NotApplicable(`missing`)
/// without a system, InputError when the file cannot be written.
void write_mooring_system(const std::optional<mooring::MooringSystem>& system,
                          const std::filesystem::path& path,
                          const char* missing);

void bind_errors(py::module_& m);
void bind_case(py::module_& m);
void bind_lines(py::module_& m);
void bind_statics(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_lts(py::module_& m);
void bind_assess(py::module_& m);
void bind_optimise(py::module_& m);
void bind_line_dynamics(py::module_& m);
void bind_environment(py::module_& m);
void bind_distances(py::module_& m);
void bind_convert(py::module_& m);

} // namespace hawser::python
