#pragma once
// The line dynamics transfer function file (formats.md 4, manual Appendix C): reader and writer.
// After the identifier line `RAO - LINE ...` and a title come four counts, each followed by its
// levels (tensions [kN], standard deviations of the top motion [m], water depths [m],
// frequencies [rad/s]), then one curve of NF moduli [kN/m] per (tension, deviation, depth), the
// depth varying fastest and the tension slowest. The layout as hawser reads it is in
// docs/user/line-transfer-file.md; the decisions are D-65 and D-66.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/io/tokenizer.hpp"
#include "hawser/linedyn/transfer_table.hpp"

namespace hawser::io {

/// Reads the text of a line transfer function file into SI (kN -> N, kN/m -> N/m). `file_name`
/// is used in messages and stored in the result's `file`. Throws InputError naming file, line,
/// column and field ("NT", "tension levels", "curve 3 (T1, S1, D3) value 5") and what was
/// expected: a first line that does not start with `RAO - LINE` (case-insensitive), a count that
/// is not an integer or is outside 1..4 (1..8 for NF), a value that is not a number, an axis that
/// is not strictly increasing or outside its domain (D-65), a negative modulus, a file that ends
/// early (naming what is missing). Text after column 80 and lines after the last curve are
/// appended to `warnings` when it is given.
[[nodiscard]] linedyn::LineTransferTable
read_line_transfer_table(std::string_view text,
                         const std::string& file_name,
                         std::vector<Diagnostic>* warnings = nullptr);
/// Reads a line transfer function file; throws InputError when it cannot be opened, and as
/// read_line_transfer_table.
[[nodiscard]] linedyn::LineTransferTable
read_line_transfer_file(const std::filesystem::path& path,
                        std::vector<Diagnostic>* warnings = nullptr);

/// The file text, within 80 columns, with numbers written so that reading them back gives the
/// same doubles. That holds for every value a reader can produce; a tension or modulus in N that
/// no double in kN converts to (some doubles in [1000, 1024) x 2^k) is written with 17 significant
/// digits and reads back as a neighbouring double. Throws InputError at the member
/// ("LineTransferTable::tension", ...) for a table that linedyn::validate rejects, and at
/// "LineTransferTable::title" for a title the file cannot hold as it is: empty, longer than 72
/// characters, over more than one line, with blanks at either end or starting with an apostrophe
/// (it would read as a comment).
[[nodiscard]] std::string write_line_transfer_table(const linedyn::LineTransferTable& table);

} // namespace hawser::io
