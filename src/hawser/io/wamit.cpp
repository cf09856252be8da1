#include "hawser/io/wamit.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstddef>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/core/constants.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/text.hpp"

namespace hawser::io {
namespace {

using Complex = std::complex<double>;
using CMat6 = Eigen::Matrix<Complex, 6, 6>;
using CVec6 = Eigen::Matrix<Complex, 6, 1>;

/// Rigid-body modes of body 1 (WAMIT numbers the modes of body n as 6(n-1)+1 .. 6n).
constexpr std::size_t modes = 6;

// Conventions (formats.md 6.3). WAMIT body axes: x forward, y to port, z up; hawser: x1 forward,
// x2 starboard, x3 down. The change of axes is T = diag(1, -1, -1, 1, -1, -1): y and z change
// sign, so do the rotations about them; the rotation about x does not (the frame stays
// right-handed).
constexpr std::array<double, modes> axis_flip = {1.0, -1.0, -1.0, 1.0, -1.0, -1.0};
/// Factor applied to a WAMIT RAO: surge and roll phase + 180 deg, the others unchanged
/// (formats.md 6.3, the rule MIMOSA applies to WADAM data). It is the axis flip T times a common
/// -1, i.e. the phase reference is the wave elevation measured along x3 (docs/user/wamit.md).
constexpr std::array<double, modes> rao_factor = {-1.0, 1.0, 1.0, -1.0, 1.0, 1.0};

constexpr double zero_frequency_period = -1.0;    ///< PER of the zero-frequency block in `.1`
constexpr double infinite_frequency_period = 0.0; ///< PER of the infinite-frequency block
/// Relative difference below which two periods of different files are the same (WAMIT writes
/// 7 significant digits).
constexpr double period_match_rtol = 1e-6;
/// Two headings closer than this are the same [deg] (WAMIT writes 7 significant digits).
constexpr double heading_tolerance_deg = 1e-6;
using constants::full_circle_deg;
constexpr double half_circle_deg = 180.0;
constexpr double quarter_circle_deg = 90.0;
/// With no symmetry, a gap between two headings wider than this gives a warning [deg].
constexpr double coverage_gap_warning_deg = 90.0;
/// |x - round(x)| allowed for an integer column (mode indices).
constexpr double integral_tolerance = 1e-6;

// Field names of the numeric files (WAMIT manual, chapter 4 of the output files).
constexpr std::array<std::string_view, 5> radiation_fields = {"PER", "I", "J", "Abar", "Bbar"};
constexpr std::array<std::string_view, 7> response_fields = {
    "PER", "BETA", "I", "Mod", "Pha", "Re", "Im"};
constexpr std::array<std::string_view, 8> drift_fields = {
    "PER", "BETA1", "BETA2", "I", "Mod", "Pha", "Re", "Im"};
constexpr std::array<std::string_view, 3> hydrostatic_fields = {"I", "J", "Cbar"};

int rotations(std::size_t i) {
    return i >= 3 ? 1 : 0;
}

/// WAMIT's non-dimensionalisation (formats.md 6.3): each quantity is the SI value divided by
/// rho^a g^b L^k with k depending on whether the indices are translations or rotations.
struct Scales {
    double rho = 0.0; ///< [kg/m^3]
    double g = 0.0;   ///< [m/s^2]
    double L = 0.0;   ///< ULEN [m]

    [[nodiscard]] double power(int k) const { return std::pow(L, k); }
    /// A = Abar rho L^k, k = 3, 4, 5.
    [[nodiscard]] double added_mass(std::size_t i, std::size_t j) const {
        return rho * power(3 + rotations(i) + rotations(j));
    }
    /// B = Bbar rho omega L^k.
    [[nodiscard]] double damping(std::size_t i, std::size_t j, double omega) const {
        return added_mass(i, j) * omega;
    }
    /// C = Cbar rho g L^k, k = 2, 3, 4.
    [[nodiscard]] double stiffness(std::size_t i, std::size_t j) const {
        return rho * g * power(2 + rotations(i) + rotations(j));
    }
    /// Exciting force per unit wave amplitude: X = Xbar rho g L^m, m = 2 forces, 3 moments.
    [[nodiscard]] double force(std::size_t i) const { return rho * g * power(2 + rotations(i)); }
    /// Motion per unit wave amplitude: xi = xibar / L^n, n = 0 translations, 1 rotations.
    [[nodiscard]] double motion(std::size_t i) const { return power(-rotations(i)); }
    /// Mean drift per squared wave amplitude: F = Fbar rho g L^m, m = 1 forces, 2 moments.
    [[nodiscard]] double drift(std::size_t i) const { return rho * g * power(1 + rotations(i)); }
};

/// T M T: from WAMIT axes to hawser axes and back (T is its own inverse).
Mat6 flip_axes(const Mat6& m) {
    Mat6 r = m;
    for (std::size_t i = 0; i < modes; ++i)
        for (std::size_t j = 0; j < modes; ++j)
            r(i, j) = r(i, j) * axis_flip[i] * axis_flip[j] + 0.0; // + 0.0: no -0 entries
    return r;
}

// ---------------------------------------------------------------------------------------------
// Text files and items

/// A whole file in memory, split into physical lines (LF or CR-LF).
class TextFile {
public:
    /// Throws InputError naming the file (and `what`) when it cannot be read.
    static TextFile load(const std::filesystem::path& path, std::string_view what = "file") {
        TextFile file;
        file.name_ = path.string();
        file.text_ = read_text_file(path, what);
        std::size_t start = 0;
        while (start < file.text_.size()) {
            std::size_t end = file.text_.find('\n', start);
            if (end == std::string::npos) end = file.text_.size();
            std::size_t length = end - start;
            if (length > 0 && file.text_[start + length - 1] == '\r') --length;
            file.lines_.emplace_back(start, length);
            start = end + 1;
        }
        return file;
    }

    [[nodiscard]] const std::string& name() const { return name_; }
    [[nodiscard]] std::size_t size() const { return lines_.size(); }
    /// Line `index` (0-based) without its end.
    [[nodiscard]] std::string_view line(std::size_t index) const {
        return std::string_view(text_).substr(lines_[index].first, lines_[index].second);
    }
    /// Location of line `index` (0-based), column `column` (1-based, 0 = unknown).
    [[nodiscard]] SourceLocation at(std::size_t index, std::size_t column = 0) const {
        return {name_, index + 1, column};
    }
    /// Location just after the last line.
    [[nodiscard]] SourceLocation end() const { return {name_, lines_.size() + 1, 0}; }

private:
    std::string name_;
    std::string text_;
    std::vector<std::pair<std::size_t, std::size_t>> lines_; ///< offset and length of each line
};

/// One blank-separated item of a line.
struct Item {
    std::string_view text;
    std::size_t column = 0; ///< 1-based
};

std::vector<Item> split_items(std::string_view line, std::size_t from = 0) {
    std::vector<Item> items;
    std::size_t i = from;
    while (i < line.size()) {
        while (i < line.size() && is_blank(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_blank(line[i]))
            ++i;
        if (i > start) items.push_back({line.substr(start, i - start), start + 1});
    }
    return items;
}

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

std::string trimmed(std::string_view text) {
    const auto items = split_items(text);
    std::string out;
    for (const Item& item : items) {
        if (!out.empty()) out += ' ';
        out += item.text;
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Numeric files: `.1`, `.3`, `.4`, `.8`, `.9`, `.hst`

/// One data line of a numeric file.
struct Row {
    std::vector<double> values;
    std::vector<std::size_t> columns; ///< 1-based column of each value
    std::size_t line = 0;             ///< 0-based line index
};

/// The data lines of a WAMIT numeric file. Leading lines whose first item is not a number are
/// headers (WAMIT option NUMHDR) and are skipped; blank lines are skipped; every other line must
/// hold min_items..fields.size() numbers.
std::vector<Row>
read_rows(const TextFile& file, std::span<const std::string_view> fields, std::size_t min_items) {
    std::vector<Row> rows;
    bool in_data = false;
    for (std::size_t n = 0; n < file.size(); ++n) {
        const auto items = split_items(file.line(n));
        if (items.empty()) continue;
        if (!in_data && !parse_number(items.front().text)) continue; // a header line
        in_data = true;
        Row row;
        row.line = n;
        for (std::size_t k = 0; k < items.size(); ++k) {
            if (k >= fields.size()) {
                throw InputError(file.at(n, items[k].column),
                                 fmt::format("expected at most {} items ({}), found {}",
                                             fields.size(),
                                             fmt::join(fields, " "),
                                             items.size()));
            }
            const auto value = parse_number(items[k].text);
            if (!value) {
                throw InputError(file.at(n, items[k].column),
                                 fmt::format("field '{}' expects a number, found \"{}\"",
                                             fields[k],
                                             items[k].text));
            }
            row.values.push_back(*value);
            row.columns.push_back(items[k].column);
        }
        if (row.values.size() < min_items) {
            const std::size_t column = items.back().column + items.back().text.size();
            throw InputError(file.at(n, column),
                             fmt::format("field '{}' is missing: expected {} items ({}), found {}",
                                         fields[row.values.size()],
                                         min_items,
                                         fmt::join(fields.first(min_items), " "),
                                         row.values.size()));
        }
        rows.push_back(std::move(row));
    }
    if (rows.empty()) throw InputError(file.end(), "the file holds no data lines");
    return rows;
}

/// A mode or matrix index (1-based in the file) of item `k`; 0-based on return.
std::size_t
index_field(const TextFile& file, const Row& row, std::size_t k, std::string_view field) {
    const double x = row.values[k];
    if (std::abs(x - std::round(x)) >= integral_tolerance || x == 0.0) {
        throw InputError(
            file.at(row.line, row.columns[k]),
            fmt::format("field '{}' expects a non-zero integer index, found {}", field, x));
    }
    return static_cast<std::size_t>(std::abs(std::lround(x))) - 1;
}

/// The PER of item 0: a positive period [s], 0 (infinite frequency) or -1 (zero frequency).
double period_field(const TextFile& file, const Row& row) {
    const double per = row.values[0];
    if (per < 0.0 && per != zero_frequency_period) {
        throw InputError(file.at(row.line, row.columns[0]),
                         fmt::format("field 'PER' expects a wave period in seconds (> 0), 0 or "
                                     "-1, found {} (was the file written with IPEROUT other than "
                                     "period?)",
                                     per));
    }
    return per;
}

double normalise_heading_deg(double beta_deg) {
    double b = std::fmod(beta_deg, full_circle_deg);
    if (b < 0.0) b += full_circle_deg;
    if (b >= full_circle_deg - heading_tolerance_deg || std::abs(b) < heading_tolerance_deg) {
        b = 0.0;
    }
    return b;
}

/// Added mass and damping of one period of `.1` (non-dimensional, WAMIT axes).
struct RadiationBlock {
    Mat6 A = Mat6::Zero();
    Mat6 B = Mat6::Zero();
    std::size_t line = 0; ///< first line of the block
};

struct RadiationTable {
    std::map<double, RadiationBlock> by_period; ///< PER -> block (PER = -1, 0 and > 0)
    bool other_bodies = false;                  ///< indices > 6 were skipped
};

RadiationTable read_radiation(const TextFile& file) {
    RadiationTable table;
    for (const Row& row : read_rows(file, radiation_fields, 4)) {
        const double per = period_field(file, row);
        const bool limit = per <= infinite_frequency_period;
        if (!limit && row.values.size() < radiation_fields.size()) {
            throw InputError(
                file.at(row.line, row.columns.back() + 1),
                fmt::format("field 'Bbar' is missing: a period of {} s needs PER I J Abar Bbar",
                            per));
        }
        const std::size_t i = index_field(file, row, 1, "I");
        const std::size_t j = index_field(file, row, 2, "J");
        auto [it, inserted] = table.by_period.try_emplace(per);
        if (inserted) it->second.line = row.line;
        if (i >= modes || j >= modes) {
            table.other_bodies = true;
            continue;
        }
        it->second.A(i, j) = row.values[3];
        if (!limit) it->second.B(i, j) = row.values[4];
    }
    return table;
}

/// Values of one (period, heading) of a `.3`, `.4`, `.8` or `.9` file (Re + i Im per mode).
struct ModeValues {
    std::array<Complex, modes> value{};
    std::array<bool, modes> given{};
    std::size_t line = 0; ///< first line
};

/// A `.3`/`.4`/`.8`/`.9` file: period -> normalised heading [deg] -> values.
struct DirectionalTable {
    std::map<double, std::map<double, ModeValues>> rows;
    std::vector<double> headings; ///< normalised headings [deg], increasing
    /// Headings skipped as repeats of a direction given before: (repeat, first) [deg], e.g.
    /// (180, -180).
    std::vector<std::pair<double, double>> aliases;
    std::size_t missing_modes = 0;         ///< (period, heading, mode) without a row
    bool other_bodies = false;             ///< modes > 6 were skipped
    std::size_t skipped_limit_periods = 0; ///< rows with PER <= 0
    std::size_t skipped_bidirectional = 0; ///< `.8`/`.9` rows with BETA1 != BETA2
};

/// Modes that a file gives: all six, or surge, sway and yaw (`.8`).
using ModeSet = std::array<bool, modes>;
constexpr ModeSet all_modes = {true, true, true, true, true, true};
constexpr ModeSet momentum_modes = {true, true, false, false, false, true};

/// Reads a `.3`/`.4` file (`bidirectional` false) or a `.8`/`.9` file (true); checks that every
/// period has every heading and counts the `expected` modes without a row.
DirectionalTable
read_directional(const TextFile& file, bool bidirectional, const ModeSet& expected = all_modes) {
    const std::span<const std::string_view> fields =
        bidirectional ? std::span<const std::string_view>(drift_fields)
                      : std::span<const std::string_view>(response_fields);
    const std::size_t mode_item = bidirectional ? 3 : 2;
    DirectionalTable table;
    std::map<double, double> raw_of; // normalised heading -> heading as first written
    for (const Row& row : read_rows(file, fields, fields.size())) {
        const double per = period_field(file, row);
        if (per <= infinite_frequency_period) {
            ++table.skipped_limit_periods;
            continue;
        }
        const double beta = row.values[1];
        if (bidirectional && std::abs(row.values[2] - beta) > heading_tolerance_deg) {
            ++table.skipped_bidirectional;
            continue;
        }
        const double mode_value = row.values[mode_item];
        if (mode_value < 0.0) continue; // `.9`: second evaluation of the moments (I = -4..-6)
        const std::size_t mode = index_field(file, row, mode_item, fields[mode_item]);
        if (mode >= modes) {
            table.other_bodies = true;
            continue;
        }
        const double key = normalise_heading_deg(beta);
        const auto [raw, first_time] = raw_of.try_emplace(key, beta);
        if (!first_time && std::abs(raw->second - beta) > heading_tolerance_deg) {
            const std::pair alias(beta, raw->second);
            if (std::find(table.aliases.begin(), table.aliases.end(), alias) ==
                table.aliases.end()) {
                table.aliases.push_back(alias);
            }
            continue;
        }
        auto [it, inserted] = table.rows[per].try_emplace(key);
        ModeValues& v = it->second;
        if (inserted) v.line = row.line;
        if (v.given[mode]) {
            throw InputError(
                file.at(row.line, row.columns[mode_item]),
                fmt::format(
                    "mode {} of PER = {} s, heading {} deg is given twice", mode + 1, per, beta));
        }
        v.given[mode] = true;
        v.value[mode] = Complex(row.values[fields.size() - 2], row.values[fields.size() - 1]);
    }
    if (table.rows.empty()) {
        throw InputError(file.end(),
                         bidirectional ? "no unidirectional (BETA1 = BETA2) rows with PER > 0"
                                       : "no rows with PER > 0");
    }
    for (const auto& [key, raw] : raw_of)
        table.headings.push_back(key);
    for (const auto& [per, by_heading] : table.rows) {
        for (const double heading : table.headings) {
            if (!by_heading.contains(heading)) {
                throw InputError(file.end(),
                                 fmt::format("no rows for PER = {} s, heading {} deg: every period "
                                             "needs every heading",
                                             per,
                                             raw_of.at(heading)));
            }
        }
        for (const auto& [heading, v] : by_heading) {
            for (std::size_t c = 0; c < modes; ++c)
                table.missing_modes += expected[c] && !v.given[c] ? 1 : 0;
        }
    }
    return table;
}

/// `.hst`: non-dimensional hydrostatic and gravitational restoring, WAMIT axes.
Mat6 read_hst(const TextFile& file) {
    Mat6 c = Mat6::Zero();
    for (const Row& row : read_rows(file, hydrostatic_fields, hydrostatic_fields.size())) {
        const std::size_t i = index_field(file, row, 0, "I");
        const std::size_t j = index_field(file, row, 1, "J");
        if (i < modes && j < modes) c(i, j) = row.values[2];
    }
    return c;
}

// ---------------------------------------------------------------------------------------------
// The main output `.out`

struct OutHeader {
    double gravity = 0.0;      ///< [m/s^2]
    double length_scale = 0.0; ///< ULEN [m]
    double water_depth = 0.0;  ///< [m]; 0 = infinite
    std::optional<double> density;
    std::optional<Vec3> volumes;         ///< VOLX, VOLY, VOLZ [m^3]
    std::optional<Vec3> buoyancy_centre; ///< [m], WAMIT axes
    std::optional<Mat6> hydrostatic;     ///< non-dimensional, WAMIT axes
    std::vector<double> gravity_centre;  ///< Zg, or Xg Yg Zg [m], WAMIT axes
    std::optional<Mat3> radii;           ///< radii of gyration [m] (alternative form 1)
    std::string version;
    std::string title;
    bool several_bodies = false;
};

std::string count_text(std::size_t count) {
    return count == 1 ? std::string("a number") : fmt::format("{} numbers", count);
}

/// The numbers after `label` on line `n`, at least `min_count` and at most `max_count`;
/// nullopt when the line does not hold `label`.
std::optional<std::vector<double>> numbers_after(const TextFile& file,
                                                 std::size_t n,
                                                 std::string_view label,
                                                 std::size_t min_count,
                                                 std::size_t max_count) {
    const std::string_view line = file.line(n);
    const std::size_t at = line.find(label);
    if (at == std::string_view::npos) return std::nullopt;
    const auto items = split_items(line, at + label.size());
    std::vector<double> values;
    for (const Item& item : items) {
        if (values.size() == max_count) break;
        const auto value = parse_number(item.text);
        if (!value) {
            if (values.size() >= min_count) break;
            throw InputError(file.at(n, item.column),
                             fmt::format("'{}' expects {}, found \"{}\"",
                                         trimmed(label),
                                         count_text(min_count),
                                         item.text));
        }
        values.push_back(*value);
    }
    if (values.size() < min_count) {
        throw InputError(
            file.at(n, line.size() + 1),
            fmt::format(
                "'{}' expects {}, found {}", trimmed(label), count_text(min_count), values.size()));
    }
    return values;
}

double positive(const TextFile& file, std::size_t n, std::string_view label, double value) {
    if (value > 0.0) return value;
    throw InputError(file.at(n),
                     fmt::format("'{}' must be positive, found {}", trimmed(label), value));
}

OutHeader read_out(const TextFile& file) {
    OutHeader h;
    std::optional<std::size_t> gravity_line, scale_line, depth_line;
    std::array<bool, 3> c_rows{};
    Mat6 c = Mat6::Zero();
    std::size_t volume_lines = 0;
    for (std::size_t n = 0; n < file.size(); ++n) {
        const std::string_view line = file.line(n);
        if (h.version.empty() && line.find("WAMIT") != std::string_view::npos &&
            line.find("Version") != std::string_view::npos) {
            h.version = trimmed(line);
        }
        if (h.title.empty() && line.find("Input from Geometric Data File:") != line.npos &&
            n + 1 < file.size()) {
            h.title = trimmed(file.line(n + 1));
        }
        if (!gravity_line) {
            if (const auto v = numbers_after(file, n, "Gravity:", 1, 1)) {
                h.gravity = positive(file, n, "Gravity:", v->front());
                gravity_line = n;
            }
        }
        if (!scale_line) {
            if (const auto v = numbers_after(file, n, "Length scale:", 1, 1)) {
                h.length_scale = positive(file, n, "Length scale:", v->front());
                scale_line = n;
            }
        }
        if (!depth_line) {
            constexpr std::string_view label = "Water depth:";
            if (const std::size_t at = line.find(label); at != line.npos) {
                const auto items = split_items(line, at + label.size());
                if (items.empty() || !(iequals(items[0].text, "infinite") ||
                                       parse_number(items[0].text).value_or(-1.0) > 0.0)) {
                    throw InputError(file.at(n, items.empty() ? line.size() + 1 : items[0].column),
                                     "'Water depth:' expects a positive depth or \"infinite\"");
                }
                h.water_depth =
                    iequals(items[0].text, "infinite") ? 0.0 : *parse_number(items[0].text);
                depth_line = n;
            }
        }
        if (!h.density) {
            if (const auto v = numbers_after(file, n, "Water density:", 1, 1)) {
                h.density = positive(file, n, "Water density:", v->front());
            }
        }
        if (const auto v = numbers_after(file, n, "Volumes (VOLX,VOLY,VOLZ):", 3, 3)) {
            if (++volume_lines > 1) {
                h.several_bodies = true;
                break; // the next body's block: body 1 only
            }
            h.volumes = Vec3((*v)[0], (*v)[1], (*v)[2]);
        }
        if (!h.buoyancy_centre) {
            if (const auto v = numbers_after(file, n, "Center of Buoyancy (Xb,Yb,Zb):", 3, 3)) {
                h.buoyancy_centre = Vec3((*v)[0], (*v)[1], (*v)[2]);
            }
        }
        if (const auto v = numbers_after(file, n, "C(3,3),C(3,4),C(3,5):", 3, 3)) {
            c(2, 2) = (*v)[0];
            c(2, 3) = c(3, 2) = (*v)[1];
            c(2, 4) = c(4, 2) = (*v)[2];
            c_rows[0] = true;
        }
        if (const auto v = numbers_after(file, n, "C(4,4),C(4,5),C(4,6):", 3, 3)) {
            c(3, 3) = (*v)[0];
            c(3, 4) = c(4, 3) = (*v)[1];
            c(3, 5) = (*v)[2];
            c_rows[1] = true;
        }
        if (const auto v = numbers_after(file, n, "C(5,5),C(5,6):", 2, 2)) {
            c(4, 4) = (*v)[0];
            c(4, 5) = (*v)[1];
            c_rows[2] = true;
        }
        if (h.gravity_centre.empty() && line.find("Center of Gravity") != line.npos) {
            if (const auto v = numbers_after(file, n, "):", 1, 3)) {
                if (v->size() == 2) {
                    throw InputError(file.at(n),
                                     "'Center of Gravity (Xg,Yg,Zg):' expects Zg or Xg Yg Zg");
                }
                h.gravity_centre = *v;
            }
        }
        if (!h.radii) {
            if (const auto v = numbers_after(file, n, "Radii of gyration:", 3, 3)) {
                Mat3 r;
                r.row(0) << (*v)[0], (*v)[1], (*v)[2];
                for (std::size_t k = 1; k < 3; ++k) {
                    if (n + k >= file.size()) {
                        throw InputError(file.end(), "'Radii of gyration:' expects three rows");
                    }
                    const auto w = numbers_after(file, n + k, "", 3, 3);
                    r.row(static_cast<Eigen::Index>(k)) << (*w)[0], (*w)[1], (*w)[2];
                }
                h.radii = r;
            }
        }
    }
    if (!gravity_line) {
        throw InputError(file.end(),
                         "no 'Gravity:' line: not a WAMIT main output file (.out) or one cut "
                         "before its header");
    }
    if (!scale_line) throw InputError(file.end(), "no 'Length scale:' line (ULEN)");
    if (!depth_line) throw InputError(file.end(), "no 'Water depth:' line");
    const bool any_c = c_rows[0] || c_rows[1] || c_rows[2];
    if (any_c && !(c_rows[0] && c_rows[1] && c_rows[2])) {
        throw InputError(file.end(),
                         "the hydrostatic restoring coefficients are incomplete: expected the "
                         "lines C(3,3),C(3,4),C(3,5):, C(4,4),C(4,5),C(4,6): and C(5,5),C(5,6):");
    }
    if (any_c) h.hydrostatic = c;
    return h;
}

// ---------------------------------------------------------------------------------------------
// Mass and external matrices: `.mmx` and `.frc`

/// Dimensional matrices about the origin, WAMIT axes.
struct BodyMatrices {
    std::optional<Mat6> mass;
    std::optional<Mat6> damping;
    std::optional<Mat6> stiffness;
    std::optional<double> density; ///< RHO of a `.frc`
    std::string source;            ///< file name, for messages
};

/// `.mmx`: the block after the line naming MASS(I,J): rows "I J MASS [DAMP STIF]", or
/// "I J MASS/RHO" (alternative form 1).
BodyMatrices read_mmx(const TextFile& file, double rho) {
    BodyMatrices m;
    m.source = file.name();
    std::size_t n = 0;
    while (n < file.size() && file.line(n).find("MASS(I,J)") == std::string_view::npos)
        ++n;
    if (n == file.size()) return m;
    const std::string_view header = file.line(n);
    const bool per_density = header.find("/RHO") != std::string_view::npos;
    const bool externals = header.find("STIF") != std::string_view::npos;
    Mat6 mass = Mat6::Zero(), damping = Mat6::Zero(), stiffness = Mat6::Zero();
    constexpr std::array<std::string_view, 5> fields = {"I", "J", "MASS", "DAMP", "STIF"};
    const std::size_t count = externals ? 5 : 3;
    for (++n; n < file.size(); ++n) {
        const auto items = split_items(file.line(n));
        if (items.empty()) continue;
        if (!parse_number(items[0].text)) break;
        Row row;
        row.line = n;
        for (std::size_t k = 0; k < count; ++k) {
            const auto value = k < items.size() ? parse_number(items[k].text) : std::nullopt;
            if (!value) {
                const std::size_t column = k < items.size()
                                               ? items[k].column
                                               : items.back().column + items.back().text.size();
                throw InputError(file.at(n, column),
                                 fmt::format("field '{}' expects a number{}",
                                             fields[k],
                                             k < items.size()
                                                 ? fmt::format(", found \"{}\"", items[k].text)
                                                 : std::string(" (the item is missing)")));
            }
            row.values.push_back(*value);
            row.columns.push_back(items[k].column);
        }
        const std::size_t i = index_field(file, row, 0, "I");
        const std::size_t j = index_field(file, row, 1, "J");
        if (i >= modes || j >= modes) continue;
        mass(i, j) = row.values[2] * (per_density ? rho : 1.0);
        if (externals) {
            damping(i, j) = row.values[3];
            stiffness(i, j) = row.values[4];
        }
    }
    m.mass = mass;
    if (externals) {
        m.damping = damping;
        m.stiffness = stiffness;
    }
    return m;
}

/// The leading numbers of a line (a `.frc` line may end in a comment such as "#RHO").
std::vector<std::pair<double, std::size_t>> leading_numbers(std::string_view line) {
    std::vector<std::pair<double, std::size_t>> values;
    for (const Item& item : split_items(line)) {
        const auto value = parse_number(item.text);
        if (!value) break;
        values.emplace_back(*value, item.column);
    }
    return values;
}

enum class FrcForm { one, two, three };

/// Items of the IOPTN line of a `.frc` (WAMIT 6 has 9, WAMIT 7 up to 16).
constexpr std::size_t ioptn_count = 9;

struct Frc {
    FrcForm form = FrcForm::one;
    BodyMatrices matrices;
};

/// `.frc` (WAMIT force control file). Alternative form 2 gives RHO, the centre of gravity and
/// optional 6x6 mass, damping and stiffness matrices; form 1 (VCG and radii of gyration) holds
/// nothing that the `.out` does not print; form 3 names per-body files, which are not read.
Frc read_frc(const TextFile& file) {
    Frc frc;
    frc.matrices.source = file.name();
    // Significant lines after the title line. Some files leave the title out and start with
    // IOPTN (9 or more integers): then the first line is data.
    const bool titled = file.size() == 0 || leading_numbers(file.line(0)).size() < ioptn_count;
    std::vector<std::size_t> lines;
    for (std::size_t n = titled ? 1 : 0; n < file.size(); ++n) {
        if (!split_items(file.line(n)).empty()) lines.push_back(n);
    }
    std::size_t next = 0;
    const auto numbers = [&](std::size_t count, std::string_view what) {
        if (next >= lines.size()) {
            throw InputError(file.end(), fmt::format("the file ends before {}", what));
        }
        const std::size_t n = lines[next++];
        const auto values = leading_numbers(file.line(n));
        if (values.size() < count) {
            const auto items = split_items(file.line(n));
            const std::size_t column =
                values.size() < items.size() ? items[values.size()].column : file.line(n).size();
            throw InputError(file.at(n, column),
                             fmt::format("expected {} ({} numbers)", what, count));
        }
        return std::pair{n, values};
    };
    // Line 2 IOPTN, line 3 RHO (forms 2, 3) or VCG (form 1), line 4 XCG YCG ZCG (form 2), a
    // file name (form 3) or the first row of XPRDCT (form 1); line 5 IMASS (form 2) or XPRDCT.
    numbers(1, "IOPTN(1..9)");
    const auto [rho_line, rho] = numbers(1, "RHO or VCG");
    if (next >= lines.size() || leading_numbers(file.line(lines[next])).empty()) {
        frc.form = FrcForm::three;
        return frc;
    }
    numbers(3, "XCG YCG ZCG or the first row of XPRDCT");
    if (next >= lines.size()) throw InputError(file.end(), "the file ends before IMASS or XPRDCT");
    if (leading_numbers(file.line(lines[next])).size() >= 3) return frc; // form 1
    frc.form = FrcForm::two;
    frc.matrices.density = positive(file, rho_line, "RHO", rho.front().first);
    const auto matrix = [&](std::string_view flag) -> std::optional<Mat6> {
        const auto [n, values] = numbers(1, flag);
        const double x = values.front().first;
        if (x != 0.0 && x != 1.0) {
            throw InputError(file.at(n, values.front().second),
                             fmt::format("field '{}' expects 0 or 1, found {}", flag, x));
        }
        if (x == 0.0) return std::nullopt;
        Mat6 m;
        for (std::size_t i = 0; i < modes; ++i) {
            const auto row = numbers(modes, fmt::format("row {} of the matrix of {}", i + 1, flag));
            for (std::size_t j = 0; j < modes; ++j)
                m(i, j) = row.second[j].first;
        }
        return m;
    };
    frc.matrices.mass = matrix("IMASS");
    frc.matrices.damping = matrix("IDAMP");
    frc.matrices.stiffness = matrix("ISTIF");
    return frc;
}

/// The mass of a freely floating body described by alternative form 1 (the `.out` prints VCG,
/// or XG YG ZG, and the radii of gyration): m = rho VOLZ, centre of gravity above the centre of
/// buoyancy unless given, I_ij = m r_ij |r_ij| about the origin's axes. WAMIT axes.
std::optional<Mat6> form1_mass(const OutHeader& h, double rho) {
    if (!h.radii || !h.volumes || h.gravity_centre.empty()) return std::nullopt;
    const double m = rho * (*h.volumes)(2);
    Vec3 cg;
    if (h.gravity_centre.size() == 3) {
        cg = Vec3(h.gravity_centre[0], h.gravity_centre[1], h.gravity_centre[2]);
    } else {
        if (!h.buoyancy_centre) return std::nullopt;
        cg = Vec3((*h.buoyancy_centre)(0), (*h.buoyancy_centre)(1), h.gravity_centre[0]);
    }
    Mat6 M = Mat6::Zero();
    M.topLeftCorner<3, 3>() = m * Mat3::Identity();
    Mat3 s; // m [cg]x: the coupling of translations and rotations
    s << 0.0, -cg(2), cg(1), cg(2), 0.0, -cg(0), -cg(1), cg(0), 0.0;
    M.topRightCorner<3, 3>() = -m * s;
    M.bottomLeftCorner<3, 3>() = m * s;
    for (Eigen::Index i = 0; i < 3; ++i)
        for (Eigen::Index j = 0; j < 3; ++j)
            M(3 + i, 3 + j) = m * (*h.radii)(i, j) * std::abs((*h.radii)(i, j));
    return M;
}

// ---------------------------------------------------------------------------------------------
// Headings and the conversion to the model

/// The headings of a file in hawser's order: going-to directions from x1 towards x2, increasing.
struct HeadingLayout {
    vessel::Symmetry symmetry = vessel::Symmetry::none;
    std::vector<double> beta;      ///< normalised WAMIT heading [deg] of each direction
    std::vector<double> direction; ///< [rad], increasing
    double largest_gap_deg = 0.0;  ///< largest gap between neighbouring directions (no symmetry)
};

/// WAMIT heading beta (counter-clockwise from +x, y to port) is the going-to direction -beta
/// from x1 towards x2 (starboard). Symmetry from the coverage (formats.md 6.3, 3.7): the headings
/// on one half circle bounded by the x axis, both ends present, are port/starboard symmetric
/// data; on one quadrant bounded by the axes, both ends present, quadrant data. Such data are
/// laid out contiguously (WAMIT 0..180 deg becomes 180..360 deg, so 360 deg rather than 0);
/// other data lie in [0, 360) deg.
HeadingLayout layout_headings(const std::vector<double>& headings) {
    struct Arc {
        double low, high;
        vessel::Symmetry symmetry;
    };
    using enum vessel::Symmetry;
    constexpr std::array<Arc, 6> arcs = {{
        {0.0, quarter_circle_deg, quadrant},
        {quarter_circle_deg, half_circle_deg, quadrant},
        {half_circle_deg, half_circle_deg + quarter_circle_deg, quadrant},
        {half_circle_deg + quarter_circle_deg, full_circle_deg, quadrant},
        {0.0, half_circle_deg, port_starboard},
        {half_circle_deg, full_circle_deg, port_starboard},
    }};
    const auto close = [](double a, double b) { return std::abs(a - b) <= heading_tolerance_deg; };
    HeadingLayout layout;
    std::vector<std::pair<double, double>> pairs; // (direction deg, beta)
    if (headings.size() >= 2) {
        for (const Arc& arc : arcs) {
            const auto on_arc = [&](double b) {
                return b == 0.0 && arc.high == full_circle_deg ? full_circle_deg : b;
            };
            bool inside = true, low = false, high = false;
            for (const double b : headings) {
                const double x = on_arc(b);
                inside = inside && x >= arc.low - heading_tolerance_deg &&
                         x <= arc.high + heading_tolerance_deg;
                low = low || close(x, arc.low);
                high = high || close(x, arc.high);
            }
            if (inside && low && high) {
                layout.symmetry = arc.symmetry;
                for (const double b : headings)
                    pairs.emplace_back(full_circle_deg - on_arc(b), b);
                break;
            }
        }
    }
    if (pairs.empty()) {
        for (const double b : headings)
            pairs.emplace_back(b == 0.0 ? 0.0 : full_circle_deg - b, b);
    }
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [direction, beta] : pairs) {
        layout.direction.push_back(units::from_degrees(direction));
        layout.beta.push_back(beta);
    }
    if (layout.symmetry == none) {
        layout.largest_gap_deg = full_circle_deg - pairs.back().first + pairs.front().first;
        for (std::size_t k = 1; k < pairs.size(); ++k) {
            layout.largest_gap_deg =
                std::max(layout.largest_gap_deg, pairs[k].first - pairs[k - 1].first);
        }
    }
    return layout;
}

/// A conversion to SI must give finite numbers; huge file values (or a huge ULEN) do not.
void require_finite(bool finite, const SourceLocation& at, std::string_view what) {
    if (!finite) {
        throw InputError(at,
                         fmt::format("{} overflows in SI units (a value or ULEN too large)", what));
    }
}

bool is_finite(Complex z) {
    return std::isfinite(z.real()) && std::isfinite(z.imag());
}

/// Frequencies [rad/s] of the periods of a table, increasing (periods decreasing).
std::vector<double> frequencies_of(const DirectionalTable& table) {
    std::vector<double> omega;
    for (auto it = table.rows.rbegin(); it != table.rows.rend(); ++it)
        omega.push_back(2.0 * std::numbers::pi / it->first);
    return omega;
}

/// Non-dimensional WAMIT RAOs (xibar) -> the model's transfer functions.
vessel::MotionTransferFunctions to_motion(const TextFile& file,
                                          const DirectionalTable& table,
                                          const HeadingLayout& layout,
                                          const Scales& s,
                                          double depth) {
    vessel::MotionTransferFunctions m;
    m.frequencies = frequencies_of(table);
    m.directions = layout.direction;
    m.symmetry = layout.symmetry;
    m.water_depth = depth;
    m.values.assign(layout.beta.size(),
                    std::vector<std::vector<Complex>>(modes, std::vector<Complex>()));
    for (std::size_t d = 0; d < layout.beta.size(); ++d) {
        for (auto it = table.rows.rbegin(); it != table.rows.rend(); ++it) {
            const ModeValues& v = it->second.at(layout.beta[d]);
            for (std::size_t c = 0; c < modes; ++c) {
                const Complex h = rao_factor[c] * s.motion(c) * v.value[c];
                require_finite(is_finite(h), file.at(v.line), "the RAO");
                m.values[d][c].push_back(h);
            }
        }
    }
    return m;
}

/// Non-dimensional WAMIT mean drift -> the model's drift coefficients (real part, axis flip).
vessel::DriftCoefficients to_drift(const TextFile& file,
                                   const DirectionalTable& table,
                                   const HeadingLayout& layout,
                                   const Scales& s,
                                   bool six_dof) {
    vessel::DriftCoefficients drift;
    drift.frequencies = frequencies_of(table);
    drift.directions = layout.direction;
    drift.symmetry = layout.symmetry;
    drift.six_dof = six_dof;
    drift.values.assign(layout.beta.size(), {});
    for (std::size_t d = 0; d < layout.beta.size(); ++d) {
        for (auto it = table.rows.rbegin(); it != table.rows.rend(); ++it) {
            const ModeValues& v = it->second.at(layout.beta[d]);
            Vec6 f = Vec6::Zero();
            for (std::size_t c = 0; c < modes; ++c) {
                if (six_dof || momentum_modes[c])
                    f(c) = axis_flip[c] * s.drift(c) * v.value[c].real();
            }
            require_finite(f.allFinite(), file.at(v.line), "the drift coefficient");
            drift.values[d].push_back(f);
        }
    }
    return drift;
}

/// Solves [-omega^2 (M + A) + i omega (B + B_ext) + C + K_ext] xi = X for every period and
/// heading of the exciting-force table (WAMIT axes, SI) and returns xibar, the form of `.4`.
DirectionalTable solve_motions(const TextFile& radiation_file,
                               const RadiationTable& radiation,
                               const TextFile& force_file,
                               const DirectionalTable& force,
                               const Mat6& M,
                               const Mat6& C,
                               const Mat6& K_external,
                               const Mat6& B_external,
                               const Scales& s) {
    DirectionalTable xibar = force;
    for (auto& [per, by_heading] : xibar.rows) {
        auto block = radiation.by_period.lower_bound(per * (1.0 - period_match_rtol));
        if (block == radiation.by_period.end() || block->first > per * (1.0 + period_match_rtol)) {
            throw InputError(force_file.at(by_heading.begin()->second.line),
                             fmt::format("PER = {} s has no added mass and damping in {}",
                                         per,
                                         radiation_file.name()));
        }
        const double omega = 2.0 * std::numbers::pi / per;
        CMat6 Z;
        for (std::size_t i = 0; i < modes; ++i) {
            for (std::size_t j = 0; j < modes; ++j) {
                const double A = block->second.A(i, j) * s.added_mass(i, j);
                const double B = block->second.B(i, j) * s.damping(i, j, omega);
                Z(i, j) = Complex(-omega * omega * (M(i, j) + A) + C(i, j) + K_external(i, j),
                                  omega * (B + B_external(i, j)));
            }
        }
        const Eigen::FullPivLU<CMat6> lu(Z);
        if (!lu.isInvertible()) {
            throw InputError(radiation_file.at(block->second.line),
                             fmt::format("the equations of motion are singular at PER = {} s "
                                         "(is the mass matrix complete?)",
                                         per));
        }
        for (auto& [heading, v] : by_heading) {
            CVec6 X;
            for (std::size_t i = 0; i < modes; ++i)
                X(i) = v.value[i] * s.force(i);
            const CVec6 xi = lu.solve(X);
            require_finite(xi.allFinite(), force_file.at(v.line), "the solved RAO");
            for (std::size_t i = 0; i < modes; ++i) {
                v.value[i] = xi(i) / s.motion(i);
                v.given[i] = true;
            }
        }
    }
    xibar.missing_modes = 0;
    return xibar;
}

// ---------------------------------------------------------------------------------------------
// Assembly

/// The sibling of the `.out` with extension `ext` (lower case first, then upper case).
std::optional<std::filesystem::path> sibling(const std::filesystem::path& out,
                                             std::string_view ext) {
    for (const bool upper : {false, true}) {
        std::string e(1, '.');
        e.append(ext);
        if (upper) {
            std::transform(e.begin(), e.end(), e.begin(), [](char ch) {
                return static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
            });
        }
        std::filesystem::path p = out;
        p.replace_extension(e);
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec)) return p;
    }
    return std::nullopt;
}

std::string expected_name(const std::filesystem::path& out, std::string_view ext) {
    std::filesystem::path p = out;
    std::string e(1, '.');
    e.append(ext);
    p.replace_extension(e);
    return p.string();
}

/// Loads an existing sibling; InputError when it exists but cannot be read.
std::optional<TextFile> load_sibling(const std::filesystem::path& out, std::string_view ext) {
    const auto path = sibling(out, ext);
    if (!path) return std::nullopt;
    return TextFile::load(*path);
}

class Reader {
public:
    Reader(const std::filesystem::path& out_file, const WamitOptions& options)
        : path_(out_file), options_(options) {}

    vessel::Vessel read(std::vector<Diagnostic>& warnings);

private:
    void warn(SourceLocation at, std::string message) {
        warnings_.push_back({std::move(at), std::move(message)});
    }
    void warn_headings(const TextFile& file, const DirectionalTable& t, const HeadingLayout& l);
    void read_body_matrices();
    void read_added_mass(vessel::Vessel& vessel);
    void read_hydrostatics(vessel::Vessel& vessel);
    void read_motions(vessel::Vessel& vessel);
    void read_drift(vessel::Vessel& vessel);

    std::filesystem::path path_;
    const WamitOptions& options_;
    std::optional<TextFile> out_;
    OutHeader header_;
    Scales scales_;
    std::optional<TextFile> radiation_file_;
    std::optional<RadiationTable> radiation_;
    std::optional<Mat6> hydrostatic_; ///< SI, WAMIT axes
    BodyMatrices body_;               ///< WAMIT axes, SI; where they came from in `source`
    std::optional<Frc> frc_;
    std::optional<BodyMatrices> mmx_;
    std::vector<Diagnostic> warnings_;
};

vessel::Vessel Reader::read(std::vector<Diagnostic>& warnings) {
    out_ = TextFile::load(path_, "WAMIT main output file (.out)");
    header_ = read_out(*out_);
    vessel::Vessel vessel;
    vessel.name = path_.stem().string();
    vessel.at = {out_->name(), 0, 0};
    if (!header_.version.empty()) vessel.descriptions.push_back(header_.version);
    if (!header_.title.empty()) vessel.descriptions.push_back(header_.title);
    if (header_.several_bodies) {
        warn(out_->at(0), "the run has several bodies; only body 1 (modes 1-6) is read");
    }

    if (auto frc = load_sibling(path_, "frc")) {
        frc_ = read_frc(*frc);
        if (frc_->form == FrcForm::three) {
            warn(frc->at(0),
                 "alternative form 3 (per-body force control files) is not read; mass and "
                 "external matrices come from the .mmx or the options");
        }
    }
    double rho = constants::sea_water_density;
    if (options_.density) {
        rho = *options_.density;
        if (header_.density && *header_.density != rho) {
            warn(out_->at(0),
                 fmt::format("density {} kg/m^3 from the options replaces the .out's {} kg/m^3",
                             rho,
                             *header_.density));
        }
    } else if (header_.density) {
        rho = *header_.density;
    } else if (frc_ && frc_->matrices.density) {
        rho = *frc_->matrices.density;
    }
    scales_ = {rho, header_.gravity, header_.length_scale};
    if (auto mmx = load_sibling(path_, "mmx")) mmx_ = read_mmx(*mmx, rho);

    read_body_matrices();
    if (body_.mass) vessel.mass = flip_axes(*body_.mass);
    read_added_mass(vessel);
    vessel.mass_six_dof = vessel.mass.has_value() || vessel.added_mass.has_value();
    read_hydrostatics(vessel);
    read_motions(vessel);
    read_drift(vessel);
    warnings.insert(warnings.end(), warnings_.begin(), warnings_.end());
    return vessel;
}

void Reader::read_body_matrices() {
    if (options_.mass) {
        body_.mass = flip_axes(*options_.mass);
        body_.source = "the options";
    } else if (mmx_ && mmx_->mass) {
        body_.mass = mmx_->mass;
        body_.source = mmx_->source;
    } else if (frc_ && frc_->matrices.mass) {
        body_.mass = frc_->matrices.mass;
        body_.source = frc_->matrices.source;
    } else if (const auto m = form1_mass(header_, scales_.rho)) {
        body_.mass = m;
        body_.source = out_->name();
    }
    const auto external = [&](const std::optional<Mat6>& option,
                              std::optional<Mat6> BodyMatrices::*member) -> std::optional<Mat6> {
        if (option) return flip_axes(*option);
        if (mmx_ && (*mmx_).*member) return (*mmx_).*member;
        if (frc_ && frc_->matrices.*member) return frc_->matrices.*member;
        return std::nullopt;
    };
    body_.stiffness = external(options_.external_stiffness, &BodyMatrices::stiffness);
    body_.damping = external(options_.external_damping, &BodyMatrices::damping);
    if (body_.mass) require_finite(body_.mass->allFinite(), {body_.source}, "the mass matrix");
}

void Reader::read_added_mass(vessel::Vessel& vessel) {
    radiation_file_ = load_sibling(path_, "1");
    if (!radiation_file_) {
        warn({expected_name(path_, "1")}, "no .1 file: the vessel has no added mass");
        return;
    }
    radiation_ = read_radiation(*radiation_file_);
    if (radiation_->other_bodies) {
        warn(radiation_file_->at(0), "indices above 6 (other bodies) are not read");
    }
    const auto& blocks = radiation_->by_period;
    auto chosen = blocks.find(zero_frequency_period);
    if (chosen == blocks.end()) {
        chosen = std::prev(blocks.end()); // the largest PER: the lowest frequency
        if (chosen->first <= infinite_frequency_period) {
            warn(radiation_file_->at(0),
                 "the .1 file has no positive period nor PER = -1: no added mass");
            return;
        }
        warn(radiation_file_->at(chosen->second.line),
             fmt::format("no zero-frequency block (PER = -1): the added mass is that of the "
                         "lowest frequency, {} rad/s (PER = {} s)",
                         2.0 * std::numbers::pi / chosen->first,
                         chosen->first));
    }
    Mat6 A;
    for (std::size_t i = 0; i < modes; ++i)
        for (std::size_t j = 0; j < modes; ++j)
            A(i, j) = chosen->second.A(i, j) * scales_.added_mass(i, j);
    require_finite(A.allFinite(), radiation_file_->at(chosen->second.line), "the added mass");
    vessel.added_mass = flip_axes(A);
}

void Reader::read_hydrostatics(vessel::Vessel& vessel) {
    Mat6 C_bar;
    SourceLocation at;
    if (const auto hst = load_sibling(path_, "hst")) {
        C_bar = read_hst(*hst);
        at = hst->at(0);
    } else if (header_.hydrostatic) {
        C_bar = *header_.hydrostatic;
        at = out_->at(0);
        warn({expected_name(path_, "hst")},
             "no .hst file: the hydrostatic stiffness comes from the .out (5 significant digits)");
    } else {
        warn({expected_name(path_, "hst")},
             "no .hst file and no restoring coefficients in the .out: no hydrostatic stiffness");
        return;
    }
    Mat6 C;
    for (std::size_t i = 0; i < modes; ++i)
        for (std::size_t j = 0; j < modes; ++j)
            C(i, j) = C_bar(i, j) * scales_.stiffness(i, j);
    require_finite(C.allFinite(), at, "the hydrostatic stiffness");
    hydrostatic_ = C;
    vessel.hydrostatic = Mat3(flip_axes(C).block<3, 3>(2, 2));
}

void Reader::warn_headings(const TextFile& file,
                           const DirectionalTable& t,
                           const HeadingLayout& layout) {
    for (const auto& [repeat, first] : t.aliases) {
        warn(file.at(0),
             fmt::format("heading {} deg is the direction of heading {} deg given before; its "
                         "rows are not read",
                         repeat,
                         first));
    }
    if (t.other_bodies) warn(file.at(0), "modes above 6 (other bodies) are not read");
    if (t.missing_modes > 0) {
        warn(file.at(0),
             fmt::format("{} values (period, heading, mode) have no row and are zero",
                         t.missing_modes));
    }
    if (layout.symmetry == vessel::Symmetry::none &&
        layout.largest_gap_deg > coverage_gap_warning_deg) {
        warn(file.at(0),
             fmt::format("the {} heading(s) leave a gap of {} deg and imply no symmetry: "
                         "directions between them are interpolated across the gap",
                         layout.beta.size(),
                         layout.largest_gap_deg));
    }
}

void Reader::read_motions(vessel::Vessel& vessel) {
    const auto rao_file =
        options_.raos == WamitRaoSource::computed ? std::nullopt : load_sibling(path_, "4");
    if (rao_file) {
        const DirectionalTable t = read_directional(*rao_file, false);
        const HeadingLayout layout = layout_headings(t.headings);
        warn_headings(*rao_file, t, layout);
        vessel.motion = to_motion(*rao_file, t, layout, scales_, header_.water_depth);
        vessel.descriptions.push_back("motion RAOs from " + rao_file->name());
        return;
    }
    if (options_.raos == WamitRaoSource::rao_file) {
        throw InputError({expected_name(path_, "4")},
                         "no .4 file (motion RAOs), and the options ask for it");
    }
    // Computed from .1, .3 (or .2), the hydrostatics, the mass and the external matrices.
    std::string missing;
    auto force_file = load_sibling(path_, "3");
    if (!force_file) force_file = load_sibling(path_, "2");
    if (!radiation_) missing += " .1 (added mass and damping),";
    if (!force_file) missing += " .3 or .2 (exciting force),";
    if (!hydrostatic_) missing += " .hst (hydrostatics),";
    if (!body_.mass) missing += " the mass (.mmx, .frc form 2, radii of gyration in the .out),";
    if (!missing.empty()) {
        missing.pop_back();
        const std::string message = fmt::format("cannot compute the RAOs, missing:{}", missing);
        if (options_.raos == WamitRaoSource::computed) throw InputError(out_->at(0), message);
        warn({expected_name(path_, "4")}, "no .4 file and " + message + ": no motion RAOs");
        return;
    }
    const DirectionalTable force = read_directional(*force_file, false);
    const DirectionalTable xibar = solve_motions(*radiation_file_,
                                                 *radiation_,
                                                 *force_file,
                                                 force,
                                                 *body_.mass,
                                                 *hydrostatic_,
                                                 body_.stiffness.value_or(Mat6::Zero()),
                                                 body_.damping.value_or(Mat6::Zero()),
                                                 scales_);
    const HeadingLayout layout = layout_headings(force.headings);
    warn_headings(*force_file, force, layout);
    vessel.motion = to_motion(*force_file, xibar, layout, scales_, header_.water_depth);
    const std::string& mass_source = body_.source;
    if (options_.raos == WamitRaoSource::automatic) {
        warn({expected_name(path_, "4")},
             fmt::format("no .4 file: the RAOs are computed from {}, {} and the mass of {}",
                         radiation_file_->name(),
                         force_file->name(),
                         mass_source));
    }
    vessel.descriptions.push_back(fmt::format("motion RAOs computed from {} and {}, mass from {}",
                                              radiation_file_->name(),
                                              force_file->name(),
                                              mass_source));
}

void Reader::read_drift(vessel::Vessel& vessel) {
    std::optional<TextFile> file;
    bool pressure = false;
    if (options_.drift != WamitDriftSource::pressure) file = load_sibling(path_, "8");
    if (!file && options_.drift == WamitDriftSource::momentum) {
        throw InputError({expected_name(path_, "8")},
                         "no .8 file (momentum drift), and the options ask for it");
    }
    if (!file) {
        file = load_sibling(path_, "9");
        pressure = file.has_value();
        if (!file && options_.drift == WamitDriftSource::pressure) {
            throw InputError({expected_name(path_, "9")},
                             "no .9 file (pressure drift), and the options ask for it");
        }
        if (!file) {
            warn({expected_name(path_, "8")}, "no .8 nor .9 file: the vessel has no drift data");
            return;
        }
        if (options_.drift == WamitDriftSource::automatic) {
            warn({expected_name(path_, "8")},
                 "no .8 file: the mean drift comes from " + file->name() +
                     " (pressure integration)");
        }
    }
    const DirectionalTable t = read_directional(*file, true, pressure ? all_modes : momentum_modes);
    const HeadingLayout layout = layout_headings(t.headings);
    warn_headings(*file, t, layout);
    if (!pressure) {
        warn(file->at(0),
             "the .8 file gives surge, sway and yaw only: heave, roll and pitch drift are zero");
    }
    vessel.drift = to_drift(*file, t, layout, scales_, pressure);
    vessel.descriptions.push_back(
        fmt::format("mean drift from {} ({})",
                    file->name(),
                    pressure ? "pressure integration" : "momentum conservation"));
}

} // namespace

vessel::Vessel read_wamit(const std::filesystem::path& out_file,
                          const WamitOptions& options,
                          std::vector<Diagnostic>* warnings) {
    if (options.density && !(*options.density > 0.0)) {
        throw invalid_value(
            "WamitOptions::density",
            fmt::format("WamitOptions::density must be positive, found {}", *options.density));
    }
    std::vector<Diagnostic> found;
    Reader reader(out_file, options);
    vessel::Vessel vessel = reader.read(found);
    if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
    return vessel;
}

} // namespace hawser::io
