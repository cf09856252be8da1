// The case file's [assessment] table: the factor sets a user works to replace the codes' own, and
// every bad value is refused at its line and column.

#include <string>

#include <gtest/gtest.h>

#include "hawser/io/case_file.hpp"

namespace hawser::io {
namespace {

TEST(CaseFileAssessment, DefaultsAreTheCodesOwnFactors) {
    const auto c = read_case_text("mooring = \"m.mim\"\n", "case.toml");
    const auto& a = c.assessment;
    EXPECT_EQ(a.code, assess::DesignCode::dnv_os_e301);
    EXPECT_EQ(a.consequence_class, 1);
    EXPECT_DOUBLE_EQ(a.dnv_class_2.uls.dynamic, assess::dnv_os_e301::uls_class_2.dynamic);
    EXPECT_DOUBLE_EQ(a.api_quasi_static.transient, assess::api_rp_2sk::transient_quasi_static);
    EXPECT_FALSE(a.allowed_offset_intact);
    EXPECT_FALSE(a.uplift_allowed_for(1));
}

TEST(CaseFileAssessment, ReadsEveryKey) {
    const auto c = read_case_text(R"(mooring = "m.mim"
[assessment]
code = "api-rp-2sk"
consequence_class = 2
dnv_capacity_factor = 0.9
dnv_class_1 = { uls = [1.2, 1.6] }
dnv_class_2 = { als = [1.0, 1.3] }
api_dynamic = { intact = 1.8 }
api_quasi_static = { damaged = 1.5, transient = 1.2 }
uplift_allowed_lines = [3, 7]
slack_allowed = true
allowed_offset_m = { intact = 30, transient = 55.5 }
)",
                                  "case.toml");
    const auto& a = c.assessment;
    EXPECT_EQ(a.code, assess::DesignCode::api_rp_2sk);
    EXPECT_EQ(a.consequence_class, 2);
    EXPECT_DOUBLE_EQ(a.dnv_capacity_factor, 0.9);
    EXPECT_DOUBLE_EQ(a.dnv_class_1.uls.mean, 1.2);
    EXPECT_DOUBLE_EQ(a.dnv_class_1.uls.dynamic, 1.6);
    EXPECT_DOUBLE_EQ(a.dnv_class_1.als.dynamic, assess::dnv_os_e301::als_class_1.dynamic);
    EXPECT_DOUBLE_EQ(a.dnv_class_2.als.dynamic, 1.3);
    EXPECT_DOUBLE_EQ(a.api_dynamic.intact, 1.8);
    EXPECT_DOUBLE_EQ(a.api_dynamic.damaged, assess::api_rp_2sk::damaged_dynamic);
    EXPECT_DOUBLE_EQ(a.api_quasi_static.damaged, 1.5);
    EXPECT_DOUBLE_EQ(a.api_quasi_static.transient, 1.2);
    EXPECT_TRUE(a.uplift_allowed_for(3));
    EXPECT_TRUE(a.uplift_allowed_for(7));
    EXPECT_FALSE(a.uplift_allowed_for(4));
    EXPECT_TRUE(a.slack_allowed);
    ASSERT_TRUE(a.allowed_offset_intact);
    EXPECT_DOUBLE_EQ(*a.allowed_offset_intact, 30.0);
    EXPECT_FALSE(a.allowed_offset_damaged);
    ASSERT_TRUE(a.allowed_offset_transient);
    EXPECT_DOUBLE_EQ(*a.allowed_offset_transient, 55.5);
}

struct BadAssessment {
    const char* name;
    const char* table; ///< the lines after [assessment]
    std::size_t line;
    std::size_t column;
    const char* message;
};

class CaseFileBadAssessment : public ::testing::TestWithParam<BadAssessment> {};

TEST_P(CaseFileBadAssessment, IsRefusedAtItsLineAndColumn) {
    const auto& bad = GetParam();
    const std::string text = std::string("mooring = \"m.mim\"\n[assessment]\n") + bad.table;
    try {
        (void)read_case_text(text, "case.toml");
        FAIL() << "no error for " << bad.name;
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "case.toml");
        EXPECT_EQ(e.where().line, bad.line) << e.describe();
        EXPECT_EQ(e.where().column, bad.column) << e.describe();
        EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos) << e.describe();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Values,
    CaseFileBadAssessment,
    ::testing::Values(
        BadAssessment{"code", "code = \"dnv\"\n", 3, 8, "dnv-os-e301"},
        BadAssessment{"class", "consequence_class = 3\n", 3, 21, "consequence_class"},
        BadAssessment{"unknown", "codes = \"api-rp-2sk\"\n", 3, 9, "unknown key 'codes'"},
        BadAssessment{"factor below 1", "dnv_class_1 = { uls = [0.9, 1.5] }\n", 3, 24, "[1, 10]"},
        BadAssessment{"one factor", "dnv_class_2 = { als = [1.0] }\n", 3, 23, "gamma_mean"},
        BadAssessment{"unknown set", "dnv_class_1 = { sls = [1.0, 1.0] }\n", 3, 23, "'sls'"},
        BadAssessment{"api text", "api_dynamic = { intact = \"1.67\" }\n", 3, 26, "intact"},
        BadAssessment{"capacity", "dnv_capacity_factor = 1.2\n", 3, 23, "dnv_capacity_factor"},
        BadAssessment{"uplift", "uplift_allowed_lines = [3, 0]\n", 3, 28, "line numbers"},
        BadAssessment{"slack", "slack_allowed = 1\n", 3, 17, "true or false"},
        BadAssessment{"offset", "allowed_offset_m = { damaged = -5 }\n", 3, 32, "positive"},
        BadAssessment{"table", "allowed_offset_m = 30\n", 3, 20, "expects a table"}),
    [](const auto& param_info) {
        std::string name = param_info.param.name;
        for (auto& ch : name)
            if (ch == ' ') ch = '_';
        return name;
    });

} // namespace
} // namespace hawser::io
