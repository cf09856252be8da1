#include "hawser/analysis/tension.hpp"

#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/analysis/statics.hpp"

namespace hawser::analysis {

TensionAnalysis
tension(const Case& c, const mooring::SeaStateLoads& loads, const TensionRequest& request) {
    MotionAnalysis m = motion(c, loads, {request.system, request.motion});
    TensionAnalysis r;
    r.dof = m.dof;
    r.status = m.status;
    r.message = m.message;
    r.warnings = std::move(m.warnings);
    r.equilibrium = std::move(m.equilibrium);
    r.motion = std::move(m.motion);
    if (!m.ok()) return r;

    const SystemRef system(c, request.system);
    r.tension = tension::line_tensions(*system,
                                       c.mooring().characteristics,
                                       r.motion,
                                       request.tension.value_or(c.file().tension_options));
    std::vector<int> failed;
    for (const auto& line : r.tension.lines) {
        if (!line.ok()) failed.push_back(line.line);
        for (const auto& w : line.warnings)
            r.warnings.push_back(fmt::format("line {}: {}", line.line, w));
    }
    r.warnings.insert(r.warnings.end(), r.tension.warnings.begin(), r.tension.warnings.end());
    if (failed.empty()) {
        r.message = "line tensions";
    } else {
        r.status = SolveStatus::numerical_failure;
        r.message = fmt::format("no tension for line(s) {}: a line does not solve at one of its "
                                "positions (see each line's message)",
                                fmt::join(failed, ", "));
    }
    return r;
}

TensionAnalysis tension(const Case& c, const TensionRequest& request) {
    return tension(c, c.loads(), request);
}

} // namespace hawser::analysis
