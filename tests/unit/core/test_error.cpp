// Unit tests of hawser/core/error: locations, invalid_value, located and HAWSER_ASSERT.

#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"

namespace hawser {
namespace {

TEST(SourceLocation, NamesWhatIsKnown) {
    EXPECT_EQ(SourceLocation().to_string(), "<input>");
    EXPECT_EQ(SourceLocation("a.mim", 3, 7).to_string(), "a.mim:3:7");
    EXPECT_EQ(SourceLocation("a.mim", 3).to_string(), "a.mim:3");
    EXPECT_EQ(SourceLocation({}, 0, 0, "Jonswap::Hs").to_string(), "field 'Jonswap::Hs'");
}

TEST(InvalidValue, IsAnInputErrorAtTheParameter) {
    const InputError e = invalid_value("Jonswap::Hs", "must not be negative, found -1 m");
    EXPECT_EQ(e.where().field, "Jonswap::Hs");
    EXPECT_TRUE(e.where().file.empty());
    EXPECT_EQ(e.describe(), "field 'Jonswap::Hs': error: must not be negative, found -1 m");
}

TEST(Located, AddsTheFileAndKeepsTheField) {
    const InputError inner = invalid_value("Jonswap::Hs", "JONSWAP: Hs must not be negative");
    const InputError outer = located(inner, {"case.toml", 4, 15}, "environment");
    EXPECT_EQ(outer.where().file, "case.toml");
    EXPECT_EQ(outer.where().line, 4u);
    EXPECT_EQ(outer.where().column, 15u);
    EXPECT_EQ(outer.where().field, "Jonswap::Hs");
    EXPECT_EQ(std::string(outer.what()), "environment: JONSWAP: Hs must not be negative");
    // Without a field of its own the error takes the reader's.
    const InputError bare = located(InputError({}, "bad"), {"f.dat", 2, 0, "OMEGA"});
    EXPECT_EQ(bare.where().field, "OMEGA");
    EXPECT_EQ(std::string(bare.what()), "bad");
}

TEST(Located, KeepsALocationInAFile) {
    const InputError inner({"spectrum.dat", 12, 3, "S"}, "density is negative");
    const InputError outer = located(inner, {"case.toml", 4, 15}, "environment");
    EXPECT_EQ(outer.where().file, "spectrum.dat");
    EXPECT_EQ(outer.where().line, 12u);
    EXPECT_EQ(outer.where().field, "S");
    EXPECT_EQ(std::string(outer.what()), "environment: density is negative");
}

TEST(HawserAssert, ThrowsAnInternalErrorNamingTheCondition) {
    const int n = 0;
    EXPECT_NO_THROW(HAWSER_ASSERT(n == 0, "n is zero"));
    try {
        HAWSER_ASSERT(n > 0, "n must be positive");
        FAIL() << "no exception";
    } catch (const InternalError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("n must be positive"), std::string::npos) << what;
        EXPECT_NE(what.find("n > 0"), std::string::npos) << what;
        EXPECT_NE(what.find("test_error.cpp"), std::string::npos) << what;
    }
}

TEST(RequirePositive, RefusesZeroNegativeAndNonFiniteValuesAtTheirField) {
    EXPECT_NO_THROW(require_positive(1e-300, "x"));
    for (const double bad : {0.0,
                             -1.0,
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
        try {
            require_positive(bad, "Options::x");
            FAIL() << bad << " accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().field, "Options::x");
            EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
        }
    }
}

TEST(RequireNonNegative, AcceptsZeroAndRefusesNegativeAndNonFiniteValues) {
    EXPECT_NO_THROW(require_non_negative(0.0, "x"));
    for (const double bad : {-1e-300,
                             std::numeric_limits<double>::quiet_NaN(),
                             -std::numeric_limits<double>::infinity()})
        EXPECT_THROW(require_non_negative(bad, "x"), InputError) << bad;
}

} // namespace
} // namespace hawser
