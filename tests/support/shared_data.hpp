#pragma once
// The shared data folder (../shared/data beside the repository, HAWSER_SHARED_DATA_DIR): public
// data sets too large to copy into tests/data. A test that needs one starts with
// HAWSER_REQUIRE_SHARED_DATA(path). Where the file is absent, the test is skipped with a loud
// message on a developer's machine, and fails in CI (the environment variable CI is "true"),
// where the folder is always beside the checkout: a CI run never passes by skipping it.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

namespace hawser::test {

/// The shared data folder this build was configured with.
inline std::filesystem::path shared_data_dir() {
    return HAWSER_SHARED_DATA_DIR;
}

/// A file of the shared data folder: `relative` is e.g. "mss-fpso-wamit/fpso.out".
inline std::filesystem::path shared_data(std::string_view relative) {
    return shared_data_dir() / std::filesystem::path(relative);
}

/// True when the tests run in CI: the environment variable CI is "true" (or "1").
inline bool running_in_ci() {
    const char* ci = std::getenv("CI");
    return ci != nullptr && (std::string_view(ci) == "true" || std::string_view(ci) == "1");
}

/// Why `path` cannot be used (absent), or nothing when it exists.
inline std::optional<std::string> shared_data_missing(const std::filesystem::path& path) {
    if (std::filesystem::exists(path)) return std::nullopt;
    return "shared data file " + path.string() +
           " is absent: the shared data folder must be ../shared/data beside the repository";
}

/// A banner on stderr for a test skipped for want of shared data, so that a local run shows it.
inline void announce_skip(const std::string& why) {
    std::fprintf(stderr,
                 "\n"
                 "**********************************************************************\n"
                 "*** SKIPPED: %s\n"
                 "**********************************************************************\n",
                 why.c_str());
}

} // namespace hawser::test

/// First statement of a test that needs `path` (a file of the shared data folder): skips the
/// test loudly when the file is absent, or fails it in CI.
#define HAWSER_REQUIRE_SHARED_DATA(path)                                                           \
    do {                                                                                           \
        if (const auto hawser_missing_ = ::hawser::test::shared_data_missing(path)) {              \
            if (::hawser::test::running_in_ci())                                                   \
                FAIL() << *hawser_missing_ << " (CI=true: a missing data set is a failure)";       \
            ::hawser::test::announce_skip(*hawser_missing_);                                       \
            GTEST_SKIP() << *hawser_missing_;                                                      \
        }                                                                                          \
    } while (false)
