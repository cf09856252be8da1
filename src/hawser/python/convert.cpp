// A vessel file of any format hawser reads written as a MOSSI file, with the blocks of other
// vessel files merged in: hawser.convert (docs/user/vessel-files.md). It releases the GIL while
// it reads and writes.

#include "hawser/analysis/convert.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/mossi.hpp"
#include "hawser/io/vessel_file.hpp"
#include "hawser/io/vessel_merge.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/convert_report.hpp"

namespace hawser::python {

namespace {

/// A conversion done: what was read and merged, where it was written, and the warnings of the
/// readers and of the writer.
struct PyConversion {
    analysis::ConvertAnalysis analysis;
    std::filesystem::path output;
    std::vector<io::Diagnostic> write_warnings;
};

PyConversion run_convert(const std::filesystem::path& vessel,
                         const std::filesystem::path& output,
                         const std::vector<std::filesystem::path>& merge,
                         bool replace,
                         double gravity,
                         std::optional<double> water_density) {
    if (io::vessel_format(output) != io::VesselFormat::mossi)
        throw InputError(SourceLocation(output.string()),
                         "the output is written as a MOSSI file: its name must end in .mos");
    require_positive(gravity, "gravity");
    if (water_density) require_positive(*water_density, "water_density");
    analysis::ConvertRequest request;
    request.vessel = vessel;
    request.merges = merge;
    request.replace = replace;
    request.gravity = gravity;
    request.water_density = water_density;
    PyConversion r{analysis::convert_vessel(request), output, {}};
    io::write_mossi_file(r.analysis.vessel, output, {.gravity = gravity}, &r.write_warnings);
    return r;
}

} // namespace

void bind_convert(py::module_& m) {
    py::class_<PyConversion>(m,
                             "Conversion",
                             "A vessel file written as a MOSSI file (hawser convert), with the "
                             "data blocks of the merged files.")
        .def_property_readonly(
            "output", [](const PyConversion& r) { return r.output; }, "the MOSSI file written")
        .def_property_readonly(
            "name",
            [](const PyConversion& r) { return r.analysis.vessel.name; },
            "the vessel's name")
        .def_property_readonly(
            "blocks",
            [](const PyConversion& r) {
                py::dict d;
                for (const auto block : io::vessel_block_order) {
                    const auto from = r.analysis.source_of.find(block);
                    if (from != r.analysis.source_of.end())
                        d[py::str(std::string(io::block_name(block)))] = from->second;
                }
                return d;
            },
            "each data block written ('mass (111xx)', 'wind coefficients (241xx)', ...), in the "
            "MOSSI file's order, with the file it was taken from")
        .def_property_readonly(
            "warnings",
            [](const PyConversion& r) {
                std::vector<std::string> texts;
                for (const auto& w : r.analysis.warnings)
                    texts.push_back(w.describe());
                for (const auto& w : r.write_warnings)
                    texts.push_back(w.describe());
                return texts;
            },
            "the readers' and then the writer's warnings, located ('file:line:column: warning: "
            "...'), as the command line writes them on its error stream")
        .def(
            "summary",
            [](const PyConversion& r) { return report::convert_summary(r.analysis, r.output); },
            "the command line's `convert` standard output: each block with the file it came "
            "from");
    m.def("convert",
          &run_convert,
          py::arg("vessel"),
          py::arg("output"),
          py::kw_only(),
          py::arg("merge") = std::vector<std::filesystem::path>{},
          py::arg("replace") = false,
          py::arg("gravity") = constants::standard_gravity,
          py::arg("water_density") = py::none(),
          py::call_guard<py::gil_scoped_release>(),
          "Reads the vessel file `vessel` (MOSSI .mos, WAMIT .out, SESAM .sif), adds the data "
          "blocks of each `merge` file in order and writes the result as the MOSSI file "
          "`output` (.mos): hawser convert. replace: a block that a merge file and the data "
          "before it both hold is taken from the merge file (else InputError); gravity "
          "[m/s^2] for the wave number of MOSSI rotational RAOs; water_density [kg/m^3] for "
          "WAMIT's coefficients (default: the .out's). Returns a Conversion. InputError, "
          "located, for a file that cannot be read or written or a block two files hold.");
}

} // namespace hawser::python
