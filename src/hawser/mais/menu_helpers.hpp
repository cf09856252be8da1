#pragma once
// What the menu program's sources (menu_program.cpp, menu_analyses.cpp, menu_draw.cpp) share:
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
