// The TOML case file: keys, defaults, relative paths and errors with their locations.

#include <numbers>

#include <gtest/gtest.h>

#include "hawser/io/case_file.hpp"

#include "support/close.hpp"

namespace hawser::io {
namespace {

TEST(CaseFile, ReadsEveryKeyAndResolvesPathsAgainstItsFolder) {
    const auto c = read_case_text(R"(mooring = "mooring.mim"
vessel = "data/vessel.mos"
dof = 6
environment = "WA JO 10 14 / 3.3 / / 180 0"
[constants]
gravity = 9.80665
water_density = 1026
)",
                                  "cases/semi/case.toml");
    EXPECT_EQ(c.mooring, std::filesystem::path("cases/semi/mooring.mim"));
    ASSERT_TRUE(c.vessel);
    EXPECT_EQ(*c.vessel, std::filesystem::path("cases/semi/data/vessel.mos"));
    EXPECT_EQ(c.dof, 6);
    ASSERT_TRUE(c.environment);
    EXPECT_EQ(*c.environment, "WA JO 10 14 / 3.3 / / 180 0");
    EXPECT_DOUBLE_EQ(c.constants.gravity, 9.80665);
    EXPECT_DOUBLE_EQ(c.constants.water_density, 1026.0); // an integer is accepted as a real
    EXPECT_EQ(c.environment_at.line, 4u);
}

TEST(CaseFile, TensionTableSetsEveryLineAndSomeLinesOwnMethod) {
    const auto c = read_case_text(R"(mooring = "m.mim"
[tension]
method = "sam"
lines = { "3" = "quasi-static", "12" = "external" }
)",
                                  "case.toml");
    EXPECT_EQ(c.tension_options.method, tension::TensionMethod::sam);
    ASSERT_EQ(c.tension_options.line_methods.size(), 2u);
    EXPECT_EQ(c.tension_options.line_methods.at(3), tension::TensionMethod::quasi_static);
    EXPECT_EQ(c.tension_options.line_methods.at(12), tension::TensionMethod::external);
}

TEST(CaseFile, DefaultsWhenOnlyTheMooringIsGiven) {
    const auto c = read_case_text("mooring = \"/abs/m.mim\"\n", "case.toml");
    EXPECT_EQ(c.mooring, std::filesystem::path("/abs/m.mim"));
    EXPECT_FALSE(c.vessel);
    EXPECT_FALSE(c.environment);
    EXPECT_EQ(c.dof, 3);
    EXPECT_DOUBLE_EQ(c.constants.gravity, 9.81);
    EXPECT_DOUBLE_EQ(c.constants.water_density, 1025.0);
}

struct BadCase {
    const char* name;
    const char* text;
    std::size_t line;
    const char* says;
};

class CaseFileError : public ::testing::TestWithParam<BadCase> {};

TEST_P(CaseFileError, NamesLineAndProblem) {
    const auto& c = GetParam();
    try {
        (void)read_case_text(c.text, "case.toml");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "case.toml");
        EXPECT_EQ(e.where().line, c.line) << e.describe();
        EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    CaseFile,
    CaseFileError,
    ::testing::Values(
        BadCase{"missing_mooring", "dof = 3\n", 0, "'mooring'"},
        BadCase{"mooring_not_string", "mooring = 3\n", 1, "expects a string"},
        BadCase{"bad_dof", "mooring = \"m\"\ndof = 4\n", 2, "3 or 6"},
        BadCase{"dof_real", "mooring = \"m\"\ndof = 3.0\n", 2, "3 or 6"},
        BadCase{"unknown_key", "mooring = \"m\"\nvesel = \"v\"\n", 2, "vesel"},
        BadCase{"syntax", "mooring = \"m\n", 1, ""},
        BadCase{"loads_not_table", "mooring = \"m\"\nloads = 3\n", 2, "[loads]"},
        BadCase{"unknown_load_key", "mooring = \"m\"\n[loads]\nship = 3\n", 3, "ship"},
        BadCase{"bad_word",
                "mooring = \"m\"\n[loads]\nwave_drift_damping = \"yes\"\n",
                3,
                "\"none\", \"file\", \"aranha\""},
        BadCase{"aranha_without_length",
                "mooring = \"m\"\n[loads]\nwave_drift_damping = \"aranha\"\n",
                3,
                "ship_length"},
        BadCase{"short_vector", "mooring = \"m\"\n[fixed_force]\nforce_kN = [1, 2]\n", 3, "three"},
        BadCase{"text_in_vector",
                "mooring = \"m\"\n[fixed_force]\npoint_m = [1, \"a\", 2]\n",
                3,
                "item 2"},
        BadCase{
            "negative_gravity", "mooring = \"m\"\n[constants]\ngravity = -9.81\n", 3, "positive"},
        BadCase{"unknown_constant", "mooring = \"m\"\n[constants]\nrho = 1025\n", 3, "rho"},
        BadCase{"unknown_tension_method",
                "mooring = \"m\"\n[tension]\nmethod = \"finite\"\n",
                3,
                "\"quasi-static\", \"sam\", \"external\", \"fem\""},
        BadCase{"tension_line_not_number",
                "mooring = \"m\"\n[tension]\nlines = { \"first\" = \"sam\" }\n",
                3,
                "'first' is not a line number"},
        BadCase{"tension_lines_not_table",
                "mooring = \"m\"\n[tension]\nlines = \"sam\"\n",
                3,
                "table of line number = method"},
        BadCase{"unknown_tension_key",
                "mooring = \"m\"\n[tension]\nmethods = \"sam\"\n",
                3,
                "unknown key 'methods' in [tension]"},
        BadCase{"statistics_not_table",
                "mooring = \"m\"\nstatistics = 3\n",
                2,
                "key 'statistics' expects a table"},
        BadCase{"unknown_statistics_key",
                "mooring = \"m\"\n[statistics]\nduration = 3\n",
                3,
                "unknown key 'duration' in [statistics]; expected one of 'duration_h'"},
        BadCase{"short_duration",
                "mooring = \"m\"\n[statistics]\nduration_h = 0.001\n",
                3,
                "key 'duration_h' expects a duration in hours in [0.01, 100]"},
        BadCase{
            "long_duration", "mooring = \"m\"\n[statistics]\nduration_h = 101\n", 3, "[0.01, 100]"},
        BadCase{"duration_text",
                "mooring = \"m\"\n[statistics]\nduration_h = \"3\"\n",
                3,
                "duration_h"},
        BadCase{"bad_extreme",
                "mooring = \"m\"\n[statistics]\nextreme = \"mean\"\n",
                3,
                "key 'extreme' expects one of \"expected\", \"most_probable\", \"quantile\""},
        BadCase{"quantile_one",
                "mooring = \"m\"\n[statistics]\nquantile = 1\n",
                3,
                "key 'quantile' expects a quantile in (0, 1)"},
        BadCase{"quantile_zero", "mooring = \"m\"\n[statistics]\nquantile = 0.0\n", 3, "(0, 1)"},
        BadCase{"bad_lf_extremes",
                "mooring = \"m\"\n[statistics]\nlf_extremes = \"N\"\n",
                3,
                "key 'lf_extremes' expects one of \"non_gaussian\", \"rayleigh\""},
        BadCase{"motion_not_table", "mooring = \"m\"\nmotion = [1]\n", 2, "[motion]"},
        BadCase{"unknown_motion_key",
                "mooring = \"m\"\n[motion]\npoint = [0, 0, 0]\n",
                3,
                "unknown key 'point' in [motion]"},
        BadCase{"one_gauss_hermite_point",
                "mooring = \"m\"\n[motion]\ngauss_hermite_points = 1\n",
                3,
                "key 'gauss_hermite_points' expects an integer from 2 to 20"},
        BadCase{"many_gauss_hermite_points",
                "mooring = \"m\"\n[motion]\ngauss_hermite_points = 21\n",
                3,
                "from 2 to 20"},
        BadCase{"real_gauss_hermite_points",
                "mooring = \"m\"\n[motion]\ngauss_hermite_points = 3.0\n",
                3,
                "an integer"},
        BadCase{"one_wf_frequency",
                "mooring = \"m\"\n[motion]\nwf_frequencies = 1\n",
                3,
                "key 'wf_frequencies' expects an integer from 2 to 10000"},
        BadCase{"too_many_wf_frequencies",
                "mooring = \"m\"\n[motion]\nwf_frequencies = 10001\n",
                3,
                "from 2 to 10000 (the limit wf_defaults::frequencies_limit)"},
        BadCase{"no_lf_iterations",
                "mooring = \"m\"\n[motion]\nlf_max_iterations = 0\n",
                3,
                "key 'lf_max_iterations' expects an integer from 1 to 1000"},
        BadCase{"too_many_lf_iterations",
                "mooring = \"m\"\n[motion]\nlf_max_iterations = 4000000000\n",
                3,
                "from 1 to 1000 (the limit lf_analysis_defaults::max_iterations_limit)"},
        BadCase{"lf_tolerance_one",
                "mooring = \"m\"\n[motion]\nlf_tolerance = 1.5\n",
                3,
                "key 'lf_tolerance' expects a relative change in (0, 1)"},
        BadCase{"negative_lf_omega_max",
                "mooring = \"m\"\n[motion]\nlf_omega_max = -0.6\n",
                3,
                "key 'lf_omega_max' expects a positive number"},
        BadCase{"short_point",
                "mooring = \"m\"\n[motion]\npoint_m = [1, 2]\n",
                3,
                "key 'point_m' expects three numbers"},
        BadCase{"direction_without_point",
                "mooring = \"m\"\n[motion]\ndirection_deg = 90\n",
                3,
                "key 'direction_deg' needs the key 'point_m'"},
        BadCase{"direction_text",
                "mooring = \"m\"\n[motion]\npoint_m = [0, 0, 0]\ndirection_deg = \"E\"\n",
                4,
                "key 'direction_deg' expects a number"}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

TEST(CaseFile, LoadsAndFixedForceTablesSetTheForceOptionsInSi) {
    const auto c = read_case_text(R"(mooring = "m.mim"
dof = 6
[constants]
gravity = 9.80665
[loads]
wave_drift_damping = "aranha"
ship_length = 115
wind_coefficient_height = 12.5
damping_model = "original"
[fixed_force]
force_kN = [100, -20, 0]
moment_kNm = [0, 0, 500.5]
point_m = [10, 0, -5]
)",
                                  "case.toml");
    const auto& o = c.force_options;
    EXPECT_TRUE(o.dof.six());
    EXPECT_DOUBLE_EQ(o.gravity, 9.80665);
    EXPECT_TRUE(o.interaction.drift_damping);
    EXPECT_EQ(o.drift_damping_source, loads::DriftDampingSource::aranha);
    EXPECT_DOUBLE_EQ(o.ship_length, 115.0);
    EXPECT_DOUBLE_EQ(o.wind.coefficient_height, 12.5);
    EXPECT_EQ(o.damping_model, loads::DampingModel::original);
    ASSERT_TRUE(o.fixed);
    EXPECT_EQ(o.fixed->force, Vec3(100e3, -20e3, 0.0));
    EXPECT_EQ(o.fixed->moment, Vec3(0.0, 0.0, 500.5e3));
    EXPECT_EQ(o.fixed->point_of_attack, Vec3(10.0, 0.0, -5.0));
}

TEST(CaseFile, WithoutLoadsTheDefaultsAreMimosas) {
    const auto c = read_case_text("mooring = \"m.mim\"\n", "case.toml");
    EXPECT_FALSE(c.force_options.dof.six());
    EXPECT_FALSE(c.force_options.interaction.drift_damping);
    EXPECT_EQ(c.force_options.damping_model, loads::DampingModel::extended);
    EXPECT_FALSE(c.force_options.fixed);
}

TEST(CaseFile, StatisticsAndMotionTablesSetTheMotionOptionsInSi) {
    const auto c = read_case_text(R"(mooring = "m.mim"
[statistics]
duration_h = 0.5
extreme = "quantile"
quantile = 0.95
lf_extremes = "rayleigh"
[motion]
gauss_hermite_points = 5
wf_frequencies = 400
lf_max_iterations = 80
lf_tolerance = 1e-5
lf_omega_max = 0.8
point_m = [50, -10, -25.5]
direction_deg = 90
)",
                                  "case.toml");
    const auto& o = c.motion_options;
    EXPECT_DOUBLE_EQ(o.statistics.duration, 1800.0); // 0.5 h in s
    EXPECT_EQ(o.statistics.statistic, response::ExtremeStatistic::quantile);
    EXPECT_DOUBLE_EQ(o.statistics.quantile, 0.95);
    EXPECT_EQ(o.lf_extremes, response::LfExtremeChoice::rayleigh);
    EXPECT_EQ(o.lf_analysis.linearisation.quadrature.points, 5);
    EXPECT_EQ(o.wf_grid.frequencies, 400);
    EXPECT_EQ(o.lf_analysis.max_iterations, 80);
    EXPECT_DOUBLE_EQ(o.lf_analysis.tolerance, 1e-5);
    EXPECT_DOUBLE_EQ(o.lf_analysis.grid.omega_max, 0.8);
    ASSERT_TRUE(o.point);
    EXPECT_EQ(*o.point, Vec3(50.0, -10.0, -25.5));
    ASSERT_TRUE(o.direction);
    // pi / 2 from 90 deg: one rounding of the degree factor.
    EXPECT_TRUE(test::is_close(*o.direction, std::numbers::pi / 2.0, 1e-15, 0.0));
}

TEST(CaseFile, MostProbableAndNonGaussianAreRead) {
    const auto c = read_case_text("mooring = \"m.mim\"\n[statistics]\nextreme = "
                                  "\"most_probable\"\nlf_extremes = \"non_gaussian\"\n"
                                  "duration_h = 100\n",
                                  "case.toml");
    EXPECT_EQ(c.motion_options.statistics.statistic, response::ExtremeStatistic::most_probable);
    EXPECT_EQ(c.motion_options.lf_extremes, response::LfExtremeChoice::non_gaussian);
    EXPECT_DOUBLE_EQ(c.motion_options.statistics.duration, 360000.0); // the largest, 100 h
}

TEST(CaseFile, WithoutStatisticsAndMotionTheDefaultsAreMimosas) {
    const auto c = read_case_text("mooring = \"m.mim\"\n", "case.toml");
    const auto& o = c.motion_options;
    EXPECT_DOUBLE_EQ(o.statistics.duration, 10800.0); // 3 hours
    EXPECT_EQ(o.statistics.statistic, response::ExtremeStatistic::expected);
    EXPECT_DOUBLE_EQ(o.statistics.quantile, 0.9);
    EXPECT_EQ(o.lf_extremes, response::LfExtremeChoice::non_gaussian);
    EXPECT_EQ(o.lf_analysis.linearisation.quadrature.points, 2);
    EXPECT_EQ(o.wf_grid.frequencies, 200);
    EXPECT_EQ(o.lf_analysis.max_iterations, 50);
    EXPECT_DOUBLE_EQ(o.lf_analysis.tolerance, 1e-3);
    EXPECT_DOUBLE_EQ(o.lf_analysis.grid.omega_max, 0.6);
    EXPECT_FALSE(o.point);
    EXPECT_FALSE(o.direction);
    EXPECT_TRUE(o.wf);
    EXPECT_TRUE(o.lf);
}

TEST(CaseFile, MotionErrorsGiveTheColumnOfTheValue) {
    try {
        (void)read_case_text("mooring = \"m\"\n[motion]\nwf_frequencies = 1\n", "case.toml");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 3u);
        EXPECT_EQ(e.where().column, 18u) << e.describe(); // the 1 after "wf_frequencies = "
    }
}

TEST(CaseEnvironment, AppliesTheLineToACalmSea) {
    const auto c = read_case_text(
        "mooring = \"m.mim\"\nenvironment = \"WA JO 10 14 / 3.3 / / 180 0 CU 1.0 90 0\"\n",
        "case.toml");
    const env::SeaState s = read_case_environment(c);
    ASSERT_TRUE(s.waves);
    EXPECT_FALSE(s.swell);
    EXPECT_FALSE(s.wind); // WI not given: the calm sea's (no wind)
    EXPECT_DOUBLE_EQ(s.current.speed, 1.0);
    const auto* jonswap = std::get_if<env::Jonswap>(&s.waves->spectrum);
    ASSERT_NE(jonswap, nullptr);
    EXPECT_DOUBLE_EQ(jonswap->Hs, 10.0);
}

TEST(CaseEnvironment, WithoutTheKeyTheSeaIsCalm) {
    const env::SeaState s =
        read_case_environment(read_case_text("mooring = \"m.mim\"\n", "c.toml"));
    EXPECT_FALSE(s.waves);
    EXPECT_FALSE(s.swell);
    EXPECT_FALSE(s.wind);
    EXPECT_DOUBLE_EQ(s.current.speed, 0.0);
}

TEST(CaseEnvironment, ErrorsPointIntoTheCaseFile) {
    const auto c = read_case_text("mooring = \"m.mim\"\nenvironment = \"WA JO 10 x\"\n", "c.toml");
    try {
        (void)read_case_environment(c);
        FAIL() << "a bad period must be refused";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "c.toml");
        EXPECT_EQ(e.where().line, 2u);
        // "WA JO 10 x" starts after `environment = "`, column 16; the bad item is 9 further on.
        EXPECT_EQ(e.where().column, 25u) << e.describe();
    }
}

} // namespace
} // namespace hawser::io
