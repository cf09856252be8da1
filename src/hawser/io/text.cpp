#include "hawser/io/text.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

namespace hawser::io {

bool is_blank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

bool is_letter(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

std::string_view trim(std::string_view text) {
    std::size_t first = 0;
    while (first < text.size() && is_blank(text[first]))
        ++first;
    std::size_t last = text.size();
    while (last > first && is_blank(text[last - 1]))
        --last;
    return text.substr(first, last - first);
}

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path.string()}, fmt::format("cannot open the {}", what));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError({path.string()}, fmt::format("cannot read the {}", what));
    return std::move(buffer).str();
}

} // namespace hawser::io
