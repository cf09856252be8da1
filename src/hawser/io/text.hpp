#pragma once
// Text helpers every reader shares: the blanks of the free format, trimming them, and reading a
// whole file into memory with an error that names the file.

#include <filesystem>
#include <string>
#include <string_view>

namespace hawser::io {

/// True for the blanks of the free format: space, tab and the other ASCII white space (FF-2).
[[nodiscard]] bool is_blank(char c);

/// True for the ASCII digits 0-9.
[[nodiscard]] bool is_digit(char c);
/// True for the ASCII letters A-Z and a-z.
[[nodiscard]] bool is_letter(char c);

/// `text` without the blanks (is_blank) at either end.
[[nodiscard]] std::string_view trim(std::string_view text);

/// The bytes of the file at `path`, as they are (no line-end conversion). Throws InputError
/// located at the file ("cannot open the MOSSI file", with `what` = "MOSSI file") when it cannot
/// be opened or read.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path,
                                         std::string_view what = "file");

} // namespace hawser::io
