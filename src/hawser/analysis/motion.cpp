#include "hawser/analysis/motion.hpp"

#include <fmt/format.h>

#include "hawser/analysis/statics.hpp"
#include "hawser/response/lf_model.hpp"
#include "hawser/response/wf_motion.hpp"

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

namespace {

/// The LF spectra of force spectrum `spectrum` for each DOF of the model, [dof][omega].
std::vector<std::vector<double>>
lf_dof_spectra(const response::LfResponse& response, std::size_t spectrum, std::size_t dofs) {
    std::vector<std::vector<double>> spectra;
    for (std::size_t i = 0; i < dofs; ++i)
        spectra.push_back(response::lf_combination_spectrum(
            response,
            spectrum,
            Eigen::VectorXd::Unit(static_cast<Eigen::Index>(dofs), static_cast<Eigen::Index>(i))));
    return spectra;
}

} // namespace

MotionSpectra motion_spectra(const response::MotionResult& motion) {
    MotionSpectra s;
    if (motion.wf_data) {
        s.wf_omega = motion.wf_data->omega;
        for (int j = 0; j < vessel::dof; ++j)
            s.wf.push_back(
                response::response_spectrum(*motion.wf_data, response::component_response(j)));
    }
    if (motion.lf && motion.lf->ok()) {
        // Response 0 is the one to the wave-drift force, 1 the one to the wind gusts.
        const response::LfResponse& r = motion.lf->response;
        s.lf_omega = r.omega;
        s.lf_dofs = motion.lf->dofs;
        const std::size_t n = s.lf_dofs.size();
        if (r.responses.size() > 0 && !r.responses[0].spectra.empty())
            s.lf_wave = lf_dof_spectra(r, 0, n);
        if (r.responses.size() > 1 && !r.responses[1].spectra.empty())
            s.lf_wind = lf_dof_spectra(r, 1, n);
    }
    return s;
}

} // namespace hawser::analysis
