// Writer of the MOSSI vessel description file (formats.md 3.8): the extended version-6 format,
// each number the file value whose conversion (mossi_detail) gives back the model's double.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/io/detail/mossi_conventions.hpp"
#include "hawser/io/mossi.hpp"
#include "hawser/vessel/interpolation.hpp"
#include "hawser/vessel/wave_number.hpp"

namespace hawser::io {

namespace {

namespace md = mossi_detail;
using md::Convention;
using vessel::Symmetry;

/// Degrees in a full circle.
using constants::full_circle_deg;
/// Characters of a text line before its text: the identifier and one blank.
constexpr std::size_t text_prefix = 6;
/// The blanks of the free format (is_blank), trimmed from the ends of a text.
constexpr const char* blanks = " \t\r\v\f";

std::string_view symmetry_name(Symmetry symmetry) {
    switch (symmetry) {
    case Symmetry::none:
        return "no";
    case Symmetry::port_starboard:
        return "port/starboard";
    case Symmetry::quadrant:
        return "quadrant";
    }
    return "no";
}

/// True when a component outside 1, 2, 6 is not zero (the data need the 6-DOF form).
bool beyond_three_dof(const Vec6& v) {
    return v(2) != 0.0 || v(3) != 0.0 || v(4) != 0.0;
}

bool beyond_three_dof(const Mat6& m) {
    for (Eigen::Index i = 0; i < vessel::dof; ++i) {
        for (Eigen::Index j = 0; j < vessel::dof; ++j) {
            const bool three = (i == 0 || i == 1 || i == 5) && (j == 0 || j == 1 || j == 5);
            if (!three && m(i, j) != 0.0) return true;
        }
    }
    return false;
}

/// The model indices of the components written in a 3-DOF or 6-DOF record.
std::vector<int> components(bool six_dof) {
    if (six_dof) return {0, 1, 2, 3, 4, 5};
    return {md::three_dof_components.begin(), md::three_dof_components.end()};
}

/// Directions of a block in the file's convention, in the order they are written.
struct FileDirections {
    std::vector<double> degrees;     ///< increasing
    std::vector<std::size_t> source; ///< model index of each
    bool exact = true;
};

FileDirections
file_directions(const std::vector<double>& radians, Convention convention, double lowest) {
    FileDirections out;
    std::vector<double> degrees;
    for (const double beta : radians) {
        const auto d = md::direction_to_file(beta, convention, lowest);
        degrees.push_back(d.degrees);
        out.exact = out.exact && d.exact;
    }
    out.source.resize(radians.size());
    std::iota(out.source.begin(), out.source.end(), std::size_t{0});
    std::stable_sort(out.source.begin(), out.source.end(), [&](std::size_t a, std::size_t b) {
        return degrees[a] < degrees[b];
    });
    for (const std::size_t i : out.source)
        out.degrees.push_back(degrees[i]);
    return out;
}

/// How a block's directions are checked on reading: an explicit ISYM (group 3) or the
/// conjecture from the last direction (group 4, coefficient blocks).
enum class SymmetryRule { isym, conjecture };

bool fits(Symmetry symmetry, const FileDirections& d, SymmetryRule rule) {
    if (d.degrees.empty()) return true;
    const double first = d.degrees.front();
    const double last = d.degrees.back();
    if (rule == SymmetryRule::isym)
        return md::symmetry_coverage_error(symmetry, first, last).empty();
    const auto conjectured = md::conjecture_symmetry(first, last);
    return conjectured.error.empty() && conjectured.symmetry == symmetry;
}

/// `field` is the member whose size gives the count ("MotionTransferFunctions::frequencies").
void check_count(std::string_view what,
                 std::string_view name,
                 std::size_t count,
                 std::string_view field) {
    if (count > static_cast<std::size_t>(md::max_count)) {
        throw invalid_value(
            field,
            fmt::format("{}: {} = {} cannot be written to a MOSSI file (at most {})",
                        what,
                        name,
                        count,
                        md::max_count));
    }
}

class MossiWriter {
public:
    MossiWriter(std::string file,
                const MossiWriteOptions& options,
                std::vector<Diagnostic>* warnings)
        : file_(std::move(file)), options_(options), warnings_(warnings) {}

    std::string write(const vessel::Vessel& vessel);

private:
    void emit(std::string_view text) {
        out_ += text;
        out_ += '\n';
        ++line_;
    }
    void record(const RecordWriter& writer);
    void warn(std::string message) {
        if (warnings_) warnings_->push_back({{file_, line_, 0}, std::move(message)});
    }
    void text_lines(const vessel::Vessel& vessel, int identifier);
    void list(int header, const std::vector<double>& values);
    /// The directions of a block as written, mirrored to the full circle when the file cannot
    /// carry the data's symmetry.
    template <typename Table>
    FileDirections
    prepare(Table& table, Convention convention, SymmetryRule rule, std::string_view what);

    void write_group_1(const vessel::Vessel& vessel);
    void write_matrix(int base, const Mat6& m, bool six_dof);
    void write_group_2(const vessel::Vessel& vessel);
    /// A coefficient block ready to write: the table (mirrored when needed), its directions.
    struct Coefficients {
        vessel::DirectionalCoefficients table;
        FileDirections directions;
        bool six_dof = false;
    };
    [[nodiscard]] Coefficients prepare_coefficients(const vessel::DirectionalCoefficients& c,
                                                    Convention convention,
                                                    std::string_view what);
    void write_coefficients(int base, const Coefficients& c);
    void write_damping(const vessel::Damping& d);
    void write_motion(const vessel::MotionTransferFunctions& rao);
    void write_drift(const vessel::DriftCoefficients& drift);
    void report();

    std::string file_;
    MossiWriteOptions options_;
    std::vector<Diagnostic>* warnings_;
    std::string out_;
    std::size_t line_ = 0;
    std::size_t shortened_ = 0; ///< records written with fewer digits to fit 80 columns
    std::size_t first_shortened_ = 0;
    std::size_t inexact_ = 0; ///< converted numbers that do not read back exactly
    std::size_t first_inexact_ = 0;
};

std::string MossiWriter::write(const vessel::Vessel& vessel) {
    if (!(options_.gravity > 0.0) || !std::isfinite(options_.gravity)) {
        throw invalid_value("MossiWriteOptions::gravity",
                            fmt::format("MossiWriteOptions::gravity {} must be positive and finite",
                                        options_.gravity));
    }
    emit("' MOSSI vessel description file (extended version-6 format) written by hawser");
    // Texts that did not come from a MOSSI text line go to comment lines.
    for (std::size_t i = 0; i < vessel.descriptions.size(); ++i) {
        const bool labelled =
            i < vessel.description_identifiers.size() &&
            std::find(md::text_identifiers.begin(),
                      md::text_identifiers.end(),
                      vessel.description_identifiers[i]) != md::text_identifiers.end();
        if (labelled) continue;
        std::string text = vessel.descriptions[i];
        std::replace(text.begin(), text.end(), '\n', ' ');
        std::replace(text.begin(), text.end(), '\r', ' ');
        emit(("' " + text).substr(0, free_format::line_width));
    }
    write_group_1(vessel);
    write_group_2(vessel);
    text_lines(vessel, md::text_group_3);
    if (vessel.motion) write_motion(*vessel.motion);
    text_lines(vessel, md::text_group_4);
    if (vessel.drift) write_drift(*vessel.drift);
    report();
    return std::move(out_);
}

void MossiWriter::record(const RecordWriter& writer) {
    bool exact = true;
    std::string text;
    try {
        text = writer.str(&exact);
    } catch (const InputError& e) { // a number of the model that is not finite
        throw located(e, {file_, line_ + 1, 0});
    }
    emit(text);
    if (!exact && shortened_++ == 0) first_shortened_ = line_;
}

void MossiWriter::report() {
    if (shortened_ > 0) {
        warn(fmt::format("{} line(s) written with fewer digits to fit {} columns (the first is "
                         "line {}); reading the file back gives slightly different values",
                         shortened_,
                         free_format::line_width,
                         first_shortened_));
    }
    if (inexact_ > 0) {
        warn(fmt::format("{} direction(s) or transfer function value(s) have no file value that "
                         "converts back to exactly the same double (the first on line {}); "
                         "written to 17 digits",
                         inexact_,
                         first_inexact_));
    }
}

void MossiWriter::text_lines(const vessel::Vessel& vessel, int identifier) {
    const std::size_t n =
        std::min(vessel.descriptions.size(), vessel.description_identifiers.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (vessel.description_identifiers[i] != identifier) continue;
        const std::string& original = vessel.descriptions[i];
        std::string text = original;
        std::replace(text.begin(), text.end(), '\n', ' ');
        const auto first = text.find_first_not_of(blanks);
        text = first == std::string::npos ? std::string() : text.substr(first);
        // A character that ends the identifier item needs no blank before it.
        const bool tight =
            !text.empty() && (text.front() == ',' || text.front() == '/' || text.front() == '\'');
        const std::size_t room = free_format::line_width - text_prefix + (tight ? 1 : 0);
        text = text.substr(0, room);
        text = text.substr(0, text.find_last_not_of(blanks) + 1);
        if (text != original) {
            warn(fmt::format("description \"{}\" written as \"{}\" (a text line holds {} "
                             "characters after its identifier, on one line, without leading or "
                             "trailing blanks)",
                             original,
                             text,
                             room));
        }
        emit(fmt::format("{}{}{}", identifier, text.empty() || tight ? "" : " ", text));
    }
}

void MossiWriter::list(int header, const std::vector<double>& values) {
    for (std::size_t i = 0, line = 1; i < values.size(); ++line) {
        RecordWriter writer;
        writer.integer(header + static_cast<long long>(line));
        for (std::size_t j = 0;
             j < static_cast<std::size_t>(md::values_per_line) && i < values.size();
             ++j, ++i)
            writer.real(values[i]);
        record(writer);
    }
}

template <typename Table>
FileDirections MossiWriter::prepare(Table& table,
                                    Convention convention,
                                    SymmetryRule rule,
                                    std::string_view what) {
    // The file directions must run increasing over less than a full turn, and a reader judges the
    // symmetry by where the set ends. [0, 360) fits every table read from a MOSSI file in [0,
    // 360); otherwise each cut of the circle just before a direction is tried (window [d, d +
    // 360) or [d - 360, d)), preferring one whose values convert back exactly.
    FileDirections d = file_directions(table.directions, convention, 0.0);
    if (fits(table.symmetry, d, rule) && d.exact) return d;
    std::optional<FileDirections> inexact;
    if (fits(table.symmetry, d, rule)) inexact = d;
    const std::vector<double> cuts = d.degrees;
    for (const double cut : cuts) {
        for (const double lowest : {cut, cut - full_circle_deg}) {
            FileDirections candidate = file_directions(table.directions, convention, lowest);
            if (!fits(table.symmetry, candidate, rule)) continue;
            if (candidate.exact) return candidate;
            if (!inexact) inexact = std::move(candidate);
        }
    }
    if (inexact) return *inexact;
    if (table.symmetry != Symmetry::none) {
        warn(fmt::format("{}: the directions cannot carry {} symmetry in a MOSSI file; written "
                         "mirrored to the full circle",
                         what,
                         symmetry_name(table.symmetry)));
        table = vessel::expand(table);
        d = file_directions(table.directions, convention, 0.0);
    }
    if (!fits(table.symmetry, d, rule)) {
        const auto conjectured = md::conjecture_symmetry(d.degrees.front(), d.degrees.back());
        warn(fmt::format("{}: the last direction written, {} deg, makes a reader assume {} "
                         "symmetry, which the data do not have",
                         what,
                         d.degrees.back(),
                         symmetry_name(conjectured.symmetry)));
    }
    return d;
}

// Group 1 ------------------------------------------------------------------------------------

void MossiWriter::write_group_1(const vessel::Vessel& vessel) {
    text_lines(vessel, md::text_mass);
    const bool six = vessel.mass_six_dof || (vessel.mass && beyond_three_dof(*vessel.mass)) ||
                     (vessel.added_mass && beyond_three_dof(*vessel.added_mass));
    if (vessel.mass) {
        record(RecordWriter().integer(md::mass_header).real(0.0).real(0.0).real(0.0));
        write_matrix(md::mass_header, *vessel.mass, six);
    }
    if (vessel.added_mass) write_matrix(md::added_mass_header, *vessel.added_mass, six);
    text_lines(vessel, md::text_stiffness);
    if (vessel.hydrostatic) {
        record(RecordWriter().integer(md::stiffness_header).real(0.0).real(0.0));
        const Mat3& k = *vessel.hydrostatic;
        for (int row = 0; row < 3; ++row) {
            record(RecordWriter()
                       .integer(md::stiffness_header + 1 + row)
                       .real(k(row, 0))
                       .real(k(row, 1))
                       .real(k(row, 2)));
        }
    }
}

void MossiWriter::write_matrix(int base, const Mat6& m, bool six_dof) {
    const auto c = components(six_dof);
    for (std::size_t row = 0; row < c.size(); ++row) {
        RecordWriter writer;
        writer.integer(base + 1 + static_cast<long long>(row));
        for (const int col : c)
            writer.real(m(c[row], col));
        record(writer);
    }
}

// Group 2 ------------------------------------------------------------------------------------

void MossiWriter::write_group_2(const vessel::Vessel& vessel) {
    text_lines(vessel, md::text_group_2);
    const auto& cq = vessel.current_quadratic;
    const auto& cl = vessel.current_linear;
    if (!cq.empty() || !cl.empty()) {
        // Prepared first: mirroring to the full circle may change the counts of 23100.
        const auto quadratic =
            prepare_coefficients(cq, Convention::going_to, "quadratic current coefficients");
        const auto linear =
            prepare_coefficients(cl, Convention::going_to, "linear current coefficients");
        record(RecordWriter()
                   .integer(md::current_header)
                   .integer(static_cast<long long>(quadratic.directions.source.size()))
                   .integer(static_cast<long long>(linear.directions.source.size())));
        write_coefficients(md::current_header, quadratic);
        write_coefficients(md::current_linear_base, linear);
    }
    write_damping(vessel.damping);
    if (!vessel.wind.empty()) {
        const auto wind =
            prepare_coefficients(vessel.wind, Convention::coming_from, "wind coefficients");
        record(RecordWriter()
                   .integer(md::wind_header)
                   .integer(static_cast<long long>(wind.directions.source.size())));
        write_coefficients(md::wind_header, wind);
    }
}

MossiWriter::Coefficients MossiWriter::prepare_coefficients(
    const vessel::DirectionalCoefficients& c, Convention convention, std::string_view what) {
    Coefficients out;
    if (c.empty()) return out;
    if (c.values.size() != c.directions.size()) {
        throw invalid_value(
            "DirectionalCoefficients::values",
            fmt::format(
                "{}: {} directions but {} values", what, c.directions.size(), c.values.size()));
    }
    out.table = c;
    out.directions = prepare(out.table, convention, SymmetryRule::conjecture, what);
    check_count(what,
                "the number of directions",
                out.directions.source.size(),
                "DirectionalCoefficients::directions");
    out.six_dof = out.table.six_dof;
    for (const auto& v : out.table.values)
        out.six_dof = out.six_dof || beyond_three_dof(v);
    return out;
}

void MossiWriter::write_coefficients(int base, const Coefficients& c) {
    const FileDirections& d = c.directions;
    for (std::size_t i = 0; i < d.source.size(); ++i) {
        RecordWriter writer;
        writer.integer(base + 1 + static_cast<long long>(i)).real(d.degrees[i]);
        for (const int component : components(c.six_dof))
            writer.real(c.table.values[d.source[i]](component));
        record(writer);
    }
    if (!d.exact && inexact_++ == 0) first_inexact_ = line_;
}

void MossiWriter::write_damping(const vessel::Damping& d) {
    if (d.quadratic_given) {
        const bool six = d.six_dof || beyond_three_dof(d.quadratic);
        RecordWriter point;
        point.integer(md::attack_point).real(d.point_of_attack.x()).real(d.point_of_attack.y());
        if (six || d.point_of_attack.z() != 0.0) point.real(d.point_of_attack.z());
        record(point);
        const auto c = components(six);
        for (std::size_t i = 0; i < c.size(); ++i) {
            record(RecordWriter()
                       .integer(md::attack_point + 1 + static_cast<long long>(i))
                       .real(d.quadratic(c[i])));
        }
    }
    if (d.linear_given) {
        const bool six = d.six_dof || beyond_three_dof(d.linear);
        record(RecordWriter().integer(md::linear_damping_header).real(0.0).real(0.0).real(0.0));
        write_matrix(md::linear_damping_header, d.linear, six);
    }
}

// Group 3 ------------------------------------------------------------------------------------

void MossiWriter::write_motion(const vessel::MotionTransferFunctions& given) {
    constexpr std::string_view what = "motion transfer functions";
    auto rao = given;
    static_cast<void>(vessel::expand(given)); // throws InputError if inconsistent
    const FileDirections d = prepare(rao, Convention::coming_from, SymmetryRule::isym, what);
    check_count(what, "NW", rao.frequencies.size(), "MotionTransferFunctions::frequencies");
    check_count(what, "NDIR", d.source.size(), "MotionTransferFunctions::directions");
    if (rao.frequencies.empty() || d.source.empty()) {
        throw invalid_value(rao.frequencies.empty() ? "MotionTransferFunctions::frequencies"
                                                    : "MotionTransferFunctions::directions",
                            "motion transfer functions without frequencies or directions cannot "
                            "be written to a MOSSI file");
    }
    record(RecordWriter()
               .integer(md::frequency_header)
               .integer(static_cast<long long>(rao.frequencies.size())));
    list(md::frequency_header, rao.frequencies);
    record(RecordWriter()
               .integer(md::direction_header)
               .integer(static_cast<long long>(d.source.size()))
               .integer(md::isym(rao.symmetry)));
    list(md::direction_header, d.degrees);
    if (!d.exact && inexact_++ == 0) first_inexact_ = line_;
    RecordWriter depth;
    depth.integer(md::water_depth_line);
    if (rao.water_depth > 0.0) depth.real(rao.water_depth);
    record(depth);

    std::vector<double> k;
    for (const double omega : rao.frequencies) {
        k.push_back(vessel::wave_number(omega, rao.water_depth, options_.gravity));
        if (!(k.back() > 0.0) || !std::isfinite(k.back())) {
            throw invalid_value("MotionTransferFunctions::frequencies",
                                fmt::format("{}: the frequency {} rad/s has no positive finite "
                                            "wave number to normalise the rotational transfer "
                                            "functions",
                                            what,
                                            omega));
        }
    }
    constexpr int first_rotation = 3; // model index of roll
    for (std::size_t i = 0; i < d.source.size(); ++i) {
        const auto& direction = rao.values[d.source[i]];
        for (int c = 0; c < vessel::dof; ++c) {
            const auto& h = direction[static_cast<std::size_t>(c)];
            for (std::size_t f = 0; f < h.size(); ++f) {
                const auto pair = md::rao_to_file(h[f], c >= first_rotation ? k[f] : 1.0);
                record(RecordWriter()
                           .integer(md::rao_identifier(
                               static_cast<int>(i) + 1, c + 1, static_cast<int>(f) + 1))
                           .real(pair.amplitude)
                           .real(pair.phase_degrees));
                if (!pair.exact && inexact_++ == 0) first_inexact_ = line_;
            }
        }
    }
}

// Group 4 ------------------------------------------------------------------------------------

void MossiWriter::write_drift(const vessel::DriftCoefficients& given) {
    constexpr std::string_view what = "drift coefficients";
    auto drift = given;
    static_cast<void>(vessel::expand(given)); // throws InputError if inconsistent
    const FileDirections d =
        prepare(drift, Convention::coming_from, SymmetryRule::conjecture, what);
    check_count(what, "NWWAC", drift.frequencies.size(), "DriftCoefficients::frequencies");
    check_count(what, "NDIRWA", d.source.size(), "DriftCoefficients::directions");
    if (drift.frequencies.empty() || d.source.empty()) {
        throw invalid_value(drift.frequencies.empty() ? "DriftCoefficients::frequencies"
                                                      : "DriftCoefficients::directions",
                            "drift coefficients without frequencies or directions cannot be "
                            "written to a MOSSI file");
    }
    RecordWriter header;
    header.integer(md::drift_header)
        .integer(static_cast<long long>(drift.frequencies.size()))
        .integer(static_cast<long long>(d.source.size()));
    if (!drift.damping.empty()) header.word(md::drift_damping_keyword);
    record(header);
    list(md::drift_frequencies, drift.frequencies);
    list(md::drift_directions, d.degrees);
    if (!d.exact && inexact_++ == 0) first_inexact_ = line_;
    bool six = drift.six_dof;
    for (const auto& row : drift.values) {
        for (const auto& v : row)
            six = six || beyond_three_dof(v);
    }
    for (std::size_t i = 0; i < d.source.size(); ++i) {
        const auto& row = drift.values[d.source[i]];
        for (std::size_t f = 0; f < row.size(); ++f) {
            RecordWriter writer;
            writer.integer(md::drift_identifier(
                md::drift_base, static_cast<int>(i) + 1, static_cast<int>(f) + 1));
            for (const int component : components(six))
                writer.real(row[f](component));
            record(writer);
        }
    }
    if (drift.damping.empty()) return;
    for (std::size_t i = 0; i < d.source.size(); ++i) {
        const auto& row = drift.damping[d.source[i]];
        for (std::size_t f = 0; f < row.size(); ++f) {
            RecordWriter writer;
            writer.integer(md::drift_identifier(
                md::drift_damping_base, static_cast<int>(i) + 1, static_cast<int>(f) + 1));
            for (Eigen::Index r = 0; r < 3; ++r) {
                for (Eigen::Index c = 0; c < 3; ++c)
                    writer.real(row[f](r, c));
            }
            record(writer);
        }
    }
}

} // namespace

std::string write_mossi_file(const vessel::Vessel& vessel,
                             const MossiWriteOptions& options,
                             std::vector<Diagnostic>* warnings) {
    return MossiWriter("<output>", options, warnings).write(vessel);
}

void write_mossi_file(const vessel::Vessel& vessel,
                      const std::filesystem::path& path,
                      const MossiWriteOptions& options,
                      std::vector<Diagnostic>* warnings) {
    const std::string text = MossiWriter(path.string(), options, warnings).write(vessel);
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError({path.string()}, "cannot write the MOSSI file");
}

} // namespace hawser::io
