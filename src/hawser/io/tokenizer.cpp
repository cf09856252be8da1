#include "hawser/io/tokenizer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "hawser/io/text.hpp"

namespace hawser::io {

namespace {

/// Characters that end an item besides blanks (FF-2, FF-4, FF-8).
bool ends_item(char c) {
    return is_blank(c) || c == ',' || c == '/' || c == '\'';
}

char to_upper(char c) {
    return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}

std::string_view first_columns(std::string_view line) {
    return line.substr(0, std::min(line.size(), free_format::line_width));
}

/// Appends the item `text` that starts at 0-based `offset`, expanding a repeat count n*value.
void push_item(Record& record, std::string_view text, std::size_t offset) {
    const SourceLocation at{record.at.file, record.at.line, offset + 1};
    std::size_t star = 0;
    while (star < text.size() && is_digit(text[star]))
        ++star;
    if (star == 0 || star == text.size() || text[star] != '*') {
        record.items.push_back({text, at, false});
        return;
    }
    // Repeat count (FF-9). Three digits are enough for any allowed count; more overflow nothing.
    constexpr std::size_t max_count_digits = 3;
    int count = 0;
    if (star <= max_count_digits) std::from_chars(text.data(), text.data() + star, count);
    if (count < 1 || count > free_format::max_repeat_count) {
        throw InputError(at,
                         fmt::format("repeat count in \"{}\" must be between 1 and {}",
                                     text,
                                     free_format::max_repeat_count));
    }
    const std::string_view value = text.substr(star + 1);
    for (int i = 0; i < count; ++i)
        record.items.push_back({value, at, value.empty()});
}

enum class NumberStatus { ok, syntax, range };

struct ParsedNumber {
    NumberStatus status = NumberStatus::syntax;
    double value = 0.0;
};

/// Checks the syntax of FF-6 and returns the text in the form std::from_chars accepts.
std::optional<std::string> normalise_number(std::string_view text) {
    std::size_t i = 0;
    const std::size_t n = text.size();
    std::string out;
    out.reserve(n);
    if (i < n && (text[i] == '+' || text[i] == '-')) {
        if (text[i] == '-') out += '-';
        ++i;
    }
    std::size_t mantissa_digits = 0;
    for (; i < n && is_digit(text[i]); ++i, ++mantissa_digits)
        out += text[i];
    if (i < n && text[i] == '.') {
        out += '.';
        for (++i; i < n && is_digit(text[i]); ++i, ++mantissa_digits)
            out += text[i];
    }
    if (mantissa_digits == 0) return std::nullopt;
    if (i < n && (to_upper(text[i]) == 'E' || to_upper(text[i]) == 'D')) {
        out += 'e';
        ++i;
        if (i < n && (text[i] == '+' || text[i] == '-')) out += text[i++];
        std::size_t exponent_digits = 0;
        for (; i < n && is_digit(text[i]); ++i, ++exponent_digits)
            out += text[i];
        if (exponent_digits == 0) return std::nullopt;
    }
    if (i != n) return std::nullopt;
    return out;
}

ParsedNumber parse_number_status(std::string_view text) {
    const auto normalised = normalise_number(text);
    if (!normalised) return {};
    double value = 0.0;
    const char* first = normalised->data();
    const char* last = first + normalised->size();
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last || !std::isfinite(value)) {
        return {NumberStatus::range, 0.0};
    }
    return {NumberStatus::ok, value};
}

[[noreturn]] void throw_absent(const Record& record,
                               std::size_t index,
                               std::string_view field,
                               std::string_view expected) {
    if (index < record.size()) {
        throw field_error(
            record,
            index,
            field,
            fmt::format("is a null item but has no default ({} is required)", expected));
    }
    const std::string_view why = record.ended_by_slash ? " after the '/' that ends the record" : "";
    throw field_error(
        record, index, field, fmt::format("is missing{} ({} is required)", why, expected));
}

/// The token of item `index` when it is given; nullptr when missing or null.
const Token* given(const Record& record, std::size_t index) {
    return record.has(index) ? &record.items[index] : nullptr;
}

double number_of(const Record& record, std::size_t index, std::string_view field) {
    const Token& token = record.items[index];
    const ParsedNumber parsed = parse_number_status(token.text);
    if (parsed.status == NumberStatus::ok) return parsed.value;
    const std::string_view note = parsed.status == NumberStatus::range ? " (out of range)" : "";
    throw field_error(
        record, index, field, fmt::format("expects a number, found \"{}\"{}", token.text, note));
}

int integer_of(const Record& record, std::size_t index, std::string_view field) {
    const Token& token = record.items[index];
    const ParsedNumber parsed = parse_number_status(token.text);
    const double x = parsed.value;
    if (parsed.status == NumberStatus::ok && std::abs(x) <= static_cast<double>(INT_MAX) &&
        std::abs(x - std::round(x)) < free_format::integral_tolerance) {
        return static_cast<int>(std::lround(x));
    }
    const bool too_large = parsed.status == NumberStatus::range ||
                           (parsed.status == NumberStatus::ok && std::abs(x) > INT_MAX);
    const std::string_view note = too_large ? " (out of range)" : "";
    throw field_error(
        record, index, field, fmt::format("expects an integer, found \"{}\"{}", token.text, note));
}

std::vector<std::string_view> split_words(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && is_blank(text[i]))
            ++i;
        const std::size_t start = i;
        while (i < text.size() && !is_blank(text[i]))
            ++i;
        if (i > start) words.push_back(text.substr(start, i - start));
    }
    return words;
}

bool starts_with_ignoring_case(std::string_view word, std::string_view prefix) {
    if (prefix.size() > word.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        if (to_upper(word[i]) != to_upper(prefix[i])) return false;
    }
    return true;
}

} // namespace

std::string Diagnostic::describe() const {
    return fmt::format("{}: warning: {}", at.to_string(), message);
}

bool starts_with_letter(std::string_view line) {
    const std::string_view text = trim(line);
    return !text.empty() && is_letter(text.front());
}

bool Record::has(std::size_t index) const {
    return index < items.size() && !items[index].null;
}

SourceLocation Record::location(std::size_t index) const {
    if (index < items.size()) return items[index].at;
    return {at.file, at.line, end_column};
}

Record tokenize_record(std::string_view line, const std::string& file, std::size_t line_number) {
    const std::string_view data = first_columns(line);
    Record record;
    record.at = {file, line_number, 0};
    bool after_value = false; // a value was read since the last comma
    std::size_t pos = 0;
    std::size_t data_end = 0;
    while (pos < data.size()) {
        const char c = data[pos];
        if (is_blank(c)) {
            ++pos;
            continue;
        }
        if (c == '\'') break;
        if (record.at.column == 0) record.at.column = pos + 1;
        if (c == '/') {
            record.ended_by_slash = true;
            data_end = pos + 1;
            break;
        }
        if (c == ',') {
            if (!after_value) record.items.push_back({{}, {file, line_number, pos + 1}, true});
            after_value = false;
            data_end = ++pos;
            continue;
        }
        const std::size_t start = pos;
        while (pos < data.size() && !ends_item(data[pos]))
            ++pos;
        push_item(record, data.substr(start, pos - start), start);
        after_value = true;
        data_end = pos;
    }
    if (record.at.column == 0) record.at.column = 1;
    record.end_column = data_end + 1;
    return record;
}

std::string text_record_value(std::string_view line) {
    std::string_view text = trim(first_columns(line));
    text = trim(text.substr(0, std::min(text.size(), free_format::text_width)));
    return std::string(text);
}

FreeFormatReader::FreeFormatReader(std::string_view text, std::string file_name)
    : text_(text), file_(std::move(file_name)) {}

FreeFormatReader::Scan FreeFormatReader::scan() {
    Scan result;
    std::size_t offset = offset_;
    std::size_t number = line_number_;
    while (offset < text_.size()) {
        const std::size_t eol = text_.find('\n', offset);
        const std::size_t end = eol == std::string_view::npos ? text_.size() : eol;
        std::string_view line = text_.substr(offset, end - offset);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        offset = eol == std::string_view::npos ? text_.size() : eol + 1;
        ++number;
        const std::string_view head = first_columns(line);
        const std::string_view content = trim(head);
        if (!content.empty() && content.front() == '\'') continue; // comment line (FF-4)
        if (line.size() > head.size() && !trim(line.substr(head.size())).empty()) {
            warnings_.push_back(
                {location(number, free_format::line_width + 1),
                 fmt::format("text after column {} ignored", free_format::line_width)});
        }
        if (content.empty()) continue; // blank line (FF-5)
        result.line = SourceLine{head, number};
        break;
    }
    result.next_offset = offset;
    result.next_number = number;
    return result;
}

std::optional<SourceLine> FreeFormatReader::peek() {
    if (!peeked_) peeked_ = scan();
    return peeked_->line;
}

void FreeFormatReader::skip() {
    if (!peeked_) peeked_ = scan();
    offset_ = peeked_->next_offset;
    line_number_ = peeked_->next_number;
    peeked_.reset();
}

std::optional<Record> FreeFormatReader::next_record() {
    const auto line = peek();
    if (!line) return std::nullopt;
    skip();
    return tokenize_record(line->text, file_, line->number);
}

std::optional<TextRecord> FreeFormatReader::next_text() {
    const auto line = peek();
    if (!line) return std::nullopt;
    skip();
    const std::string_view content = trim(line->text);
    const auto column = static_cast<std::size_t>(content.data() - line->text.data()) + 1;
    if (content.size() > free_format::text_width &&
        !trim(content.substr(free_format::text_width)).empty()) {
        warnings_.push_back({location(line->number, column + free_format::text_width),
                             fmt::format("text record longer than {} characters: the rest is "
                                         "ignored",
                                         free_format::text_width)});
    }
    return TextRecord{text_record_value(line->text), location(line->number, column)};
}

SourceLocation FreeFormatReader::location(std::size_t number, std::size_t column) const {
    return {file_, number, column};
}

SourceLocation FreeFormatReader::end_location() const {
    const auto lines = static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n'));
    const bool open_last_line = !text_.empty() && text_.back() != '\n';
    return location(std::max<std::size_t>(1, lines + (open_last_line ? 1 : 0)));
}

bool word_prefix_match(std::string_view given, std::string_view target) {
    const auto given_words = split_words(given);
    const auto target_words = split_words(target);
    if (given_words.empty() || given_words.size() > target_words.size()) return false;
    for (std::size_t i = 0; i < given_words.size(); ++i) {
        if (!starts_with_ignoring_case(target_words[i], given_words[i])) return false;
    }
    return true;
}

std::vector<std::size_t> match_identifier(std::string_view given,
                                          std::span<const std::string_view> targets) {
    std::vector<std::size_t> matches;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        if (word_prefix_match(given, targets[i])) matches.push_back(i);
    }
    return matches;
}

std::string_view identifier_text(std::string_view line) {
    const std::string_view head = first_columns(line);
    return trim(head.substr(0, std::min(head.size(), head.find('\''))));
}

std::optional<double> parse_number(std::string_view text) {
    const ParsedNumber parsed = parse_number_status(text);
    if (parsed.status != NumberStatus::ok) return std::nullopt;
    return parsed.value;
}

InputError field_error(const Record& record,
                       std::size_t index,
                       std::string_view field,
                       std::string_view what) {
    SourceLocation at = record.location(index);
    at.field = std::string(field);
    if (record.label.empty()) return InputError(at, fmt::format("field '{}' {}", field, what));
    return InputError(at, fmt::format("field '{}' ({}) {}", field, record.label, what));
}

double read_real(const Record& record, std::size_t index, std::string_view field) {
    if (!given(record, index)) throw_absent(record, index, field, "a number");
    return number_of(record, index, field);
}

std::optional<double>
read_optional_real(const Record& record, std::size_t index, std::string_view field) {
    if (!given(record, index)) return std::nullopt;
    return number_of(record, index, field);
}

double
read_real_or(const Record& record, std::size_t index, std::string_view field, double fallback) {
    return read_optional_real(record, index, field).value_or(fallback);
}

int read_int(const Record& record, std::size_t index, std::string_view field) {
    if (!given(record, index)) throw_absent(record, index, field, "an integer");
    return integer_of(record, index, field);
}

std::optional<int>
read_optional_int(const Record& record, std::size_t index, std::string_view field) {
    if (!given(record, index)) return std::nullopt;
    return integer_of(record, index, field);
}

int read_int_or(const Record& record, std::size_t index, std::string_view field, int fallback) {
    return read_optional_int(record, index, field).value_or(fallback);
}

std::string_view read_word(const Record& record, std::size_t index, std::string_view field) {
    const Token* token = given(record, index);
    if (!token) throw_absent(record, index, field, "a word");
    if (!is_letter(token->text.front())) {
        throw field_error(
            record,
            index,
            field,
            fmt::format("expects a word starting with a letter, found \"{}\"", token->text));
    }
    return token->text;
}

} // namespace hawser::io
