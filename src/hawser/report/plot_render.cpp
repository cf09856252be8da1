#include "hawser/report/plot_render.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <mutex>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/error.hpp"

#ifdef HAWSER_HAVE_PLPLOT
#include <plplot.h>
#endif

namespace hawser::report {

std::optional<PlotFormat> plot_format(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) {
        return static_cast<char>(std::tolower(c));
    });
    if (ext == ".svg") return PlotFormat::svg;
    if (ext == ".png") return PlotFormat::png;
    if (ext == ".pdf") return PlotFormat::pdf;
    return std::nullopt;
}

std::vector<std::filesystem::path> plot_files(const std::filesystem::path& output) {
    if (plot_format(output)) return {output};
    auto svg = output;
    auto png = output;
    svg += ".svg";
    png += ".png";
    return {svg, png};
}

#ifndef HAWSER_HAVE_PLPLOT

bool plotting_available() noexcept {
    return false;
}

void render(const PlotFigure&, const std::filesystem::path& path, const RenderOptions&) {
    throw NotApplicable(fmt::format("{}: this build of hawser has no plotting (PLplot with its "
                                    "cairo driver was not found when it was configured)",
                                    path.string()));
}

#else

namespace plot_render_detail {

/// Page size per panel and the most panels a row [px].
constexpr int panel_width = 1100;
constexpr int panel_height = 760;
constexpr int max_columns = 2;
/// Bands of the page above the panels, and margins of a panel within its cell [px].
constexpr double title_band = 46.0;
constexpr double identification_band = 24.0;
constexpr double margin_left = 115.0;
constexpr double margin_bottom = 70.0;
constexpr double margin_top = 48.0;
constexpr double margin_right = 24.0;
constexpr double legend_band = 340.0; ///< room right of a panel with a legend [px]
/// Digits of a tick label before PLplot writes a common exponent.
constexpr int axis_digits = 7;
/// Data padding on each side of a panel, as a fraction of the data's range [-].
constexpr double padding = 0.04;
/// Line width of a series of width 1, and of the frame [PLplot width units].
constexpr double series_width = 1.6;
/// Character heights relative to PLplot's default [-].
constexpr double text_scale = 0.72;
constexpr double title_scale = 1.0;
constexpr double legend_text_scale = 0.7;
/// Legend entries longer than this are cut, with an ellipsis [characters].
constexpr std::size_t legend_length = 24;
constexpr double marker_scale = 0.45;

/// PLplot's colour map 0: 0 the white background, 1 black, 2-11 the series colours, 12 grey,
/// 13 the light grey of the grid. SeriesStyle::color c is entry c + 1.
constexpr std::array<std::array<int, 3>, 14> palette{{{255, 255, 255},
                                                      {0, 0, 0},
                                                      {31, 119, 180},
                                                      {255, 127, 14},
                                                      {44, 160, 44},
                                                      {214, 39, 40},
                                                      {148, 103, 189},
                                                      {140, 86, 75},
                                                      {227, 119, 194},
                                                      {23, 190, 207},
                                                      {188, 189, 34},
                                                      {90, 90, 90},
                                                      {128, 128, 128},
                                                      {225, 225, 225}}};
constexpr int pl_black = 1;
constexpr int pl_grid = 13;
constexpr int series_colours = 10;

std::mutex& plplot_lock() {
    static std::mutex m;
    return m;
}

/// The PLplot colour of a series: its own, or the panel's next.
PLINT colour_of(const SeriesStyle& style, std::size_t index) {
    if (style.color >= 0 && style.color + 1 < static_cast<int>(palette.size()))
        return style.color + 1;
    return 2 + static_cast<PLINT>(index % series_colours);
}

/// PLplot's predefined line styles: 1 continuous, 2 short dashes, 3 long dashes.
PLINT style_of(PlotLine l) {
    switch (l) {
    case PlotLine::dashed:
        return 3;
    case PlotLine::dotted:
        return 2;
    default:
        return 1;
    }
}

const char* glyph_of(PlotMarker m) {
    switch (m) {
    case PlotMarker::circle:
        return "●";
    case PlotMarker::cross:
        return "✕";
    case PlotMarker::square:
        return "■";
    case PlotMarker::triangle:
        return "▲";
    case PlotMarker::none:
        return "";
    }
    return "";
}

/// Text for PLplot: '#' is its escape character; "^2" as the superscript two.
std::string plot_text(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '#') {
            out += "##";
        } else if (s[i] == '^' && i + 1 < s.size() && s[i + 1] == '2') {
            out += "²";
            ++i;
        } else {
            out += s[i];
        }
    }
    return out;
}

/// A legend entry: at most legend_length characters (UTF-8 kept whole).
std::string legend_text(const std::string& s) {
    std::size_t chars = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if ((static_cast<unsigned char>(s[i]) & 0xC0U) != 0x80U && ++chars > legend_length)
            return s.substr(0, i) + "…";
    }
    return s;
}

struct Range {
    double low = INFINITY;
    double high = -INFINITY;
    void add(double v) {
        low = std::min(low, v);
        high = std::max(high, v);
    }
    [[nodiscard]] bool empty() const { return !(low <= high); }
    /// Padded on both sides; a single value widened to a unit around it.
    void pad() {
        if (empty()) {
            low = 0.0;
            high = 1.0;
            return;
        }
        const double span = high - low;
        const double margin = span > 0.0 ? padding * span : std::max(1.0, 0.1 * std::abs(low));
        low -= margin;
        high += margin;
    }
    [[nodiscard]] double span() const { return high - low; }
};

/// The finite points of a series.
void finite_points(const PlotSeries& s, std::vector<PLFLT>& x, std::vector<PLFLT>& y) {
    x.clear();
    y.clear();
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
        if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
        x.push_back(s.x[k]);
        y.push_back(s.y[k]);
    }
}

/// A rectangle of the page in normalised coordinates (0..1, y up).
struct Box {
    double x0, x1, y0, y1;
};

void draw_legend(const PlotPanel& panel, double k) {
    std::vector<PLINT> opts, text_colours, line_colours, line_styles, symbol_colours, numbers;
    std::vector<PLFLT> widths, symbol_scales;
    std::vector<std::string> texts, symbols;
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
        const auto& s = panel.series[i];
        if (s.name.empty()) continue;
        PLINT opt = 0;
        if (s.style.line != PlotLine::none) opt |= PL_LEGEND_LINE;
        if (s.style.marker != PlotMarker::none) opt |= PL_LEGEND_SYMBOL;
        if (opt == 0) opt = PL_LEGEND_NONE;
        opts.push_back(opt);
        texts.push_back(plot_text(legend_text(s.name)));
        text_colours.push_back(pl_black);
        line_colours.push_back(colour_of(s.style, i));
        line_styles.push_back(style_of(s.style.line));
        widths.push_back(series_width * s.style.width);
        symbol_colours.push_back(colour_of(s.style, i));
        symbol_scales.push_back(marker_scale * k);
        numbers.push_back(1);
        symbols.emplace_back(glyph_of(s.style.marker));
    }
    if (opts.empty()) return;
    std::vector<const char*> text_ptrs, symbol_ptrs;
    for (const auto& t : texts)
        text_ptrs.push_back(t.c_str());
    for (const auto& t : symbols)
        symbol_ptrs.push_back(t.c_str());
    PLFLT width = 0.0;
    PLFLT height = 0.0;
    const auto n = static_cast<PLINT>(opts.size());
    pllegend(&width,
             &height,
             PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_RIGHT | PL_POSITION_OUTSIDE,
             0.02,
             0.0,
             0.08,
             0,
             pl_black,
             1,
             0,
             0,
             n,
             opts.data(),
             1.0,
             legend_text_scale * k,
             2.0,
             0.0,
             text_colours.data(),
             text_ptrs.data(),
             nullptr,
             nullptr,
             nullptr,
             nullptr,
             line_colours.data(),
             line_styles.data(),
             widths.data(),
             symbol_colours.data(),
             symbol_scales.data(),
             numbers.data(),
             symbol_ptrs.data());
}

void draw_panel(const PlotPanel& panel, const Box& cell, double page_w, double page_h, double k) {
    const bool has_legend = std::any_of(
        panel.series.begin(), panel.series.end(), [](const auto& s) { return !s.name.empty(); });
    const Box area{cell.x0 + margin_left / page_w,
                   cell.x1 - (margin_right + (has_legend ? legend_band : 0.0)) / page_w,
                   cell.y0 + margin_bottom / page_h,
                   cell.y1 - margin_top / page_h};
    Range xr, yr;
    std::vector<PLFLT> x, y;
    for (const auto& s : panel.series) {
        finite_points(s, x, y);
        for (std::size_t i = 0; i < x.size(); ++i) {
            xr.add(x[i]);
            yr.add(y[i]);
        }
    }
    const bool no_data = xr.empty();
    xr.pad();
    yr.pad();
    if (panel.equal_scale && !no_data) {
        // Widen the shorter range so that the data fill the area at one scale.
        const double area_aspect = ((area.y1 - area.y0) * page_h) / ((area.x1 - area.x0) * page_w);
        const double want = yr.span() / xr.span();
        if (want < area_aspect) {
            const double grow = (area_aspect * xr.span() - yr.span()) / 2.0;
            yr.low -= grow;
            yr.high += grow;
        } else {
            const double grow = (yr.span() / area_aspect - xr.span()) / 2.0;
            xr.low -= grow;
            xr.high += grow;
        }
    }
    plvpor(area.x0, area.x1, area.y0, area.y1);
    // Tick labels in plain numbers up to 7 digits: no "x10^3" beside the axis.
    plsxax(axis_digits, 0);
    plsyax(axis_digits, 0);
    plwind(xr.low, xr.high, yr.low, yr.high);
    plschr(0.0, text_scale * k);
    plwidth(1.0);
    pllsty(1);
    plcol0(pl_grid);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plcol0(pl_black);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab(plot_text(axis_text(panel.x)).c_str(),
          plot_text(axis_text(panel.y)).c_str(),
          plot_text(panel.title).c_str());
    if (no_data) {
        plptex(0.5 * (xr.low + xr.high), 0.5 * (yr.low + yr.high), 1.0, 0.0, 0.5, "no data");
        return;
    }
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
        const auto& s = panel.series[i];
        finite_points(s, x, y);
        if (x.empty()) continue;
        plcol0(colour_of(s.style, i));
        if (s.style.line != PlotLine::none && x.size() > 1) {
            pllsty(style_of(s.style.line));
            plwidth(series_width * s.style.width);
            plline(static_cast<PLINT>(x.size()), x.data(), y.data());
        }
        if (s.style.marker != PlotMarker::none) {
            plschr(0.0, marker_scale * k);
            plstring(static_cast<PLINT>(x.size()), x.data(), y.data(), glyph_of(s.style.marker));
            plschr(0.0, text_scale * k);
        }
    }
    pllsty(1);
    plwidth(1.0);
    plcol0(pl_black);
    draw_legend(panel, k);
}

const char* device_of(PlotFormat f) {
    switch (f) {
    case PlotFormat::svg:
        return "svgcairo";
    case PlotFormat::png:
        return "pngcairo";
    case PlotFormat::pdf:
        return "pdfcairo";
    }
    return "svgcairo";
}

/// Whether PLplot has the device `name` (its cairo driver is a package of its own).
bool has_device(const char* name) {
    constexpr int most_devices = 128;
    std::array<const char*, most_devices> menu{};
    std::array<const char*, most_devices> names{};
    int n = most_devices;
    const char** menu_ptr = menu.data();
    const char** names_ptr = names.data();
    plgDevs(&menu_ptr, &names_ptr, &n);
    for (int i = 0; i < n && i < most_devices; ++i)
        if (names[static_cast<std::size_t>(i)] &&
            std::string_view(names[static_cast<std::size_t>(i)]) == name)
            return true;
    return false;
}

} // namespace plot_render_detail

bool plotting_available() noexcept {
    return true;
}

void render(const PlotFigure& figure,
            const std::filesystem::path& path,
            const RenderOptions& options) {
    namespace prd = plot_render_detail;
    const auto format = plot_format(path);
    if (!format)
        throw InputError({path.string(), 0, 0},
                         fmt::format("a plot file ends in .svg, .png or .pdf, not '{}'",
                                     path.extension().string()));
    // The device first: without it no file is created and an existing plot stays.
    std::lock_guard lock(prd::plplot_lock());
    if (!prd::has_device(prd::device_of(*format)))
        throw NotApplicable(fmt::format("{}: PLplot has no '{}' device (install "
                                        "plplot-driver-cairo)",
                                        path.string(),
                                        prd::device_of(*format)));
    // PLplot ends the process when it cannot open its file: try it first.
    {
        std::ofstream probe(path, std::ios::binary | std::ios::trunc);
        if (!probe) throw InputError({path.string(), 0, 0}, "cannot write the plot file here");
    }
    const std::size_t panels = std::max<std::size_t>(figure.panels.size(), 1);
    const std::size_t columns = std::min<std::size_t>(panels, prd::max_columns);
    const std::size_t rows = (panels + columns - 1) / columns;
    const double top = prd::title_band +
                       prd::identification_band * static_cast<double>(figure.identification.size());
    const int width =
        options.width > 0 ? options.width : static_cast<int>(columns) * prd::panel_width;
    const int height = options.height > 0
                           ? options.height
                           : static_cast<int>(rows) * prd::panel_height + static_cast<int>(top);
    const double w = width;
    const double h = height;
    PLINT previous = 0;
    plgstrm(&previous);
    PLINT stream = 0;
    plmkstrm(&stream);
    plsdev(prd::device_of(*format));
    plsfnam(path.string().c_str());
    plspage(0.0, 0.0, width, height, 0, 0);
    std::array<PLINT, prd::palette.size()> r{}, g{}, b{};
    for (std::size_t i = 0; i < prd::palette.size(); ++i) {
        r[i] = prd::palette[i][0];
        g[i] = prd::palette[i][1];
        b[i] = prd::palette[i][2];
    }
    plscmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(prd::palette.size()));
    plinit();
    pladv(0);
    // The cairo driver's characters grow with the page: keep them the size they have on a page
    // of one panel.
    const double k = std::min(1.0, prd::panel_width / std::max(w, h));
    // Title and identification lines across the page.
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, w, 0.0, h);
    plcol0(prd::pl_black);
    plschr(0.0, prd::title_scale * k);
    plptex(
        w / 2.0, h - 0.62 * prd::title_band, 1.0, 0.0, 0.5, prd::plot_text(figure.title).c_str());
    plschr(0.0, prd::text_scale * k);
    for (std::size_t i = 0; i < figure.identification.size(); ++i)
        plptex(w / 2.0,
               h - prd::title_band - prd::identification_band * (static_cast<double>(i) + 0.6),
               1.0,
               0.0,
               0.5,
               prd::plot_text(figure.identification[i]).c_str());
    const double cell_w = 1.0 / static_cast<double>(columns);
    const double cell_h = (1.0 - top / h) / static_cast<double>(rows);
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
        const double col = static_cast<double>(i % columns);
        const double row = static_cast<double>(i / columns);
        const prd::Box cell{col * cell_w,
                            (col + 1.0) * cell_w,
                            1.0 - top / h - (row + 1.0) * cell_h,
                            1.0 - top / h - row * cell_h};
        prd::draw_panel(figure.panels[i], cell, w, h, k);
    }
    plend1();
    if (previous != stream) plsstrm(previous);
}

#endif

} // namespace hawser::report
