// Reader of the MOSSI vessel description file (formats.md section 3). The text is first split
// into its data lines (identifier, line, column), which lets the old-format check look at the
// whole file and the block readers look ahead; then one function per block reads its lines in
// the order the format fixes, each line checked against the identifier it must carry (MO-9), and
// converts to the model's conventions on the spot (mossi_detail).

#include "hawser/io/mossi.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "hawser/core/constants.hpp"
#include "hawser/io/detail/mossi_conventions.hpp"
#include "hawser/io/text.hpp"
#include "hawser/vessel/wave_number.hpp"

namespace hawser::io {

namespace {

namespace md = mossi_detail;
using md::Convention;
using vessel::Symmetry;

/// Identifiers of the first data line (MO-3): groups 1 to 4.
constexpr int first_identifier = 10000;
constexpr int last_identifier = 49999;
constexpr int number_of_groups = 4;
constexpr std::size_t identifier_digits = 5;
/// Characters of an unexpected item quoted in a message.
constexpr std::size_t quoted_length = 20;
/// Degrees in a full circle: a direction set must span less.
using constants::full_circle_deg;

bool equal_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto upper = [](char c) {
            return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
        };
        if (upper(a[i]) != upper(b[i])) return false;
    }
    return true;
}

/// The first item of a line: where it stands and, when it is a 5-digit identifier, its value.
struct FirstItem {
    std::string_view text;
    std::size_t column = 0; ///< 1-based
    std::size_t end = 0;    ///< offset just after it
    std::optional<int> identifier;
};

FirstItem first_item(std::string_view line) {
    FirstItem item;
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i]))
        ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]) && line[i] != ',' && line[i] != '/' &&
           line[i] != '\'')
        ++i;
    item.text = line.substr(start, i - start);
    item.column = start + 1;
    item.end = i;
    const bool digits = std::all_of(
        item.text.begin(), item.text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (item.text.size() == identifier_digits && digits) {
        int value = 0;
        for (const char c : item.text)
            value = value * 10 + (c - '0');
        item.identifier = value;
    }
    return item;
}

/// One data line of the file.
struct DataLine {
    std::string_view text;  ///< the first 80 columns
    std::size_t number = 0; ///< 1-based line number
    int identifier = 0;
    std::size_t column = 0; ///< column of the identifier
    std::size_t rest = 0;   ///< offset just after the identifier
};

/// A number read from the file, remembered with its place for checks made later.
struct Item {
    double value = 0.0;
    SourceLocation at;
    std::string field;
    std::string label;
};

[[noreturn]] void reject(const Item& item, std::string_view what) {
    SourceLocation at = item.at;
    at.field = item.field;
    throw InputError(at, fmt::format("field '{}' ({}) {}", item.field, item.label, what));
}

/// Identifiers [first, last] that continue the block starting with `block`.
struct Continuation {
    int first;
    int last;
    int block;
};

constexpr int dof = vessel::dof;
constexpr int stiffness_rows = 3;
constexpr int per_block = 100;  ///< identifiers of one block share all but the last two digits
constexpr int per_drift = 1000; ///< 41dff and 42dff share all but the last three digits
constexpr std::array<Continuation, 12> continuations = {{
    {md::mass_header + 1, md::mass_header + dof, md::mass_header},
    {md::added_mass_header + 2, md::added_mass_header + dof, md::added_mass_header + 1},
    {md::stiffness_header + 1, md::stiffness_header + stiffness_rows, md::stiffness_header},
    {md::current_header + 1, md::current_header + md::max_count, md::current_header},
    {md::current_linear_base + 1, md::current_linear_base + md::max_count, md::current_header},
    {md::attack_point + 1, md::attack_point + dof, md::attack_point},
    {md::linear_damping_header + 1, md::linear_damping_header + dof, md::linear_damping_header},
    {md::wind_header + 1, md::wind_header + md::max_count, md::wind_header},
    {md::drift_frequencies + 1, md::drift_frequencies + md::max_count, md::drift_header},
    {md::drift_directions + 1, md::drift_directions + md::max_count, md::drift_header},
    {md::drift_base + 1, md::drift_base + per_drift - 1, md::drift_header},
    {md::drift_damping_base + 1, md::drift_damping_base + per_drift - 1, md::drift_header},
}};

/// The block that line `identifier` belongs to when it is one of the format's lines that cannot
/// start a block (formats.md 3.4-3.7), else 0.
int owning_block(int identifier) {
    for (const auto& c : continuations) {
        if (identifier >= c.first && identifier <= c.last) return c.block;
    }
    // Group 3 after 30100: frequency and direction lines, 30300 and the 3dcff lines, c <= 6.
    const int component = identifier / per_block % md::cycle;
    if (identifier > md::frequency_header && identifier < md::text_group_3 + md::group_size &&
        component <= dof) {
        return md::frequency_header;
    }
    return 0;
}

/// Reorders `directions` increasing and `values` with them.
template <typename T>
void sort_by_direction(std::vector<double>& directions, std::vector<T>& values) {
    std::vector<std::size_t> order(directions.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return directions[a] < directions[b];
    });
    std::vector<double> sorted_directions;
    std::vector<T> sorted_values;
    sorted_directions.reserve(order.size());
    sorted_values.reserve(order.size());
    for (const std::size_t i : order) {
        sorted_directions.push_back(directions[i]);
        sorted_values.push_back(std::move(values[i]));
    }
    directions = std::move(sorted_directions);
    values = std::move(sorted_values);
}

class MossiReader {
public:
    MossiReader(std::string_view text, std::string file, const MossiOptions& options)
        : file_(std::move(file)), options_(options) {
        if (!(options_.gravity > 0.0) || !std::isfinite(options_.gravity)) {
            throw invalid_value("MossiOptions::gravity",
                                fmt::format("MossiOptions::gravity {} must be positive and finite",
                                            options_.gravity));
        }
        split(text);
    }

    vessel::Vessel read();
    std::vector<Diagnostic>& warnings() { return warnings_; }

private:
    // Framework.
    void split(std::string_view text);
    void check_old_format() const;
    void warn(SourceLocation at, std::string message) {
        warnings_.push_back({std::move(at), std::move(message)});
    }
    [[nodiscard]] SourceLocation location(const DataLine& line) const {
        return {file_, line.number, line.column};
    }
    [[nodiscard]] SourceLocation end_location() const { return {file_, last_line_ + 1, 0}; }
    [[nodiscard]] const DataLine* peek(std::size_t ahead = 0) const {
        return pos_ + ahead < lines_.size() ? &lines_[pos_ + ahead] : nullptr;
    }
    [[nodiscard]] bool next_is(int identifier) const {
        const DataLine* line = peek();
        return line && line->identifier == identifier;
    }
    [[nodiscard]] Record take(int expected, std::string label);
    void check_extra(const Record& record, std::size_t used, std::string_view last_field);
    void once(std::string_view block, const DataLine& line);
    void enter_group(const DataLine& line);
    void read_block(const DataLine& line);

    [[nodiscard]] int
    count(const Record& record, std::size_t index, std::string_view field, int low, int high) const;
    [[nodiscard]] std::vector<Item>
    read_list(int header, int count, std::string_view prefix, const std::string& label);
    void check_increasing(const std::vector<Item>& items, std::string_view unit) const;
    void check_span(const std::vector<Item>& directions) const;
    [[nodiscard]] static std::vector<double> model_directions(const std::vector<Item>& directions,
                                                              Convention convention);
    void warn_three_dof(const SourceLocation& at, std::string_view what);

    // Blocks.
    void read_text();
    void read_mass(bool added);
    void read_stiffness();
    void read_current();
    [[nodiscard]] vessel::DirectionalCoefficients read_coefficients(
        int base, int count, std::string_view prefix, std::string_view what, Convention convention);
    void read_quadratic_damping();
    void read_linear_damping();
    void read_wind();
    void read_motion();
    void read_drift();

    std::string file_;
    MossiOptions options_;
    std::vector<DataLine> lines_;
    std::size_t last_line_ = 0; ///< number of the last physical line of the file
    std::size_t pos_ = 0;       ///< index of the next unread data line
    vessel::Vessel vessel_;
    std::vector<Diagnostic> warnings_;
    std::map<std::string, std::size_t, std::less<>> blocks_; ///< block -> line it started
    int current_group_ = 0;
    std::array<std::size_t, number_of_groups + 1> group_end_{}; ///< last line of each group
    std::size_t unknown_lines_ = 0;
    std::optional<DataLine> first_unknown_;
};

void MossiReader::split(std::string_view text) {
    std::size_t offset = 0;
    std::size_t number = 0;
    bool started = false;
    while (offset < text.size()) {
        const std::size_t eol = text.find('\n', offset);
        const std::size_t end = eol == std::string_view::npos ? text.size() : eol;
        std::string_view line = text.substr(offset, end - offset);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        offset = eol == std::string_view::npos ? text.size() : eol + 1;
        ++number;
        const std::string_view head =
            line.substr(0, std::min(line.size(), free_format::line_width));
        const FirstItem item = first_item(head);
        if (!started) {
            // Leading lines without identifiers are skipped (MO-3).
            if (!item.identifier || *item.identifier < first_identifier ||
                *item.identifier > last_identifier) {
                continue;
            }
            started = true;
        }
        const std::string_view content = trim(head);
        if (!content.empty() && content.front() == '\'') continue; // comment line (MO-5)
        if (line.size() > head.size() && !trim(line.substr(head.size())).empty()) {
            warn({file_, number, free_format::line_width + 1},
                 fmt::format("text after column {} ignored", free_format::line_width));
        }
        if (content.empty()) continue; // blank line
        if (!item.identifier) {
            throw InputError({file_, number, item.column},
                             fmt::format("expected a line starting with a 5-digit identifier "
                                         "(MO-1), found \"{}\"",
                                         item.text.substr(0, quoted_length)));
        }
        lines_.push_back({head, number, *item.identifier, item.column, item.end});
    }
    last_line_ = number;
}

void MossiReader::check_old_format() const {
    // The pre-version-6 layout has 21xxx and 22xxx lines, which the extended format does not.
    constexpr std::array<int, 2> old_blocks = {21, 22};
    const auto old = std::find_if(lines_.begin(), lines_.end(), [&](const DataLine& line) {
        const int block = line.identifier / per_drift;
        return block == old_blocks[0] || block == old_blocks[1];
    });
    if (old == lines_.end()) return;
    const bool extended_mass = std::any_of(lines_.begin(), lines_.end(), [](const DataLine& l) {
        return l.identifier > md::mass_header && l.identifier <= md::mass_header + dof;
    });
    if (extended_mass) return;
    throw InputError(location(*old),
                     fmt::format("old MOSSI format not supported: the file has {}xxx lines (the "
                                 "pre-version-6 layout, with the mass data in group 2) and no "
                                 "extended-format mass lines 11101..; convert it to the extended "
                                 "format of manual Appendix B",
                                 old->identifier / per_drift));
}

Record MossiReader::take(int expected, std::string label) {
    const DataLine* line = peek();
    if (!line) {
        throw InputError(
            end_location(),
            fmt::format("the file ends where identifier {} ({}) is expected", expected, label));
    }
    if (line->identifier != expected) {
        throw InputError(
            location(*line),
            fmt::format(
                "expected identifier {}, found {} ({})", expected, line->identifier, label));
    }
    ++pos_;
    Record record = tokenize_record(line->text, file_, line->number);
    record.label = fmt::format("{} {}", expected, label);
    return record;
}

void MossiReader::check_extra(const Record& record, std::size_t used, std::string_view last_field) {
    if (record.size() <= used) return;
    warn(record.location(used),
         fmt::format(
             "{}: {} item(s) after {} ignored", record.label, record.size() - used, last_field));
}

void MossiReader::once(std::string_view block, const DataLine& line) {
    const auto [it, inserted] = blocks_.emplace(std::string(block), line.number);
    if (!inserted) {
        throw InputError(location(line),
                         fmt::format("{} given twice (first at line {})", block, it->second));
    }
}

void MossiReader::enter_group(const DataLine& line) {
    const int group = line.identifier / md::group_size;
    if (group < 1 || group > number_of_groups || group == current_group_) return;
    const auto g = static_cast<std::size_t>(group);
    if (group_end_[g] != 0) {
        throw InputError(location(line),
                         fmt::format("identifier {}: lines of group {} must not be mixed with "
                                     "lines of other groups (group {} already ended at line {})",
                                     line.identifier,
                                     group,
                                     group,
                                     group_end_[g]));
    }
    current_group_ = group;
}

int MossiReader::count(
    const Record& record, std::size_t index, std::string_view field, int low, int high) const {
    const int value = read_int(record, index, field);
    if (value < low || value > high) {
        throw field_error(record,
                          index,
                          field,
                          fmt::format("must be between {} and {}, found {}", low, high, value));
    }
    return value;
}

std::vector<Item>
MossiReader::read_list(int header, int count, std::string_view prefix, const std::string& label) {
    std::vector<Item> items;
    items.reserve(static_cast<std::size_t>(count));
    for (int line = 1; items.size() < static_cast<std::size_t>(count); ++line) {
        const Record record = take(header + line, fmt::format("{}, line {}", label, line));
        const std::size_t wanted = std::min<std::size_t>(
            md::values_per_line, static_cast<std::size_t>(count) - items.size());
        std::string field;
        for (std::size_t j = 1; j <= wanted; ++j) {
            field = fmt::format("{}{:02}", prefix, items.size() + 1);
            items.push_back({read_real(record, j, field), record.location(j), field, record.label});
        }
        if (record.size() > wanted + 1) {
            throw field_error(record,
                              wanted + 1,
                              field,
                              fmt::format("is the last value of this line: {} value(s) per line "
                                          "({} in all), found {} item(s) more",
                                          md::values_per_line,
                                          count,
                                          record.size() - wanted - 1));
        }
    }
    return items;
}

void MossiReader::check_increasing(const std::vector<Item>& items, std::string_view unit) const {
    for (std::size_t i = 1; i < items.size(); ++i) {
        if (!(items[i].value > items[i - 1].value)) {
            reject(items[i],
                   fmt::format("must be greater than the value before it, {} {}",
                               items[i - 1].value,
                               unit));
        }
    }
}

void MossiReader::check_span(const std::vector<Item>& directions) const {
    if (directions.back().value - directions.front().value >= full_circle_deg) {
        reject(directions.back(),
               fmt::format("must be less than 360 deg after the first direction {} deg (the "
                           "directions must be different modulo 360 deg)",
                           directions.front().value));
    }
}

std::vector<double> MossiReader::model_directions(const std::vector<Item>& directions,
                                                  Convention convention) {
    std::vector<double> out;
    out.reserve(directions.size());
    for (const auto& d : directions)
        out.push_back(md::direction_from_file(d.value, convention));
    // Different file values may round to one angle in radians (e.g. 0.1 and 0.1 + 1e-15 deg
    // after the 180 deg turn): the model needs distinct directions.
    for (std::size_t i = 0; i < out.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (out[i] == out[j]) {
                reject(directions[i],
                       fmt::format("gives the same direction in radians as the direction {} deg",
                                   directions[j].value));
            }
        }
    }
    return out;
}

void MossiReader::warn_three_dof(const SourceLocation& at, std::string_view what) {
    if (!options_.dof.six()) return;
    warn(at,
         fmt::format("{} given in 3-DOF form: components 3-5 (heave, roll, pitch) are zero in the "
                     "6-DOF model",
                     what));
}

vessel::Vessel MossiReader::read() {
    check_old_format();
    vessel_.name = file_;
    vessel_.at = {file_, 0, 0};
    if (lines_.empty()) {
        warn({file_, 0, 0},
             "the file has no MOSSI data line (a line starting with an identifier 10000 to "
             "49999)");
    }
    while (const DataLine* line = peek()) {
        const DataLine start = *line;
        enter_group(start);
        read_block(start);
        const int group = start.identifier / md::group_size;
        if (group >= 1 && group <= number_of_groups) {
            group_end_[static_cast<std::size_t>(group)] = lines_[pos_ - 1].number;
        }
    }
    if (first_unknown_) {
        warn(location(*first_unknown_),
             fmt::format("{} line(s) with identifiers hawser does not use were skipped (MO-8), "
                         "the first with identifier {}",
                         unknown_lines_,
                         first_unknown_->identifier));
    }
    if (options_.require_mass && !vessel_.mass) {
        throw InputError({file_, 0, 0},
                         "the file has no structural mass data (11101..): a MOSSI file read for "
                         "its mass needs them (MO-11; give dummy mass lines when the mass comes "
                         "from a SESAM file read later)");
    }
    if (options_.require_mass && options_.dof.six() && !vessel_.hydrostatic) {
        throw InputError({file_, 0, 0},
                         "6-DOF model needs the hydrostatic stiffness (12101..12103), which the "
                         "file does not give");
    }
    // Descriptions in the order the writer puts their text lines (stable within one identifier).
    std::vector<std::size_t> order(vessel_.descriptions.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return vessel_.description_identifiers[a] < vessel_.description_identifiers[b];
    });
    std::vector<std::string> descriptions;
    std::vector<int> identifiers;
    for (const std::size_t i : order) {
        descriptions.push_back(std::move(vessel_.descriptions[i]));
        identifiers.push_back(vessel_.description_identifiers[i]);
    }
    vessel_.descriptions = std::move(descriptions);
    vessel_.description_identifiers = std::move(identifiers);
    return std::move(vessel_);
}

void MossiReader::read_block(const DataLine& line) {
    switch (line.identifier) {
    case md::text_mass:
    case md::text_stiffness:
    case md::text_group_2:
    case md::text_group_3:
    case md::text_group_4:
        read_text();
        return;
    case md::mass_header:
    case md::mass_header + 1:
        read_mass(false);
        return;
    case md::added_mass_header + 1:
        read_mass(true);
        return;
    case md::stiffness_header:
    case md::stiffness_header + 1:
        read_stiffness();
        return;
    case md::current_header:
        read_current();
        return;
    case md::attack_point:
    case md::attack_point + 1:
        read_quadratic_damping();
        return;
    case md::linear_damping_header:
    case md::linear_damping_header + 1:
        read_linear_damping();
        return;
    case md::wind_header:
        read_wind();
        return;
    case md::frequency_header:
        read_motion();
        return;
    case md::drift_header:
        read_drift();
        return;
    default:
        break;
    }
    if (const int block = owning_block(line.identifier)) {
        throw InputError(location(line),
                         fmt::format("identifier {} is out of sequence: its line belongs to the "
                                     "block that starts with identifier {}",
                                     line.identifier,
                                     block));
    }
    ++unknown_lines_;
    if (!first_unknown_) first_unknown_ = line;
    ++pos_;
}

// Group 1 ------------------------------------------------------------------------------------

void MossiReader::read_text() {
    const DataLine& line = lines_[pos_++];
    vessel_.descriptions.emplace_back(trim(line.text.substr(line.rest)));
    vessel_.description_identifiers.push_back(line.identifier);
}

void MossiReader::read_mass(bool added) {
    const DataLine start = *peek();
    const std::string_view what = added ? "added mass" : "structural mass";
    const char symbol = added ? 'a' : 'm';
    const int base = added ? md::added_mass_header : md::mass_header;
    once(fmt::format("{} ({}..)", what, base + 1), start);
    if (!added && next_is(md::mass_header)) {
        (void)take(md::mass_header, "structural mass, dummy line"); // three dummies, ignored
    }
    Record first = take(base + 1, fmt::format("{}, row 1", what));
    const std::size_t n = first.size() - 1;
    if (n != 3 && n != static_cast<std::size_t>(vessel::dof)) {
        throw InputError(first.location(1),
                         fmt::format("{0}: row 1 needs 3 values (3-DOF form {1}11 {1}12 {1}16) "
                                     "or 6 (6-DOF form {1}11 .. {1}16), found {2}",
                                     first.label,
                                     symbol,
                                     n));
    }
    const bool six = n == static_cast<std::size_t>(vessel::dof);
    if (options_.dof.six() && !six) {
        throw InputError(first.location(0),
                         fmt::format("6-DOF model needs 6x6 mass matrices: the {} ({}..) is given "
                                     "in 3-DOF form",
                                     what,
                                     base + 1));
    }
    const auto component = [&](std::size_t i) {
        return six ? static_cast<int>(i) : md::three_dof_components[i];
    };
    Mat6 m = Mat6::Zero();
    for (std::size_t row = 0; row < n; ++row) {
        Record record = row == 0 ? std::move(first)
                                 : take(base + 1 + static_cast<int>(row),
                                        fmt::format("{}, row {}", what, row + 1));
        if (record.size() - 1 != n) {
            throw InputError(record.location(std::min(record.size(), n + 1)),
                             fmt::format("{}: needs {} values like row 1 ({}-DOF form), found {}",
                                         record.label,
                                         n,
                                         six ? 6 : 3,
                                         record.size() - 1));
        }
        for (std::size_t col = 0; col < n; ++col) {
            const std::string field =
                fmt::format("{}{}{}", symbol, component(row) + 1, component(col) + 1);
            m(component(row), component(col)) = read_real(record, col + 1, field);
        }
    }
    (added ? vessel_.added_mass : vessel_.mass) = m;
    vessel_.mass_six_dof = vessel_.mass_six_dof || six;
}

void MossiReader::read_stiffness() {
    once("hydrostatic stiffness (12101..12103)", *peek());
    if (next_is(md::stiffness_header)) {
        (void)take(md::stiffness_header, "hydrostatic stiffness, dummy line"); // two dummies
    }
    Mat3 k = Mat3::Zero();
    constexpr int first_component = 3; // heave, roll, pitch
    for (int row = 0; row < 3; ++row) {
        const Record record =
            take(md::stiffness_header + 1 + row,
                 fmt::format("hydrostatic stiffness, row {}", row + first_component));
        std::string field;
        for (int col = 0; col < 3; ++col) {
            field = fmt::format("k{}{}", row + first_component, col + first_component);
            k(row, col) = read_real(record, static_cast<std::size_t>(col) + 1, field);
        }
        check_extra(record, 4, field);
    }
    vessel_.hydrostatic = k;
}

// Group 2 ------------------------------------------------------------------------------------

void MossiReader::read_current() {
    once("current coefficients (23100)", *peek());
    const Record record = take(md::current_header, "current coefficients, direction counts");
    const int quadratic = count(record, 1, "NDIRCU", 0, md::max_count);
    const int linear = record.has(2) ? count(record, 2, "NDIRLI", 0, md::max_count) : 0;
    check_extra(record, 3, "NDIRLI");
    if (quadratic > 0) {
        vessel_.current_quadratic = read_coefficients(md::current_header,
                                                      quadratic,
                                                      "CQ",
                                                      "quadratic current coefficients",
                                                      Convention::going_to);
    }
    if (linear > 0) {
        vessel_.current_linear = read_coefficients(md::current_linear_base,
                                                   linear,
                                                   "CL",
                                                   "linear current coefficients",
                                                   Convention::going_to);
    }
}

vessel::DirectionalCoefficients MossiReader::read_coefficients(
    int base, int count, std::string_view prefix, std::string_view what, Convention convention) {
    SourceLocation start;
    constexpr std::size_t three = 4; // Dir and components 1, 2, 6
    constexpr std::size_t six = 7;   // Dir and components 1..6
    vessel::DirectionalCoefficients c;
    std::vector<Item> directions;
    for (int i = 1; i <= count; ++i) {
        const Record record = take(base + i, fmt::format("{}, direction {}", what, i));
        const std::size_t n = record.size() - 1;
        if (i == 1) {
            start = record.location(0);
            if (n != three && n != six) {
                throw InputError(record.location(std::min(record.size(), six + 1)),
                                 fmt::format("{0}: needs Dir and 3 values (3-DOF form: Dir {1}1 "
                                             "{1}2 {1}6) or Dir and 6 values (6-DOF form: Dir "
                                             "{1}1 .. {1}6), found {2} item(s)",
                                             record.label,
                                             prefix,
                                             n));
            }
            c.six_dof = n == six;
        } else if (n != (c.six_dof ? six : three)) {
            throw InputError(record.location(std::min(record.size(), six + 1)),
                             fmt::format("{}: needs {} items like direction 1 ({}-DOF form), "
                                         "found {}",
                                         record.label,
                                         c.six_dof ? six : three,
                                         c.six_dof ? 6 : 3,
                                         n));
        }
        directions.push_back(
            {read_real(record, 1, "Dir"), record.location(1), "Dir", record.label});
        Vec6 v = Vec6::Zero();
        for (std::size_t j = 0; j + 1 < n; ++j) {
            const int component = c.six_dof ? static_cast<int>(j) : md::three_dof_components[j];
            v(component) = read_real(record, j + 2, fmt::format("{}{}", prefix, component + 1));
        }
        c.values.push_back(v);
    }
    check_increasing(directions, "deg");
    check_span(directions);
    const auto rule = md::conjecture_symmetry(directions.front().value, directions.back().value);
    if (!rule.error.empty()) reject(directions.back(), rule.error);
    c.symmetry = rule.symmetry;
    c.directions = model_directions(directions, convention);
    sort_by_direction(c.directions, c.values);
    if (!c.six_dof) warn_three_dof(start, what);
    return c;
}

void MossiReader::read_quadratic_damping() {
    const DataLine start = *peek();
    once("quadratic damping (23500..)", start);
    vessel::Damping& d = vessel_.damping;
    if (next_is(md::attack_point)) {
        const Record record = take(md::attack_point, "quadratic damping, point of attack");
        d.point_of_attack = Vec3(read_real(record, 1, "r1"),
                                 read_real(record, 2, "r2"),
                                 read_real_or(record, 3, "r3", 0.0));
        check_extra(record, 4, "r3");
    }
    // 3-DOF form: 23501..23503 = cdq1, cdq2, cdq6; 6-DOF form: 23501..23506 = cdq1..cdq6.
    const DataLine* after_third = peek(3);
    const bool six = after_third && after_third->identifier == md::attack_point + 4;
    const int lines = six ? vessel::dof : 3;
    Vec6 q = Vec6::Zero();
    for (int i = 0; i < lines; ++i) {
        const int component = six ? i : md::three_dof_components[static_cast<std::size_t>(i)];
        const std::string field = fmt::format("cdq{}", component + 1);
        const Record record =
            take(md::attack_point + 1 + i, fmt::format("quadratic damping, {}", field));
        q(component) = read_real(record, 1, field);
        check_extra(record, 2, field);
    }
    d.quadratic = q;
    d.quadratic_given = true;
    d.six_dof = d.six_dof || six;
    if (!six) warn_three_dof(location(start), "quadratic damping");
}

void MossiReader::read_linear_damping() {
    const DataLine start = *peek();
    once("linear damping (23601..)", start);
    if (next_is(md::linear_damping_header)) {
        (void)take(md::linear_damping_header, "linear damping, dummy line"); // three dummies
    }
    const int base = md::linear_damping_header;
    Record first = take(base + 1, "linear damping, row 1");
    const std::size_t n = first.size() - 1;
    if (n != 3 && n != static_cast<std::size_t>(vessel::dof)) {
        throw InputError(first.location(1),
                         fmt::format("{}: row 1 needs 3 values (3-DOF form cl11 cl12 cl16) or 6 "
                                     "(6-DOF form cl11 .. cl16), found {}",
                                     first.label,
                                     n));
    }
    const bool six = n == static_cast<std::size_t>(vessel::dof);
    const auto component = [&](std::size_t i) {
        return six ? static_cast<int>(i) : md::three_dof_components[i];
    };
    Mat6 m = Mat6::Zero();
    for (std::size_t row = 0; row < n; ++row) {
        Record record = row == 0 ? std::move(first)
                                 : take(base + 1 + static_cast<int>(row),
                                        fmt::format("linear damping, row {}", component(row) + 1));
        if (record.size() - 1 != n) {
            throw InputError(record.location(std::min(record.size(), n + 1)),
                             fmt::format("{}: needs {} values like row 1 ({}-DOF form), found {}",
                                         record.label,
                                         n,
                                         six ? 6 : 3,
                                         record.size() - 1));
        }
        for (std::size_t col = 0; col < n; ++col) {
            const std::string field = fmt::format("cl{}{}", component(row) + 1, component(col) + 1);
            m(component(row), component(col)) = read_real(record, col + 1, field);
        }
    }
    vessel::Damping& d = vessel_.damping;
    d.linear = m;
    d.linear_given = true;
    d.six_dof = d.six_dof || six;
    if (!six) warn_three_dof(location(start), "linear damping");
}

void MossiReader::read_wind() {
    once("wind coefficients (24100)", *peek());
    const Record record = take(md::wind_header, "wind coefficients, direction count");
    const int directions = count(record, 1, "NDIRWI", 0, md::max_count);
    check_extra(record, 2, "NDIRWI");
    if (directions > 0) {
        vessel_.wind = read_coefficients(
            md::wind_header, directions, "WQ", "wind coefficients", Convention::coming_from);
    }
}

// Group 3 ------------------------------------------------------------------------------------

void MossiReader::read_motion() {
    once("motion transfer functions (30100..)", *peek());
    const std::string what = "motion transfer functions";
    const Record counts = take(md::frequency_header, what + ", number of frequencies");
    const int nw = count(counts, 1, "NW", 1, md::max_count);
    check_extra(counts, 2, "NW");
    const auto frequencies = read_list(md::frequency_header, nw, "w", what + ", frequencies");
    for (const auto& w : frequencies) {
        if (!(w.value > 0.0)) reject(w, fmt::format("must be greater than 0, found {}", w.value));
    }
    check_increasing(frequencies, "rad/s");

    const Record header = take(md::direction_header, what + ", number of directions");
    const int ndir = count(header, 1, "NDIR", 1, md::max_count);
    const int isym = header.has(2) ? count(header, 2, "ISYM", 0, 2) : 0;
    check_extra(header, 3, "ISYM");
    const auto directions = read_list(md::direction_header, ndir, "d", what + ", directions");
    check_increasing(directions, "deg");
    check_span(directions);
    vessel::MotionTransferFunctions rao;
    rao.symmetry =
        isym == 1 ? Symmetry::port_starboard : (isym == 2 ? Symmetry::quadrant : Symmetry::none);
    const std::string coverage = md::symmetry_coverage_error(
        rao.symmetry, directions.front().value, directions.back().value);
    if (!coverage.empty()) reject(directions.front(), coverage);

    if (next_is(md::water_depth_line)) {
        const Record depth = take(md::water_depth_line, what + ", water depth");
        rao.water_depth = std::max(0.0, read_real_or(depth, 1, "WDEPTH", 0.0)); // <= 0: infinite
        check_extra(depth, 2, "WDEPTH");
    }
    std::vector<double> k;
    for (const auto& w : frequencies) {
        rao.frequencies.push_back(w.value);
        k.push_back(vessel::wave_number(w.value, rao.water_depth, options_.gravity));
        if (!(k.back() > 0.0) || !std::isfinite(k.back())) {
            reject(w,
                   fmt::format("gives the wave number {} rad/m, which cannot de-normalise the "
                               "rotational transfer functions",
                               k.back()));
        }
    }

    constexpr int first_rotation = 4; // roll, pitch, yaw are per unit wave slope
    const auto frequencies_count = static_cast<std::size_t>(nw);
    rao.values.assign(static_cast<std::size_t>(ndir),
                      std::vector<std::vector<std::complex<double>>>(
                          vessel::dof, std::vector<std::complex<double>>(frequencies_count)));
    for (int d = 1; d <= ndir; ++d) {
        for (int c = 1; c <= vessel::dof; ++c) {
            for (int f = 1; f <= nw; ++f) {
                const Record record =
                    take(md::rao_identifier(d, c, f),
                         fmt::format("motion transfer function, direction {}, {}, frequency {}",
                                     d,
                                     md::component_names[static_cast<std::size_t>(c - 1)],
                                     f));
                const double amplitude = read_real(record, 1, "AMPL");
                const double phase = read_real(record, 2, "PHASE");
                check_extra(record, 3, "PHASE");
                const auto fi = static_cast<std::size_t>(f - 1);
                const std::complex<double> h =
                    md::rao_from_file(amplitude, phase, c >= first_rotation ? k[fi] : 1.0);
                if (!std::isfinite(h.real()) || !std::isfinite(h.imag())) {
                    throw field_error(record,
                                      1,
                                      "AMPL",
                                      "gives a transfer function whose SI value is not finite");
                }
                rao.values[static_cast<std::size_t>(d - 1)][static_cast<std::size_t>(c - 1)][fi] =
                    h;
            }
        }
    }
    rao.directions = model_directions(directions, Convention::coming_from);
    sort_by_direction(rao.directions, rao.values);
    vessel_.motion = std::move(rao);
}

// Group 4 ------------------------------------------------------------------------------------

void MossiReader::read_drift() {
    const DataLine start = *peek();
    once("drift coefficients (40100..)", start);
    const std::string what = "drift coefficients";
    const Record header = take(md::drift_header, what + ", counts");
    const int nw = count(header, 1, "NWWAC", 1, md::max_count);
    const int ndir = count(header, 2, "NDIRWA", 1, md::max_count);
    bool damping = false;
    if (header.has(3)) {
        const std::string_view mode = read_word(header, 3, "MDSTR");
        if (!equal_ignoring_case(mode, md::drift_damping_keyword)) {
            throw field_error(header,
                              3,
                              "MDSTR",
                              fmt::format("must be {} (drift damping coefficients follow) or "
                                          "absent, found \"{}\"",
                                          md::drift_damping_keyword,
                                          mode));
        }
        damping = true;
    }
    check_extra(header, 4, "MDSTR");
    const auto frequencies = read_list(md::drift_frequencies, nw, "w", what + ", frequencies");
    for (const auto& w : frequencies) {
        if (!(w.value >= 0.0)) reject(w, fmt::format("must be 0 or greater, found {}", w.value));
    }
    check_increasing(frequencies, "rad/s");
    const auto directions = read_list(md::drift_directions, ndir, "d", what + ", directions");
    check_increasing(directions, "deg");
    check_span(directions);
    const auto rule = md::conjecture_symmetry(directions.front().value, directions.back().value);
    if (!rule.error.empty()) reject(directions.back(), rule.error);

    vessel::DriftCoefficients drift;
    drift.symmetry = rule.symmetry;
    for (const auto& w : frequencies)
        drift.frequencies.push_back(w.value);
    constexpr std::size_t three = 3;
    const auto six = static_cast<std::size_t>(vessel::dof);
    for (int d = 1; d <= ndir; ++d) {
        std::vector<Vec6> row;
        for (int f = 1; f <= nw; ++f) {
            const Record record =
                take(md::drift_identifier(md::drift_base, d, f),
                     fmt::format("drift coefficients, direction {}, frequency {}", d, f));
            const std::size_t n = record.size() - 1;
            if (d == 1 && f == 1) {
                if (n != three && n != six) {
                    throw InputError(record.location(std::min(record.size(), six + 1)),
                                     fmt::format("{}: needs 3 values (3-DOF form: WDC1 WDC2 "
                                                 "WDC6) or 6 (6-DOF form: WDC1 .. WDC6), found {}",
                                                 record.label,
                                                 n));
                }
                drift.six_dof = n == six;
            } else if (n != (drift.six_dof ? six : three)) {
                throw InputError(record.location(std::min(record.size(), six + 1)),
                                 fmt::format("{}: needs {} values like the first line ({}-DOF "
                                             "form), found {}",
                                             record.label,
                                             drift.six_dof ? six : three,
                                             drift.six_dof ? 6 : 3,
                                             n));
            }
            Vec6 v = Vec6::Zero();
            for (std::size_t j = 0; j < n; ++j) {
                const int component =
                    drift.six_dof ? static_cast<int>(j) : md::three_dof_components[j];
                v(component) = read_real(record, j + 1, fmt::format("WDC{}", component + 1));
            }
            row.push_back(v);
        }
        drift.values.push_back(std::move(row));
    }
    if (damping) {
        constexpr std::array<std::string_view, 9> fields = {"WDDC11",
                                                            "WDDC12",
                                                            "WDDC16",
                                                            "WDDC21",
                                                            "WDDC22",
                                                            "WDDC26",
                                                            "WDDC61",
                                                            "WDDC62",
                                                            "WDDC66"};
        for (int d = 1; d <= ndir; ++d) {
            std::vector<Mat3> row;
            for (int f = 1; f <= nw; ++f) {
                const Record record = take(
                    md::drift_identifier(md::drift_damping_base, d, f),
                    fmt::format("drift damping coefficients, direction {}, frequency {}", d, f));
                Mat3 b;
                for (std::size_t j = 0; j < fields.size(); ++j) {
                    b(static_cast<Eigen::Index>(j / 3), static_cast<Eigen::Index>(j % 3)) =
                        read_real(record, j + 1, fields[j]);
                }
                check_extra(record, fields.size() + 1, fields.back());
                row.push_back(b);
            }
            drift.damping.push_back(std::move(row));
        }
    }
    drift.directions = model_directions(directions, Convention::coming_from);
    if (!drift.damping.empty()) {
        auto same_directions = drift.directions;
        sort_by_direction(same_directions, drift.damping);
    }
    sort_by_direction(drift.directions, drift.values);
    if (!drift.six_dof) warn_three_dof(location(start), what);
    vessel_.drift = std::move(drift);
}

} // namespace

vessel::Vessel read_mossi_text(std::string_view text,
                               std::string file_name,
                               std::vector<Diagnostic>* warnings,
                               const MossiOptions& options) {
    MossiReader reader(text, std::move(file_name), options);
    vessel::Vessel vessel = reader.read();
    if (warnings) {
        auto& found = reader.warnings();
        warnings->insert(warnings->end(), found.begin(), found.end());
    }
    return vessel;
}

vessel::Vessel read_mossi_file(const std::filesystem::path& path,
                               std::vector<Diagnostic>* warnings,
                               const MossiOptions& options) {
    const std::string text = read_text_file(path, "MOSSI file");
    return read_mossi_text(text, path.string(), warnings, options);
}

} // namespace hawser::io
