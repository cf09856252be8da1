// The plots' figures against the analysis results they come from (the shipped example): the
// lines end at their anchors and fairlead, the profiles at the ends' depths, the characteristic,
// restoring, transient and spectrum series are the results in the axes' units; and the renderer
// writes SVG, PNG and PDF files that are what their extensions say.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/environment.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/core/units.hpp"
#include "hawser/report/plot_figure.hpp"
#include "hawser/report/plot_render.hpp"

#include "support/input_error.hpp"

namespace hawser::report {
namespace {

/// A solved line's ends agree with its profile's to the catenary's closure (1e-10 of ~2 km of
/// line, far below 1 um) plus the round-off of placing the profile in plan; 1 mm is far below any
/// plotted difference and far above both.
constexpr double position_tolerance = 1e-3; // [m]
/// Series hold the results divided by a unit: only round-off separates them [relative].
constexpr double unit_round_off = 1e-12;

const analysis::Case& example() {
    static const analysis::Case c = analysis::Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                                         "examples" / "semi-400m" / "case.toml");
    return c;
}

const PlotSeries* find_series(const PlotPanel& p, const std::string& name) {
    for (const auto& s : p.series)
        if (s.name == name) return &s;
    return nullptr;
}

void expect_same(double expected, double got, const std::string& what) {
    EXPECT_NEAR(got, expected, unit_round_off * std::max(1.0, std::abs(expected))) << what;
}

TEST(PlotFigure, PlanLinesRunFromAnchorToFairlead) {
    const auto& system = example().positioning();
    const auto f = layout_figure(system, example().mooring().curves);
    ASSERT_EQ(f.panels.size(), 2U);
    const auto& plan = f.panels[0];
    EXPECT_TRUE(plan.equal_scale);
    int drawn = 0;
    for (const auto& line : system.lines) {
        const auto* s = find_series(plan, "line " + std::to_string(line.number));
        ASSERT_NE(s, nullptr) << line.number;
        ++drawn;
        ASSERT_GE(s->x.size(), 2U);
        // Plan axes: x east (X2), y north (X1).
        EXPECT_NEAR(s->x.front(), line.anchor.y(), position_tolerance) << line.number;
        EXPECT_NEAR(s->y.front(), line.anchor.x(), position_tolerance) << line.number;
        EXPECT_NEAR(s->x.back(), line.fairlead.y(), position_tolerance) << line.number;
        EXPECT_NEAR(s->y.back(), line.fairlead.x(), position_tolerance) << line.number;
    }
    EXPECT_EQ(drawn, static_cast<int>(system.lines.size()));
    const auto* anchors = find_series(plan, "anchors");
    ASSERT_NE(anchors, nullptr);
    EXPECT_EQ(anchors->x.size(), system.lines.size());
    EXPECT_EQ(anchors->style.line, PlotLine::none);
}

TEST(PlotFigure, LocalCurvesArePlacedAtTheVesselPose) {
    const auto& system = example().positioning();
    const auto& curves = example().mooring().curves;
    const auto f = horizontal_projection_figure(system, curves);
    // The deck outline is a LOCAL curve: its first node (40, 40) in vessel axes turned by the
    // heading and moved to the vessel origin.
    const auto deck =
        std::find_if(curves.begin(), curves.end(), [](const auto& c) { return !c.global; });
    ASSERT_NE(deck, curves.end());
    const auto* s = find_series(f.panels[0], deck->description);
    ASSERT_NE(s, nullptr);
    const Vec6& pose = system.initial_pose;
    const Vec3& n = deck->nodes.front();
    const double north = pose(0) + std::cos(pose(5)) * n.x() - std::sin(pose(5)) * n.y();
    const double east = pose(1) + std::sin(pose(5)) * n.x() + std::cos(pose(5)) * n.y();
    expect_same(east, s->x.front(), "deck east");
    expect_same(north, s->y.front(), "deck north");
    const auto bare = horizontal_projection_figure(system, curves, {.include_curves = false});
    EXPECT_EQ(find_series(bare.panels[0], deck->description), nullptr);
}

TEST(PlotFigure, VerticalProjectionIsAlongThePlane) {
    const auto& system = example().positioning();
    LayoutOptions o;
    o.vertical_direction = units::from_degrees(90.0); // the plane's axis points east
    const auto f = vertical_projection_figure(system, {}, o);
    const auto& line = system.lines.front();
    const auto* s = find_series(f.panels[0], "line " + std::to_string(line.number));
    ASSERT_NE(s, nullptr);
    EXPECT_NEAR(s->x.front(), line.anchor.y(), position_tolerance);
    EXPECT_NEAR(s->y.front(), -*line.anchor_depth, position_tolerance);
    EXPECT_NEAR(s->x.back(), line.fairlead.y(), position_tolerance);
    EXPECT_NEAR(s->y.back(), -line.fairlead.z(), position_tolerance);
    // A seabed at every anchor's depth (the example's anchors lie at two depths); depths within
    // 5 cm share one line (same_seabed_depth).
    for (const auto& l : system.lines) {
        if (l.is_table()) continue;
        EXPECT_TRUE(std::any_of(f.panels[0].series.begin(),
                                f.panels[0].series.end(),
                                [&](const auto& series) {
                                    return series.name.starts_with("seabed") &&
                                           std::abs(series.y.front() + *l.anchor_depth) <= 0.05;
                                }))
            << "no seabed under line " << l.number;
    }
}

TEST(PlotFigure, ProfilesEndAtTheLineEnds) {
    const auto& system = example().positioning();
    const auto f = profiles_figure(system);
    ASSERT_EQ(f.panels.size(), 1U);
    int profiles = 0;
    for (const auto& line : system.lines) {
        const auto* s = find_series(f.panels[0], "line " + std::to_string(line.number));
        if (line.is_table()) {
            EXPECT_EQ(s, nullptr) << "a direct-table line has no profile";
            continue;
        }
        ASSERT_NE(s, nullptr) << line.number;
        ++profiles;
        const auto ends = line.ends();
        EXPECT_NEAR(s->x.front(), 0.0, position_tolerance);
        EXPECT_NEAR(s->y.front(), -ends.anchor_depth, position_tolerance);
        EXPECT_NEAR(s->x.back(), ends.horizontal_distance, position_tolerance);
        EXPECT_NEAR(s->y.back(), -ends.fairlead_depth, position_tolerance);
        // The line never goes below the seabed it lies on (flat here) by more than the tolerance.
        for (const double y : s->y)
            EXPECT_GE(y, -ends.anchor_depth - position_tolerance);
    }
    EXPECT_GT(profiles, 0);
    const auto one = profiles_figure(system, system.lines.front().number);
    EXPECT_EQ(std::count_if(one.panels[0].series.begin(),
                            one.panels[0].series.end(),
                            [](const auto& s) { return s.name.starts_with("line "); }),
              1);
}

TEST(PlotFigure, CharacteristicSeriesAreTheTableInKilonewtons) {
    const auto r = analysis::characteristics(example(), 1);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto f = characteristic_figure(r);
    const auto& levels = r.table.levels;
    ASSERT_FALSE(levels.empty());
    const std::string suffix =
        levels.size() > 1
            ? ", fairlead at " + fmt::format("{:.1f}", levels[0].fairlead_depth) + " m depth"
            : "";
    const auto* tension = find_series(f.panels[0], "tension" + suffix);
    const auto* horizontal = find_series(f.panels[0], "horizontal force" + suffix);
    ASSERT_NE(tension, nullptr);
    ASSERT_NE(horizontal, nullptr);
    const auto& rows = levels[0].rows;
    ASSERT_EQ(tension->x.size(), rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        expect_same(rows[k].horizontal_distance, tension->x[k], "distance");
        expect_same(rows[k].tension / units::kN, tension->y[k], "tension");
        expect_same(rows[k].horizontal / units::kN, horizontal->y[k], "horizontal");
    }
}

TEST(PlotFigure, RestoringSeriesAreTheRestoringResults) {
    analysis::RestoringRequest request;
    request.direction = units::from_degrees(180.0);
    request.offsets = {0.0, 10.0, 20.0, 30.0};
    const auto r = analysis::restoring(example(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto f = restoring_figure(r);
    ASSERT_EQ(f.panels.size(), 2U);
    const auto* surge = find_series(f.panels[0], "surge (vessel axes)");
    const auto* sway = find_series(f.panels[0], "sway (vessel axes)");
    const auto* along = find_series(f.panels[0], "along the offset");
    ASSERT_TRUE(surge && sway && along);
    ASSERT_EQ(surge->x.size(), r.points.size());
    for (std::size_t k = 0; k < r.points.size(); ++k) {
        const auto& p = r.points[k];
        expect_same(request.offsets[k], surge->x[k], "offset");
        expect_same(p.force[0] / units::kN, surge->y[k], "surge");
        expect_same(p.force[1] / units::kN, sway->y[k], "sway");
        // Along 180 deg: minus the north component of the force turned by the heading.
        const double h = p.pose(5);
        const double north = std::cos(h) * p.force[0] - std::sin(h) * p.force[1];
        EXPECT_NEAR(along->y[k], -north / units::kN, 1e-9 * std::abs(north / units::kN) + 1e-9);
    }
    // The vessel pulled south is pulled back north: the restoring force opposes the offset.
    EXPECT_LT(along->y.back(), along->y.front());
    for (std::size_t i = 0; i < r.line_numbers.size(); ++i) {
        const auto* t = find_series(f.panels[1], "line " + std::to_string(r.line_numbers[i]));
        ASSERT_NE(t, nullptr);
        for (std::size_t k = 0; k < r.points.size(); ++k)
            expect_same(r.points[k].tensions[i] / units::kN, t->y[k], "tension");
    }
}

TEST(PlotFigure, YawRestoringIsTheMomentAgainstRotationInDegrees) {
    analysis::RestoringRequest request;
    request.yaw = true;
    request.offsets = {units::from_degrees(-5.0), 0.0, units::from_degrees(5.0)};
    const auto r = analysis::restoring(example(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto f = restoring_figure(r);
    const auto* m = find_series(f.panels[0], "yaw moment");
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(f.panels[0].x.unit, "deg");
    for (std::size_t k = 0; k < r.points.size(); ++k) {
        expect_same(units::to_degrees(request.offsets[k]), m->x[k], "rotation");
        expect_same(r.points[k].force[5] / units::kNm, m->y[k], "moment");
    }
}

TEST(PlotFigure, TransientSeriesAreTheRun) {
    analysis::TransientRequest request;
    request.transient.broken_lines = {12};
    request.transient.integration.duration = 40.0;
    request.tension_with_motion = false;
    const auto r = analysis::transient(example(), request);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto& t = r.transient;
    const auto f = transient_figure(t);
    ASSERT_EQ(f.panels.size(), 3U);
    const auto* track = find_series(f.panels[0], "track");
    ASSERT_NE(track, nullptr);
    ASSERT_EQ(track->x.size(), t.point.size());
    for (std::size_t k = 0; k < t.point.size(); ++k) {
        expect_same(t.point[k].y(), track->x[k], "east");
        expect_same(t.point[k].x(), track->y[k], "north");
    }
    EXPECT_EQ(find_series(f.panels[1], "line 12"), nullptr) << "the broken line is left out";
    for (std::size_t i = 0; i < t.line_numbers.size(); ++i) {
        if (t.line_numbers[i] == 12) continue;
        const auto* s = find_series(f.panels[1], "line " + std::to_string(t.line_numbers[i]));
        ASSERT_NE(s, nullptr) << t.line_numbers[i];
        ASSERT_EQ(s->y.size(), t.time.size());
        for (std::size_t k = 0; k < t.time.size(); ++k) {
            expect_same(t.time[k], s->x[k], "time");
            expect_same(t.tensions[i][k] / units::kN, s->y[k], "tension");
        }
    }
    const auto* north = find_series(f.panels[2], "north");
    ASSERT_NE(north, nullptr);
    EXPECT_DOUBLE_EQ(north->y.front(), 0.0);
    expect_same(t.point.back().x() - t.point.front().x(), north->y.back(), "north offset");

    // The panels alone, as the menu program's TRANSIENT items draw them: the same series, from
    // the same computation, so equal bit for bit (no tolerance).
    const auto track_alone = transient_track_figure(t);
    ASSERT_EQ(track_alone.panels.size(), 1U);
    EXPECT_EQ(track_alone.title, f.title);
    EXPECT_EQ(figure_json(track_alone)["panels"][0], figure_json(f)["panels"][0]);
    const auto offsets_alone = transient_offsets_figure(t);
    ASSERT_EQ(offsets_alone.panels.size(), 1U);
    EXPECT_EQ(figure_json(offsets_alone)["panels"][0], figure_json(f)["panels"][2]);
    const int kept = t.line_numbers.front() == 12 ? t.line_numbers.back() : t.line_numbers.front();
    const auto one = transient_tension_figure(t, kept);
    ASSERT_EQ(one.panels.size(), 1U);
    ASSERT_EQ(one.panels[0].series.size(), 1U);
    EXPECT_EQ(one.panels[0].series[0].name, "line " + std::to_string(kept));
    const auto* in_all = find_series(f.panels[1], "line " + std::to_string(kept));
    ASSERT_NE(in_all, nullptr);
    EXPECT_EQ(one.panels[0].series[0].y, in_all->y)
        << "the same computation of the same run: equal bit for bit";
    EXPECT_EQ(one.panels[0].series[0].style.color, in_all->style.color) << "its colour";
    EXPECT_TRUE(transient_tension_figure(t, 12).panels[0].series.empty()) << "line 12 broke";
}

TEST(PlotFigure, LineProfileFigureIsTheProfileAboveStillWater) {
    const std::vector<line::ProfilePoint> profile{
        {.x = 0.0, .depth = 400.0}, {.x = 300.0, .depth = 350.0}, {.x = 900.0, .depth = 20.0}};
    const auto f = line_profile_figure(4, profile);
    EXPECT_EQ(f.title, "Profile of line 4");
    ASSERT_EQ(f.panels.size(), 1U);
    const auto* s = find_series(f.panels[0], "line 4");
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->x.size(), profile.size());
    for (std::size_t k = 0; k < profile.size(); ++k) {
        expect_same(profile[k].x, s->x[k], "distance");
        expect_same(-profile[k].depth, s->y[k], "height");
    }
}

TEST(PlotFigure, SpectrumSeriesAreTheSpectraInPlottedUnits) {
    const std::vector<double> omega{0.2, 0.4, 0.6, 0.8};
    const auto sea = analysis::spectrum(example().sea_state(), {omega, {}});
    ASSERT_TRUE(sea.summary.waves.has_value());
    const auto alone = spectrum_figure(sea.summary, nullptr);
    ASSERT_EQ(alone.panels.size(), 1U);
    const auto* waves = find_series(alone.panels[0], "wind sea");
    ASSERT_NE(waves, nullptr);
    for (std::size_t k = 0; k < omega.size(); ++k)
        expect_same(sea.summary.waves->density[k], waves->y[k], "S");

    const auto m = analysis::motion(example());
    ASSERT_TRUE(m.ok()) << m.message;
    const auto spectra = analysis::motion_spectra(m.motion);
    const auto f = spectrum_figure(sea.summary, &spectra);
    ASSERT_GE(f.panels.size(), 4U);
    const auto* roll = find_series(f.panels[2], "roll");
    ASSERT_NE(roll, nullptr);
    ASSERT_EQ(roll->y.size(), spectra.wf_omega.size());
    const double deg2 = 1.0 / (units::degree * units::degree);
    for (std::size_t k = 0; k < roll->y.size(); ++k)
        expect_same(spectra.wf[3][k] * deg2, roll->y[k], "roll spectrum");
    const auto* lf_surge = find_series(f.panels[3], "surge");
    ASSERT_NE(lf_surge, nullptr);
    ASSERT_EQ(spectra.lf_dofs.front(), 0);
    for (std::size_t k = 0; k < lf_surge->y.size(); ++k)
        expect_same(spectra.lf_wave[0][k] + spectra.lf_wind[0][k], lf_surge->y[k], "LF surge");
}

TEST(PlotFigure, JsonHoldsEverySeries) {
    const auto f = profiles_figure(example().positioning());
    const auto j = figure_json(f);
    ASSERT_EQ(j["panels"].size(), 1U);
    const auto& series = j["panels"][0]["series"];
    ASSERT_EQ(series.size(), f.panels[0].series.size());
    EXPECT_EQ(series[0]["name"], f.panels[0].series[0].name);
    EXPECT_EQ(series[0]["x"].size(), f.panels[0].series[0].x.size());
    EXPECT_EQ(j["panels"][0]["y"]["unit"], "m");
    EXPECT_EQ(axis_text(f.panels[0].x), "Horizontal distance from the anchor (m)");
}

// The renderer -----------------------------------------------------------------------------------

std::string file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t big_endian(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i)
        v = (v << 8) | static_cast<unsigned char>(s[at + i]);
    return v;
}

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "hawser-plot-tests";
    std::filesystem::create_directories(dir);
    return dir / name;
}

TEST(PlotRender, FileNamesChooseTheFormat) {
    EXPECT_EQ(plot_format("a/b.SVG"), PlotFormat::svg);
    EXPECT_EQ(plot_format("b.png"), PlotFormat::png);
    EXPECT_EQ(plot_format("b.pdf"), PlotFormat::pdf);
    EXPECT_FALSE(plot_format("b.jpg"));
    EXPECT_EQ(plot_files("out/layout").size(), 2U);
    EXPECT_EQ(plot_files("out/layout").front(), std::filesystem::path("out/layout.svg"));
    EXPECT_EQ(plot_files("out/layout.png").size(), 1U);
}

TEST(PlotRender, WritesSvgPngAndPdf) {
    if (!plotting_available()) GTEST_SKIP() << "built without PLplot";
    auto f = restoring_figure([] {
        analysis::RestoringRequest request;
        request.offsets = {0.0, 20.0, 40.0};
        return analysis::restoring(example(), request);
    }());
    f.identification = {"restoring test", "case.toml"};
    RenderOptions small;
    small.width = 900;
    small.height = 500;
    const auto svg = scratch("restoring.svg");
    const auto png = scratch("restoring.png");
    const auto pdf = scratch("restoring.pdf");
    render(f, svg, small);
    render(f, png, small);
    render(f, pdf, small);
    const auto s = file_bytes(svg);
    EXPECT_TRUE(s.starts_with("<?xml")) << s.substr(0, 40);
    EXPECT_NE(s.find("<svg"), std::string::npos);
    EXPECT_NE(s.find("<path"), std::string::npos);
    EXPECT_NE(s.rfind("</svg>"), std::string::npos);
    const auto p = file_bytes(png);
    ASSERT_GT(p.size(), 24U);
    EXPECT_EQ(p.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(p.substr(12, 4), "IHDR");
    EXPECT_EQ(big_endian(p, 16), 900U);
    EXPECT_EQ(big_endian(p, 20), 500U);
    EXPECT_TRUE(file_bytes(pdf).starts_with("%PDF"));
}

TEST(PlotRender, BadFilesAreLocatedErrors) {
    const PlotFigure f;
    EXPECT_TRUE(test::throws_input_error([&] { render(f, scratch("x.jpg")); }, "", ".svg"));
    if (!plotting_available()) GTEST_SKIP() << "built without PLplot";
    EXPECT_TRUE(test::throws_input_error(
        [&] { render(f, scratch("no-such-dir") / "x.svg"); }, "", "cannot write"));
    // An empty figure is a page with its title only, not an error.
    render(f, scratch("empty.png"));
    EXPECT_GT(std::filesystem::file_size(scratch("empty.png")), 0U);
}

} // namespace
} // namespace hawser::report
