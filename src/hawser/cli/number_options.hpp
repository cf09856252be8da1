#pragma once
// The command line's options that hold several numbers, "a,b,c": a point (--point,
// --fixed-point, --reference-point) and a pose or move (--to, --by). One parser, one set of
// rules: comma-separated finite numbers (blanks around an item allowed), their count one of
// those the option takes; anything else is an InputError located at the option.

#include <cstddef>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "hawser/core/vec.hpp"

namespace hawser::cli {

/// The numbers of `text`, the value of option `option`, when their count is one of `counts`.
[[nodiscard]] std::vector<double> parse_numbers(std::string_view option,
                                                std::string_view text,
                                                std::initializer_list<std::size_t> counts);

/// A point "X,Y[,Z]" of option `option` [m]: 2 or 3 numbers, Z = 0 when left out.
[[nodiscard]] Vec3 parse_point(std::string_view option, std::string_view text);

} // namespace hawser::cli
