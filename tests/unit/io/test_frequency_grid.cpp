// Frequency grids of the command line: ranges, lists and their errors.

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"
#include "hawser/io/frequency_grid.hpp"

namespace hawser::io {
namespace {

TEST(FrequencyGrid, RangeIncludesItsEndDespiteRounding) {
    // 0.1 + 20 * 0.1 is not exactly 2.1 in binary: the end is kept within a millionth of a step.
    const auto g = parse_grid("--omega", "0.1:2.1:0.1", grid_limits::spectrum);
    ASSERT_EQ(g.size(), 21u);
    EXPECT_DOUBLE_EQ(g.front(), 0.1);
    EXPECT_NEAR(g.back(), 2.1, 1e-12);
}

TEST(FrequencyGrid, RangeStopsBelowAnEndOffTheGrid) {
    const auto g = parse_grid("--omega", "0:1:0.3", grid_limits::spectrum);
    ASSERT_EQ(g.size(), 4u);
    EXPECT_NEAR(g.back(), 0.9, 1e-15);
}

TEST(FrequencyGrid, ListIsTakenAsGiven) {
    const auto g = parse_grid("--freq", "0.01,0.05,1e-1", grid_limits::spectrum);
    EXPECT_EQ(g, (std::vector<double>{0.01, 0.05, 0.1}));
}

class FrequencyGridError : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(FrequencyGridError, NamesTheOptionAndTheProblem) {
    const auto& [text, expected] = GetParam();
    try {
        (void)parse_grid("--omega", text, grid_limits::spectrum);
        FAIL() << text << " must be refused";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("--omega"), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases,
    FrequencyGridError,
    ::testing::Values(std::pair<std::string, std::string>{"0:1", "A:B:STEP"},
                      std::pair<std::string, std::string>{"0:1:0", "STEP must be positive"},
                      std::pair<std::string, std::string>{"1:0:0.1", "B must not be below A"},
                      std::pair<std::string, std::string>{"0.1,x", "'x' is not a number"},
                      std::pair<std::string, std::string>{"", "is not a number"},
                      std::pair<std::string, std::string>{"0.2,0.1", "increase strictly"},
                      std::pair<std::string, std::string>{"-1,1", "negative"},
                      std::pair<std::string, std::string>{"0:1e9:1e-3", "grid_limits::spectrum"},
                      std::pair<std::string, std::string>{"nan", "not a number"}));

TEST(FrequencyGrid, EachUseHasItsLimit) {
    // Up to the limit a grid is made; one point more is refused, naming the option and the
    // limit, for a range (counted before any point is made) and for a list.
    EXPECT_EQ(parse_signed_grid("--offsets", "0:9999:1", grid_limits::restoring).size(), 10'000u);
    for (const std::string text : {"0:10000:1", "-1e300:1e300:1e-300"}) {
        try {
            (void)parse_signed_grid("--offsets", text, grid_limits::restoring);
            ADD_FAILURE() << text << " must be refused";
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("--offsets"), std::string::npos) << message;
            EXPECT_NE(message.find("grid_limits::restoring"), std::string::npos) << message;
        }
    }
    const GridLimit three{3, "three"};
    EXPECT_EQ(parse_signed_grid("--yaw", "-1,0,1", three).size(), 3u);
    EXPECT_THROW((void)parse_signed_grid("--yaw", "-1,0,1,2", three), InputError);
    EXPECT_EQ(parse_grid("--omega", "0:2e-5:1e-5", three).size(), 3u);
    EXPECT_THROW((void)parse_grid("--omega", "0:3e-5:1e-5", three), InputError);
    EXPECT_THROW((void)parse_grid("--omega", "0:1:1e-5", grid_limits::spectrum), InputError);
}

} // namespace
} // namespace hawser::io
