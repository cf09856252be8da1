#include "hawser/io/case_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "hawser/core/units.hpp"
#include "hawser/io/environment_line.hpp"
#include "hawser/io/text.hpp"

namespace hawser::io {

namespace {

constexpr int three_dof = 3;
constexpr int six_dof = 6;
constexpr std::array<std::string_view, 12> top_level_keys = {"mooring",
                                                             "vessel",
                                                             "dof",
                                                             "environment",
                                                             "constants",
                                                             "fixed_force",
                                                             "loads",
                                                             "statistics",
                                                             "motion",
                                                             "tension",
                                                             "assessment",
                                                             "fatigue"};
constexpr std::array<std::string_view, 2> constant_keys = {"gravity", "water_density"};
constexpr std::array<std::string_view, 3> fixed_force_keys = {"force_kN", "moment_kNm", "point_m"};
constexpr std::array<std::string_view, 4> load_keys = {
    "wave_drift_damping", "ship_length", "wind_coefficient_height", "damping_model"};

constexpr std::array<std::string_view, 5> statistics_keys = {
    "duration_h", "extreme", "quantile", "lf_extremes", "wf_tension_extremes"};
constexpr std::array<std::string_view, 7> motion_keys = {"gauss_hermite_points",
                                                         "wf_frequencies",
                                                         "lf_max_iterations",
                                                         "lf_tolerance",
                                                         "lf_omega_max",
                                                         "point_m",
                                                         "direction_deg"};
// The ranges MIMOSA's SET STATISTICAL PARAMETERS menu accepts (dialogue.md 5.5).
constexpr double least_duration_h = 0.01;
constexpr double largest_duration_h = 100.0;
constexpr int least_wf_frequencies = 2;

SourceLocation location(const std::filesystem::path& file, const toml::source_region& at) {
    return {file.string(), at.begin.line, at.begin.column};
}

template <class Keys>
void refuse_unknown_keys(const toml::table& table,
                         const Keys& known,
                         std::string_view where,
                         const std::filesystem::path& file) {
    for (const auto& [key, node] : table) {
        bool ok = false;
        for (const auto k : known)
            ok = ok || key.str() == k;
        if (!ok) {
            std::string list;
            for (const auto k : known)
                list += fmt::format("{}'{}'", list.empty() ? "" : ", ", k);
            throw InputError(
                location(file, node.source()),
                fmt::format("unknown key '{}' in {}; expected one of {}", key.str(), where, list));
        }
    }
}

std::string required_string(const toml::table& table,
                            std::string_view key,
                            const std::filesystem::path& file,
                            SourceLocation& at) {
    const auto* node = table.get(key);
    if (!node)
        throw InputError({file.string(), 0, 0},
                         fmt::format("the case needs the key '{}' (a path)", key));
    at = location(file, node->source());
    const auto* text = node->as_string();
    if (!text) throw InputError(at, fmt::format("key '{}' expects a string", key));
    return text->get();
}

double positive_number(const toml::table& table,
                       std::string_view key,
                       double fallback,
                       const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return fallback;
    const auto value = node->value<double>(); // integers are accepted as reals
    if (!value || !(*value > 0.0))
        throw InputError(location(file, node->source()),
                         fmt::format("key '{}' expects a positive number", key));
    return *value;
}

/// A number key in [least, largest] (open ends when `open`); `fallback` when absent. `what`
/// names the quantity in the message.
double number_in_range(const toml::table& table,
                       std::string_view key,
                       double fallback,
                       double least,
                       double largest,
                       bool open,
                       std::string_view what,
                       const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return fallback;
    const auto value = node->value<double>(); // integers are accepted as reals
    const bool inside =
        value && std::isfinite(*value) &&
        (open ? *value > least && *value < largest : *value >= least && *value <= largest);
    if (!inside)
        throw InputError(location(file, node->source()),
                         fmt::format("key '{}' expects {} in {}{:g}, {:g}{}",
                                     key,
                                     what,
                                     open ? "(" : "[",
                                     least,
                                     largest,
                                     open ? ")" : "]"));
    return *value;
}

/// An integer key in [least, largest]; `fallback` when absent. `limit` names where `largest`
/// is defined, for the message.
int integer_in_range(const toml::table& table,
                     std::string_view key,
                     int fallback,
                     int least,
                     int largest,
                     std::string_view limit,
                     const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return fallback;
    const auto value = node->value<std::int64_t>();
    if (!node->is_integer() || !value || *value < least || *value > largest)
        throw InputError(location(file, node->source()),
                         fmt::format("key '{}' expects an integer from {} to {} (the limit {})",
                                     key,
                                     least,
                                     largest,
                                     limit));
    return static_cast<int>(*value);
}

const toml::table&
sub_table(const toml::node& node, std::string_view key, const std::filesystem::path& file) {
    const auto* table = node.as_table();
    if (!table)
        throw InputError(location(file, node.source()),
                         fmt::format("key '{}' expects a table: [{}]", key, key));
    return *table;
}

/// A 3-vector key [a, b, c] of numbers, times `scale`; zero when absent.
Vec3 vector3(const toml::table& table,
             std::string_view key,
             double scale,
             const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return Vec3::Zero();
    const auto* array = node->as_array();
    const auto at = location(file, node->source());
    constexpr std::size_t components = 3;
    if (!array || array->size() != components)
        throw InputError(at, fmt::format("key '{}' expects three numbers [x1, x2, x3]", key));
    Vec3 v;
    for (std::size_t i = 0; i < components; ++i) {
        const auto value = (*array)[i].value<double>();
        if (!value || !std::isfinite(*value))
            throw InputError(at, fmt::format("key '{}': item {} is not a number", key, i + 1));
        v[static_cast<Eigen::Index>(i)] = *value * scale;
    }
    return v;
}

/// The value of a key with a fixed set of words, as its index in `words`; `fallback` when absent.
template <std::size_t N>
std::size_t word(const toml::table& table,
                 std::string_view key,
                 const std::array<std::string_view, N>& words,
                 std::size_t fallback,
                 const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return fallback;
    const auto text = node->value<std::string>();
    for (std::size_t i = 0; text && i < N; ++i)
        if (*text == words[i]) return i;
    std::string list;
    for (const auto w : words)
        list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", w);
    throw InputError(location(file, node->source()),
                     fmt::format("key '{}' expects one of {}", key, list));
}

constexpr std::array<std::string_view, 3> drift_damping_words = {"none", "file", "aranha"};
constexpr std::array<std::string_view, 2> damping_model_words = {"extended", "original"};
// In the order of response::ExtremeStatistic and response::LfExtremeChoice.
constexpr std::array<std::string_view, 3> extreme_words = {"expected", "most_probable", "quantile"};
constexpr std::array<std::string_view, 2> lf_extreme_words = {"non_gaussian", "rayleigh"};
// In the order of tension::WfTensionExtremes.
constexpr std::array<std::string_view, 2> wf_tension_extreme_words = {"non_rayleigh", "rayleigh"};

void read_statistics(const toml::table& table,
                     response::MotionOptions& options,
                     tension::TensionOptions& tension_options,
                     const std::filesystem::path& file) {
    refuse_unknown_keys(table, statistics_keys, "[statistics]", file);
    auto& s = options.statistics;
    s.duration = units::hour * number_in_range(table,
                                               "duration_h",
                                               s.duration / units::hour,
                                               least_duration_h,
                                               largest_duration_h,
                                               false,
                                               "a duration in hours",
                                               file);
    constexpr std::array statistics = {response::ExtremeStatistic::expected,
                                       response::ExtremeStatistic::most_probable,
                                       response::ExtremeStatistic::quantile};
    s.statistic = statistics[word(table, "extreme", extreme_words, 0, file)];
    s.quantile = number_in_range(table, "quantile", s.quantile, 0.0, 1.0, true, "a quantile", file);
    options.lf_extremes = word(table, "lf_extremes", lf_extreme_words, 0, file) == 0
                              ? response::LfExtremeChoice::non_gaussian
                              : response::LfExtremeChoice::rayleigh;
    tension_options.wf_extremes =
        word(table, "wf_tension_extremes", wf_tension_extreme_words, 0, file) == 0
            ? tension::WfTensionExtremes::non_rayleigh
            : tension::WfTensionExtremes::rayleigh;
}

constexpr std::array<std::string_view, 4> tension_keys = {"method", "lines", "external", "spectra"};

tension::TensionMethod
method_word(const toml::node& node, std::string_view key, const std::filesystem::path& file) {
    const auto text = node.value<std::string>();
    if (const auto method = text ? tension::tension_method(*text) : std::nullopt) return *method;
    throw InputError(
        location(file, node.source()),
        fmt::format("key '{}' expects one of \"quasi-static\", \"sam\", \"external\", \"fem\"",
                    key));
}

/// A line number written as a TOML key: digits only.
std::optional<int> line_number_key(std::string_view key) {
    int value = 0;
    const auto [end, error] = std::from_chars(key.data(), key.data() + key.size(), value);
    if (error != std::errc() || end != key.data() + key.size() || value < 1) return std::nullopt;
    return value;
}

/// Calls `entry(line number, value)` for each key of the table at `key` (`{"3" = ...}`).
template <class Entry>
void for_each_line_key(const toml::table& table,
                       std::string_view key,
                       std::string_view expects,
                       const std::filesystem::path& file,
                       Entry entry) {
    const auto* node = table.get(key);
    if (!node) return;
    const auto* lines = node->as_table();
    if (!lines)
        throw InputError(location(file, node->source()),
                         fmt::format("key '{}' expects a table of line number = {}", key, expects));
    for (const auto& [name, value] : *lines) {
        const auto number = line_number_key(name.str());
        if (!number)
            throw InputError(
                location(file, value.source()),
                fmt::format("[tension.{}] key '{}' is not a line number", key, name.str()));
        entry(*number, value);
    }
}

/// [tension]: the method of every line, of some lines their own (`lines = {"3" = "sam"}`), and
/// the external transfer function files (`external = {"5" = "chain.tf"}`).
void read_tension(const toml::table& table, CaseFile& c, const std::filesystem::path& file) {
    refuse_unknown_keys(table, tension_keys, "[tension]", file);
    auto& options = c.tension_options;
    if (const auto* node = table.get("method")) options.method = method_word(*node, "method", file);
    for_each_line_key(table, "lines", "method", file, [&](int line, const toml::node& value) {
        options.line_methods[line] = method_word(value, std::to_string(line), file);
    });
    for_each_line_key(table, "external", "file", file, [&](int line, const toml::node& value) {
        const auto text = value.value<std::string>();
        if (!text)
            throw InputError(location(file, value.source()),
                             fmt::format("[tension.external] line {} expects a path", line));
        const std::filesystem::path given(*text);
        c.transfer_files[line] = {given.is_absolute() ? given : file.parent_path() / given,
                                  location(file, value.source())};
    });
    if (const auto* node = table.get("spectra")) {
        const auto value = node->value<bool>();
        if (!node->is_boolean() || !value)
            throw InputError(location(file, node->source()), "key 'spectra' expects true or false");
        options.spectra = *value;
    }
}

constexpr std::array<std::string_view, 6> fatigue_keys = {
    "method", "curve", "lines", "segments", "design_fatigue_factor", "design_life_years"};
constexpr std::array<std::string_view, 3> user_curve_keys = {"m", "a_d", "area"};
// A design fatigue factor above this or a design life longer than this is a typing error.
constexpr double largest_design_fatigue_factor = 100.0;
constexpr double largest_design_life_years = 1000.0;

/// A T-N curve: a name ("studless", "studlink") or a user curve {m = 3, a_d = 6e10, area =
/// "chain"} (area "chain" when absent). `where` names the key in messages.
fatigue::TnCurve
tn_curve(const toml::node& node, std::string_view where, const std::filesystem::path& file) {
    const auto at = location(file, node.source());
    if (const auto name = node.value<std::string>()) {
        if (const auto curve = fatigue::named_curve(*name)) return *curve;
        throw InputError(at,
                         fmt::format("{} expects \"studless\", \"studlink\" or a user curve "
                                     "{{ m = ..., a_d = ..., area = \"chain\" }}; found \"{}\"",
                                     where,
                                     *name));
    }
    const auto* table = node.as_table();
    if (!table)
        throw InputError(
            at, fmt::format("{} expects a curve name or a table {{ m = ..., a_d = ... }}", where));
    refuse_unknown_keys(*table, user_curve_keys, where, file);
    fatigue::TnCurve curve;
    curve.name = "user";
    for (const std::string_view key : {"m", "a_d"})
        if (!table->contains(key))
            throw InputError(at, fmt::format("{} needs the key '{}'", where, key));
    curve.m = positive_number(*table, "m", 0.0, file);
    curve.a_d = positive_number(*table, "a_d", 0.0, file);
    for (const double v : {curve.m, curve.a_d})
        if (!std::isfinite(v))
            throw InputError(at, fmt::format("{}: m and a_d must be finite", where));
    if (const auto* area = table->get("area")) {
        const auto text = area->value<std::string>();
        const auto rule = text ? fatigue::area_rule(*text) : std::nullopt;
        if (!rule)
            throw InputError(location(file, area->source()),
                             fmt::format("{} key 'area' expects \"chain\", \"bar\" or "
                                         "\"effective\"",
                                         where));
        curve.area = *rule;
    }
    return curve;
}

/// "3.2": line 3, segment 2.
std::optional<std::pair<int, int>> segment_key(std::string_view key) {
    const auto dot = key.find('.');
    if (dot == std::string_view::npos) return std::nullopt;
    const auto line = line_number_key(key.substr(0, dot));
    const auto segment = line_number_key(key.substr(dot + 1));
    if (!line || !segment) return std::nullopt;
    return std::pair{*line, *segment};
}

/// [fatigue]: the damage method, the curves (every segment, by line, by "line.segment"), the
/// design fatigue factor and the design life. Asks the tensions for their spectra.
void read_fatigue(const toml::table& table, CaseFile& c, const std::filesystem::path& file) {
    refuse_unknown_keys(table, fatigue_keys, "[fatigue]", file);
    fatigue::FatigueOptions options;
    if (const auto* node = table.get("method")) {
        const auto text = node->value<std::string>();
        const auto method = text ? fatigue::damage_method(*text) : std::nullopt;
        if (!method)
            throw InputError(location(file, node->source()),
                             "key 'method' expects one of \"narrow-band\", \"simple-summation\", "
                             "\"dual-narrow-band\", \"wirsching-light\"");
        options.method = *method;
    }
    if (const auto* node = table.get("curve"))
        options.curve = tn_curve(*node, "[fatigue] curve", file);
    const auto keyed = [&](std::string_view key) -> const toml::table* {
        const auto* node = table.get(key);
        if (!node) return nullptr;
        const auto* sub = node->as_table();
        if (!sub)
            throw InputError(location(file, node->source()),
                             fmt::format("[fatigue] key '{}' expects a table {{ \"{}\" = curve }}",
                                         key,
                                         key == "lines" ? "3" : "3.2"));
        return sub;
    };
    if (const auto* lines = keyed("lines")) {
        for (const auto& [name, value] : *lines) {
            const auto line = line_number_key(name.str());
            if (!line)
                throw InputError(
                    location(file, value.source()),
                    fmt::format("[fatigue.lines] key '{}' is not a line number", name.str()));
            options.line_curves[*line] =
                tn_curve(value, fmt::format("[fatigue.lines] line {}", *line), file);
            c.fatigue_line_at[*line] = location(file, value.source());
        }
    }
    if (const auto* segments = keyed("segments")) {
        for (const auto& [name, value] : *segments) {
            const auto key = segment_key(name.str());
            if (!key)
                throw InputError(location(file, value.source()),
                                 fmt::format("[fatigue.segments] key '{}' is not \"line.segment\" "
                                             "(e.g. \"3.2\": line 3, segment 2 from the anchor)",
                                             name.str()));
            options.segment_curves[*key] = tn_curve(
                value,
                fmt::format("[fatigue.segments] line {} segment {}", key->first, key->second),
                file);
            c.fatigue_segment_at[*key] = location(file, value.source());
        }
    }
    options.design_fatigue_factor = number_in_range(table,
                                                    "design_fatigue_factor",
                                                    options.design_fatigue_factor,
                                                    1.0,
                                                    largest_design_fatigue_factor,
                                                    false,
                                                    "a design fatigue factor",
                                                    file);
    options.design_life_years = number_in_range(table,
                                                "design_life_years",
                                                options.design_life_years,
                                                0.0,
                                                largest_design_life_years,
                                                false,
                                                "a design life in years",
                                                file);
    if (!(options.design_life_years > 0.0))
        throw InputError(location(file, table.get("design_life_years")->source()),
                         "key 'design_life_years' expects a design life in years > 0");
    c.fatigue = std::move(options);
    c.fatigue_at = location(file, table.source());
    c.tension_options.spectra = true;
}

void read_motion(const toml::table& table,
                 response::MotionOptions& options,
                 const std::filesystem::path& file) {
    refuse_unknown_keys(table, motion_keys, "[motion]", file);
    auto& lf = options.lf_analysis;
    auto& quadrature = lf.linearisation.quadrature;
    quadrature.points = integer_in_range(table,
                                         "gauss_hermite_points",
                                         quadrature.points,
                                         response::linearisation_defaults::min_points,
                                         response::linearisation_defaults::max_points,
                                         "linearisation_defaults::max_points",
                                         file);
    options.wf_grid.frequencies = integer_in_range(table,
                                                   "wf_frequencies",
                                                   options.wf_grid.frequencies,
                                                   least_wf_frequencies,
                                                   response::wf_defaults::frequencies_limit,
                                                   "wf_defaults::frequencies_limit",
                                                   file);
    lf.max_iterations = integer_in_range(table,
                                         "lf_max_iterations",
                                         lf.max_iterations,
                                         1,
                                         response::lf_analysis_defaults::max_iterations_limit,
                                         "lf_analysis_defaults::max_iterations_limit",
                                         file);
    lf.tolerance = number_in_range(
        table, "lf_tolerance", lf.tolerance, 0.0, 1.0, true, "a relative change", file);
    lf.grid.omega_max = positive_number(table, "lf_omega_max", lf.grid.omega_max, file);
    if (table.contains("point_m")) options.point = vector3(table, "point_m", units::metre, file);
    if (const auto* node = table.get("direction_deg")) {
        const auto value = node->value<double>();
        const auto at = location(file, node->source());
        if (!value || !std::isfinite(*value))
            throw InputError(at, "key 'direction_deg' expects a number (degrees)");
        if (!options.point)
            throw InputError(at,
                             "key 'direction_deg' needs the key 'point_m' (the point it moves)");
        options.direction = units::from_degrees(*value);
    }
}

void read_loads(const toml::table& table,
                loads::EnvironmentForceOptions& options,
                const std::filesystem::path& file) {
    refuse_unknown_keys(table, load_keys, "[loads]", file);
    const auto damping = word(table, "wave_drift_damping", drift_damping_words, 0, file);
    options.interaction.drift_damping = damping != 0;
    options.drift_damping_source =
        damping == 2 ? loads::DriftDampingSource::aranha : loads::DriftDampingSource::vessel_data;
    options.ship_length = positive_number(table, "ship_length", options.ship_length, file);
    if (damping == 2 && !(options.ship_length > 0.0))
        throw InputError(location(file, table.get("wave_drift_damping")->source()),
                         "wave_drift_damping = \"aranha\" needs the key 'ship_length' (m)");
    options.wind.coefficient_height =
        positive_number(table, "wind_coefficient_height", options.wind.coefficient_height, file);
    options.damping_model = word(table, "damping_model", damping_model_words, 0, file) == 0
                                ? loads::DampingModel::extended
                                : loads::DampingModel::original;
}

void read_fixed_force(const toml::table& table,
                      loads::EnvironmentForceOptions& options,
                      const std::filesystem::path& file) {
    refuse_unknown_keys(table, fixed_force_keys, "[fixed_force]", file);
    loads::FixedForce fixed;
    fixed.force = vector3(table, "force_kN", units::kN, file);
    fixed.moment = vector3(table, "moment_kNm", units::kN * units::metre, file);
    fixed.point_of_attack = vector3(table, "point_m", units::metre, file);
    options.fixed = fixed;
}

constexpr std::array<std::string_view, 10> assessment_keys = {"code",
                                                              "consequence_class",
                                                              "dnv_capacity_factor",
                                                              "dnv_class_1",
                                                              "dnv_class_2",
                                                              "api_dynamic",
                                                              "api_quasi_static",
                                                              "uplift_allowed_lines",
                                                              "slack_allowed",
                                                              "allowed_offset_m"};
constexpr std::array<std::string_view, 2> dnv_set_keys = {"uls", "als"};
constexpr std::array<std::string_view, 3> condition_keys = {"intact", "damaged", "transient"};
// A safety factor below 1 would ask less than the characteristic tension, which no code does; one
// above 10 is a typing error.
constexpr double least_safety_factor = 1.0;
constexpr double largest_safety_factor = 10.0;

/// A safety factor of the [assessment] table: a number in [1, 10].
double
safety_factor(const toml::node& node, std::string_view key, const std::filesystem::path& file) {
    const auto value = node.value<double>();
    if (!value || !std::isfinite(*value) || *value < least_safety_factor ||
        *value > largest_safety_factor)
        throw InputError(
            location(file, node.source()),
            fmt::format("[assessment] key '{}' expects a safety factor in [{:g}, {:g}]",
                        key,
                        least_safety_factor,
                        largest_safety_factor));
    return *value;
}

/// `uls = [gamma_mean, gamma_dyn]` or `als = [...]` of a DNV factor set.
assess::PartialFactors
partial_factors(const toml::node& node, std::string_view key, const std::filesystem::path& file) {
    const auto* array = node.as_array();
    constexpr std::size_t factors = 2;
    if (!array || array->size() != factors)
        throw InputError(location(file, node.source()),
                         fmt::format("[assessment] key '{}' expects [gamma_mean, gamma_dyn]", key));
    return {safety_factor((*array)[0], key, file), safety_factor((*array)[1], key, file)};
}

void read_dnv_set(const toml::table& table,
                  std::string_view key,
                  assess::DnvFactorSet& set,
                  const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return;
    const auto& sub = sub_table(*node, key, file);
    refuse_unknown_keys(sub, dnv_set_keys, fmt::format("[assessment.{}]", key), file);
    if (const auto* uls = sub.get("uls")) set.uls = partial_factors(*uls, "uls", file);
    if (const auto* als = sub.get("als")) set.als = partial_factors(*als, "als", file);
}

void read_api_set(const toml::table& table,
                  std::string_view key,
                  assess::ApiFactorSet& set,
                  const std::filesystem::path& file) {
    const auto* node = table.get(key);
    if (!node) return;
    const auto& sub = sub_table(*node, key, file);
    refuse_unknown_keys(sub, condition_keys, fmt::format("[assessment.{}]", key), file);
    if (const auto* n = sub.get("intact")) set.intact = safety_factor(*n, "intact", file);
    if (const auto* n = sub.get("damaged")) set.damaged = safety_factor(*n, "damaged", file);
    if (const auto* n = sub.get("transient")) set.transient = safety_factor(*n, "transient", file);
}

void read_allowed_offsets(const toml::table& table,
                          assess::AssessmentOptions& options,
                          const std::filesystem::path& file) {
    const auto* node = table.get("allowed_offset_m");
    if (!node) return;
    const auto& sub = sub_table(*node, "allowed_offset_m", file);
    refuse_unknown_keys(sub, condition_keys, "[assessment.allowed_offset_m]", file);
    const auto offset = [&](std::string_view key) -> std::optional<double> {
        if (!sub.contains(key)) return std::nullopt;
        return units::metre * positive_number(sub, key, 0.0, file);
    };
    options.allowed_offset_intact = offset("intact");
    options.allowed_offset_damaged = offset("damaged");
    options.allowed_offset_transient = offset("transient");
}

void read_uplift_lines(const toml::table& table,
                       assess::AssessmentOptions& options,
                       const std::filesystem::path& file) {
    const auto* node = table.get("uplift_allowed_lines");
    if (!node) return;
    const auto* array = node->as_array();
    if (!array)
        throw InputError(location(file, node->source()),
                         "key 'uplift_allowed_lines' expects a list of line numbers");
    for (const auto& item : *array) {
        const auto line = item.value<std::int64_t>();
        if (!item.is_integer() || !line || *line < 1)
            throw InputError(location(file, item.source()),
                             "key 'uplift_allowed_lines' expects line numbers (1, 2, ...)");
        options.uplift_allowed[static_cast<int>(*line)] = true;
    }
}

/// [assessment]: the code and consequence class, factor sets replacing the codes' own, and the
/// uplift, slack and offset checks.
void read_assessment(const toml::table& table,
                     assess::AssessmentOptions& options,
                     const std::filesystem::path& file) {
    refuse_unknown_keys(table, assessment_keys, "[assessment]", file);
    if (const auto* node = table.get("code")) {
        const auto text = node->value<std::string>();
        const auto code = text ? assess::design_code(*text) : std::nullopt;
        if (!code)
            throw InputError(location(file, node->source()),
                             "key 'code' expects one of \"dnv-os-e301\", \"api-rp-2sk\"");
        options.code = *code;
    }
    options.consequence_class = integer_in_range(table,
                                                 "consequence_class",
                                                 options.consequence_class,
                                                 assess::least_consequence_class,
                                                 assess::largest_consequence_class,
                                                 "of DNV-OS-E301's consequence classes",
                                                 file);
    options.dnv_capacity_factor = number_in_range(table,
                                                  "dnv_capacity_factor",
                                                  options.dnv_capacity_factor,
                                                  0.0,
                                                  1.0,
                                                  false,
                                                  "a share of the breaking strength",
                                                  file);
    if (!(options.dnv_capacity_factor > 0.0))
        throw InputError(location(file, table.get("dnv_capacity_factor")->source()),
                         "key 'dnv_capacity_factor' expects a share of the breaking strength > 0");
    read_dnv_set(table, "dnv_class_1", options.dnv_class_1, file);
    read_dnv_set(table, "dnv_class_2", options.dnv_class_2, file);
    read_api_set(table, "api_dynamic", options.api_dynamic, file);
    read_api_set(table, "api_quasi_static", options.api_quasi_static, file);
    read_uplift_lines(table, options, file);
    if (const auto* node = table.get("slack_allowed")) {
        const auto value = node->value<bool>();
        if (!node->is_boolean() || !value)
            throw InputError(location(file, node->source()),
                             "key 'slack_allowed' expects true or false");
        options.slack_allowed = *value;
    }
    read_allowed_offsets(table, options, file);
}

std::filesystem::path relative_to(const std::filesystem::path& case_file, const std::string& p) {
    const std::filesystem::path given(p);
    return given.is_absolute() ? given : case_file.parent_path() / given;
}

} // namespace

CaseFile read_case_text(std::string_view text, const std::filesystem::path& path) {
    toml::table root;
    try {
        root = toml::parse(text, path.string());
    } catch (const toml::parse_error& e) {
        throw InputError(location(path, e.source()), std::string(e.description()));
    }
    refuse_unknown_keys(root, top_level_keys, "the case file", path);
    CaseFile c;
    c.path = path;
    c.mooring = relative_to(path, required_string(root, "mooring", path, c.mooring_at));
    if (root.contains("vessel"))
        c.vessel = relative_to(path, required_string(root, "vessel", path, c.vessel_at));
    if (const auto* node = root.get("dof")) {
        const auto dof = node->value<std::int64_t>();
        if (!node->is_integer() || !dof || (*dof != three_dof && *dof != six_dof))
            throw InputError(location(path, node->source()), "key 'dof' expects 3 or 6");
        c.dof = static_cast<int>(*dof);
    }
    if (root.contains("environment"))
        c.environment = required_string(root, "environment", path, c.environment_at);
    if (const auto* node = root.get("constants")) {
        const auto* table = &sub_table(*node, "constants", path);
        refuse_unknown_keys(*table, constant_keys, "[constants]", path);
        c.constants.gravity = positive_number(*table, "gravity", c.constants.gravity, path);
        c.constants.water_density =
            positive_number(*table, "water_density", c.constants.water_density, path);
    }
    if (const auto* node = root.get("loads"))
        read_loads(sub_table(*node, "loads", path), c.force_options, path);
    if (const auto* node = root.get("fixed_force"))
        read_fixed_force(sub_table(*node, "fixed_force", path), c.force_options, path);
    if (const auto* node = root.get("statistics"))
        read_statistics(
            sub_table(*node, "statistics", path), c.motion_options, c.tension_options, path);
    if (const auto* node = root.get("motion"))
        read_motion(sub_table(*node, "motion", path), c.motion_options, path);
    if (const auto* node = root.get("tension"))
        read_tension(sub_table(*node, "tension", path), c, path);
    if (const auto* node = root.get("assessment"))
        read_assessment(sub_table(*node, "assessment", path), c.assessment, path);
    if (const auto* node = root.get("fatigue"))
        read_fatigue(sub_table(*node, "fatigue", path), c, path);
    c.force_options.dof = DofModel::with_six_dof(c.dof == six_dof);
    c.force_options.gravity = c.constants.gravity;
    c.tension_options.sam.gravity = c.constants.gravity;
    c.tension_options.sam.water_density = c.constants.water_density;
    c.tension_options.fem.gravity = c.constants.gravity;
    c.tension_options.fem.water_density = c.constants.water_density;
    return c;
}

env::SeaState read_case_environment(const CaseFile& c) {
    if (!c.environment) return {};
    SourceLocation at = c.environment_at;
    ++at.column; // the text starts after the opening quote
    EnvironmentLineOptions options;
    options.base_directory = c.path.parent_path();
    options.label = "case key 'environment'";
    return read_environment_groups(*c.environment, env::SeaState{}, at, options);
}

CaseFile read_case_file(const std::filesystem::path& path) {
    return read_case_text(read_text_file(path, "case file"), path);
}

} // namespace hawser::io
