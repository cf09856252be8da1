#pragma once
// Checks that a call fails with an InputError located at a given field (a parameter such as
// "Jonswap::Hs", or a field of a file format such as "TENSION"), and optionally that its message
// holds some text. Bare standard exceptions count as failures: none may cross the library
// boundary (architecture.md, "Errors").

#include <exception>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"

namespace hawser::test {

template <typename Call>
::testing::AssertionResult
throws_input_error(Call&& call, std::string_view field, std::string_view text = {}) {
    try {
        call();
    } catch (const InputError& e) {
        if (e.where().field != field) {
            return ::testing::AssertionFailure()
                   << "InputError at field '" << e.where().field << "', expected '" << field
                   << "': " << e.describe();
        }
        if (!text.empty() && std::string_view(e.what()).find(text) == std::string_view::npos) {
            return ::testing::AssertionFailure()
                   << "InputError message lacks \"" << text << "\": " << e.describe();
        }
        return ::testing::AssertionSuccess() << e.describe();
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "not an InputError: " << e.what();
    }
    return ::testing::AssertionFailure()
           << "no exception (expected an InputError at '" << field << "')";
}

} // namespace hawser::test
