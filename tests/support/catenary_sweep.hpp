#pragma once
// Random physical line cases for the catenary robustness sweeps (unit slice and long run).

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "hawser/line/catenary.hpp"

namespace hawser::test {

struct SweepSummary {
    int cases = 0;
    int failures = 0;    ///< cases that did not converge (with a status and a message)
    int unexplained = 0; ///< failures without a message, or "converged" with a bad closure
    int refused = 0;     ///< unphysical ends (fairlead below the seabed) refused as invalid
    std::string first_failure;
    line::LineModel first_failed_line; ///< for reproducing the first failure
    line::LineEnds first_failed_ends;

    [[nodiscard]] std::string report() const {
        std::ostringstream out;
        out << "catenary sweep: " << cases << " cases, " << failures << " failures, " << unexplained
            << " unexplained, " << refused << " unphysical ends refused";
        if (!first_failure.empty()) out << "; first failure: " << first_failure;
        return out.str();
    }
};

inline line::CatenarySegment random_segment(std::mt19937_64& rng, double length) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    line::CatenarySegment s;
    s.length = length;
    s.w = 30.0 + 3000.0 * u(rng) * u(rng); // polyester .. heavy chain [N/m]
    s.elasticity = line::Elasticity::linear(std::pow(10.0, 7.0 + 2.5 * u(rng))); // 1e7..3e9 N
    return s;
}

/// One random case of the sweep: a line and its ends, or ends that put the fairlead below the
/// sloping seabed (`unphysical`), which the solver must refuse.
struct SweepCase {
    line::LineModel line;
    line::LineEnds ends;
    bool unphysical = false;
};

/// Random line and ends: 1-4 segments, seabed or not, friction 0..1.5, slope -5..5 deg, buoys
/// and clumps at joints; the horizontal distance from slack to slightly beyond taut.
inline SweepCase random_case(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SweepCase c;
    line::LineModel& line = c.line;
    const int n = 1 + static_cast<int>(4 * u(rng)) % 4;
    double length = 0.0;
    for (int k = 0; k < n; ++k) {
        const double L = 50.0 + 1500.0 * u(rng);
        line.segments.push_back(random_segment(rng, L));
        length += L;
    }
    for (int k = 1; k < n; ++k) {
        if (u(rng) < 0.3) {
            line::Buoy b;
            b.number = k;
            const double f = (u(rng) < 0.5 ? -1.0 : 1.0) * 0.3 * line.segments[k].w *
                             line.segments[k].length * u(rng);
            b.force = {{0.0, f}};
            line.segments[static_cast<std::size_t>(k)].load = b;
        }
    }
    line.seabed_contact = u(rng) < 0.85;
    line.friction = line.seabed_contact ? 1.5 * u(rng) : 0.0;
    line.seabed_slope = line.seabed_contact ? (u(rng) - 0.5) * 10.0 * M_PI / 180.0 : 0.0;
    const double h = (0.05 + 0.85 * u(rng)) * length;
    const double reach = std::sqrt(std::max(length * length - h * h, 0.0));
    const double X = reach * (0.3 + 0.75 * u(rng)); // slack ... slightly stretched
    c.ends = {X, 10.0, 10.0 + h};
    c.unphysical = line.seabed_contact && h <= X * std::tan(line.seabed_slope);
    return c;
}

/// Case `index` (0-based) of the sweep with `seed`, exactly as run_catenary_sweep meets it.
inline SweepCase sweep_case(unsigned long seed, int index) {
    std::mt19937_64 rng(seed);
    for (int c = 0; c < index; ++c)
        (void)random_case(rng);
    return random_case(rng);
}

/// Solves `cases` random cases from `seed` and counts the outcomes.
inline SweepSummary run_catenary_sweep(unsigned long seed, int cases) {
    std::mt19937_64 rng(seed);
    SweepSummary summary;
    for (int c = 0; c < cases; ++c) {
        const SweepCase sc = random_case(rng);
        const line::LineModel& line = sc.line;
        const double length = line.total_length();
        if (sc.unphysical) {
            // The fairlead would sit below the sloping seabed: not a physical case, but it
            // must be refused with a message, never solved.
            const auto refused = line::solve_line_ends(line, sc.ends);
            ++summary.refused;
            if (refused.status != SolveStatus::invalid_input || refused.message.empty())
                ++summary.unexplained;
            continue;
        }
        const auto s = line::solve_line_ends(line, sc.ends);
        ++summary.cases;
        std::ostringstream what;
        what << "seed " << seed << " case " << c << " (" << line.segments.size() << " segments, L "
             << length << " m, X " << sc.ends.horizontal_distance << " m, h "
             << sc.ends.vertical_span() << " m): " << s.message;
        if (!s.ok()) {
            ++summary.failures;
            if (s.message.empty()) ++summary.unexplained;
            if (summary.first_failure.empty()) {
                summary.first_failure = what.str();
                summary.first_failed_line = line;
                summary.first_failed_ends = sc.ends;
            }
        } else if (!(s.residual <= 1e-6 * length) || !std::isfinite(s.fairlead_tension)) {
            ++summary.unexplained;
            if (summary.first_failure.empty()) summary.first_failure = what.str();
        }
    }
    return summary;
}

} // namespace hawser::test
