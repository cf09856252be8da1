#include "hawser/assess/criteria.hpp"

#include <cmath>

#include "hawser/core/error.hpp"

namespace hawser::assess {

namespace {

void require_strength(const CharacteristicTension& t, std::string_view check) {
    if (!(t.breaking_strength > 0.0) || !std::isfinite(t.breaking_strength))
        throw invalid_value(std::string(check) + "(breaking_strength)",
                            "a tension check needs a positive breaking strength");
}

std::optional<double> factor_of_safety_of(const CharacteristicTension& t) {
    if (!(t.extreme > 0.0)) return std::nullopt;
    return t.breaking_strength / t.extreme;
}

} // namespace

std::string_view to_string(DesignCode code) noexcept {
    return code == DesignCode::dnv_os_e301 ? "dnv-os-e301" : "api-rp-2sk";
}

std::optional<DesignCode> design_code(std::string_view name) noexcept {
    if (name == "dnv-os-e301") return DesignCode::dnv_os_e301;
    if (name == "api-rp-2sk") return DesignCode::api_rp_2sk;
    return std::nullopt;
}

std::string_view to_string(Condition condition) noexcept {
    switch (condition) {
    case Condition::intact:
        return "intact";
    case Condition::damaged:
        return "damaged";
    case Condition::transient:
        return "transient";
    }
    return "intact";
}

std::string_view to_string(AnalysisType type) noexcept {
    return type == AnalysisType::quasi_static ? "quasi-static" : "dynamic";
}

const DnvFactorSet& AssessmentOptions::dnv() const noexcept {
    return consequence_class == largest_consequence_class ? dnv_class_2 : dnv_class_1;
}

const ApiFactorSet& AssessmentOptions::api(AnalysisType type) const noexcept {
    return type == AnalysisType::dynamic ? api_dynamic : api_quasi_static;
}

std::optional<double> AssessmentOptions::allowed_offset(Condition condition) const noexcept {
    switch (condition) {
    case Condition::intact:
        return allowed_offset_intact;
    case Condition::damaged:
        return allowed_offset_damaged;
    case Condition::transient:
        return allowed_offset_transient;
    }
    return std::nullopt;
}

bool AssessmentOptions::uplift_allowed_for(int line) const noexcept {
    const auto it = uplift_allowed.find(line);
    return it != uplift_allowed.end() && it->second;
}

TensionCheck
dnv_check(const CharacteristicTension& t, const PartialFactors& factors, double capacity_factor) {
    require_strength(t, "dnv_check");
    TensionCheck c;
    c.design_tension = factors.mean * t.mean + factors.dynamic * t.dynamic();
    c.capacity = capacity_factor * t.breaking_strength;
    c.factor_of_safety = factor_of_safety_of(t);
    c.utilisation = c.design_tension / c.capacity;
    return c;
}

TensionCheck api_check(const CharacteristicTension& t, double factor_of_safety) {
    require_strength(t, "api_check");
    TensionCheck c;
    c.design_tension = t.extreme;
    c.capacity = t.breaking_strength / factor_of_safety;
    c.factor_of_safety = factor_of_safety_of(t);
    c.required_factor_of_safety = factor_of_safety;
    c.utilisation = c.design_tension / c.capacity;
    return c;
}

TensionCheck check_tension(const CharacteristicTension& t,
                           Condition condition,
                           AnalysisType type,
                           const AssessmentOptions& options) {
    if (options.code == DesignCode::dnv_os_e301) {
        const auto& set = options.dnv();
        return dnv_check(
            t, condition == Condition::intact ? set.uls : set.als, options.dnv_capacity_factor);
    }
    const auto& set = options.api(type);
    const double factor = condition == Condition::intact    ? set.intact
                          : condition == Condition::damaged ? set.damaged
                                                            : set.transient;
    return api_check(t, factor);
}

} // namespace hawser::assess
