#include "hawser/analysis/motion.hpp"

#include <fmt/format.h>

#include "hawser/analysis/statics.hpp"

namespace hawser::analysis {

MotionAnalysis
motion(const Case& c, const mooring::SeaStateLoads& loads, const MotionRequest& request) {
    if (!c.vessel())
        throw InputError(SourceLocation(c.file().path.string()),
                         "the motion needs a vessel (its RAOs and mass)");
    const SystemRef system(c, request.system);
    MotionAnalysis r;
    r.dof = system->dof;
    r.equilibrium = mooring::find_equilibrium(*system, loads);
    if (!r.equilibrium.ok()) {
        take_equilibrium_failure(r, r.equilibrium);
        return r;
    }
    const response::MotionOptions options = request.options.value_or(c.file().motion_options);
    r.motion = response::motion_analysis(
        *system, loads, *c.vessel(), r.equilibrium.solution.pose, options);
    r.warnings = r.motion.warnings;
    r.lf_failed = options.lf && (!r.motion.lf || !r.motion.lf->ok());
    if (r.lf_failed) {
        r.status = r.motion.lf ? r.motion.lf->status : SolveStatus::numerical_failure;
        r.message = r.motion.lf ? fmt::format("LF analysis did not converge ({}): {}",
                                              to_string(r.motion.lf->status),
                                              r.motion.lf->message)
                                : "LF analysis did not run";
    } else {
        r.message = "motion statistics";
    }
    return r;
}

MotionAnalysis motion(const Case& c, const MotionRequest& request) {
    return motion(c, c.loads(), request);
}

} // namespace hawser::analysis
