// What the JSON writers share: the document text, the pose and force forms, bearings in rad.

#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hawser/report/json.hpp"

#include "support/si_json.hpp"

namespace hawser::report {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Json, DumpIndentsByTwoAndEndsTheLine) {
    EXPECT_EQ(dump({{"a", 1}, {"b", nlohmann::json::array({2.5})}}),
              "{\n  \"a\": 1,\n  \"b\": [\n    2.5\n  ]\n}\n");
    EXPECT_EQ(json_indent, 2);
}

TEST(Json, DumpReplacesAnInvalidUtf8ByteInsteadOfThrowing) {
    // "Bjørnafjorden" in Latin-1 (0xF8 alone is not UTF-8), as an identification text from an
    // older file would come.
    const std::string latin1 = "Bj\xF8rnafjorden";
    std::string text;
    ASSERT_NO_THROW(text = dump({{"identification", latin1}}));
    EXPECT_NE(text.find("Bj\xEF\xBF\xBDrnafjorden"), std::string::npos) << text;
}

TEST(Json, PoseAndForceComponentsInTheForceTablesOrder) {
    Vec6 v;
    v << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
    EXPECT_EQ(pose_json(v).dump(),
              R"({"heading":6.0,"pitch":5.0,"roll":4.0,"x1":1.0,"x2":2.0,"x3":3.0})");
    EXPECT_EQ(force_order_json(DofModel::planar()).dump(), R"(["surge","sway","yaw"])");
    EXPECT_EQ(force_components_json(v, DofModel::planar()).dump(), "[1.0,2.0,6.0]");
    EXPECT_EQ(force_order_json(DofModel::full()).size(), 6u);
    EXPECT_EQ(force_components_json(v, DofModel::full()).dump(), "[1.0,2.0,3.0,4.0,5.0,6.0]");
    EXPECT_TRUE(optional_json(std::nullopt).is_null());
    EXPECT_EQ(optional_json(2.0).get<double>(), 2.0);
}

TEST(Json, BearingsAreInZeroToTwoPi) {
    // fmod is exact; adding 2 pi rounds once: 1e-15 of 2 pi.
    EXPECT_EQ(bearing(0.5), 0.5);
    EXPECT_NEAR(bearing(-0.5), 2.0 * pi - 0.5, 1e-15);
    EXPECT_NEAR(bearing(7.0), 7.0 - 2.0 * pi, 1e-15);
    EXPECT_EQ(bearing(-1e-17), 0.0); // 2 pi - 1e-17 rounds to 2 pi, which is 0
    EXPECT_LT(bearing(-2.0 * pi), 2.0 * pi);
}

TEST(Json, NonSiKeysAreFound) {
    nlohmann::json j;
    j["direction"] = 1.0;
    j["a"] = nlohmann::json::array({nlohmann::json{{"azimuth_deg", 2.0}}});
    j["f_kN"] = 3;
    EXPECT_EQ(test::non_si_keys(j), (std::vector<std::string>{"/a[]/azimuth_deg", "/f_kN"}));
}

} // namespace
} // namespace hawser::report
