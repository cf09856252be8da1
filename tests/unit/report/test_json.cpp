// What the JSON writers share: the document text, the pose and force forms.

#include <gtest/gtest.h>

#include "hawser/report/json.hpp"

namespace hawser::report {
namespace {

TEST(Json, DumpIndentsByTwoAndEndsTheLine) {
    EXPECT_EQ(dump({{"a", 1}, {"b", nlohmann::json::array({2.5})}}),
              "{\n  \"a\": 1,\n  \"b\": [\n    2.5\n  ]\n}\n");
    EXPECT_EQ(json_indent, 2);
}

TEST(Json, PoseAndForceComponentsInTheForceTablesOrder) {
    Vec6 v;
    v << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
    EXPECT_EQ(pose_json(v).dump(),
              R"({"heading":6.0,"pitch":5.0,"roll":4.0,"x1":1.0,"x2":2.0,"x3":3.0})");
    EXPECT_EQ(force_order_json(false).dump(), R"(["surge","sway","yaw"])");
    EXPECT_EQ(force_components_json(v, false).dump(), "[1.0,2.0,6.0]");
    EXPECT_EQ(force_order_json(true).size(), 6u);
    EXPECT_EQ(force_components_json(v, true).dump(), "[1.0,2.0,3.0,4.0,5.0,6.0]");
    EXPECT_TRUE(optional_json(std::nullopt).is_null());
    EXPECT_EQ(optional_json(2.0).get<double>(), 2.0);
}

} // namespace
} // namespace hawser::report
