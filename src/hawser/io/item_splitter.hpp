#pragma once
// Items of a line for the formats that are not cut at column 80 and whose '/' is a default item
// rather than the end of the record: the LTS keyword records (formats.md 8.2, LE-1, LE-3) and
// the numerical spectrum file (formats.md 5, NS-6). Items are the free format's (FF-2, FF-4,
// FF-8), and the result is an io::Record, so the field readers of tokenizer.hpp apply.

#include <string_view>

#include "hawser/io/tokenizer.hpp"

namespace hawser::io {

/// Splits `line` (without its line end, of any length) into items: blanks or one comma
/// separate; ",," (or a leading comma) is a null item; an apostrophe ends the data. A '/' that
/// begins an item is a null item of its own (LE-3: "take the default") and, unlike FF-8, does
/// not end the record; a '/' inside an item belongs to it (file names). `at` gives the file,
/// the line and the column of line[0] (0 is taken as 1). Tokens view `line`, which must outlive
/// the record.
[[nodiscard]] Record split_items(std::string_view line, const SourceLocation& at);

/// The item text starting at `token` up to the next blank, comma or apostrophe, '/' included:
/// a file name as written. `line` and `at` must be those given to split_items.
[[nodiscard]] std::string_view
raw_item(std::string_view line, const SourceLocation& at, const Token& token);

} // namespace hawser::io
