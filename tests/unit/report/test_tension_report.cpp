// The line-tension tables and JSON: MIMOSA's columns in kN, the capped safety factor, the rows of
// a line whose method does not apply and of a failed line, and an SI-only JSON.

#include <string>

#include <gtest/gtest.h>

#include "hawser/report/tension_report.hpp"

#include "support/si_json.hpp"

namespace hawser::report {
namespace {

tension::TensionRow row(double base) {
    tension::TensionRow r;
    r.static_tension = base;
    r.lf_sdev = 0.1 * base;
    r.lf_significant = 0.2 * base;
    r.lf_extreme = 0.4 * base;
    r.wf_base = 1.2 * base;
    r.wf_sdev = 0.05 * base;
    r.wf_significant = 0.1 * base;
    r.wf_extreme = 0.2 * base;
    r.total = 1.4 * base;
    return r;
}

tension::TensionResult two_lines() {
    tension::TensionResult r;
    r.lf = r.wf = true;
    tension::LineTension a;
    a.line = 1;
    a.max = row(1.0e6);
    a.min = row(1.0e6);
    a.anchor.max = row(0.5e6);
    a.breaking_strength = 5.6e6;
    a.safety_factor = 4.0;
    a.least_segment_safety_factor = 3.5;
    a.least_segment = 2;
    a.segments.push_back({1, 5.6e6, row(0.8e6), row(0.8e6), 5.0});
    a.segments.push_back({2, 4.9e6, row(1.0e6), row(1.0e6), 3.5});
    tension::LineTension b = a;
    b.line = 2;
    b.method = tension::TensionMethod::sam;
    b.not_applicable = "a buoy on segment 2";
    b.least_segment_safety_factor = 250.0;
    tension::LineTension c;
    c.line = 3;
    c.status = SolveStatus::numerical_failure;
    c.message = "line 3: the line does not solve at the WF extreme offset";
    r.lines = {a, b, c};
    r.failed_lines = 1;
    return r;
}

TEST(TensionReport, TheLineTableHasMimosasColumnsInKilonewtons) {
    const std::string text = max_line_tension_table(two_lines());
    EXPECT_NE(text.find("MAXIMUM LINE TENSIONS. LF AND WF MOTION"), std::string::npos) << text;
    // Line 1: static 1000.0, StD LF 100.0, Max LF 400.0, WF base 1200.0, StD WF 50.0, Max WF
    // 200.0, Max Tot 1400.0 kN, safety factor 3.50 in segment 2 (I4, seven F9.1, F8.2, I5).
    EXPECT_NE(text.find("   1   1000.0    100.0    400.0   1200.0     50.0    200.0   1400.0"
                        "    3.50    2\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("** Chosen method of calculation not applicable ** (a buoy on segment 2)"),
              std::string::npos);
    EXPECT_NE(text.find("99.99"), std::string::npos) << "a safety factor of 250 prints capped";
    EXPECT_NE(text.find("no tension: line 3"), std::string::npos);
    EXPECT_NE(text.find("WF tensions calculated using quasistatic model"), std::string::npos);
    EXPECT_NE(text.find("Maxima: Expected"), std::string::npos);
}

TEST(TensionReport, TheJsonIsSiAndCarriesTheIssuesFields) {
    const nlohmann::json j = tension_json(two_lines());
    EXPECT_TRUE(test::non_si_keys(j).empty());
    ASSERT_EQ(j["lines"].size(), 3u);
    const auto& a = j["lines"][0];
    EXPECT_EQ(a["line"], 1);
    EXPECT_EQ(a["method"], "quasi-static");
    EXPECT_DOUBLE_EQ(a["static"].get<double>(), 1.0e6);
    EXPECT_DOUBLE_EQ(a["lf"]["std"].get<double>(), 1.0e5);
    EXPECT_DOUBLE_EQ(a["wf"]["max"].get<double>(), 2.0e5);
    EXPECT_DOUBLE_EQ(a["max_total"].get<double>(), 1.4e6);
    EXPECT_DOUBLE_EQ(a["least_segment_safety_factor"].get<double>(), 3.5);
    EXPECT_TRUE(a["not_applicable"].is_null());
    EXPECT_EQ(a["segments"].size(), 2u);
    EXPECT_FALSE(a["anchor"]["uplift"].get<bool>());
    EXPECT_EQ(j["lines"][1]["not_applicable"], "a buoy on segment 2");
    EXPECT_EQ(j["lines"][2]["status"], "numerical_failure");
    EXPECT_FALSE(j["lines"][2].contains("max_total"));
}

TEST(TensionReport, TheSummaryNamesTheMostLoadedLine) {
    const std::string text = tension_summary(two_lines());
    EXPECT_NE(text.find("Most loaded line: 1 (segment 2)"), std::string::npos) << text;
    EXPECT_NE(text.find("1 line(s) without tension"), std::string::npos) << text;
}

} // namespace
} // namespace hawser::report
