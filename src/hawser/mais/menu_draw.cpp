// The menu program's DRAW items (manual 3.1.3, 3.4.4 items 4 and 5, 3.6.1, 3.7.10; dialogue.md
// 5.6, 5.8, 5.9): each builds the figure of report/plot_figure.hpp that `hawser plot` draws
// (docs/user/plot.md), with the run identification as its identification lines, and writes it
// as the session's next plot files beside the report file (decisions D-181..D-186).

#include <algorithm>
#include <charconv>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/units.hpp"
#include "hawser/mais/menu_helpers.hpp"
#include "hawser/mais/menu_program.hpp"
#include "hawser/mais/prompts.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/plot_figure.hpp"
#include "hawser/report/plot_render.hpp"
#include "hawser/report/transient_report.hpp"

namespace hawser::mais {

namespace {

/// The plot numbers' digits in the file names (dialogue.md 7: PLOT<nn>).
constexpr int draw_number_width = 2;

/// TRANSIENT. MOTION PRESENTATION (dialogue.md 5.9 item 10).
Menu draw_motion_presentation_menu() {
    return make_menu("TRANSIENT. MOTION PRESENTATION",
                     "TRANSIENT. MOTION PRESENTATION",
                     MenuStyle::plain,
                     {{0, "Return"},
                      {1, "PRINT RESULTS"},
                      {2, "PRINT TRANSIENT"},
                      {3, "DRAW MOTION IN NORTH - EAST SYSTEM"},
                      {4, "DRAW TIME SERIES OF TRANSIENT MOTION"}});
}

/// TRANSIENT. TENSION PRESENTATION (dialogue.md 5.9 item 10).
Menu draw_tension_presentation_menu() {
    return make_menu("TRANSIENT. TENSION PRESENTATION",
                     "TRANSIENT. TENSION PRESENTATION",
                     MenuStyle::plain,
                     {{0, "Return"},
                      {1, "PRINT TENSION DURING TRANSIENT"},
                      {2, "DRAW LINE TENSION"},
                      {3, "MAXIMUM TENSION"}});
}

/// The highest plot number of files `<stem name>-plot-<n>-...` in `folder` (0 = none).
int draw_last_number(const std::filesystem::path& folder, const std::string& stem) {
    int last = 0;
    std::error_code error;
    const std::string prefix = stem + "-plot-";
    for (const auto& entry : std::filesystem::directory_iterator(
             folder.empty() ? std::filesystem::path(".") : folder, error)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        int n = 0;
        const char* first = name.data() + prefix.size();
        const auto [end, ec] = std::from_chars(first, name.data() + name.size(), n);
        if (ec == std::errc() && end != first && *end == '-') last = std::max(last, n);
    }
    return last;
}

} // namespace

std::string plot_file_stem(const std::string& report_name, int number, const std::string& what) {
    const std::filesystem::path report(report_name.empty() ? "REPORT.DAT" : report_name);
    const std::string name =
        fmt::format("{}-plot-{:0{}d}-{}", report.stem().string(), number, draw_number_width, what);
    return (report.parent_path() / name).string();
}

void MenuProgram::draw(report::PlotFigure figure, const std::string& what) {
    if (plots_ == 0 && state_.append) {
        // Appending to a report: the plots of the earlier sessions stay, numbered before.
        const std::filesystem::path report(state_.report_name);
        plots_ = draw_last_number(resolve(report.parent_path().string()), report.stem().string());
    }
    const std::string stem = plot_file_stem(state_.report_name, plots_ + 1, what);
    figure.identification = state_.identification;
    std::vector<std::string> written;
    const std::string data = stem + ".json";
    {
        std::ofstream out(resolve(data));
        out << report::dump(report::figure_json(figure));
        if (!out) {
            input_.application_error("*** Plot file cannot be written: " + data + " ***");
            return;
        }
    }
    ++plots_;
    if (report::plotting_available()) {
        for (const auto* extension : {".svg", ".png"}) {
            const std::string file = stem + extension;
            try {
                report::render(figure, resolve(file));
            } catch (const InputError&) {
                input_.application_error("*** Plot file cannot be written: " + file + " ***");
                continue;
            } catch (const std::exception& e) {
                input_.application_error(std::string("*** ") + e.what() + " ***");
                continue;
            }
            written.push_back(file);
        }
    } else {
        input_.print_line(program_messages::no_plotting);
    }
    written.push_back(data);
    std::string files;
    for (const auto& f : written)
        files += (files.empty() ? "" : ", ") + f;
    const std::string line = fmt::format("Plot {} written: {}", plots_, files);
    input_.print_line(line);
    to_report(" " + line);
}

void MenuProgram::projection_item(bool horizontal) {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return;
    report::LayoutOptions options;
    if (!horizontal)
        options.vertical_direction =
            units::from_degrees(ask_real(input_,
                                         "Direction of projection plane (deg)",
                                         0.0,
                                         -menu_max_direction,
                                         menu_max_direction));
    const auto& curves = *session_curves(*c);
    options.include_curves = !curves.empty() && ask_yes_no(input_, "Include curves ?", false);
    (void)run_analysis(input_, [&] {
        const analysis::SystemRef system(*c, system_variant());
        if (horizontal)
            draw(report::horizontal_projection_figure(*system, curves, options), "plan");
        else
            draw(report::vertical_projection_figure(*system, curves, options), "elevation");
    });
}

void MenuProgram::transient_point_menu(const analysis::Case& c,
                                       analysis::TransientRequest request) {
    const auto given = ask_vessel_point(input_, "Point in vessel");
    auto& point = request.transient.point;
    point = Vec3(given[0], given[1], given[2]);
    // The point's track: the transient again with that point followed (the motion is the same).
    request.tension_with_motion = false;
    analysis::TransientAnalysis r;
    if (!run_analysis(input_, [&] { r = analysis::transient(c, request); })) return;
    if (!r.intact.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return;
    }
    const Menu menu = draw_motion_presentation_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 1:
            result_to_file(report::point_motion_block(point, r.transient.point_motion));
            break;
        case 3:
            draw(report::transient_track_figure(r.transient), "transient-track");
            break;
        case 4:
            draw(report::transient_offsets_figure(r.transient), "transient-motion");
            break;
        default:
            not_available();
            break;
        }
    }
}

void MenuProgram::transient_tension_menu(const mooring::TransientResult& transient) {
    const auto& numbers = transient.line_numbers;
    if (numbers.empty() || transient.time.empty()) {
        input_.application_error("*** No line tensions in the transient ***");
        return;
    }
    int largest = 0;
    for (const int n : numbers)
        largest = std::max(largest, n);
    const int fallback =
        transient.max_tension.line > 0 ? transient.max_tension.line : numbers.front();
    int line = 0;
    std::size_t row = 0;
    for (;;) {
        line = ask_integer(input_, "Line number", fallback, 1, largest);
        const auto it = std::find(numbers.begin(), numbers.end(), line);
        const auto state = std::find_if(transient.lines.begin(),
                                        transient.lines.end(),
                                        [line](const auto& l) { return l.number == line; });
        const bool broken = state != transient.lines.end() && !state->intact;
        if (it != numbers.end() && !broken) {
            row = static_cast<std::size_t>(it - numbers.begin());
            break;
        }
        input_.application_error(broken ? fmt::format("*** Line {} is broken ***", line)
                                        : fmt::format("*** No line {} ***", line));
    }
    if (row >= transient.tensions.size()) {
        input_.application_error("*** No line tensions in the transient ***");
        return;
    }
    const std::string maximum = report::transient_line_maximum(transient, row);
    if (!maximum.empty()) input_.print_line(maximum);
    const Menu menu = draw_tension_presentation_menu();
    for (;;) {
        switch (ask_menu(input_, menu)) {
        case 0:
            return;
        case 2:
            draw(report::transient_tension_figure(transient, line),
                 fmt::format("transient-tension-{}", line));
            break;
        default:
            not_available();
            break;
        }
    }
}

} // namespace hawser::mais
