#include "hawser/tension/fem_extreme.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace hawser::tension {

FemExtremeResult fem_extreme_tension(const linedyn::FemDynamicModel& model,
                                     const linedyn::FemSpectralExcitation& excitation,
                                     const response::StatisticalParameters& parameters,
                                     WfTensionExtremes method,
                                     const linedyn::FemDynamicsOptions& options) {
    return fem_extreme_tension(model,
                               std::span<const linedyn::FemSpectralExcitation>(&excitation, 1),
                               parameters,
                               method,
                               options);
}

FemExtremeResult fem_extreme_tension(const linedyn::FemDynamicModel& model,
                                     std::span<const linedyn::FemSpectralExcitation> excitation,
                                     const response::StatisticalParameters& parameters,
                                     WfTensionExtremes method,
                                     const linedyn::FemDynamicsOptions& options) {
    response::validate(parameters);
    FemExtremeResult r;
    r.method = method;
    r.first = linedyn::fem_spectral_response(model, excitation, options);
    if (!r.first.ok()) {
        r.status = r.first.status;
        r.message = r.first.message;
        return r;
    }
    const std::size_t n = r.first.tension_std.size();
    r.fairlead_rayleigh = response::rayleigh_extreme_from_deviations(
        r.first.fairlead_std(), r.first.fairlead_rate_std(), parameters);
    r.ratio =
        r.first.fairlead_std() > 0.0 ? r.fairlead_rayleigh.value / r.first.fairlead_std() : 0.0;
    if (method == WfTensionExtremes::rayleigh) {
        for (std::size_t i = 0; i < n; ++i)
            r.extreme.push_back(response::rayleigh_extreme_from_deviations(
                                    r.first.tension_std[i], r.first.tension_rate_std[i], parameters)
                                    .value);
        r.status = SolveStatus::converged;
        r.message = "Rayleigh extremes of the linearised model: " + r.first.message;
        return r;
    }
    if (r.ratio == 0.0) {
        r.extreme.assign(n, 0.0);
        r.status = SolveStatus::converged;
        r.message = "no dynamic tension";
        return r;
    }
    linedyn::FemDynamicsOptions second = options;
    second.tension_density = false;
    r.second = linedyn::fem_spectral_response(model, excitation, second, 0.5 * r.ratio * r.ratio);
    if (!r.second.ok()) {
        r.status = r.second.status;
        r.message = "modified extreme, second run: " + r.second.message;
        return r;
    }
    for (std::size_t i = 0; i < n; ++i)
        r.extreme.push_back(std::numbers::sqrt2 * r.second.tension_std[i]);
    r.status = SolveStatus::converged;
    r.message = fmt::format("modified extreme: R = {:.4g}, the spectrum scaled by {:.4g}; {}",
                            r.ratio,
                            0.5 * r.ratio * r.ratio,
                            r.second.message);
    return r;
}

} // namespace hawser::tension
