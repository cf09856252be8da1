#include "hawser/io/item_splitter.hpp"

namespace hawser::io {

namespace {

bool ends_item(char c) {
    return is_blank(c) || c == ',' || c == '\'';
}

std::size_t first_column(const SourceLocation& at) {
    return at.column == 0 ? 1 : at.column;
}

} // namespace

Record split_items(std::string_view line, const SourceLocation& at) {
    const std::size_t column0 = first_column(at);
    Record record;
    record.at = {at.file, at.line, 0};
    auto here = [&](std::size_t offset) {
        return SourceLocation{at.file, at.line, column0 + offset};
    };
    bool after_value = false; // an item was read since the last comma
    std::size_t pos = 0;
    std::size_t data_end = 0;
    while (pos < line.size()) {
        const char c = line[pos];
        if (is_blank(c)) {
            ++pos;
            continue;
        }
        if (c == '\'') break;
        if (record.at.column == 0) record.at.column = column0 + pos;
        if (c == ',') {
            if (!after_value) record.items.push_back({{}, here(pos), true});
            after_value = false;
            data_end = ++pos;
            continue;
        }
        if (c == '/') {
            record.items.push_back({line.substr(pos, 1), here(pos), true});
            after_value = true;
            data_end = ++pos;
            continue;
        }
        const std::size_t start = pos;
        while (pos < line.size() && !ends_item(line[pos]))
            ++pos;
        record.items.push_back({line.substr(start, pos - start), here(start), false});
        after_value = true;
        data_end = pos;
    }
    if (record.at.column == 0) record.at.column = column0;
    record.end_column = column0 + data_end;
    return record;
}

std::string_view raw_item(std::string_view line, const SourceLocation& at, const Token& token) {
    const std::size_t start = token.at.column - first_column(at);
    std::size_t end = start;
    while (end < line.size() && !ends_item(line[end]))
        ++end;
    return line.substr(start, end - start);
}

} // namespace hawser::io
