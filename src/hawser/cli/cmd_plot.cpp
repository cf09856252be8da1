// `hawser plot`: the manual's DRAW items as files (docs/user/plot.md): the projections of the
// mooring system, the line profiles, a line characteristic, a restoring curve, a transient and
// the spectra, drawn as SVG, PNG or PDF and, with --data, their numbers as JSON.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/environment.hpp"
#include "hawser/analysis/lines.hpp"
#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/number_options.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/frequency_grid.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/plot_figure.hpp"
#include "hawser/report/plot_render.hpp"
#include "hawser/report/positioning_report.hpp"

namespace hawser::cli {

namespace {

/// The wave grid of the spectrum plot: the wave-frequency range of moored-vessel analyses.
constexpr std::string_view plot_default_omega = "0.02:2.0:0.01"; // [rad/s]

/// The largest page a plot may have [px]: a poster at screen resolution.
constexpr int max_page_size = 10'000;

struct PlotArgs {
    std::string case_file;
    std::string what;
    std::string output;
    std::string data;
    std::optional<int> line;
    double direction_deg = 0.0;
    std::string offsets = "0:50:5";
    std::string yaw;
    std::vector<int> broken;        ///< transient: broken at t = 0
    std::vector<int> broken_static; ///< broken for the whole analysis
    bool ata_off = false;
    bool no_curves = false;
    double plane_deg = 0.0;
    double time_step = mooring::TimeIntegrationOptions{}.time_step;
    double duration = mooring::TimeIntegrationOptions{}.duration;
    std::optional<std::string> point;
    std::string omega{plot_default_omega};
    int width = 0;
    int height = 0;
};

/// The option `name` that `what` does not use, refused with its location.
void refuse_unused(const PlotArgs& args,
                   const CLI::App& cmd,
                   std::initializer_list<const char*> used) {
    static constexpr const char* specific[] = {"--line",
                                               "--direction",
                                               "--offsets",
                                               "--yaw",
                                               "--break",
                                               "--plane",
                                               "--no-curves",
                                               "--dt",
                                               "--duration",
                                               "--point",
                                               "--omega"};
    for (const char* name : specific) {
        if (cmd.count(name) == 0) continue;
        bool ok = false;
        for (const char* u : used)
            ok = ok || std::string_view(u) == name;
        if (!ok)
            throw invalid_value(name,
                                fmt::format("is not an option of 'hawser plot {}'", args.what));
    }
}

mooring::TimeIntegrationOptions plot_integration(const PlotArgs& args) {
    mooring::TimeIntegrationOptions o;
    o.time_step = args.time_step;
    o.duration = args.duration;
    try {
        (void)mooring::step_count(o);
    } catch (const InputError& e) {
        const auto& field = e.where().field;
        if (field == "TimeIntegrationOptions::time_step") throw invalid_value("--dt", e.what());
        throw invalid_value("--duration", e.what());
    }
    return o;
}

/// InputError at `option` unless the case's mooring system has line `number`.
void require_line(const analysis::Case& c, const char* option, int number) {
    if (!c.mooring().find_line(number))
        throw invalid_value(option, fmt::format("the mooring system has no line {}", number));
}

/// The figure `args.what` asks for, and whether its analysis answered in full.
struct Built {
    report::PlotFigure figure;
    bool ok = true;
};

Built build_figure(const PlotArgs& args, const CLI::App& cmd) {
    Built b;
    const auto variant = system_variant(args.ata_off, args.broken_static);
    if (args.what == "layout" || args.what == "plan" || args.what == "elevation") {
        refuse_unused(args, cmd, {"--plane", "--no-curves"});
        const auto c = load_case(args.case_file);
        const analysis::SystemRef system(c, variant);
        report::LayoutOptions o;
        o.include_curves = !args.no_curves;
        o.vertical_direction = units::from_degrees(args.plane_deg);
        const auto& curves = c.mooring().curves;
        b.figure = args.what == "plan" ? report::horizontal_projection_figure(*system, curves, o)
                   : args.what == "elevation"
                       ? report::vertical_projection_figure(*system, curves, o)
                       : report::layout_figure(*system, curves, o);
    } else if (args.what == "profiles") {
        refuse_unused(args, cmd, {"--line"});
        const auto c = load_case(args.case_file);
        const analysis::SystemRef system(c, variant);
        if (args.line) require_line(c, "--line", *args.line);
        b.figure = report::profiles_figure(*system, args.line.value_or(0));
    } else if (args.what == "characteristic") {
        refuse_unused(args, cmd, {"--line"});
        if (!args.line)
            throw invalid_value("--line", "'hawser plot characteristic' needs --line N");
        const auto c = load_case(args.case_file);
        require_line(c, "--line", *args.line);
        const auto r = analysis::characteristics(c, *args.line);
        if (!r.ok()) fmt::print(stderr, "{}\n", r.message);
        b.ok = r.ok();
        b.figure = report::characteristic_figure(r);
    } else if (args.what == "restoring") {
        refuse_unused(args, cmd, {"--direction", "--offsets", "--yaw"});
        if (cmd.count("--yaw") > 0 && cmd.count("--offsets") > 0)
            throw invalid_value("--yaw", "give --yaw or --offsets, not both");
        analysis::RestoringRequest request;
        request.system = variant;
        if (!args.yaw.empty()) {
            request.yaw = true;
            for (const double r :
                 io::parse_signed_grid("--yaw", args.yaw, io::grid_limits::restoring))
                request.offsets.push_back(units::from_degrees(r));
        } else {
            request.offsets =
                io::parse_signed_grid("--offsets", args.offsets, io::grid_limits::restoring);
            request.direction = units::from_degrees(args.direction_deg);
        }
        const auto c = load_case(args.case_file);
        const auto r = analysis::restoring(c, request);
        std::cerr << (r.yaw ? report::yaw_restoring_failures(r.points)
                            : report::restoring_failures(r.points));
        b.ok = r.ok();
        b.figure = report::restoring_figure(r);
    } else if (args.what == "transient") {
        refuse_unused(args, cmd, {"--break", "--dt", "--duration", "--point"});
        if (args.broken.empty())
            throw invalid_value("--break", "'hawser plot transient' needs --break N[,N...]");
        analysis::TransientRequest request;
        request.transient.broken_lines = args.broken;
        request.transient.integration = plot_integration(args);
        if (args.point) request.transient.point = parse_point("--point", *args.point);
        request.tension_with_motion = false;
        const auto c = load_case(args.case_file);
        for (const int n : args.broken)
            require_line(c, "--break", n);
        request.system = variant;
        const auto r = analysis::transient(c, request);
        if (!r.intact.ok()) {
            std::cerr << report::equilibrium_not_found(r.intact);
            b.ok = false;
            b.figure = report::transient_figure(mooring::TransientResult{});
            return b;
        }
        if (!r.ok()) fmt::print(stderr, "{}\n", r.message);
        b.ok = r.ok();
        b.figure = report::transient_figure(r.transient);
    } else { // spectrum
        refuse_unused(args, cmd, {"--omega"});
        const auto omega = io::parse_grid("--omega", args.omega, io::grid_limits::spectrum);
        const auto c = load_case(args.case_file);
        const auto sea = analysis::spectrum(c.sea_state(), {omega, {}});
        std::optional<analysis::MotionSpectra> spectra;
        if (c.vessel()) {
            try {
                analysis::MotionRequest request;
                request.system = variant;
                const auto m = analysis::motion(c, request);
                if (m.equilibrium.ok() && !m.lf_failed) {
                    spectra = analysis::motion_spectra(m.motion);
                } else {
                    fmt::print(stderr, "no motion spectra: {}\n", m.message);
                    b.ok = false;
                }
            } catch (const InputError& e) {
                fmt::print(stderr, "no motion spectra: {}\n", e.describe());
            } catch (const NotApplicable& e) {
                fmt::print(stderr, "no motion spectra: {}\n", e.what());
            }
        }
        b.figure = report::spectrum_figure(sea.summary, spectra ? &*spectra : nullptr);
    }
    return b;
}

/// The run's identification lines on the plot: the mooring system's description and the case.
std::vector<std::string> identification(const PlotArgs& args) {
    return {fmt::format("hawser plot {}", args.what),
            std::filesystem::path(args.case_file).filename().string()};
}

/// The default output name: the plot's name beside nothing else (SVG and PNG).
std::string default_output(const PlotArgs& args) {
    if (args.what == "characteristic" && args.line)
        return fmt::format("characteristic-line{}", *args.line);
    if (args.what == "transient" && !args.broken.empty())
        return fmt::format("transient-break{}", args.broken.front());
    return args.what;
}

int run_plot(const PlotArgs& args, const CLI::App& cmd) {
    if (!args.output.empty() && std::filesystem::path(args.output).has_extension() &&
        !report::plot_format(args.output))
        throw invalid_value("-o",
                            fmt::format("'{}': a plot file ends in .svg, .png or .pdf (or give "
                                        "no extension for both SVG and PNG)",
                                        args.output));
    for (const auto& [name, value] : {std::pair{"--width", args.width}, {"--height", args.height}})
        if (value < 0 || value > max_page_size)
            throw invalid_value(
                name,
                fmt::format("{} px: give 0 (by the panels) up to {} px", value, max_page_size));
    auto built = build_figure(args, cmd);
    built.figure.identification = identification(args);
    if (!args.data.empty()) {
        const auto text = report::dump(report::figure_json(built.figure));
        if (args.data == "-") {
            std::cout << text;
        } else {
            std::ofstream out(args.data);
            if (!out) throw InputError({args.data, 0, 0}, "cannot write the data file");
            out << text;
        }
    }
    // --data alone writes the data only; otherwise the drawing too.
    if (args.output.empty() && !args.data.empty()) return built.ok ? 0 : 1;
    const auto output = args.output.empty() ? default_output(args) : args.output;
    report::RenderOptions options;
    options.width = args.width;
    options.height = args.height;
    for (const auto& file : report::plot_files(output)) {
        report::render(built.figure, file, options);
        if (args.data != "-") fmt::print("{}\n", file.string());
    }
    return built.ok ? 0 : 1;
}

} // namespace

Runner add_plot_command(CLI::App& app) {
    auto args = std::make_shared<PlotArgs>();
    auto* cmd = app.add_subcommand(
        "plot",
        "Draw the mooring system, line profiles, a characteristic, a restoring curve, a "
        "transient or the spectra (SVG, PNG, PDF; --data for the numbers as JSON)");
    cmd->add_option("case", args->case_file, "case file (case.toml) or mooring file (.mim)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("what",
                    args->what,
                    "layout (plan and vertical projection), plan, elevation, profiles, "
                    "characteristic, restoring, transient or spectrum")
        ->required()
        ->check(CLI::IsMember({"layout",
                               "plan",
                               "elevation",
                               "profiles",
                               "characteristic",
                               "restoring",
                               "transient",
                               "spectrum"}));
    cmd->add_option("-o,--output",
                    args->output,
                    "plot file: .svg, .png or .pdf; without an extension both NAME.svg and "
                    "NAME.png (default: the plot's name, e.g. layout.svg and layout.png)");
    cmd->add_option("--data",
                    args->data,
                    "FILE.json: also the figure's data series as JSON, in the axes' units "
                    "(- for standard output; without -o only the data)");
    cmd->add_option("--line", args->line, "characteristic: the line; profiles: only this line");
    cmd->add_option("--direction",
                    args->direction_deg,
                    "restoring: global direction of the offsets, from north clockwise [deg] (0)");
    cmd->add_option(
        "--offsets", args->offsets, "restoring: offsets [m], A:B:STEP or a list (0:50:5)");
    cmd->add_option(
        "--yaw", args->yaw, "restoring: heading rotations [deg], A:B:STEP or a list (yaw moment)");
    cmd->add_option("--break", args->broken, "transient: line number(s) broken at t = 0")
        ->delimiter(',');
    cmd->add_option("--dt", args->time_step, "transient: time step [s] (2)");
    cmd->add_option("--duration", args->duration, "transient: duration [s] (200)");
    cmd->add_option("--point",
                    args->point,
                    "transient: X,Y[,Z] followed point in vessel axes [m] (the origin)");
    cmd->add_option("--plane",
                    args->plane_deg,
                    "layout, elevation: direction of the vertical projection plane, from north "
                    "clockwise [deg] (0)");
    cmd->add_flag("--no-curves", args->no_curves, "layout, plan, elevation: leave the curves out");
    cmd->add_option("--omega",
                    args->omega,
                    fmt::format("spectrum: angular frequencies [rad/s], A:B:STEP or a list ({})",
                                plot_default_omega));
    cmd->add_option("--broken", args->broken_static, "line number(s) broken for the analysis")
        ->delimiter(',');
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    cmd->add_option("--width", args->width, "page width [px] (by the number of panels)");
    cmd->add_option("--height", args->height, "page height [px] (by the number of panels)");
    return [args, cmd] { return run_plot(*args, *cmd); };
}

} // namespace hawser::cli
