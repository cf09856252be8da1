// Mooring-system statics of a case (manual 3.7): `hawser equilibrium`, `hawser stiffness`,
// `hawser restoring` and `hawser transient`.

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/core/units.hpp"
#include "hawser/io/case_loader.hpp"
#include "hawser/io/frequency_grid.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/mooring/moves.hpp"
#include "hawser/mooring/static_equilibrium.hpp"
#include "hawser/mooring/transient.hpp"
#include "hawser/report/equilibrium_report.hpp"
#include "hawser/report/forces_report.hpp"

namespace hawser::cli {

namespace {

constexpr int json_indent = 2;

struct CaseArgs {
    std::string case_file;
    bool json = false;
    bool csv = false;
    bool ata_off = false;
    double direction_deg = 0.0;
    std::string offsets = "0:50:5";
    std::string yaw;                 ///< heading rotations of a yaw restoring curve [deg]
    std::vector<int> broken;         ///< transient: broken at t = 0
    std::vector<int> broken_static;  ///< broken before the analysis (--broken)
    std::vector<double> reference;   ///< reference point, vessel axes [m]
    std::vector<double> point;       ///< transient: followed point, vessel axes [m]
    std::vector<double> fixed_point; ///< transient: fixed point, global [m]
    std::string keep_final;          ///< transient: mooring file of the last position
    double time_step = mooring::TimeIntegrationOptions{}.time_step;
    double duration = mooring::TimeIntegrationOptions{}.duration;
    bool rk4 = false;
};

LoadedSystem load(const CaseArgs& args) {
    return load_system(args.case_file, args.ata_off, args.broken_static);
}

int run_equilibrium(const CaseArgs& args) {
    const auto l = load(args);
    const bool six = l.system.six_dof;
    const auto e = mooring::find_equilibrium(l.system);
    const auto point = reference_point(l, args.reference);
    std::optional<mooring::ReferencePointForce> at_point;
    if (point)
        at_point = mooring::reference_point_force(e.forces.mooring, *point, l.system.initial_pose);
    if (args.json) {
        auto j = report::equilibrium_json(e, six);
        j["reference_point"] =
            at_point ? report::reference_point_json(*at_point, six) : nlohmann::json(nullptr);
        std::cout << j.dump(json_indent) << '\n';
        return e.ok() ? 0 : 1;
    }
    for (const auto& w : e.forces.environment.warnings)
        fmt::print(stderr, "warning: {}\n", w);
    std::cout << report::equilibrium_position_block(e, six) << '\n';
    if (at_point) std::cout << report::reference_point_block(*at_point, six) << '\n';
    std::cout << report::external_forces_table(
                     report::external_forces(e.forces.environment, e.solution.pose, six),
                     "ENVIRONMENTAL FORCES AT EQUILIBRIUM")
              << '\n'
              << report::line_tensions_table(e.forces.mooring) << '\n'
              << report::force_balance_table(e.forces, six);
    const auto thrusters = report::thruster_forces_table(e.forces.thrust);
    if (!thrusters.empty()) std::cout << '\n' << thrusters;
    return e.ok() ? 0 : 1;
}

int run_stiffness(const CaseArgs& args) {
    const auto l = load(args);
    const Mat6 k = mooring::positioning_stiffness(l.system, l.system.initial_pose);
    const std::vector<Eigen::Index> order = l.system.six_dof
                                                ? std::vector<Eigen::Index>{0, 1, 2, 3, 4, 5}
                                                : std::vector<Eigen::Index>{0, 1, 5};
    constexpr std::array<const char*, 6> names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    if (args.json) {
        nlohmann::json j;
        for (const auto i : order)
            j["order"].push_back(names[static_cast<std::size_t>(i)]);
        for (const auto i : order) {
            nlohmann::json row = nlohmann::json::array();
            for (const auto jx : order)
                row.push_back(k(i, jx));
            j["stiffness"].push_back(row);
        }
        std::cout << j.dump(json_indent) << '\n';
        return 0;
    }
    std::cout << " * POSITIONING SYSTEM STIFFNESS (vessel axes, about the vessel origin) *\n"
              << " Units: N/m, N/rad, N m/m, N m/rad\n";
    std::cout << fmt::format(" {:>6}", "");
    for (const auto i : order)
        std::cout << fmt::format("{:>14}", names[static_cast<std::size_t>(i)]);
    std::cout << '\n';
    for (const auto i : order) {
        std::cout << fmt::format(" {:>6}", names[static_cast<std::size_t>(i)]);
        for (const auto jx : order)
            std::cout << fmt::format("{:>14.5g}", k(i, jx));
        std::cout << '\n';
    }
    return 0;
}

double largest(const std::vector<double>& values) {
    double m = 0.0;
    for (const double v : values)
        m = std::max(m, v);
    return m;
}

/// `restoring --yaw GRID`: the moment (and forces) against the heading rotation.
/// The force and line-tension arrays of a restoring curve (the JSON, SI).
void add_curve_json(nlohmann::json& j,
                    const std::vector<mooring::PositioningPoint>& points,
                    const std::vector<mooring::LineState>& lines) {
    j["force"] = nlohmann::json::array();
    for (const auto& p : points)
        j["force"].push_back({p.force[0], p.force[1], p.force[5]});
    j["lines"] = nlohmann::json::array();
    for (std::size_t n = 0; n < lines.size(); ++n) {
        nlohmann::json tensions = nlohmann::json::array();
        for (const auto& p : points)
            tensions.push_back(p.tensions[n]);
        j["lines"].push_back({{"line", lines[n].number}, {"tension", tensions}});
    }
}

/// The CSV header's tension columns, one per line, and the end of the header.
void print_tension_columns(const std::vector<mooring::LineState>& lines) {
    for (const auto& line : lines)
        std::cout << fmt::format(",tension_line{}_N", line.number);
    std::cout << '\n';
}

int run_yaw_restoring(const CaseArgs& args, const LoadedSystem& l) {
    const auto rotations_deg = io::parse_signed_grid("--yaw", args.yaw, io::grid_limits::restoring);
    std::vector<double> rotations;
    for (const double r : rotations_deg)
        rotations.push_back(units::from_degrees(r));
    const auto points = mooring::positioning_yaw_restoring(l.system, rotations);
    int failures = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
        if (!points[k].ok) {
            ++failures;
            fmt::print(stderr, "rotation {} deg: {}\n", rotations_deg[k], points[k].message);
        }
    if (args.json) {
        nlohmann::json j = {{"rotation_deg", rotations_deg}, {"rotation", rotations}};
        add_curve_json(j, points, l.system.lines);
        std::cout << j.dump(json_indent) << '\n';
    } else if (args.csv) {
        std::cout << "rotation_deg,surge_N,sway_N,yaw_Nm";
        print_tension_columns(l.system.lines);
        for (std::size_t k = 0; k < points.size(); ++k) {
            const auto& p = points[k];
            std::cout << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}",
                                     rotations_deg[k],
                                     p.force[0],
                                     p.force[1],
                                     p.force[5]);
            for (const double t : p.tensions)
                std::cout << fmt::format(",{:.9g}", t);
            std::cout << '\n';
        }
    } else {
        std::cout << " * RESTORING MOMENT, HEADING ROTATION *\n"
                  << " Rotation (deg)   Surge (kN)    Sway (kN)    Yaw (kNm)  Max tension (kN)\n";
        for (std::size_t k = 0; k < points.size(); ++k) {
            const auto& p = points[k];
            std::cout << fmt::format(" {:>14.2f} {:>12.1f} {:>12.1f} {:>12.1f} {:>17.1f}\n",
                                     rotations_deg[k],
                                     p.force[0] / units::kN,
                                     p.force[1] / units::kN,
                                     p.force[5] / (units::kN * units::metre),
                                     largest(p.tensions) / units::kN);
        }
    }
    return failures == 0 ? 0 : 1;
}

int run_restoring(const CaseArgs& args) {
    const auto l = load(args);
    if (!args.yaw.empty()) return run_yaw_restoring(args, l);
    const auto offsets =
        io::parse_signed_grid("--offsets", args.offsets, io::grid_limits::restoring);
    const auto points =
        mooring::positioning_restoring(l.system, units::from_degrees(args.direction_deg), offsets);
    int failures = 0;
    for (const auto& p : points)
        if (!p.ok) {
            ++failures;
            fmt::print(stderr, "offset {} m: {}\n", p.offset, p.message);
        }
    if (args.json) {
        nlohmann::json j = {{"direction_deg", args.direction_deg}, {"offsets", offsets}};
        add_curve_json(j, points, l.system.lines);
        std::cout << j.dump(json_indent) << '\n';
    } else if (args.csv) {
        std::cout << "offset_m,surge_N,sway_N,yaw_Nm";
        print_tension_columns(l.system.lines);
        for (const auto& p : points) {
            std::cout << fmt::format(
                "{:.9g},{:.9g},{:.9g},{:.9g}", p.offset, p.force[0], p.force[1], p.force[5]);
            for (const double t : p.tensions)
                std::cout << fmt::format(",{:.9g}", t);
            std::cout << '\n';
        }
    } else {
        std::cout << fmt::format(" * RESTORING FORCE, OFFSET TOWARDS {:.1f} DEG *\n",
                                 args.direction_deg)
                  << "  Offset (m)   Surge (kN)    Sway (kN)    Yaw (kNm)  Max tension (kN)\n";
        for (const auto& p : points) {
            double max_tension = 0.0;
            for (const double t : p.tensions)
                max_tension = std::max(max_tension, t);
            std::cout << fmt::format(" {:>11.2f} {:>12.1f} {:>12.1f} {:>12.1f} {:>17.1f}\n",
                                     p.offset,
                                     p.force[0] / units::kN,
                                     p.force[1] / units::kN,
                                     p.force[5] / (units::kN * units::metre),
                                     max_tension / units::kN);
        }
    }
    return failures == 0 ? 0 : 1;
}

Vec3 vector_option(std::string_view option, const std::vector<double>& v) {
    if (v.empty()) return Vec3::Zero();
    const auto& c = expect_count(option, v, {2, 3});
    return {c[0], c[1], c.size() == 3 ? c[2] : 0.0};
}

/// The manual's PRINT RESULTS of TRANSIENT MOTION OF SELECTED POINT (dialogue.md 8.6).
std::string point_motion_block(const Vec3& point, const mooring::PointMotionSummary& m) {
    const Vec3& f = m.fixed_point;
    std::string text =
        fmt::format(" TRANSIENT MOTION OF POINT ({:7.2f},{:7.2f},{:7.2f}) (m) IN THE VESSEL\n",
                    point.x(),
                    point.y(),
                    point.z());
    text += " " + std::string(70, '-') + "\n";
    text += fmt::format(" Maximum offset in direction {:6.1f} deg : {:9.2f} m, after {:7.1f} s\n",
                        units::to_degrees(m.direction),
                        m.max_offset_along.value,
                        m.max_offset_along.time);
    const auto distance = [&](const char* which, const mooring::TransientExtreme& e) {
        return fmt::format(" {} distance from point ({:7.2f} m,{:7.2f} m,{:7.2f} m) : {:9.2f} m, "
                           "after {:7.1f} s\n",
                           which,
                           f.x(),
                           f.y(),
                           f.z(),
                           e.value,
                           e.time);
    };
    text += distance("Maximum", m.max_distance);
    text += distance("Minimum", m.min_distance);
    return text;
}

/// --dt and --duration, refused before anything is computed when they are not positive or ask
/// for more steps than the limit (TimeIntegrationOptions::max_steps).
mooring::TimeIntegrationOptions integration_options(const CaseArgs& args) {
    mooring::TimeIntegrationOptions o;
    o.time_step = args.time_step;
    o.duration = args.duration;
    o.integrator =
        args.rk4 ? mooring::Integrator::runge_kutta_4 : mooring::Integrator::modified_euler;
    try {
        (void)mooring::step_count(o);
    } catch (const InputError& e) {
        const auto& field = e.where().field;
        if (field == "TimeIntegrationOptions::time_step") throw invalid_value("--dt", e.what());
        if (field == "TimeIntegrationOptions::duration")
            throw invalid_value("--duration", e.what());
        throw invalid_value(
            "--duration", fmt::format("{}; give a longer --dt or a shorter --duration", e.what()));
    }
    return o;
}

int run_transient(const CaseArgs& args) {
    const auto integration = integration_options(args);
    const auto l = load(args);
    if (!l.c.vessel)
        throw InputError({l.c.file.path.string(), 0, 0},
                         "transient motion needs a vessel (its mass)");
    Mat6 mass;
    try {
        mass = mooring::virtual_mass(*l.c.vessel);
    } catch (const std::invalid_argument& e) {
        throw InputError({l.c.file.vessel->string(), 0, 0}, e.what());
    }
    mooring::TransientOptions o;
    o.broken_lines = args.broken;
    o.integration = integration;
    o.point = vector_option("--point", args.point);
    o.offset_direction = units::from_degrees(args.direction_deg);
    if (!args.fixed_point.empty()) o.fixed_point = vector_option("--fixed-point", args.fixed_point);
    // The lines break with the vessel at rest in its intact equilibrium (manual 2.5.2).
    const auto intact = mooring::find_equilibrium(l.system);
    if (!intact.ok()) {
        fmt::print(stderr, "*** Equilibrium position not found ***\n{}\n", intact.solution.message);
        return 1;
    }
    mooring::TransientResult r;
    try {
        r = mooring::simulate_transient(l.system, mass, intact.solution.pose, o);
    } catch (const std::invalid_argument& e) {
        throw InputError({}, e.what());
    }
    if (args.csv) {
        std::cout << "time_s,x1_m,x2_m,heading_deg";
        for (const int n : r.line_numbers)
            std::cout << fmt::format(",tension_line{}_N", n);
        std::cout << ",point_x1_m,point_x2_m,point_x3_m\n";
        for (std::size_t k = 0; k < r.time.size(); ++k) {
            std::cout << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}",
                                     r.time[k],
                                     r.pose[k][0],
                                     r.pose[k][1],
                                     units::to_degrees(r.pose[k][5]));
            for (const auto& line : r.tensions)
                std::cout << fmt::format(",{:.9g}", line[k]);
            std::cout << fmt::format(
                ",{:.9g},{:.9g},{:.9g}\n", r.point[k].x(), r.point[k].y(), r.point[k].z());
        }
    } else {
        std::cout << " * TRANSIENT MOTION *\n";
        std::cout << fmt::format(" Broken lines: {}\n", fmt::join(args.broken, ", "));
        std::cout << fmt::format(
            " Maximum tension ........................... : {:8.1f} kN, line {} at {:.1f} s\n",
            r.max_tension.value / units::kN,
            r.max_tension.line,
            r.max_tension.time);
        if (r.min_safety_factor.line != 0)
            std::cout << fmt::format(
                " Minimum safety factor ..................... : {:8.2f}, line {} at {:.1f} s\n",
                r.min_safety_factor.value,
                r.min_safety_factor.line,
                r.min_safety_factor.time);
        std::cout << fmt::format(
            " Maximum offset from the start ............. : {:8.2f} m at {:.1f} s\n",
            r.max_offset.value,
            r.max_offset.time);
        if (!r.time.empty())
            std::cout << '\n' << point_motion_block(o.point, r.point_motion) << '\n';
        std::cout
            << "   Time (s)  X1 (m)    X2 (m)  Heading (deg)  Max tension (kN)  Point X1 (m)  "
               "Point X2 (m)\n";
        for (std::size_t k = 0; k < r.time.size(); ++k) {
            double most = 0.0;
            for (const auto& line : r.tensions)
                most = std::max(most, line[k]);
            std::cout << fmt::format(" {:>10.1f} {:>8.2f} {:>9.2f} {:>14.2f} {:>17.1f} {:>13.2f} "
                                     "{:>13.2f}\n",
                                     r.time[k],
                                     r.pose[k][0],
                                     r.pose[k][1],
                                     units::to_degrees(r.pose[k][5]),
                                     most / units::kN,
                                     r.point[k].x(),
                                     r.point[k].y());
        }
    }
    if (!args.keep_final.empty()) {
        // The vessel remains in its last position (manual 3.7.10): the mooring file the next
        // analysis reads, with the lines placed there and the broken ones INTACT = 0.
        const auto placed = mooring::place_lines(r.lines, r.final_pose, l.system.positioning);
        io::write_mooring_file(mooring::mooring_system_at(l.c.mooring, placed, r.final_pose),
                               args.keep_final);
        fmt::print(stderr,
                   "vessel kept at its last position ({:.2f} m N, {:.2f} m E, {:.2f} deg): {}\n",
                   r.final_pose[0],
                   r.final_pose[1],
                   units::to_degrees(r.final_pose[5]),
                   args.keep_final);
    }
    if (!r.ok()) fmt::print(stderr, "{}\n", r.message);
    return r.ok() ? 0 : 1;
}

CLI::App* case_command(CLI::App& app, const char* name, const char* help, CaseArgs& args) {
    auto* cmd = app.add_subcommand(name, help);
    cmd->add_option("case", args.case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_flag("--ata-off", args.ata_off, "switch the automatic thruster assistance off");
    return cmd;
}

/// `--broken N,...`: lines broken (INTACT = 0) for the whole analysis.
void add_broken_option(CLI::App* cmd, CaseArgs& args) {
    cmd->add_option("--broken", args.broken_static, "line number(s) broken for the analysis")
        ->delimiter(',');
}

} // namespace

Runner add_equilibrium_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd = case_command(app,
                             "equilibrium",
                             "Equilibrium position of the moored vessel in the case's environment",
                             *args);
    cmd->add_flag("--json", args->json, "one JSON object, SI units");
    add_broken_option(cmd, *args);
    cmd->add_option("--reference-point",
                    args->reference,
                    "X,Y[,Z]: reference point in vessel axes [m] whose offset is reported "
                    "(default: the ATA's reference point)")
        ->delimiter(',');
    return [args] { return run_equilibrium(*args); };
}

Runner add_stiffness_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd =
        case_command(app,
                     "stiffness",
                     "Positioning-system stiffness at the vessel's position (lines and ATA)",
                     *args);
    cmd->add_flag("--json", args->json, "{\"order\": [...], \"stiffness\": [[...]]}, SI units");
    add_broken_option(cmd, *args);
    return [args] { return run_stiffness(*args); };
}

Runner add_restoring_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd = case_command(
        app, "restoring", "Restoring force of the positioning system against offset", *args);
    cmd->add_option("--direction",
                    args->direction_deg,
                    "global direction of the offsets, from north clockwise [deg]");
    auto* offsets = cmd->add_option(
        "--offsets", args->offsets, "offsets [m]: A:B:STEP or a list (default 0:50:5)");
    auto* yaw = cmd->add_option(
        "--yaw",
        args->yaw,
        "heading rotations [deg]: A:B:STEP or a list; the yaw moment against rotation");
    yaw->excludes(offsets);
    add_broken_option(cmd, *args);
    auto* json = cmd->add_flag("--json", args->json, "one JSON object, SI units");
    auto* csv = cmd->add_flag("--csv", args->csv, "CSV, SI units");
    json->excludes(csv);
    return [args] { return run_restoring(*args); };
}

Runner add_transient_command(CLI::App& app) {
    auto args = std::make_shared<CaseArgs>();
    auto* cmd = case_command(
        app, "transient", "Transient motion after lines break at the intact equilibrium", *args);
    cmd->add_option("--break", args->broken, "line number(s) broken at t = 0")->required();
    cmd->add_option("--dt", args->time_step, "time step [s] (default 2)");
    cmd->add_option("--duration", args->duration, "duration [s] (default 200)");
    cmd->add_flag("--rk4", args->rk4, "fourth-order Runge-Kutta instead of modified Euler");
    cmd->add_flag("--csv", args->csv, "time series and the point's trajectory as CSV, SI units");
    cmd->add_option("--point", args->point, "X,Y[,Z]: followed point in vessel axes [m] (origin)")
        ->delimiter(',');
    cmd->add_option("--direction",
                    args->direction_deg,
                    "global direction of the point's offset, from north clockwise [deg] (0)");
    cmd->add_option("--fixed-point",
                    args->fixed_point,
                    "N,E[,Z]: fixed global point for the distance extremes [m] (the point's start)")
        ->delimiter(',');
    cmd->add_option("--keep-final",
                    args->keep_final,
                    "OUT.mim: the vessel remains in its last position; write the mooring file "
                    "the next analysis reads");
    return [args] { return run_transient(*args); };
}

} // namespace hawser::cli
