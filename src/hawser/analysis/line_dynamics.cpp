#include "hawser/analysis/line_dynamics.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hawser/core/error.hpp"
#include "hawser/line/fem_statics.hpp"
#include "hawser/linedyn/sam.hpp"
#include "hawser/linedyn/sam_harmonic.hpp"
#include "hawser/mooring/line_state.hpp"

namespace hawser::analysis {

namespace {

using linedyn::Complex;

void line_dynamics_check(const LineDynamicsRequest& r) {
    if (!(r.amplitude > 0.0) || !std::isfinite(r.amplitude))
        throw invalid_value("amplitude",
                            fmt::format("must be finite and > 0 m, found {}", r.amplitude));
    if (r.omega.empty() && (!(r.period > 0.0) || !std::isfinite(r.period)))
        throw invalid_value("period", fmt::format("must be finite and > 0 s, found {}", r.period));
    for (const double w : r.omega)
        if (!(w > 0.0) || !std::isfinite(w))
            throw invalid_value(
                "transfer-function",
                fmt::format("frequencies must be finite and > 0 rad/s, found {}", w));
}

void fail(LineDynamicsAnswer& a, SolveStatus status, const std::string& message) {
    a.status = status;
    a.message = fmt::format("line {}: {}", a.line, message);
}

void fem_answer(LineDynamicsAnswer& a,
                const mooring::LineState& state,
                const line::LineCharacteristic& characteristic,
                const LineDynamicsRequest& request,
                const mooring::LineSolveOptions& lines) {
    // The statics the case's lines solve: a LINPTY 3 line's placed solution is that problem
    // (its fairlead where the placement put it); any other line is solved by the FEM at its
    // ends, with its drag in the case's current and the case's FemOptions.
    line::FemStaticSolution solved;
    const line::FemStaticSolution* placed = state.fem.get();
    const line::LineEnds ends = state.ends();
    const Vec3 fairlead = placed ? placed->nodes.back().position
                                 : Vec3(ends.horizontal_distance, 0.0, ends.vertical_span());
    const line::FemLineInput input = mooring::fem_line_input(state, fairlead, lines);
    if (!placed) solved = mooring::solve_fem_at(state, fairlead, lines);
    const line::FemStaticSolution& statics = placed ? *placed : solved;
    if (!statics.ok()) return fail(a, statics.status, statics.message);
    a.warnings = statics.warnings;
    const auto props = linedyn::fem_segment_properties(characteristic, request.options);
    const auto model = linedyn::build_fem_dynamic_model(input, statics, props, request.options);
    a.mean_fairlead_tension = model.fairlead_tension;
    const auto mean = model.node_mean_tension();
    if (!request.omega.empty()) {
        const auto tf = linedyn::fem_transfer_functions(
            model, request.omega, request.amplitude, request.options);
        a.iterations = tf.iterations;
        if (!tf.ok()) return fail(a, tf.status, tf.message);
        a.omega = tf.omega;
        for (int c = 0; c < 3; ++c)
            for (std::size_t k = 0; k < tf.omega.size(); ++k) {
                a.fairlead[c].push_back(std::abs(tf.fairlead[c][k]));
                a.anchor[c].push_back(std::abs(tf.anchor[c][k]));
            }
        if (tf.omega.size() <= linedyn::transfer_limits::max_frequencies) {
            a.table = linedyn::fem_transfer_table(
                model,
                tf,
                fmt::format("hawser FEM line {}, amplitude {:g} m", a.line, request.amplitude));
            a.has_table = true;
        }
        a.message = fmt::format("line {}: {}", a.line, tf.message);
        return;
    }
    const double omega = 2.0 * std::numbers::pi / request.period;
    const Vec3 direction = model.motion_axes.col(static_cast<int>(request.component));
    const auto r = linedyn::fem_harmonic_response(
        model, omega, (request.amplitude * direction).cast<Complex>(), request.options);
    a.iterations = r.iterations;
    if (!r.ok()) return fail(a, r.status, r.message);
    for (std::size_t i = 0; i < model.nodes(); ++i)
        a.nodes.push_back({model.arc[i], model.positions[i], mean[i], std::abs(r.node_tension[i])});
    a.fairlead_tension_amplitude = std::abs(r.fairlead());
    a.anchor_tension_amplitude = std::abs(r.anchor());
    a.message = fmt::format("line {}: {}", a.line, r.message);
}

void sam_answer(LineDynamicsAnswer& a,
                const mooring::LineState& state,
                const line::LineCharacteristic& characteristic,
                const LineDynamicsRequest& request) {
    if (const auto why = linedyn::sam_not_applicable(characteristic))
        throw NotApplicable(fmt::format("line {}: {}", a.line, *why));
    const line::LineEnds ends = state.ends();
    // The shapes about the base are taken over +-2 sigma, sigma = amplitude / sqrt(2).
    const auto coefficients = linedyn::sam_coefficients(
        characteristic, state.model, ends, request.amplitude / std::numbers::sqrt2);
    if (!coefficients.ok()) return fail(a, coefficients.status, coefficients.message);
    const auto& k = coefficients.coefficients;
    a.mean_fairlead_tension = k.top_tension;
    // The line's plane: inline along x, vertical along z; SAM moves along t = (H, V) / T only.
    const std::array<double, 3> along = {k.tangent.x(), 0.0, k.tangent.y()};
    const auto solve = [&](double omega, int component, double& modulus) {
        const double x = request.amplitude * std::abs(along[component]);
        if (x == 0.0) {
            modulus = 0.0;
            return true;
        }
        const auto r = linedyn::sam_harmonic_tension(k, omega, x);
        a.iterations = std::max(a.iterations, r.iterations);
        if (!r.ok()) {
            fail(a, r.status, r.message);
            return false;
        }
        modulus = std::abs(r.tension);
        return true;
    };
    if (!request.omega.empty()) {
        a.omega = request.omega;
        for (int c = 0; c < 3; ++c)
            for (const double w : request.omega) {
                double m = 0.0;
                if (!solve(w, c, m)) return;
                // Per unit motion of the component: T_D / (component amplitude).
                a.fairlead[c].push_back(m / request.amplitude);
                a.anchor[c].push_back(m / request.amplitude);
            }
        a.message = fmt::format(
            "line {}: SAM transfer functions at {} frequencies", a.line, request.omega.size());
        return;
    }
    double amplitude = 0.0;
    if (!solve(2.0 * std::numbers::pi / request.period,
               static_cast<int>(request.component),
               amplitude))
        return;
    a.fairlead_tension_amplitude = amplitude;
    a.anchor_tension_amplitude = amplitude; // SAM's dynamic tension is the same along the line
    const auto solution = line::solve_line_ends(state.model, ends);
    if (solution.ok())
        for (const auto& p : line::line_profile(state.model, ends, solution))
            a.nodes.push_back(
                {p.arc_length, Vec3(p.x, 0.0, ends.anchor_depth - p.depth), p.tension, amplitude});
    a.message = fmt::format("line {}: SAM, m* {:.4g} kg, c_Q {:.4g} N s^2/m^2, kG {:.4g} N/m, "
                            "kE {:.4g} N/m",
                            a.line,
                            k.mass,
                            k.drag,
                            k.geometric_stiffness,
                            k.elastic_stiffness);
}

} // namespace

const char* to_string(LineDynamicsMethod method) noexcept {
    return method == LineDynamicsMethod::fem ? "fem" : "sam";
}

LineDynamicsAnswer line_dynamics(const Case& c, const LineDynamicsRequest& request) {
    line_dynamics_check(request);
    const mooring::MooringSystem& system = c.mooring();
    const mooring::LineData* data = nullptr;
    for (const auto& l : system.lines)
        if (l.number == request.line) data = &l;
    if (!data)
        throw invalid_value("line", fmt::format("the mooring system has no line {}", request.line));
    LineDynamicsAnswer a;
    a.line = request.line;
    a.method = request.method;
    // The line as the case places it: its water density and current, and the dynamics in the
    // case's water with its gravity ([constants]).
    const mooring::LineSolveOptions lines = line_solve_options(c);
    const auto state = mooring::initialise_line(system, *data, lines);
    const auto* characteristic = system.find_characteristic(data->characteristic);
    HAWSER_ASSERT(characteristic != nullptr, "an initialised line has its characteristic");
    if (state.is_table())
        throw NotApplicable(fmt::format("line {} has a direct characteristic (LINPTY 1): no "
                                        "make-up for a dynamic model",
                                        a.line));
    LineDynamicsRequest in_case = request;
    in_case.options.water_density = c.file().constants.water_density;
    in_case.options.gravity = c.file().constants.gravity;
    if (request.method == LineDynamicsMethod::fem)
        fem_answer(a, state, *characteristic, in_case, lines);
    else
        sam_answer(a, state, *characteristic, request);
    return a;
}

} // namespace hawser::analysis
