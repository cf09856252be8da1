#pragma once
// MIMOSA free format (formats.md section 1), shared by the mooring system file and the other
// legacy readers: physical lines cut at column 80, comment and blank lines, records split into
// items (blank/comma separators, null items, '/' ends a record, n*value repeats), text records
// (A72), data group identifiers matched by the word-prefix rule WP, and field readers whose
// errors name the format's field. The writing half (numbers that read back to the same double,
// records that fit 80 columns) is at the end.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/io/text.hpp" // is_blank, trim

namespace hawser::io {

/// A warning found while reading or writing a file (e.g. text after column 80). The library
/// never prints it; the front end decides how to show it.
struct Diagnostic {
    SourceLocation at;
    std::string message;

    /// "file:line:column: warning: message".
    [[nodiscard]] std::string describe() const;
};

/// Limits of the free format.
namespace free_format {
inline constexpr std::size_t line_width = 80;      ///< columns read of each physical line (FF-1)
inline constexpr std::size_t text_width = 72;      ///< characters kept of a text record (FF-11)
inline constexpr int max_repeat_count = 80;        ///< largest n of an n*value item (FF-9)
inline constexpr double integral_tolerance = 1e-6; ///< |x - round(x)| allowed for integers (FF-7)
} // namespace free_format

/// One item of a data record.
struct Token {
    std::string_view text; ///< the item as written; empty for a null item
    SourceLocation at;     ///< file, line and column of its first character
    bool null = false;     ///< a null item (",," or "n*"): the field takes its default (FF-8)
};

/// One data record: a physical line split into items.
struct Record {
    std::vector<Token> items;
    SourceLocation at;           ///< line, and column of the first non-blank character
    std::size_t end_column = 0;  ///< column just after the data (where a missing item would be)
    bool ended_by_slash = false; ///< a '/' ended the record: the remaining items take defaults
    std::string label; ///< what the record is, for messages: "LINE DATA 3, fairlead record"

    [[nodiscard]] std::size_t size() const { return items.size(); }
    /// True when item `index` is present and not null.
    [[nodiscard]] bool has(std::size_t index) const;
    /// Where item `index` stands, or where it would stand when it is missing.
    [[nodiscard]] SourceLocation location(std::size_t index) const;
};

/// A text record (A72 fields such as CHMOOR, FF-11).
struct TextRecord {
    std::string text; ///< at most 72 characters, no leading or trailing blanks, never empty
    SourceLocation at;
};

/// One significant physical line (not a comment, not blank) as a reader sees it.
struct SourceLine {
    std::string_view text;  ///< the first 80 columns, without the line end
    std::size_t number = 0; ///< 1-based line number
};

/// True when the first non-blank character of `line` is a letter (an identifier or text).
[[nodiscard]] bool starts_with_letter(std::string_view line);

/// Splits the data part of one physical line into items (FF-2 to FF-4, FF-8, FF-9). `line` is
/// the line without its end; only the first 80 columns are looked at. Throws InputError for a
/// malformed repeat count.
[[nodiscard]] Record
tokenize_record(std::string_view line, const std::string& file, std::size_t line_number);

/// Text of a text record: the first 80 columns, blanks trimmed at both ends, cut to 72 characters
/// (FF-11; trimming the leading blanks is hawser's choice, see docs/user/mooring-file.md).
[[nodiscard]] std::string text_record_value(std::string_view line);

/// Reads a file of the free format line by line, skipping comment and blank lines (FF-4, FF-5),
/// and collects the column-80 warnings (FF-1). `text` must outlive the reader.
class FreeFormatReader {
public:
    FreeFormatReader(std::string_view text, std::string file_name);
    /// The reader keeps a view of the text: a temporary would dangle.
    FreeFormatReader(std::string&& text, std::string file_name) = delete;
    FreeFormatReader(const char* text, std::string file_name)
        : FreeFormatReader(std::string_view(text), std::move(file_name)) {}

    /// The next significant line without consuming it; nullopt at the end of the file.
    [[nodiscard]] std::optional<SourceLine> peek();
    /// Consumes the line that peek() returns (nothing at the end of the file).
    void skip();
    /// Consumes the next significant line as a data record; nullopt at the end of the file.
    [[nodiscard]] std::optional<Record> next_record();
    /// Consumes the next significant line as a text record; nullopt at the end of the file.
    [[nodiscard]] std::optional<TextRecord> next_text();

    [[nodiscard]] const std::string& file_name() const { return file_; }
    /// Location of line `number`, column `column`, in this file.
    [[nodiscard]] SourceLocation location(std::size_t number, std::size_t column = 0) const;
    /// Location just after the last line, for "the file ends before ...".
    [[nodiscard]] SourceLocation end_location() const;
    /// Warnings collected so far (only for the lines already read).
    [[nodiscard]] std::vector<Diagnostic>& warnings() { return warnings_; }

private:
    struct Scan {
        std::optional<SourceLine> line;
        std::size_t next_offset = 0;
        std::size_t next_number = 0;
    };
    Scan scan();

    std::string_view text_;
    std::string file_;
    std::size_t offset_ = 0;      ///< byte offset of the next unread physical line
    std::size_t line_number_ = 0; ///< number of the last physical line consumed
    std::optional<Scan> peeked_;
    std::vector<Diagnostic> warnings_;
};

// Data group identifiers (FF-12).

/// Word-prefix rule WP: `given` selects `target` when it has 1..words(target) words and each of
/// its words begins word i of `target` (blanks collapsed, case-insensitive).
[[nodiscard]] bool word_prefix_match(std::string_view given, std::string_view target);
/// Indices of the `targets` that `given` selects by WP (none, one, or several = ambiguous).
[[nodiscard]] std::vector<std::size_t> match_identifier(std::string_view given,
                                                        std::span<const std::string_view> targets);
/// The identifier written on a line: the line without a trailing ' comment, trimmed.
[[nodiscard]] std::string_view identifier_text(std::string_view line);

// Field readers. `field` is the name the format gives the item (e.g. "EMOD"); errors read
// "field 'EMOD' (LINE CHARACTERISTICS DATA 2, segment line B of segment 3) expects a number,
// found "7.5e9x"" and stand at the item's line and column.

/// A number of the free format (FF-6): sign, digits with an optional point, optional exponent
/// E/e/D/d; ".5" and "5." too. nullopt when `text` is not such a number or is out of range.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

/// The error for item `index` of `record`, located at the item and the field `field`:
/// "field 'F' (record label) <what>".
[[nodiscard]] InputError
field_error(const Record& record, std::size_t index, std::string_view field, std::string_view what);

/// A required real. Throws when the item is missing, null or not a number.
[[nodiscard]] double read_real(const Record& record, std::size_t index, std::string_view field);
/// A real that may be omitted: nullopt when missing or null.
[[nodiscard]] std::optional<double>
read_optional_real(const Record& record, std::size_t index, std::string_view field);
/// A real with a default for a missing or null item.
[[nodiscard]] double
read_real_or(const Record& record, std::size_t index, std::string_view field, double fallback);
/// A required integer; a real must be integral (FF-7).
[[nodiscard]] int read_int(const Record& record, std::size_t index, std::string_view field);
/// An integer that may be omitted: nullopt when missing or null.
[[nodiscard]] std::optional<int>
read_optional_int(const Record& record, std::size_t index, std::string_view field);
/// An integer with a default for a missing or null item.
[[nodiscard]] int
read_int_or(const Record& record, std::size_t index, std::string_view field, int fallback);
/// A required alphanumeric item (starts with a letter, FF-10).
[[nodiscard]] std::string_view
read_word(const Record& record, std::size_t index, std::string_view field);

// Writing.

/// How a real is written so that reading it back and multiplying by `unit` gives the same double.
struct RealText {
    std::string readable; ///< for people: "900.", "0.084", "6E7", "-2.5E-5"
    std::string compact;  ///< the shortest form of the same digits: "900", ".084", "6E7"
    int digits = 0;       ///< significant digits used
    bool exact = true;    ///< reading back gives exactly the value (false only if impossible)
};

/// Formats the SI `value` in file units (value / unit) with the fewest significant digits (at
/// most `max_digits`) such that parse_number(text) * unit == value, i.e. the reader's conversion
/// gives the same double back. Throws InputError at "format_real(value)" for a non-finite value
/// (or one that is not finite in file units).
[[nodiscard]] RealText format_real(double value, double unit = 1.0, int max_digits = 17);

/// Builds one data record of at most 80 columns, items separated by one blank.
class RecordWriter {
public:
    RecordWriter& integer(long long value);
    /// A real given in SI, written in file units (`unit` = SI value of one file unit).
    RecordWriter& real(double value, double unit = 1.0);
    RecordWriter& word(std::string_view text);
    /// The record. Uses the readable forms when they fit 80 columns, the compact forms otherwise,
    /// and as a last resort fewer digits; `exact` (when given) is then set false. Throws
    /// InputError for a real that cannot be written (not finite), located at its field: its name
    /// in `names` (one per item, as the comment before the record gives them), else "item N".
    [[nodiscard]] std::string str(bool* exact = nullptr,
                                  std::span<const std::string_view> names = {}) const;

private:
    struct Item {
        std::string fixed; ///< integers and words
        double value = 0.0;
        double unit = 1.0;
        bool is_real = false;
    };
    std::vector<Item> items_;
};

} // namespace hawser::io
