// The parser of the command line's number-list options (--point, --fixed-point,
// --reference-point, --to, --by): the same rules for every option, and errors located at it.

#include <string>

#include <gtest/gtest.h>

#include "hawser/cli/number_options.hpp"
#include "hawser/core/error.hpp"

namespace hawser::cli {
namespace {

/// The InputError of parse_point(option, text); fails the test when there is none.
InputError point_error(const char* option, const char* text) {
    try {
        (void)parse_point(option, text);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << option << " '" << text << "' was accepted";
    return InputError({}, "");
}

TEST(PointOption, TwoOrThreeNumbersWithZDefaultingToZero) {
    // Decimal text to the nearest double: exact comparisons.
    EXPECT_EQ(parse_point("--point", "1,2,3"), Vec3(1.0, 2.0, 3.0));
    EXPECT_EQ(parse_point("--point", "50,-10"), Vec3(50.0, -10.0, 0.0));
    EXPECT_EQ(parse_point("--fixed-point", "-1.5e2, +0.25 ,7"), Vec3(-150.0, 0.25, 7.0));
    EXPECT_EQ(parse_point("--reference-point", "0,0,0"), Vec3::Zero());
}

TEST(PointOption, AnythingElseIsAnInputErrorNamingTheOption) {
    for (const char* option : {"--point", "--fixed-point", "--reference-point"}) {
        for (const char* text : {"1",
                                 "1,2,3,4",
                                 "",
                                 "1,,2",
                                 "1,2,",
                                 "a,b,c",
                                 "1,2,3x",
                                 "1;2;3",
                                 "nan,0,0",
                                 "1,inf",
                                 "1e999,0"}) {
            const InputError e = point_error(option, text);
            EXPECT_EQ(e.where().file, option) << text;
            EXPECT_NE(std::string(e.what()).find("expects 2 or 3 comma-separated numbers"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_NE(std::string(point_error("--point", "1").what()).find("1 number given"),
              std::string::npos);
    EXPECT_NE(std::string(point_error("--point", "1,x").what()).find("item 2 'x' is not a number"),
              std::string::npos);
    EXPECT_EQ(point_error("--fixed-point", "1,2,3,4").describe(),
              "--fixed-point: error: '1,2,3,4': 4 numbers given; expects 2 or 3 comma-separated "
              "numbers");
}

TEST(NumbersOption, CountsAreTheOptionsOwn) {
    EXPECT_EQ(parse_numbers("--by", "10,0,0", {3, 6}), (std::vector<double>{10.0, 0.0, 0.0}));
    EXPECT_EQ(parse_numbers("--to", "1,2,3,4,5,6", {3, 6}).size(), 6U);
    try {
        (void)parse_numbers("--to", "1,2", {3, 6});
        ADD_FAILURE() << "two numbers accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.describe(),
                  "--to: error: '1,2': 2 numbers given; expects 3 or 6 comma-separated numbers");
    }
}

} // namespace
} // namespace hawser::cli
