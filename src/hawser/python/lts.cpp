// The long-term simulation in-process: hawser.pick_items and hawser.lts (docs/user/lts.md). The
// records of an environment file or a scatter diagram are analysed on every core with the GIL
// released, through the same analysis::analyse_sea_state as `hawser lts`, and come back as
// arrays in record order. No result store: a Python caller keeps what it needs.

#include "hawser/analysis/lts.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "hawser/analysis/lts_input.hpp"
#include "hawser/analysis/lts_long_term.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/response_file.hpp"
#include "hawser/python/bindings.hpp"
#include "hawser/report/lts_report.hpp"

namespace hawser::python {

namespace {

struct PyLts {
    std::vector<analysis::PickItem> picks;
    std::vector<analysis::LtsRecord> records;
    std::vector<analysis::LtsOutcome> outcomes;
    std::optional<analysis::LtsLongTermResult> long_term;
};

// Every record of the file (the records of an environment file are cumulative: read in order).
std::vector<analysis::LtsRecord> read_records(const analysis::Case& c,
                                              const std::filesystem::path& path,
                                              const std::string& old_form_spectrum) {
    std::vector<analysis::LtsRecord> records;
    analysis::LtsRecordReader reader(c, path, old_form_spectrum);
    while (auto r = reader.next())
        records.push_back(std::move(*r));
    return records;
}

PyLts run_lts(const PyCase& c,
              const std::filesystem::path& environment,
              const std::optional<std::vector<std::string>>& picks,
              const std::optional<std::filesystem::path>& pick_file,
              int threads,
              const std::vector<int>& transient_breaks,
              bool long_term,
              bool fatigue,
              double return_period,
              const std::string& old_form_spectrum) {
    PyLts out;
    const auto catalogue = analysis::pick_catalogue(c.loaded, {.swell = true});
    // As the command line's --pick (each may hold several separated by ';') and --pick-file.
    std::vector<std::string> answers;
    if (picks)
        for (const auto& p : *picks)
            for (auto& a : analysis::split_pick_answers(p))
                answers.push_back(std::move(a));
    if (pick_file)
        for (auto& a : analysis::read_pick_file(*pick_file))
            answers.push_back(std::move(a));
    out.picks = analysis::select_picks(
        catalogue, answers.empty() ? analysis::default_pick_names(c.loaded) : answers);
    analysis::LtsRequest request;
    request.system = c.variant;
    request.transient_breaks = transient_breaks;
    request.long_term = long_term;
    if (c.loaded.file().fatigue)
        request.fatigue = *c.loaded.file().fatigue;
    else if (fatigue)
        request.fatigue.emplace();
    analysis::validate_lts_request(c.loaded, out.picks, request);
    out.records = read_records(c.loaded, environment, old_form_spectrum);
    out.outcomes.resize(out.records.size());
    const tbb::global_control parallelism(
        tbb::global_control::max_allowed_parallelism,
        static_cast<std::size_t>(threads > 0 ? threads : tbb::info::default_concurrency()));
    tbb::parallel_for(std::size_t{0}, out.records.size(), [&](std::size_t k) {
        out.outcomes[k] = analysis::analyse_sea_state(c.loaded, out.records[k], out.picks, request);
    });
    if (long_term || request.fatigue) {
        analysis::LtsLongTermOptions options;
        options.return_period_years = return_period;
        analysis::LtsAccumulator sums(c.loaded, request, options);
        const double hindcast_weight =
            1.0 / static_cast<double>(std::max<std::size_t>(1, out.records.size()));
        for (std::size_t k = 0; k < out.records.size(); ++k)
            sums.add(out.outcomes[k], out.records[k].probability.value_or(hindcast_weight));
        out.long_term = sums.result();
    }
    return out;
}

/// Opens `path` for writing; InputError at it when it cannot.
std::ofstream lts_output_file(const std::filesystem::path& path) {
    std::ofstream out(path);
    if (!out) throw InputError(SourceLocation(path.string()), "cannot write the file");
    return out;
}

/// The response file (the picked values in the file's units, `values_per_record` a line, one set
/// per record) and the identification file, as `hawser lts -o RESPONSE --id IDENTIFICATION
/// --values-per-record N` writes them.
void write_lts_response(const PyLts& r,
                        const std::filesystem::path& response,
                        const std::filesystem::path& identification,
                        int values_per_record) {
    const auto& allowed = io::response_file::allowed_values_per_record;
    if (std::find(allowed.begin(), allowed.end(), values_per_record) == allowed.end())
        throw invalid_value("values_per_record", "expects 5, 10 or 100");
    {
        std::ofstream out = lts_output_file(response);
        std::vector<double> in_file_units;
        for (const auto& o : r.outcomes) {
            in_file_units.resize(o.values.size());
            for (std::size_t i = 0; i < o.values.size(); ++i)
                in_file_units[i] = i < r.picks.size()
                                       ? io::response_file_unit(o.values[i], r.picks[i].file_unit)
                                       : o.values[i];
            io::write_response_set(out, in_file_units, values_per_record);
        }
        if (!out.flush()) throw InputError(SourceLocation(response.string()), "cannot write");
    }
    std::vector<std::string> names;
    for (const auto& p : r.picks)
        names.push_back(p.name);
    std::ofstream out = lts_output_file(identification);
    io::write_identification_file(out, names);
    if (!out.flush()) throw InputError(SourceLocation(identification.string()), "cannot write");
}

} // namespace

void bind_lts(py::module_& m) {
    m.def(
        "pick_items",
        [](const PyCase& c) {
            std::vector<std::string> names;
            for (const auto& p : analysis::pick_catalogue(c.loaded, {.swell = true}))
                names.push_back(p.name);
            return names;
        },
        py::arg("case"),
        "The names of every pick item of the case, in the catalogue's order (dialogue.md 9).");

    py::class_<PyLts>(m, "LtsResult", "The sea states of a long-term simulation, in record order.")
        .def_property_readonly(
            "names",
            [](const PyLts& r) {
                std::vector<std::string> names;
                for (const auto& p : r.picks)
                    names.push_back(p.name);
                return names;
            },
            "the picked items' names, the columns of values")
        .def_property_readonly(
            "si_units",
            [](const PyLts& r) {
                std::vector<std::string> units;
                for (const auto& p : r.picks)
                    units.push_back(p.si_unit);
                return units;
            },
            "each column's SI unit")
        .def_property_readonly(
            "records",
            [](const PyLts& r) {
                std::vector<int> numbers;
                for (const auto& o : r.outcomes)
                    numbers.push_back(o.number);
                return numbers;
            },
            "the record numbers (1-based)")
        .def_property_readonly(
            "identification",
            [](const PyLts& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& rec : r.records)
                    rows.emplace_back(rec.identification.begin(), rec.identification.end());
                return to_array(rows, analysis::lts_identification_items);
            },
            "T1..T5 of each record (records x 5)")
        .def_property_readonly(
            "values",
            [](const PyLts& r) {
                std::vector<std::vector<double>> rows;
                for (const auto& o : r.outcomes)
                    rows.push_back(o.values);
                return to_array(rows, r.picks.size());
            },
            "the picked values in SI (records x picks); NaN where a sea state has none")
        .def_property_readonly(
            "failures",
            [](const PyLts& r) {
                std::vector<std::optional<std::string>> reasons;
                for (const auto& o : r.outcomes)
                    reasons.push_back(o.ok() ? std::nullopt
                                             : std::optional<std::string>(
                                                   std::string(analysis::to_string(o.failure))));
                return reasons;
            },
            "each sea state's failure reason, None when it answered")
        .def_property_readonly(
            "messages",
            [](const PyLts& r) {
                std::vector<std::string> messages;
                for (const auto& o : r.outcomes)
                    messages.push_back(o.message);
                return messages;
            },
            "each sea state's message (empty when it answered)")
        .def_property_readonly(
            "long_term",
            [](const PyLts& r) -> py::object {
                return r.long_term ? to_python(report::long_term_json(*r.long_term)) : py::none();
            },
            "the long-term tensions and fatigue as `hawser lts --long-term` writes them (SI), or "
            "None when not asked for")
        .def(
            "json_lines",
            [](const PyLts& r) {
                py::list lines;
                lines.append(to_python(report::lts_json_lines_header(r.picks)));
                for (std::size_t k = 0; k < r.outcomes.size(); ++k)
                    lines.append(to_python(
                        report::lts_json_line(r.outcomes[k], r.records[k].identification)));
                return lines;
            },
            "The objects of `hawser lts --json-lines FILE`, one a line of that file: first "
            "{'picks': [{'name', 'si_unit'}]}, then per record {'record', 'identification' "
            "(T1..T5), 'failure' (None or the reason), 'message', 'values' (SI, None where not "
            "computed)}")
        .def(
            "write_response",
            [](const PyLts& r,
               const std::filesystem::path& response,
               const std::filesystem::path& identification,
               int values_per_record) {
                py::gil_scoped_release release;
                write_lts_response(r, response, identification, values_per_record);
            },
            py::arg("response") = "RES.DAT",
            py::arg("identification") = "ID_RES.DAT",
            py::kw_only(),
            py::arg("values_per_record") = io::response_file::default_values_per_record,
            "Writes the response file (the picked values in the file's units: kN, kNm, deg, m, "
            "s; G14.6, values_per_record 5, 10 or 100 a line, one set per record, NaN where not "
            "computed) and the identification file (the picks' names), as `hawser lts -o "
            "RESPONSE --id IDENTIFICATION --values-per-record N` (formats.md 9). InputError for "
            "another values_per_record or a file that cannot be written.");

    m.def("lts",
          &run_lts,
          py::arg("case"),
          py::arg("environment"),
          py::kw_only(),
          py::arg("picks") = py::none(),
          py::arg("pick_file") = py::none(),
          py::arg("threads") = 0,
          py::arg("transient_breaks") = std::vector<int>{},
          py::arg("long_term") = false,
          py::arg("fatigue") = false,
          py::arg("return_period") = 100.0,
          py::arg("old_form_spectrum") = "JO",
          py::call_guard<py::gil_scoped_release>(),
          "Every record of an LTS environment file (or every row of a .csv scatter diagram) as "
          "one sea state of the case, on every core (threads=0) or `threads`: picks as "
          "`hawser lts --pick` names them (default: T1..T5, the equilibrium X, Y, heading and "
          "every line's maximum total tension; an answer may hold several separated by ';'), and "
          "the lines of `pick_file` after them (--pick-file: one a line, blank lines and lines "
          "starting with an apostrophe left out); transient_breaks: the lines breaking for the "
          "transient picks (--break); long_term / fatigue as --long-term / --fatigue, "
          "return_period [years] as --return-period; old_form_spectrum as "
          "--old-form-spectrum. InputError for a transient pick without transient_breaks.");
}

} // namespace hawser::python
