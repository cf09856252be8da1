// hawser.Case: a case file loaded once, its properties, and the cases made from it (another sea
// state, lines broken, the ATA off), each a new immutable object sharing the loaded data.

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <toml++/toml.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/python/bindings.hpp"

namespace hawser::python {

namespace {

/// The name that stands for the case file of Case.from_files in messages; empty folder, so
/// relative paths are taken from the working directory.
constexpr const char* from_files_name = "Case.from_files";

/// A case-file key's value that TOML cannot hold.
InputError not_toml(const std::string& key) {
    return InputError(SourceLocation(from_files_name, 0, 0, key),
                      "expects a number, a string, a bool, a list or a dict");
}

void insert_toml(toml::table& table, const std::string& key, const py::handle& value);

toml::array toml_array(const py::sequence& values, const std::string& key) {
    toml::array array;
    for (const auto& v : values) {
        if (py::isinstance<py::bool_>(v))
            array.push_back(v.cast<bool>());
        else if (py::isinstance<py::int_>(v))
            array.push_back(v.cast<std::int64_t>());
        else if (py::isinstance<py::float_>(v))
            array.push_back(v.cast<double>());
        else if (py::isinstance<py::str>(v))
            array.push_back(v.cast<std::string>());
        else if (py::isinstance<py::sequence>(v))
            array.push_back(toml_array(v.cast<py::sequence>(), key));
        else
            throw not_toml(key);
    }
    return array;
}

toml::table toml_table(const py::dict& dict) {
    toml::table table;
    for (const auto& [name, value] : dict)
        insert_toml(table, py::str(name).cast<std::string>(), value);
    return table;
}

/// `value` at `key` of `table`, as TOML (InputError at `key` for a type TOML lacks).
void insert_toml(toml::table& table, const std::string& key, const py::handle& value) {
    if (py::isinstance<py::bool_>(value))
        table.insert_or_assign(key, value.cast<bool>());
    else if (py::isinstance<py::int_>(value))
        table.insert_or_assign(key, value.cast<std::int64_t>());
    else if (py::isinstance<py::float_>(value))
        table.insert_or_assign(key, value.cast<double>());
    else if (py::isinstance<py::str>(value))
        table.insert_or_assign(key, value.cast<std::string>());
    else if (py::isinstance<py::dict>(value))
        table.insert_or_assign(key, toml_table(value.cast<py::dict>()));
    else if (py::isinstance<py::sequence>(value))
        table.insert_or_assign(key, toml_array(value.cast<py::sequence>(), key));
    else
        throw not_toml(key);
}

/// The text of the case file Case.from_files stands for.
std::string case_text(const std::filesystem::path& mooring,
                      const std::optional<std::filesystem::path>& vessel,
                      int dof,
                      const std::optional<std::string>& environment,
                      const py::kwargs& tables) {
    toml::table root;
    root.insert_or_assign("mooring", mooring.string());
    if (vessel) root.insert_or_assign("vessel", vessel->string());
    root.insert_or_assign("dof", static_cast<std::int64_t>(dof));
    if (environment) root.insert_or_assign("environment", *environment);
    for (const auto& [name, value] : tables)
        insert_toml(root, py::str(name).cast<std::string>(), value);
    std::ostringstream text;
    text << root << '\n';
    return text.str();
}

py::dict line_dict(const mooring::LineState& l) {
    py::dict d;
    d["number"] = l.number;
    d["characteristic"] = l.characteristic;
    d["intact"] = l.intact;
    d["fairlead"] = Vec3(l.fairlead);
    d["fairlead_local"] = Vec3(l.fairlead_local);
    d["anchor"] = Vec2(l.anchor);
    d["anchor_depth"] = l.anchor_depth;
    d["azimuth"] = l.azimuth;
    d["table"] = l.is_table();
    d["fairlead_tension"] = l.solution.fairlead_tension;
    d["horizontal_distance"] = l.solution.horizontal_distance;
    d["length"] = l.is_table() ? py::object(py::none()) : py::float_(l.model.total_length());
    d["breaking_strength"] = l.breaking_strength;
    d["winch_operable"] = l.winch_operable;
    d["winch_run"] = l.winch_run;
    py::list segments;
    for (const auto& s : l.model.segments) {
        py::dict segment;
        segment["length"] = s.length;
        segment["weight"] = s.w;
        // EA at zero tension: the slope of a linear line, the first of a stress-strain curve.
        segment["axial_stiffness"] = s.elasticity.tangent_stiffness(0.0);
        segment["linear"] = s.elasticity.is_linear();
        segment["breaking_strength"] = s.breaking_strength;
        segment["elements"] = s.elements;
        segment["point_load"] = s.load.has_value();
        segments.append(segment);
    }
    d["segments"] = segments;
    return d;
}

py::object vessel_dict(const vessel::Vessel* v) {
    if (!v) return py::none();
    py::dict d;
    d["name"] = v->name;
    d["mass"] = v->mass;
    d["added_mass"] = v->added_mass;
    d["hydrostatic"] = v->hydrostatic;
    d["raos"] = v->motion.has_value();
    d["drift"] = v->drift.has_value();
    return d;
}

PyCase with_variant(const PyCase& c, analysis::SystemVariant variant) {
    // Builds the variant once, so that a line number the system lacks is refused here.
    if (!variant.is_as_loaded()) (void)analysis::system_for(c.loaded, variant);
    return {c.loaded, std::move(variant)};
}

} // namespace

py::object case_with_mooring(const PyCase& c, const std::optional<mooring::MooringSystem>& system) {
    if (!system) return py::none();
    PyCase made = [&] {
        py::gil_scoped_release release;
        return PyCase{c.loaded.with_mooring(*system), c.variant};
    }();
    return py::cast(std::move(made));
}

void write_mooring_system(const std::optional<mooring::MooringSystem>& system,
                          const std::filesystem::path& path,
                          const char* missing) {
    if (!system) throw NotApplicable(missing);
    py::gil_scoped_release release;
    io::write_mooring_file(*system, path);
}

void bind_case(py::module_& m) {
    py::class_<PyCase>(m,
                       "Case",
                       "A case: mooring system, vessel, DOF model, environment and options, "
                       "loaded once and immutable. Copies share it; any number of threads may "
                       "run analyses on one case at once.")
        .def_static(
            "load",
            [](const std::filesystem::path& path) {
                return PyCase{analysis::Case::load(path), {}};
            },
            py::arg("path"),
            py::call_guard<py::gil_scoped_release>(),
            "Reads a case file (.toml) and everything it names, or a mooring file (any other "
            "extension) alone. Raises InputError located at the first problem.")
        .def_static(
            "from_files",
            [](const std::filesystem::path& mooring,
               const std::optional<std::filesystem::path>& vessel,
               int dof,
               const std::optional<std::string>& environment,
               const py::kwargs& tables) {
                const std::string text = case_text(mooring, vessel, dof, environment, tables);
                py::gil_scoped_release release;
                return PyCase{analysis::Case::from_text(text, from_files_name), {}};
            },
            py::arg("mooring"),
            py::kw_only(),
            py::arg("vessel") = py::none(),
            py::arg("dof") = 3,
            py::arg("environment") = py::none(),
            "A case from its files, as a case file would name them: mooring file, vessel file "
            "(MOSSI, WAMIT .out or SESAM .SIF), dof 3 or 6, the environment line; the case "
            "file's tables as keyword arguments of dicts (constants={'gravity': 9.81}, "
            "loads={...}, fixed_force, statistics, motion, tension), with the case file's keys "
            "and units (docs/user/case-file.md). Relative paths are taken from the working "
            "directory.")
        .def_property_readonly(
            "path",
            [](const PyCase& c) { return c.loaded.file().path; },
            "the case file (the mooring file for a mooring file alone)")
        .def_property_readonly(
            "dof", [](const PyCase& c) { return c.loaded.dof().six() ? 6 : 3; }, "3 or 6")
        .def_property_readonly(
            "lines",
            [](const PyCase& c) {
                py::list lines;
                for (const auto& l : analysis::system_for(c.loaded, c.variant).lines)
                    lines.append(line_dict(l));
                return lines;
            },
            "the lines placed at the initial position, file order: number, characteristic, "
            "intact, fairlead (global) and fairlead_local (vessel axes) [m], anchor (north, "
            "east) [m], anchor_depth [m], azimuth (fairlead to anchor, from north) [rad], "
            "fairlead_tension (the pretension) [N], horizontal_distance [m], length "
            "(unstretched) [m] (None: direct table), breaking_strength (weakest segment) [N], "
            "winch_operable, winch_run [m], segments (anchor first; empty for a direct table): "
            "length [m], weight (submerged) [N/m], axial_stiffness (EA at zero tension) [N], "
            "linear, breaking_strength [N], elements, point_load (a buoy or clump at its lower "
            "end)")
        .def_property_readonly(
            "line_numbers",
            [](const PyCase& c) {
                std::vector<int> numbers;
                for (const auto& l : c.loaded.mooring().lines)
                    numbers.push_back(l.number);
                return numbers;
            },
            "the mooring file's line numbers, file order")
        .def_property_readonly(
            "vessel",
            [](const PyCase& c) { return vessel_dict(c.loaded.vessel()); },
            "None without a vessel; else name, mass and added_mass (6x6, about the vessel "
            "origin) [kg, kg m, kg m^2], hydrostatic (heave, roll, pitch 3x3) [N/m, N, N m/rad] "
            "(None when the file has none), raos and drift (whether it has them)")
        .def_property_readonly(
            "environment",
            [](const PyCase& c) { return c.loaded.file().environment; },
            "the environment line (None: calm water)")
        .def_property_readonly(
            "broken_lines",
            [](const PyCase& c) { return c.variant.broken; },
            "lines broken for every analysis of this case")
        .def_property_readonly(
            "ata", [](const PyCase& c) { return c.variant.ata; }, "automatic thruster assistance")
        .def_property_readonly(
            "warnings",
            [](const PyCase& c) {
                std::vector<std::string> warnings;
                for (const auto& w : c.loaded.warnings())
                    warnings.push_back(w.describe());
                return warnings;
            },
            "what the readers warned about, located, in reading order")
        .def(
            "with_environment",
            [](const PyCase& c, const std::string& line) {
                return PyCase{c.loaded.with_environment(line), c.variant};
            },
            py::arg("line"),
            py::call_guard<py::gil_scoped_release>(),
            "This case in another sea state: `line` in the case file's environment syntax "
            "('WA JO 10 14 / 3.3 / / 180 0 WI I 30 10 180 CU 1.0 180 0'), on a calm sea. Raises "
            "InputError (file 'environment', the column in `line`).")
        .def(
            "with_broken_lines",
            [](const PyCase& c, const std::vector<int>& lines) {
                analysis::SystemVariant v = c.variant;
                v.broken = lines;
                return with_variant(c, std::move(v));
            },
            py::arg("lines"),
            "This case with the lines `lines` broken (INTACT = 0) for every analysis. Raises "
            "InputError for a number the mooring file lacks.")
        .def(
            "with_ata",
            [](const PyCase& c, bool on) {
                analysis::SystemVariant v = c.variant;
                v.ata = on;
                return with_variant(c, std::move(v));
            },
            py::arg("on"),
            "This case with the automatic thruster assistance on (as the file says) or off.")
        .def("__repr__", [](const PyCase& c) {
            std::string text = "hawser.Case('" + c.loaded.file().path.string() + "'";
            if (!c.variant.broken.empty()) text += ", broken lines";
            if (!c.variant.ata) text += ", ATA off";
            return text + ")";
        });
}

} // namespace hawser::python
