#include "hawser/report/motion_report.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::report {

namespace {

using response::MotionResult;
using response::ResponseStatistics;
using response::SignalStatistics;

struct Component {
    const char* name; ///< in the tables
    const char* json;
    bool angle; ///< printed in degrees (else m)
};
constexpr std::array<Component, 6> components = {{{"Surge", "surge", false},
                                                  {"Sway", "sway", false},
                                                  {"Heave", "heave", false},
                                                  {"Roll", "roll", true},
                                                  {"Pitch", "pitch", true},
                                                  {"Yaw", "yaw", true}}};

constexpr int mode_width = 13;
constexpr int column_width = 12;
constexpr int motion_decimals = 3;
constexpr int period_decimals = 2;
constexpr int width_decimals = 3;
constexpr int matrix_width = 14;
constexpr int matrix_digits = 5;
constexpr int eigen_real_width = 13; // the manual's " (  -.24118E-02,  .28435E-01)"
constexpr int eigen_imag_width = 12;
constexpr double percent = 100.0;

const Component& component(std::size_t i) {
    return components.at(i);
}

/// A value in the table's unit: degrees for angles (also per s, per s^2), else as it is.
double shown(double value, bool angle) {
    return angle ? units::to_degrees(value) : value;
}

std::string cell(double value, int decimals = motion_decimals) {
    return fixed(value, column_width, decimals);
}
std::string cell(const std::optional<double>& value, int decimals = motion_decimals) {
    return value ? cell(*value, decimals) : fmt::format("{:>{}}", "-", column_width);
}
std::string blank_cell() {
    return fmt::format("{:>{}}", "-", column_width);
}
std::string heading_cell(std::string_view text) {
    return fmt::format("{:>{}}", text, column_width);
}

std::string unit_of(bool angle, int derivative) {
    constexpr std::array<const char*, 3> metres = {"m", "m/s", "m/s2"};
    constexpr std::array<const char*, 3> degrees = {"deg", "deg/s", "deg/s2"};
    return angle ? degrees.at(static_cast<std::size_t>(derivative))
                 : metres.at(static_cast<std::size_t>(derivative));
}

std::string mode_cell(std::string_view name, std::string_view unit) {
    return fmt::format(" {:<{}}", fmt::format("{} ({})", name, unit), mode_width);
}

/// "expected", "most probable", "q = 0.90": the short name of a statistic for a heading.
std::string statistic_heading(const response::StatisticalParameters& s) {
    switch (s.statistic) {
    case response::ExtremeStatistic::expected:
        return "(expected)";
    case response::ExtremeStatistic::most_probable:
        return "(most prob.)";
    case response::ExtremeStatistic::quantile:
        return fmt::format("(q = {:.2f})", s.quantile);
    }
    return {};
}

/// "Maxima: Expected" as the manual's footers (dialogue.md 8.2).
std::string maxima_footer(const response::StatisticalParameters& s) {
    switch (s.statistic) {
    case response::ExtremeStatistic::expected:
        return " Maxima: Expected\n";
    case response::ExtremeStatistic::most_probable:
        return " Maxima: Most probable\n";
    case response::ExtremeStatistic::quantile:
        return fmt::format(" Maxima: Quantile, q = {:.2f}\n", s.quantile);
    }
    return {};
}

std::string_view extreme_word(response::ExtremeStatistic s) {
    switch (s) {
    case response::ExtremeStatistic::expected:
        return "expected";
    case response::ExtremeStatistic::most_probable:
        return "most_probable";
    case response::ExtremeStatistic::quantile:
        return "quantile";
    }
    return {};
}

std::string_view lf_extremes_word(response::LfExtremeChoice c) {
    return c == response::LfExtremeChoice::rayleigh ? "rayleigh" : "non_gaussian";
}

std::string_view coupling_word(response::LinearisationCoupling c) {
    return c == response::LinearisationCoupling::joint ? "joint" : "separate";
}

/// A few-cycles extreme (N < e, decisions D-40) gets a star.
std::string extreme_cell(const response::ExtremeValue& e, bool angle, bool& starred) {
    const bool few = e.status == response::ExtremeStatus::few_cycles;
    starred = starred || few;
    std::string text = cell(shown(e.value, angle));
    return few ? text + "*" : text + " ";
}

std::string few_cycles_footer(bool starred) {
    return starred ? " * fewer than e zero up-crossings in the duration: the maximum is taken "
                     "at N = e (decisions D-40)\n"
                   : std::string{};
}

std::string signal_row(
    std::string_view name, bool angle, int derivative, const SignalStatistics& s, bool& starred) {
    std::string row = mode_cell(name, unit_of(angle, derivative));
    row += cell(shown(s.sigma, angle));
    row += cell(shown(s.significant, angle));
    row += extreme_cell(s.extreme, angle, starred);
    row += cell(s.zero_crossing_period, period_decimals);
    row += cell(s.spectral_width, width_decimals);
    return row + '\n';
}

const SignalStatistics& wf_signal(const response::WfResponseStatistics& s, int derivative) {
    if (derivative == 1) return s.velocity;
    if (derivative == 2) return s.acceleration;
    return s.position;
}

bool any_wf(const MotionResult& r) {
    for (const auto& c : r.components)
        if (c.wf) return true;
    return false;
}

bool any_lf(const MotionResult& r) {
    for (const auto& c : r.components)
        if (c.lf) return true;
    return false;
}

std::string lf_failure_lines(const MotionResult& r) {
    if (!r.lf) return " *** LF motion not computed ***\n";
    return fmt::format(" *** LF analysis failed ({}) ***\n {}\n",
                       to_string(r.lf->status),
                       r.lf->message.empty() ? std::string("no message") : r.lf->message);
}

/// WF max, LF max and total of one response in `unit`, "-" for an absent part.
std::string combined_cells(const ResponseStatistics& s, bool angle) {
    std::string text;
    text += s.wf ? cell(shown(s.wf->position.sigma, angle)) : blank_cell();
    text += s.wf ? cell(shown(s.wf->position.extreme.value, angle)) : blank_cell();
    text += s.lf ? cell(shown(s.lf->sigma, angle)) : blank_cell();
    text += s.lf ? cell(shown(s.lf->max, angle)) : blank_cell();
    text += s.total_max ? cell(shown(*s.total_max, angle)) : blank_cell();
    return text;
}

std::string combined_heading() {
    return heading_cell("StD WF") + heading_cell("Max WF") + heading_cell("StD LF") +
           heading_cell("Max LF") + heading_cell("Max total") + '\n';
}

std::string
matrix_text(std::string_view title, const Eigen::MatrixXd& m, const std::vector<int>& dofs) {
    std::string text = fmt::format(" {}\n", title);
    if (m.size() == 0) return text + "   (not available)\n";
    if (m.isZero(0.0)) return text + "   (zero)\n";
    text += fmt::format(" {:<8}", "");
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
        const auto dof =
            j < static_cast<Eigen::Index>(dofs.size())
                ? component(static_cast<std::size_t>(dofs[static_cast<std::size_t>(j)])).name
                : "?";
        text += fmt::format("{:>{}}", dof, matrix_width);
    }
    text += '\n';
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        const auto dof =
            i < static_cast<Eigen::Index>(dofs.size())
                ? component(static_cast<std::size_t>(dofs[static_cast<std::size_t>(i)])).name
                : "?";
        text += fmt::format(" {:<8}", dof);
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            text += fmt::format("{:>{}.{}e}",
                                m(i, j) + 0.0, // no "-0.0000e+00"
                                matrix_width,
                                matrix_digits - 1);
        text += '\n';
    }
    return text;
}

std::string complex_pair(std::complex<double> z) {
    return fmt::format(
        " ({},{})", fortran_e(z.real(), eigen_real_width), fortran_e(z.imag(), eigen_imag_width));
}

// --- JSON ---------------------------------------------------------------------------------

nlohmann::json wf_json(const response::WfResponseStatistics& s) {
    return {{"std", s.position.sigma},
            {"std_velocity", s.velocity.sigma},
            {"std_acceleration", s.acceleration.sigma},
            {"significant", s.position.significant},
            {"Tz", optional_json(s.position.zero_crossing_period)},
            {"max", s.position.extreme.value}};
}

nlohmann::json wf_details_json(const response::WfResponseStatistics& s) {
    return {{"spectral_width", s.position.spectral_width},
            {"Tz_velocity", optional_json(s.velocity.zero_crossing_period)},
            {"max_velocity", s.velocity.extreme.value},
            {"max_acceleration", s.acceleration.extreme.value},
            {"cycles", s.position.extreme.cycles},
            {"max_status", std::string(to_string(s.position.extreme.status))},
            {"moments", s.moments.m}};
}

nlohmann::json lf_json(const response::LfResponseStatistics& s) {
    return {{"std", s.sigma},
            {"std_wave", s.wave.sigma},
            {"std_wind", s.wind.sigma},
            {"significant", s.significant},
            {"Tz", optional_json(s.zero_crossing_period)},
            {"max_rayleigh", s.max_rayleigh},
            {"max_non_gaussian", s.max_non_gaussian},
            {"max", s.max}};
}

nlohmann::json lf_details_json(const response::LfResponseStatistics& s) {
    const auto& g = s.non_gaussian;
    return {{"Tz_wave", optional_json(s.wave.zero_crossing_period)},
            {"Tz_wind", optional_json(s.wind.zero_crossing_period)},
            {"max_wave_rayleigh", s.wave.extreme.value},
            {"max_wind", s.wind.extreme.value},
            {"max_wave_non_gaussian", g.extreme.value},
            {"non_gaussian_method", std::string(to_string(g.method))},
            {"non_gaussian_message", g.extreme.message},
            {"bandwidth_ratio", g.bandwidth_ratio},
            {"excursions", g.excursions},
            {"force_bandwidth", s.force_bandwidth},
            {"response_bandwidth", s.response_bandwidth}};
}

/// {"wf": {...} | null, "lf": {...} | null, "max": total | null}.
nlohmann::json response_json(const ResponseStatistics& s) {
    return {{"wf", s.wf ? wf_json(*s.wf) : nlohmann::json(nullptr)},
            {"lf", s.lf ? lf_json(*s.lf) : nlohmann::json(nullptr)},
            {"max", optional_json(s.total_max)}};
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            row.push_back(m(i, j));
        rows.push_back(row);
    }
    return rows;
}

nlohmann::json vector_json(const Eigen::VectorXd& v) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.push_back(v[i]);
    return a;
}

nlohmann::json dofs_json(const std::vector<int>& dofs) {
    nlohmann::json a = nlohmann::json::array();
    for (const int d : dofs)
        a.push_back(component(static_cast<std::size_t>(d)).json);
    return a;
}

} // namespace

std::string fortran_e(double value, int width, int digits) {
    std::string text;
    if (!std::isfinite(value)) {
        text = fmt::format("{}", value);
    } else {
        const double magnitude = std::abs(value);
        int exponent = 0;
        long long mantissa = 0;
        const double scale = std::pow(10.0, digits);
        if (magnitude > 0.0) {
            exponent = static_cast<int>(std::floor(std::log10(magnitude))) + 1;
            mantissa = std::llround(magnitude / std::pow(10.0, exponent) * scale);
            if (mantissa >= static_cast<long long>(scale)) { // 0.999995 rounds to 1.00000
                mantissa /= 10;
                ++exponent;
            } else if (mantissa < static_cast<long long>(scale / 10.0)) { // log10 rounded up
                mantissa = std::llround(magnitude / std::pow(10.0, exponent - 1) * scale);
                --exponent;
            }
        }
        text = fmt::format("{}.{:0{}d}E{}{:02d}",
                           value < 0.0 && mantissa != 0 ? "-" : "",
                           mantissa,
                           digits,
                           exponent < 0 ? '-' : '+',
                           std::abs(exponent));
    }
    return fmt::format("{:>{}}", text, width);
}

std::string wave_drift_damping_label(const loads::EnvironmentForceOptions& options) {
    if (!options.interaction.drift_damping) return "none";
    if (options.drift_damping_source == loads::DriftDampingSource::aranha)
        return fmt::format("Aranha (L = {:.1f} m)", options.ship_length);
    return "vessel data";
}

std::string motion_options_block(const MotionResult& r, const MotionReportOptions& options) {
    const auto& o = r.options;
    const auto& s = o.statistics;
    std::string text = title_block("MOTION ANALYSIS");
    text += labelled_line("Degrees of freedom", r.dof.six() ? "6" : "3 (surge, sway, yaw)");
    text += labelled_line("Motion computed",
                          o.wf && o.lf ? "WF + LF"
                          : o.wf       ? "WF"
                          : o.lf       ? "LF"
                                       : "none");
    text += labelled_value("Duration of short term statistics", s.duration / units::hour, "h");
    text += labelled_line("Maxima",
                          s.statistic == response::ExtremeStatistic::quantile
                              ? fmt::format("Quantile, q = {:.3g}", s.quantile)
                          : s.statistic == response::ExtremeStatistic::most_probable
                              ? std::string("Most probable")
                              : std::string("Expected"));
    if (o.lf) {
        text += labelled_line("LF motion extremes",
                              o.lf_extremes == response::LfExtremeChoice::rayleigh
                                  ? "Rayleigh"
                                  : "Non-Rayleigh (Stansberg-type (reconstructed))");
        const int points =
            r.lf ? r.lf->gauss_hermite_points : o.lf_analysis.linearisation.quadrature.points;
        text += labelled_line("Gauss-Hermite points (LF linearisation)",
                              fmt::format("{} per dimension, {} pose and velocity",
                                          points,
                                          coupling_word(o.lf_analysis.linearisation.coupling)));
        if (!options.wave_drift_damping.empty())
            text += labelled_line("Wave-drift damping", options.wave_drift_damping);
        const auto& g = o.lf_analysis.grid;
        text += labelled_line("LF frequency grid",
                              r.lf && !r.lf->response.omega.empty()
                                  ? fmt::format("0 - {:.3f} rad/s, {} points ({} base intervals{})",
                                                g.omega_max,
                                                r.lf->response.omega.size(),
                                                g.base_points,
                                                g.refine ? ", refined at the modes" : "")
                                  : fmt::format("0 - {:.3f} rad/s, {} base intervals{}",
                                                g.omega_max,
                                                g.base_points,
                                                g.refine ? ", refined at the modes" : ""));
        text += labelled_line("LF iteration",
                              fmt::format("tolerance {:.1e}, at most {} iterations",
                                          o.lf_analysis.tolerance,
                                          o.lf_analysis.max_iterations));
    }
    if (o.wf) {
        if (r.wf_grid)
            text +=
                labelled_line("WF frequency grid",
                              fmt::format("{:.3f} - {:.3f} rad/s, {} points, wave components: {}",
                                          r.wf_grid->omega_min,
                                          r.wf_grid->omega_max,
                                          r.wf_grid->frequencies,
                                          r.wf_grid->components));
        else
            text +=
                labelled_line("WF frequency grid", fmt::format("{} points", o.wf_grid.frequencies));
        if (r.wf_grid && r.wf_grid->energy_outside_grid > 0.0)
            text += labelled_value(
                "Wave energy outside the WF grid", percent * r.wf_grid->energy_outside_grid, "%");
    }
    if (o.point) {
        text += labelled_line(
            "Response point (vessel axes)",
            fmt::format("{:.2f}, {:.2f}, {:.2f} m", (*o.point)[0], (*o.point)[1], (*o.point)[2]));
        if (o.direction)
            text += labelled_value("Direction in vessel", units::to_degrees(*o.direction), "deg");
    }
    if (r.specific_force) text += labelled_value("Gravity (specific force)", r.gravity, "m/s2");
    text += '\n' + title_block("MEAN POSITION");
    const Vec6& p = r.mean_pose;
    text += labelled_value("Position X1 (north)", p[0], "m");
    text += labelled_value("Position X2 (east)", p[1], "m");
    if (r.dof.six()) {
        text += labelled_value("Position X3 (down)", p[2], "m");
        text += labelled_value("Roll", units::to_degrees(p[3]), "deg");
        text += labelled_value("Pitch", units::to_degrees(p[4]), "deg");
    }
    text += labelled_value("Heading", units::to_degrees(p[5]), "deg");
    text += " Motion statistics are offsets from this mean position, in vessel axes.\n";
    for (const auto& w : r.warnings)
        text += fmt::format(" Warning: {}\n", w);
    return text;
}

std::string wf_derivative_table(const MotionResult& r, int derivative) {
    if (!any_wf(r)) return {};
    constexpr std::array<const char*, 3> titles = {
        "WF MOTION", "WF MOTION. VELOCITY", "WF MOTION. ACCELERATION"};
    std::string text = title_block(titles.at(static_cast<std::size_t>(derivative)));
    text += fmt::format(" {:<{}}", "Mode", mode_width) + heading_cell("Std. dev.") +
            heading_cell("Significant") + heading_cell("Maximum") + " " +
            heading_cell("Mean period") + heading_cell("Spectral") + '\n';
    text += fmt::format(" {:<{}}", "", mode_width) + heading_cell("") + heading_cell("amplitude") +
            heading_cell(statistic_heading(r.options.statistics)) + " " + heading_cell("Tz (s)") +
            heading_cell("width") + '\n';
    bool starred = false;
    for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = r.components.at(i);
        if (!c.wf) continue;
        text += signal_row(component(i).name,
                           component(i).angle,
                           derivative,
                           wf_signal(*c.wf, derivative),
                           starred);
    }
    text += maxima_footer(r.options.statistics);
    text += few_cycles_footer(starred);
    return text;
}

std::string wf_motion_table(const MotionResult& r) {
    return wf_derivative_table(r, 0);
}

std::string lf_motion_table(const MotionResult& r) {
    if (!r.options.lf) return {};
    std::string text = title_block("LF MOTION");
    if (r.lf && !r.lf->ok()) text += lf_failure_lines(r);
    if (!any_lf(r)) return r.lf ? text : text + lf_failure_lines(r);
    text += fmt::format(" {:<{}}", "Mode", mode_width) + heading_cell("StD total") +
            heading_cell("StD wave") + heading_cell("StD wind") + heading_cell("Significant") +
            heading_cell("Mean period") + heading_cell("Max") + " " + heading_cell("Max non-") +
            " " + heading_cell("Max") + '\n';
    text += fmt::format(" {:<{}}", "", mode_width) + heading_cell("") + heading_cell("") +
            heading_cell("") + heading_cell("amplitude") + heading_cell("Tz (s)") +
            heading_cell("Rayleigh") + " " + heading_cell("Gaussian") + " " +
            heading_cell(statistic_heading(r.options.statistics)) + '\n';
    bool fell_back = false;
    for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = r.components.at(i);
        if (!c.lf) continue;
        const auto& s = *c.lf;
        const bool angle = component(i).angle;
        const bool rayleigh = s.non_gaussian.method == response::LfExtremeMethod::rayleigh;
        fell_back = fell_back || rayleigh;
        text += mode_cell(component(i).name, unit_of(angle, 0));
        text += cell(shown(s.sigma, angle)) + cell(shown(s.wave.sigma, angle)) +
                cell(shown(s.wind.sigma, angle)) + cell(shown(s.significant, angle)) +
                cell(s.zero_crossing_period, period_decimals) + cell(shown(s.max_rayleigh, angle)) +
                " " + cell(shown(s.max_non_gaussian, angle)) + (rayleigh ? "R" : " ") +
                cell(shown(s.max, angle)) + '\n';
    }
    text += r.options.lf_extremes == response::LfExtremeChoice::rayleigh
                ? " Max LF: Rayleigh based\n"
                : " Max LF: Non-Rayleigh based (wave part Stansberg-type (reconstructed), wind "
                  "part Rayleigh, combined by (2.63))\n";
    text += maxima_footer(r.options.statistics);
    if (fell_back)
        text += " R: too few LF excursions for the Stansberg-type extreme; Rayleigh used for the "
                "wave part\n";
    return text;
}

std::string total_motion_table(const MotionResult& r) {
    bool any = false;
    for (const auto& c : r.components)
        any = any || c.total_max.has_value();
    if (!any) return {};
    std::string text = title_block("WF + LF MOTION");
    text += fmt::format(" {:<{}}", "Mode", mode_width) + combined_heading();
    for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = r.components.at(i);
        if (!c.total_max) continue;
        text += mode_cell(component(i).name, unit_of(component(i).angle, 0)) +
                combined_cells(c, component(i).angle) + '\n';
    }
    text += " Max total (2.64): max(2 StD LF + Max WF, 2 StD WF + Max LF), from the mean "
            "position\n";
    text += maxima_footer(r.options.statistics);
    return text;
}

std::string point_motion_table(const MotionResult& r) {
    if (!r.options.point) return {};
    const Vec3& p = *r.options.point;
    std::string text = title_block(
        fmt::format("MOTION OF POINT ({:.2f}, {:.2f}, {:.2f}) m, VESSEL AXES", p[0], p[1], p[2]));
    text += fmt::format(" {:<{}}", "Motion", mode_width) + combined_heading();
    for (std::size_t i = 0; i < r.point.size(); ++i)
        text += mode_cell(component(i).name, "m") + combined_cells(r.point.at(i), false) + '\n';
    if (r.point_along_direction && r.options.direction)
        text += fmt::format(" {:<{}}",
                            fmt::format("{:.1f} deg (m)", units::to_degrees(*r.options.direction)),
                            mode_width) +
                combined_cells(*r.point_along_direction, false) + '\n';
    text += maxima_footer(r.options.statistics);
    return text;
}

std::string fairlead_motion_table(const MotionResult& r) {
    if (r.fairleads.empty()) return {};
    std::string text = title_block("FAIRLEAD MOTION ALONG THE LINE (m)");
    text += fmt::format(" {:>4} {:>10}", "Line", "Dir. (deg)") + combined_heading();
    for (const auto& f : r.fairleads)
        text += fmt::format(" {:>4} {}", f.line, fixed(units::to_degrees(f.direction), 10, 1)) +
                combined_cells(f.motion, false) + '\n';
    text += " Direction: horizontal, towards the anchor, vessel axes\n";
    text += maxima_footer(r.options.statistics);
    return text;
}

std::string specific_force_table(const MotionResult& r) {
    if (!r.specific_force) return {};
    std::string text = title_block("SPECIFIC FORCE (m/s2), VARYING PART");
    if (r.options.point) {
        const Vec3& p = *r.options.point;
        text += fmt::format(" Point in vessel ({:.2f}, {:.2f}, {:.2f}) m\n", p[0], p[1], p[2]);
    } else {
        text += " At the vessel origin\n";
    }
    text += fmt::format(" {:<{}}", "Direction", mode_width) + heading_cell("Std. dev.") +
            heading_cell("StD WF") + heading_cell("StD LF") + heading_cell("Mean period") +
            heading_cell("Maximum") + '\n';
    const auto statistic = (*r.specific_force)[0].extreme.statistic;
    response::StatisticalParameters named = r.options.statistics;
    named.statistic = statistic;
    text += fmt::format(" {:<{}}", "", mode_width) + heading_cell("") + heading_cell("") +
            heading_cell("") + heading_cell("Tz (s)") + heading_cell(statistic_heading(named)) +
            '\n';
    bool starred = false;
    for (std::size_t i = 0; i < r.specific_force->size(); ++i) {
        const auto& s = r.specific_force->at(i);
        text += fmt::format(" {:<{}}", component(i).name, mode_width) + cell(s.sigma) +
                cell(s.sigma_wf) + cell(s.sigma_lf) +
                cell(s.zero_crossing_period, period_decimals) +
                extreme_cell(s.extreme, false, starred) + '\n';
    }
    text += few_cycles_footer(starred);
    return text;
}

std::string lf_matrices_block(const response::LfAnalysis& lf) {
    std::string text = title_block("LF MODEL MATRICES");
    text += " Vessel axes at the mean position; SI: kg, kg m, kg m^2 (M); N s/m, N s, N m s/rad "
            "(C); N/m, N, N m/rad (K)\n";
    const auto& d = lf.dofs;
    const auto& p = lf.parts;
    text += matrix_text("Mass matrix M (mass + zero-frequency added mass)", lf.model.M, d);
    text += matrix_text("  structural mass", p.mass, d);
    text += matrix_text("  added mass (zero frequency)", p.added_mass, d);
    text += matrix_text("Damping matrix C (linearised)", lf.model.C, d);
    text += matrix_text("  current and vessel damping (linearised)", p.damping, d);
    text += matrix_text("  wave-drift damping", p.wave_drift_damping, d);
    text += matrix_text("  ATA damping G_V", p.ata_damping, d);
    text += matrix_text("Stiffness matrix K (linearised)", lf.model.K, d);
    text += matrix_text("  lines (linearised)", p.lines, d);
    text += matrix_text("  environment (tangent of the mean forces)", p.environment, d);
    text += matrix_text("  hydrostatics", p.hydrostatic, d);
    text += matrix_text("  ATA stiffness G_P", p.ata_stiffness, d);
    return text;
}

std::string lf_modes_lines(const response::LfEigensystem& e) {
    std::string text = "  No.  Natural period (s)  Damping ratio\n";
    for (std::size_t i = 0; i < e.modes.size(); ++i) {
        const auto& m = e.modes[i];
        text += fmt::format(" {:>4}  {:>18}  {:>13.4f}\n",
                            i + 1,
                            m.natural_period ? fixed(*m.natural_period, 18, 2) : "-",
                            m.damping_ratio);
    }
    if (!e.modes.empty() && !e.stable)
        text += " The LF model is unstable: an eigenvalue has a real part >= 0\n";
    return text;
}

std::string lf_modes_table(const response::LfEigensystem& e) {
    std::string text = title_block("LF MODES");
    if (!e.ok())
        text += fmt::format(" Eigensystem not found ({}): {}\n", to_string(e.status), e.message);
    return text + lf_modes_lines(e);
}

std::string eigensystem_block(const response::LfEigensystem& e, bool eigenvectors) {
    std::string text = " *** Eigenvalues ***\n\n";
    if (!e.ok())
        text += fmt::format(" Eigensystem not found ({}): {}\n", to_string(e.status), e.message);
    for (const auto& m : e.modes)
        text += complex_pair(m.eigenvalue) + '\n';
    if (eigenvectors) {
        text += "\n *** Eigenvectors ***\n";
        for (std::size_t i = 0; i < e.modes.size(); ++i) {
            text += fmt::format("\n Eigenvector {:>3}\n", i + 1);
            const auto& v = e.modes[i].eigenvector;
            for (Eigen::Index k = 0; k < v.size(); ++k)
                text += complex_pair(v[k]) + '\n';
        }
    }
    return text + '\n' + lf_modes_lines(e);
}

std::string lf_iteration_table(const response::LfAnalysis& lf) {
    std::string text = title_block("LF ITERATIONS");
    // Two heading rows: the DOF, then the unit of the position or the velocity column.
    std::string names = fmt::format(" {:>4}", "It.");
    std::string units_row = fmt::format(" {:>4}", "");
    for (const int derivative : {0, 1})
        for (const int d : lf.dofs) {
            const auto& c = component(static_cast<std::size_t>(d));
            names += heading_cell(c.name);
            units_row += heading_cell(fmt::format("({})", unit_of(c.angle, derivative)));
        }
    text += names + heading_cell("Change") + '\n' + units_row + '\n';
    for (std::size_t k = 0; k < lf.history.size(); ++k) {
        const auto& h = lf.history[k];
        text += fmt::format(" {:>4}", k + 1);
        for (std::size_t i = 0; i < lf.dofs.size(); ++i) {
            const bool angle = component(static_cast<std::size_t>(lf.dofs[i])).angle;
            const auto j = static_cast<Eigen::Index>(i);
            text += j < h.sigma_x.size() ? cell(shown(h.sigma_x[j], angle), 4) : blank_cell();
        }
        for (std::size_t i = 0; i < lf.dofs.size(); ++i) {
            const bool angle = component(static_cast<std::size_t>(lf.dofs[i])).angle;
            const auto j = static_cast<Eigen::Index>(i);
            text += j < h.sigma_v.size() ? cell(shown(h.sigma_v[j], angle), 4) : blank_cell();
        }
        text += k == 0 ? blank_cell() : fmt::format("{:>{}.2e}", h.change, column_width);
        text += h.relaxed ? " relaxed\n" : "\n";
    }
    text += " Standard deviations of the LF position and velocity (waves + wind); step 1 is the "
            "tangent model\n";
    text += labelled_line("LF iteration", std::string(to_string(lf.status)));
    text += labelled_line("Iterations / last relative change",
                          fmt::format("{} / {:.2e}", lf.iterations, lf.residual));
    text += labelled_line("Force evaluations (lines, damping)",
                          fmt::format("{}", lf.force_evaluations));
    if (!lf.ok() && !lf.message.empty()) text += fmt::format(" {}\n", lf.message);
    for (const auto& w : lf.warnings)
        text += fmt::format(" Warning: {}\n", w);
    return text;
}

std::string motion_report(const MotionResult& r, const MotionReportOptions& options) {
    std::string text = motion_options_block(r, options);
    const auto add = [&text](const std::string& part) {
        if (!part.empty()) text += '\n' + part;
    };
    add(wf_motion_table(r));
    if (options.velocity) add(wf_derivative_table(r, 1));
    if (options.acceleration) add(wf_derivative_table(r, 2));
    add(lf_motion_table(r));
    add(total_motion_table(r));
    add(point_motion_table(r));
    add(fairlead_motion_table(r));
    add(specific_force_table(r));
    if (r.lf) {
        if (options.matrices) {
            add(lf_matrices_block(*r.lf));
            add(eigensystem_block(r.lf->response.eigensystem, true));
        } else {
            add(lf_modes_table(r.lf->response.eigensystem));
        }
        add(lf_iteration_table(*r.lf));
    }
    return text;
}

std::string lf_not_converged(const MotionResult& r) {
    if (!r.lf || r.lf->ok()) return {};
    return fmt::format(
        "LF analysis did not converge ({}): {}\n", to_string(r.lf->status), r.lf->message);
}

nlohmann::json motion_json(const MotionResult& r,
                           const MotionReportOptions& options,
                           const mooring::Equilibrium* equilibrium) {
    const auto& o = r.options;
    nlohmann::json j;
    j["equilibrium"] = equilibrium
                           ? nlohmann::json{{"converged", equilibrium->ok()},
                                            {"iterations", equilibrium->solution.iterations},
                                            {"residual", equilibrium->solution.residual_norm}}
                           : nlohmann::json(nullptr);
    nlohmann::json wf = nlohmann::json::object();
    nlohmann::json wf_details = nlohmann::json::object();
    nlohmann::json lf = nlohmann::json::object();
    nlohmann::json lf_details = nlohmann::json::object();
    nlohmann::json total = nlohmann::json::object();
    for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = r.components.at(i);
        const char* name = component(i).json;
        if (c.wf) {
            wf[name] = wf_json(*c.wf);
            wf_details[name] = wf_details_json(*c.wf);
        }
        if (c.lf) {
            lf[name] = lf_json(*c.lf);
            lf_details[name] = lf_details_json(*c.lf);
        }
        if (c.total_max) total[name] = {{"max", *c.total_max}};
    }
    j["wf"] = o.wf && any_wf(r) ? wf : nlohmann::json(nullptr);
    j["lf"] = o.lf && any_lf(r) ? lf : nlohmann::json(nullptr);
    nlohmann::json eigen = nlohmann::json::array();
    if (r.lf)
        for (const auto& m : r.lf->response.eigensystem.modes)
            eigen.push_back({{"real", m.eigenvalue.real()},
                             {"imag", m.eigenvalue.imag()},
                             {"period", optional_json(m.natural_period)},
                             {"damping_ratio", m.damping_ratio}});
    j["lf_eigen"] = eigen;
    j["total"] = total;
    j["options"] = {
        {"wf", o.wf},
        {"lf", o.lf},
        {"duration", o.statistics.duration},
        {"extreme", std::string(extreme_word(o.statistics.statistic))},
        {"quantile", o.statistics.quantile},
        {"lf_extremes", std::string(lf_extremes_word(o.lf_extremes))},
        {"gauss_hermite_points",
         r.lf ? r.lf->gauss_hermite_points : o.lf_analysis.linearisation.quadrature.points},
        {"linearisation_coupling",
         std::string(coupling_word(o.lf_analysis.linearisation.coupling))},
        {"wf_frequencies", o.wf_grid.frequencies},
        {"lf_max_iterations", o.lf_analysis.max_iterations},
        {"lf_tolerance", o.lf_analysis.tolerance},
        {"lf_omega_max", o.lf_analysis.grid.omega_max},
        {"lf_base_points", o.lf_analysis.grid.base_points},
        {"point", o.point ? vec3_json(*o.point) : nlohmann::json(nullptr)},
        {"direction", optional_json(o.direction)},
        {"wave_drift_damping",
         options.wave_drift_damping.empty() ? nlohmann::json(nullptr)
                                            : nlohmann::json(options.wave_drift_damping)},
        {"gravity", r.gravity}};
    j["six_dof"] = r.dof.six();
    j["mean_pose"] = pose_json(r.mean_pose);
    j["wf_details"] = wf_details;
    j["lf_details"] = lf_details;
    if (r.wf_grid)
        j["wf_grid"] = {{"omega_min", r.wf_grid->omega_min},
                        {"omega_max", r.wf_grid->omega_max},
                        {"d_omega", r.wf_grid->d_omega},
                        {"frequencies", r.wf_grid->frequencies},
                        {"components", r.wf_grid->components},
                        {"energy_outside_grid", r.wf_grid->energy_outside_grid}};
    else
        j["wf_grid"] = nullptr;
    if (r.lf) {
        const auto& a = *r.lf;
        j["lf_status"] = {{"status", std::string(to_string(a.status))},
                          {"converged", a.ok()},
                          {"message", a.message},
                          {"iterations", a.iterations},
                          {"residual", a.residual},
                          {"force_evaluations", a.force_evaluations},
                          {"grid_points", a.response.omega.size()},
                          {"stable", a.response.eigensystem.stable},
                          {"dofs", dofs_json(a.dofs)}};
        nlohmann::json history = nlohmann::json::array();
        for (const auto& h : a.history)
            history.push_back({{"sigma_x", vector_json(h.sigma_x)},
                               {"sigma_v", vector_json(h.sigma_v)},
                               {"change", h.change},
                               {"relaxed", h.relaxed}});
        j["lf_iterations"] = history;
    } else {
        j["lf_status"] = nullptr;
        j["lf_iterations"] = nlohmann::json::array();
    }
    if (o.point) {
        nlohmann::json point = {{"position", vec3_json(*o.point)}};
        for (std::size_t i = 0; i < r.point.size(); ++i)
            point[component(i).json] = response_json(r.point.at(i));
        j["point"] = point;
    } else {
        j["point"] = nullptr;
    }
    if (r.point_along_direction && o.direction)
        j["direction"] = {{"direction", *o.direction},
                          {"motion", response_json(*r.point_along_direction)}};
    else
        j["direction"] = nullptr;
    nlohmann::json fairleads = nlohmann::json::array();
    for (const auto& f : r.fairleads) {
        nlohmann::json entry = response_json(f.motion);
        entry["line"] = f.line;
        entry["point"] = vec3_json(f.point);
        entry["direction"] = f.direction;
        fairleads.push_back(entry);
    }
    j["fairleads"] = fairleads;
    if (r.specific_force) {
        nlohmann::json s = nlohmann::json::object();
        for (std::size_t i = 0; i < r.specific_force->size(); ++i) {
            const auto& f = r.specific_force->at(i);
            s[component(i).json] = {{"std", f.sigma},
                                    {"std_wf", f.sigma_wf},
                                    {"std_lf", f.sigma_lf},
                                    {"Tz", optional_json(f.zero_crossing_period)},
                                    {"max", f.extreme.value}};
        }
        j["specific_force"] = s;
    } else {
        j["specific_force"] = nullptr;
    }
    j["warnings"] = r.warnings;
    if (options.matrices && r.lf) {
        const auto& a = *r.lf;
        const auto& parts = a.parts;
        nlohmann::json vectors = nlohmann::json::array();
        for (const auto& m : a.response.eigensystem.modes) {
            nlohmann::json v = nlohmann::json::array();
            for (Eigen::Index k = 0; k < m.eigenvector.size(); ++k)
                v.push_back({{"real", m.eigenvector[k].real()}, {"imag", m.eigenvector[k].imag()}});
            vectors.push_back(v);
        }
        j["matrices"] = {{"dofs", dofs_json(a.dofs)},
                         {"M", matrix_json(a.model.M)},
                         {"C", matrix_json(a.model.C)},
                         {"K", matrix_json(a.model.K)},
                         {"parts",
                          {{"mass", matrix_json(parts.mass)},
                           {"added_mass", matrix_json(parts.added_mass)},
                           {"lines", matrix_json(parts.lines)},
                           {"environment", matrix_json(parts.environment)},
                           {"hydrostatic", matrix_json(parts.hydrostatic)},
                           {"ata_stiffness", matrix_json(parts.ata_stiffness)},
                           {"damping", matrix_json(parts.damping)},
                           {"wave_drift_damping", matrix_json(parts.wave_drift_damping)},
                           {"ata_damping", matrix_json(parts.ata_damping)}}},
                         {"eigenvectors", vectors}};
    }
    return j;
}

} // namespace hawser::report
