#include "hawser/analysis/environment.hpp"

#include "hawser/mooring/positioning.hpp"
#include "hawser/mooring/thrusters.hpp"

namespace hawser::analysis {

SpectrumAnalysis spectrum(const env::SeaState& sea_state, const SpectrumRequest& request) {
    SpectrumAnalysis r;
    r.sea_state = sea_state;
    r.summary = env::summarise_spectra(sea_state, request.omega, request.frequencies);
    return r;
}

ForcesAnalysis forces(const Case& c) {
    ForcesAnalysis r;
    r.dof = c.dof();
    r.pose = mooring::initial_pose(c.mooring());
    r.sea_state = c.sea_state();
    vessel::Vessel none;
    none.name = "none";
    r.environment = loads::environment_forces(c.vessel() ? *c.vessel() : none,
                                              c.sea_state(),
                                              r.pose,
                                              Vec6::Zero(),
                                              c.file().force_options);
    const mooring::MooringSystem& m = c.mooring();
    if (m.thrusters || m.assistance) {
        r.thrust = mooring::thrust_forces(m.thrusters ? &*m.thrusters : nullptr,
                                          m.assistance ? &*m.assistance : nullptr,
                                          r.pose,
                                          Vec6::Zero())
                       .force;
    }
    if (!c.vessel())
        r.warnings.emplace_back(
            "the case has no vessel: wind, current and wave forces need its data");
    r.warnings.insert(
        r.warnings.end(), r.environment.warnings.begin(), r.environment.warnings.end());
    return r;
}

} // namespace hawser::analysis
