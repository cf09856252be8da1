#pragma once
// What the menu program's sources (menu_program.cpp, menu_analyses.cpp, menu_draw.cpp) share:
// the menu constructor, the limits of the coordinates and directions asked, the point prompts and
// the running of an analysis whose error is shown as the menu's message line.

#include <array>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hawser/core/error.hpp"
#include "hawser/mais/input_system.hpp"
#include "hawser/mais/prompts.hpp"

namespace hawser::mais {

/// m: the largest vessel coordinate (point in the vessel, vessel position) asked.
inline constexpr double menu_max_coordinate = 1.0e4;
/// deg: the largest direction or heading asked (either sign).
inline constexpr double menu_max_direction = 360.0;

/// A menu of `items` titled `title`, labelled `label` (the @HELP and macro name), in `style`;
/// `one_shot`: the menu is left after one item.
[[nodiscard]] Menu make_menu(std::string title,
                             std::string label,
                             MenuStyle style,
                             std::vector<MenuItem> items,
                             bool one_shot = false);

/// The three prompts "<lead> x (m)", "<lead> y (m)", "<lead> z (m)" of a point in the vessel's
/// axes, each with its default in `defaults` and within +-menu_max_coordinate [m].
[[nodiscard]] std::array<double, 3> ask_vessel_point(InputSystem& input,
                                                     std::string_view lead,
                                                     const std::array<double, 3>& defaults = {});

/// Runs `call` (an analysis entry point and what it sets); true when it returned. An InputError
/// (its describe()) or another error of the analysis (NotApplicable, ConvergenceError: "*** what
/// ***") is shown as the menu's message line and false returned, the session going on. A bug
/// (InternalError or another std::logic_error) is not caught.
template <class Call> bool run_analysis(InputSystem& input, Call&& call) {
    try {
        std::forward<Call>(call)();
        return true;
    } catch (const InputError& e) {
        input.application_error(e.describe());
    } catch (const std::logic_error&) {
        throw;
    } catch (const std::exception& e) {
        input.application_error(std::string("*** ") + e.what() + " ***");
    }
    return false;
}

} // namespace hawser::mais
