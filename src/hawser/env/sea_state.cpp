#include "hawser/env/sea_state.hpp"

namespace hawser::env {

std::vector<DirectionalComponent> directional_components(const SeaState& sea_state,
                                                         const QuadratureOptions& options) {
    std::vector<DirectionalComponent> result;
    if (sea_state.waves) {
        result =
            directional_components(sea_state.waves->spectrum, sea_state.waves->spreading, options);
    }
    if (sea_state.swell) {
        for (auto& component : directional_components(WaveSpectrum{*sea_state.swell}, {}, options))
            result.push_back(std::move(component));
    }
    return result;
}

void validate(const SeaState& sea_state) {
    if (sea_state.waves) {
        validate(sea_state.waves->spectrum);
        validate(sea_state.waves->spreading);
    }
    if (sea_state.swell) validate(WaveSpectrum{*sea_state.swell});
    if (sea_state.wind) validate(*sea_state.wind);
    validate(sea_state.current);
}

} // namespace hawser::env
