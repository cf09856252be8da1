// Line tensions with the dynamic WF models on the shipped example: SAM where it applies (its
// dynamic tension the same along the line, at the fairlead, every segment and the anchor), the
// quasi-static values with the reason where it does not, and an external transfer function equal
// to SAM's giving SAM's answer.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/core/error.hpp"
#include "hawser/linedyn/sam.hpp"
#include "hawser/tension/line_tension.hpp"

namespace hawser::tension {
namespace {

std::filesystem::path example(const char* file) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / "semi-400m" / file;
}

const analysis::Case& semi() {
    static const analysis::Case c = analysis::Case::load(example("case.toml"));
    return c;
}

analysis::TensionAnalysis tensions(TensionOptions options) {
    analysis::TensionRequest request;
    request.tension = std::move(options);
    return analysis::tension(semi(), request);
}

const LineTension& line(const analysis::TensionAnalysis& r, int number) {
    const auto it = std::ranges::find(r.tension.lines, number, &LineTension::line);
    EXPECT_NE(it, r.tension.lines.end()) << "line " << number;
    return *it;
}

// Sums of tensions of 1e6 N: exact to round-off.
constexpr double round_off = 1e-6; // [N]

TEST(LineTension, SamAddsOneDynamicTensionAlongTheWholeLine) {
    TensionOptions options;
    options.method = TensionMethod::sam;
    const auto r = tensions(options);
    ASSERT_TRUE(r.ok()) << r.message;
    const LineTension& t = line(r, 10);
    ASSERT_FALSE(t.not_applicable) << *t.not_applicable;
    ASSERT_TRUE(t.sam_max && t.dynamic_max && t.sam_min && t.dynamic_min);
    const double dynamic = t.dynamic_max->value;
    EXPECT_GT(dynamic, 0.0);
    EXPECT_NEAR(t.max.wf_sdev, t.sam_max->sigma_td, round_off);
    EXPECT_NEAR(t.max.total, t.max.wf_base + dynamic, round_off);
    EXPECT_NEAR(t.anchor.max.total, t.anchor.max.wf_base + dynamic, round_off);
    for (const auto& s : t.segments)
        EXPECT_NEAR(s.max.total, s.max.wf_base + dynamic, round_off) << "segment " << s.segment;
    EXPECT_NEAR(t.min.total, std::max(0.0, t.min.wf_base - t.dynamic_min->value), round_off);
    // The LF part is quasi-static whatever the WF method.
    const auto q = tensions({});
    EXPECT_DOUBLE_EQ(t.max.lf_extreme, line(q, 10).max.lf_extreme);
    EXPECT_DOUBLE_EQ(t.max.wf_base, line(q, 10).max.wf_base);
}

TEST(LineTension, ALineWithABuoyKeepsItsQuasiStaticValuesAndSaysWhy) {
    TensionOptions options;
    options.method = TensionMethod::sam;
    const auto r = tensions(options);
    const auto q = tensions({});
    const LineTension& t = line(r, 4); // a buoy on segment 3
    ASSERT_TRUE(t.not_applicable);
    EXPECT_NE(t.not_applicable->find("buoy or clump weight"), std::string::npos)
        << *t.not_applicable;
    EXPECT_FALSE(t.sam_max);
    EXPECT_DOUBLE_EQ(t.max.total, line(q, 4).max.total);
    const LineTension& table = line(r, 8); // a direct characteristic table
    ASSERT_TRUE(table.not_applicable);
    EXPECT_NE(table.not_applicable->find("table"), std::string::npos);
}

TEST(LineTension, ALineOwnMethodOverridesEveryLines) {
    TensionOptions options;
    options.method = TensionMethod::sam;
    options.line_methods[10] = TensionMethod::quasi_static;
    const auto r = tensions(options);
    EXPECT_FALSE(line(r, 10).sam_max);
    EXPECT_TRUE(line(r, 11).sam_max);
}

TEST(LineTension, AnExternalTransferFunctionEqualToSamsGivesSamsAnswer) {
    TensionOptions sam;
    sam.method = TensionMethod::sam;
    sam.wf_extremes = WfTensionExtremes::rayleigh; // the external table's extremes are Rayleigh's
    const auto with_sam = tensions(sam);
    const LineTension& s = line(with_sam, 10);
    ASSERT_TRUE(s.sam_max) << s.message;
    // SAM's |H_TD| at the table's eight frequencies across the whole WF grid, one level of
    // tension, motion and depth (so the table is entered the same way at both sides' bases).
    const auto& omega = with_sam.motion.wf_data->omega;
    linedyn::LineTransferTable table;
    table.title = "SAM of line 10";
    table.tension = {1.0e6};
    table.deviation = {1.0};
    table.depth = {400.0};
    const std::size_t n = linedyn::transfer_limits::max_frequencies;
    for (std::size_t k = 0; k < n; ++k) {
        const double w = omega.front() + (omega.back() - omega.front()) * double(k) / double(n - 1);
        table.omega.push_back(w);
        table.moduli.push_back(std::abs(linedyn::sam_tension_transfer(s.sam_max->coefficients, w)));
    }
    // sigma_ext^2 / sigma_SAM^2 = int |H_lin|^2 S / int |H|^2 S, so the relative difference of the
    // standard deviations is bounded by the largest relative error of the table's linear
    // interpolation of |H| on the grid.
    double bound = 0.0;
    for (const double w : omega) {
        const double exact = std::abs(linedyn::sam_tension_transfer(s.sam_max->coefficients, w));
        bound = std::max(bound, std::abs(table.modulus(w, 1.0e6, 1.0, 400.0) / exact - 1.0));
    }
    TensionOptions external;
    external.method = TensionMethod::external;
    external.external_tables[10] = table;
    const auto with_table = tensions(external);
    const LineTension& e = line(with_table, 10);
    ASSERT_TRUE(e.ok()) << e.message;
    ASSERT_FALSE(e.not_applicable) << *e.not_applicable;
    ASSERT_TRUE(e.external_max);
    // Eight frequencies follow SAM's smooth |H_TD| to within 10 % everywhere on the grid (the
    // largest errors lie at its ends, where the motion has little energy).
    EXPECT_LT(bound, 0.1);
    EXPECT_NEAR(e.max.wf_sdev / s.max.wf_sdev, 1.0, bound);
    EXPECT_NEAR(
        e.max.total - e.max.wf_base, (s.max.total - s.max.wf_base), bound * s.max.wf_extreme);
    // The other lines have no table: quasi-static, with the reason.
    ASSERT_TRUE(line(with_table, 11).not_applicable);
}

TEST(LineTension, TheCaseFileNamesEachLinesTransferFunctionFile) {
    const auto dir = std::filesystem::temp_directory_path() / "hawser-tension-external";
    std::filesystem::create_directories(dir);
    const auto write_case = [&](int line_number) {
        std::ofstream(dir / "case.toml")
            << "mooring = \"" << example("mooring.mim").string() << "\"\nvessel = \""
            << example("vessel.mos").string()
            << "\"\nenvironment = \"WA JO 10 14 / 3.3 / / 180 0 WI I 30 10 180 CU 1.0 180 0\"\n"
            << "[loads]\nwave_drift_damping = \"aranha\"\nship_length = 115.0\n"
            << "[tension]\nmethod = \"external\"\nexternal = { \"" << line_number << "\" = \""
            << (std::filesystem::path(HAWSER_SOURCE_DIR) /
                "tests/data/line_transfer/manual_example.tf")
                   .string()
            << "\" }\n";
    };
    write_case(10);
    const analysis::Case c = analysis::Case::load(dir / "case.toml");
    const auto r = analysis::tension(c);
    ASSERT_TRUE(r.ok()) << r.message;
    const LineTension& t = line(r, 10);
    ASSERT_TRUE(t.external_max) << t.message;
    EXPECT_GT(t.external_max->sigma_tension, 0.0);
    EXPECT_NE(t.message.find("manual_example.tf"), std::string::npos) << t.message;
    write_case(99);
    try {
        (void)analysis::Case::load(dir / "case.toml");
        FAIL() << "line 99 is not in the mooring file";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 9u) << e.describe();
        EXPECT_NE(std::string(e.what()).find("line 99"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace hawser::tension
