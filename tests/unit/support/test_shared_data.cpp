// The shared data helper of the tests: an absent file is reported with its path, never passed
// over in silence; CI is recognised from the environment.

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "support/shared_data.hpp"

namespace hawser::test {
namespace {

TEST(SharedData, AnAbsentFileIsReportedWithItsPath) {
    const auto absent = shared_data("no-such-data-set/none.out");
    const auto why = shared_data_missing(absent);
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find(absent.string()), std::string::npos) << *why;
    EXPECT_NE(why->find("../shared/data"), std::string::npos) << *why;
}

TEST(SharedData, APresentFileIsNotMissing) {
    EXPECT_FALSE(shared_data_missing(HAWSER_SOURCE_DIR "/README.md").has_value());
}

TEST(SharedData, CiIsTheEnvironmentVariable) {
    const char* before = std::getenv("CI");
    const std::string saved = before ? before : "";
    setenv("CI", "true", 1);
    EXPECT_TRUE(running_in_ci());
    setenv("CI", "false", 1);
    EXPECT_FALSE(running_in_ci());
    unsetenv("CI");
    EXPECT_FALSE(running_in_ci());
    if (before) setenv("CI", saved.c_str(), 1);
}

} // namespace
} // namespace hawser::test
