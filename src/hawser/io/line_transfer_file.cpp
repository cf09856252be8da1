#include "hawser/io/line_transfer_file.hpp"

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/io/text.hpp"

namespace hawser::io {

namespace {

/// What the first line must start with (formats.md 4.2, order 1), compared without case.
constexpr std::string_view file_identifier = "RAO - LINE";
/// What the writer puts on the first line (the manual's example).
constexpr std::string_view written_identifier = "RAO - LINE DYNAMICS";
/// SI value of one rad/s, the file's unit of frequency.
constexpr double rad_per_s = 1.0;

/// One axis of the file: the name of its count, the words of its messages, its unit and limit.
struct AxisFormat {
    std::string_view count; ///< "NT"
    std::string_view list;  ///< "tension levels": the field of every value of the list
    std::string_view level; ///< "tension level"
    std::string_view unit;  ///< "kN"
    double to_si;           ///< SI value of one file unit
    std::size_t max_levels;
    bool positive;           ///< > 0 rather than >= 0 (a water depth)
    std::string_view header; ///< the writer's annotation of the count line
};

constexpr AxisFormat tension_format{"NT",
                                    "tension levels",
                                    "tension level",
                                    "kN",
                                    units::kN,
                                    linedyn::transfer_limits::max_tension_levels,
                                    false,
                                    "Tension levels (kN)"};
constexpr AxisFormat deviation_format{"NS",
                                      "standard deviations",
                                      "standard deviation",
                                      "m",
                                      units::metre,
                                      linedyn::transfer_limits::max_deviation_levels,
                                      false,
                                      "St. dev. of motion (m)"};
constexpr AxisFormat depth_format{"ND",
                                  "depths",
                                  "depth",
                                  "m",
                                  units::metre,
                                  linedyn::transfer_limits::max_depths,
                                  true,
                                  "Depths (m)"};
constexpr AxisFormat omega_format{"NF",
                                  "frequencies",
                                  "frequency",
                                  "rad/s",
                                  rad_per_s,
                                  linedyn::transfer_limits::max_frequencies,
                                  false,
                                  "Frequencies (rad/s)"};

char to_upper(char c) {
    return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}

/// `line` trimmed, runs of blanks as one blank, upper case: what the identifier is compared with.
std::string normalised(std::string_view line) {
    std::string out;
    bool blank = false;
    for (const char c : trim(line)) {
        if (is_blank(c)) {
            blank = true;
            continue;
        }
        if (blank) out += ' ';
        blank = false;
        out += to_upper(c);
    }
    return out;
}

/// True when the first item of `line` begins like a number (a digit, or a sign or point
/// followed by one): a data line of the curves. Any other line there is a label (D-66).
bool starts_like_number(std::string_view line) {
    const std::string_view text = trim(line);
    std::size_t i = 0;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (i < text.size() && text[i] == '.') ++i;
    return i < text.size() && is_digit(text[i]);
}

/// The line up to the end of its first item: a count line yields its first number and the rest
/// is annotation, which must not be parsed (it may hold '/', '*' or anything).
std::string_view first_word(std::string_view line) {
    std::size_t begin = 0;
    while (begin < line.size() && is_blank(line[begin]))
        ++begin;
    const auto separator = [](char c) { return is_blank(c) || c == ',' || c == '/' || c == '\''; };
    std::size_t end = begin;
    while (end < line.size() && !separator(line[end]))
        ++end;
    if (end == begin && end < line.size()) ++end; // a leading ',' (null item) or '/'
    return line.substr(0, end);
}

class TransferFileReader {
public:
    TransferFileReader(std::string_view text, const std::string& file_name)
        : in_(text, file_name) {}

    linedyn::LineTransferTable read() {
        linedyn::LineTransferTable table;
        table.file = in_.file_name();
        read_identifier();
        table.title = read_title();
        table.tension = read_axis(tension_format, false);
        table.deviation = read_axis(deviation_format, false);
        table.depth = read_axis(depth_format, false);
        // Counts known: from here on label and separator lines are skipped (formats.md 4.2).
        table.omega = read_axis(omega_format, true);
        read_curves(table);
        if (const auto extra = in_.peek()) {
            in_.warnings().push_back(
                {in_.location(extra->number, 1),
                 fmt::format("{} curves read; the lines from here on are ignored",
                             table.tension.size() * table.deviation.size() * table.depth.size())});
        }
        return table;
    }

    [[nodiscard]] std::vector<Diagnostic>& warnings() { return in_.warnings(); }

private:
    [[nodiscard]] InputError ends_early(std::string_view field, std::string_view what) const {
        SourceLocation at = in_.end_location();
        at.field = std::string(field);
        return InputError(at, fmt::format("the file ends where {} is expected", what));
    }

    void read_identifier() {
        const auto line = in_.peek();
        if (!line) {
            throw InputError({in_.file_name(), 1, 0, "identifier"},
                             fmt::format("the file has no data: its first line must start with "
                                         "'{}'",
                                         file_identifier));
        }
        in_.skip();
        if (!normalised(line->text).starts_with(file_identifier)) {
            const std::string_view text = trim(line->text);
            const auto column = static_cast<std::size_t>(text.data() - line->text.data()) + 1;
            throw InputError({in_.file_name(), line->number, column, "identifier"},
                             fmt::format("a line transfer function file must start with '{}' "
                                         "(case-insensitive), found \"{}\"",
                                         file_identifier,
                                         text));
        }
    }

    std::string read_title() {
        const auto title = in_.next_text();
        if (!title) throw ends_early("title", "the title line");
        return title->text;
    }

    std::size_t read_count(const AxisFormat& format) {
        const auto line = in_.peek();
        if (!line) {
            throw ends_early(format.count,
                             fmt::format("{}, the number of {},", format.count, format.list));
        }
        in_.skip();
        Record record = tokenize_record(first_word(line->text), in_.file_name(), line->number);
        record.label = fmt::format("line transfer file, number of {}", format.list);
        const int count = read_int(record, 0, format.count);
        if (count < 1 || static_cast<std::size_t>(count) > format.max_levels) {
            throw field_error(
                record,
                0,
                format.count,
                fmt::format("must be between 1 and {}, found {}", format.max_levels, count));
        }
        return static_cast<std::size_t>(count);
    }

    /// The next record of a value list, skipping label lines when `skip_labels`; throws at the end
    /// of the file naming the value that is missing.
    Record next_values(bool skip_labels, std::string_view field, std::string_view what) {
        while (true) {
            const auto line = in_.peek();
            if (!line) throw ends_early(field, what);
            if (skip_labels && !starts_like_number(line->text)) {
                in_.skip();
                continue;
            }
            return *in_.next_record();
        }
    }

    std::vector<double> read_axis(const AxisFormat& format, bool skip_labels) {
        const std::size_t count = read_count(format);
        std::vector<double> levels;
        const auto what = [&] {
            return fmt::format("{} {} of {}", format.level, levels.size() + 1, count);
        };
        while (levels.size() < count) {
            Record record = next_values(skip_labels, format.list, what());
            for (std::size_t item = 0; levels.size() < count; ++item) {
                record.label = fmt::format("line transfer file, {}", what());
                if (item == record.size() && !record.ended_by_slash) break;
                const double value = read_real(record, item, format.list);
                levels.push_back(checked_level(record, item, format, value, levels));
            }
        }
        return levels;
    }

    static double checked_level(const Record& record,
                                std::size_t item,
                                const AxisFormat& format,
                                double value,
                                const std::vector<double>& levels) {
        const double x = value * format.to_si;
        if (!std::isfinite(x)) {
            throw field_error(record,
                              item,
                              format.list,
                              fmt::format("is out of range in SI ({} {})", value, format.unit));
        }
        if (format.positive ? !(x > 0.0) : x < 0.0) {
            throw field_error(
                record,
                item,
                format.list,
                fmt::format(
                    "must be {} 0 {}, found {}", format.positive ? ">" : ">=", format.unit, value));
        }
        // Compared in SI: two file numbers that convert to the same double are not increasing.
        if (!levels.empty() && !(x > levels.back())) {
            throw field_error(record,
                              item,
                              format.list,
                              fmt::format("must be larger than the previous {}'s {} {}, found {}",
                                          format.level,
                                          levels.back() / format.to_si,
                                          format.unit,
                                          value));
        }
        return x;
    }

    void read_curves(linedyn::LineTransferTable& table) {
        const std::size_t nf = table.omega.size();
        table.moduli.reserve(table.tension.size() * table.deviation.size() * table.depth.size() *
                             nf);
        std::size_t number = 0;
        for (std::size_t it = 0; it < table.tension.size(); ++it) {
            for (std::size_t is = 0; is < table.deviation.size(); ++is) {
                for (std::size_t id = 0; id < table.depth.size(); ++id) {
                    ++number;
                    const std::string curve =
                        fmt::format("curve {} (T{}, S{}, D{})", number, it + 1, is + 1, id + 1);
                    read_curve(table, curve, nf);
                }
            }
        }
    }

    /// The NF moduli of one curve, read across lines; the rest of its last line is ignored.
    void read_curve(linedyn::LineTransferTable& table, const std::string& curve, std::size_t nf) {
        std::size_t k = 0;
        const auto field = [&] { return fmt::format("{} value {}", curve, k + 1); };
        while (k < nf) {
            Record record = next_values(true, field(), fmt::format("{} of {}", field(), nf));
            record.label = "line transfer file, curves";
            for (std::size_t item = 0; k < nf; ++item, ++k) {
                if (item == record.size() && !record.ended_by_slash) break;
                const double value = read_real(record, item, field());
                const double modulus = value * units::kN_per_m;
                if (!std::isfinite(modulus) || modulus < 0.0) {
                    throw field_error(record,
                                      item,
                                      field(),
                                      std::isfinite(modulus)
                                          ? fmt::format("must be >= 0 kN/m, found {}", value)
                                          : fmt::format("is out of range in SI ({} kN/m)", value));
                }
                table.moduli.push_back(modulus);
            }
        }
    }

    FreeFormatReader in_;
};

/// Values in file units on lines of at most 80 columns, separated by one blank.
void append_values(std::string& out, std::span<const double> values, double unit) {
    std::string line;
    for (const double value : values) {
        const std::string text = format_real(value, unit).readable;
        if (!line.empty() && line.size() + 1 + text.size() > free_format::line_width) {
            out.append(line).push_back('\n');
            line.clear();
        }
        if (!line.empty()) line.push_back(' ');
        line.append(text);
    }
    out.append(line).push_back('\n');
}

void check_title(std::string_view title) {
    const auto refuse = [&](std::string_view why) {
        throw invalid_value("LineTransferTable::title",
                            fmt::format("line transfer file: the title {}", why));
    };
    if (trim(title).empty()) refuse("is empty (the file needs a title line)");
    if (title.find('\n') != std::string_view::npos) refuse("holds a line break");
    if (title.size() > free_format::text_width) {
        refuse(fmt::format(
            "has {} characters, at most {} are read back", title.size(), free_format::text_width));
    }
    if (trim(title) != title) refuse("has blanks at its start or end, which are not read back");
    if (title.front() == '\'') refuse("starts with an apostrophe (it would read as a comment)");
}

void append_axis(std::string& out, const AxisFormat& format, const std::vector<double>& levels) {
    out +=
        fmt::format("{:<9} {:<30} (Max. = {})\n", levels.size(), format.header, format.max_levels);
    append_values(out, levels, format.to_si);
}

} // namespace

linedyn::LineTransferTable read_line_transfer_table(std::string_view text,
                                                    const std::string& file_name,
                                                    std::vector<Diagnostic>* warnings) {
    TransferFileReader reader(text, file_name);
    linedyn::LineTransferTable table = reader.read();
    if (warnings) {
        warnings->insert(warnings->end(), reader.warnings().begin(), reader.warnings().end());
    }
    return table;
}

linedyn::LineTransferTable read_line_transfer_file(const std::filesystem::path& path,
                                                   std::vector<Diagnostic>* warnings) {
    const std::string content = read_text_file(path, "line transfer function file");
    return read_line_transfer_table(content, path.string(), warnings);
}

std::string write_line_transfer_table(const linedyn::LineTransferTable& table) {
    linedyn::validate(table);
    check_title(table.title);
    std::string out(written_identifier);
    out.push_back('\n');
    out.append(table.title).push_back('\n');
    append_axis(out, tension_format, table.tension);
    append_axis(out, deviation_format, table.deviation);
    append_axis(out, depth_format, table.depth);
    append_axis(out, omega_format, table.omega);
    out += "**** Curves ****\n";
    std::size_t number = 0;
    for (std::size_t it = 0; it < table.tension.size(); ++it) {
        for (std::size_t is = 0; is < table.deviation.size(); ++is) {
            for (std::size_t id = 0; id < table.depth.size(); ++id) {
                ++number;
                out += fmt::format(
                    "Curve {}: D = D{}, S = S{}, T = T{}\n", number, id + 1, is + 1, it + 1);
                append_values(out, table.curve(it, is, id), units::kN_per_m);
            }
        }
    }
    return out;
}

} // namespace hawser::io
