// The line-tension criteria of DNV-OS-E301 and API RP 2SK, checked by hand on one line: a
// chain of 6000 kN breaking strength with 2000 kN mean and 3500 kN extreme tension.

#include <gtest/gtest.h>

#include "hawser/assess/criteria.hpp"
#include "hawser/core/error.hpp"
#include "hawser/core/units.hpp"

namespace hawser::assess {
namespace {

// The checks are a few products and one quotient: they agree with the hand values to round-off.
constexpr double round_off = 1e-12;

const CharacteristicTension chain{2000.0 * units::kN, 3500.0 * units::kN, 6000.0 * units::kN};

TEST(Criteria, DnvUlsClass1ByHand) {
    // T_d = 1.10 * 2000 + 1.50 * 1500 = 4450 kN; S_c = 0.95 * 6000 = 5700 kN.
    const auto c = dnv_check(chain, dnv_os_e301::uls_class_1, dnv_os_e301::capacity_factor);
    EXPECT_NEAR(c.design_tension, 4450.0 * units::kN, round_off * c.design_tension);
    EXPECT_NEAR(c.capacity, 5700.0 * units::kN, round_off * c.capacity);
    EXPECT_NEAR(c.utilisation, 4450.0 / 5700.0, round_off);
    ASSERT_TRUE(c.factor_of_safety);
    EXPECT_NEAR(*c.factor_of_safety, 6000.0 / 3500.0, round_off);
    EXPECT_FALSE(c.required_factor_of_safety);
    EXPECT_TRUE(c.pass());
}

TEST(Criteria, DnvClass2UlsFailsWhereClass1Passes) {
    // T_d = 1.40 * 2000 + 2.10 * 1500 = 5950 kN > 5700 kN.
    AssessmentOptions options;
    options.consequence_class = 2;
    const auto uls = check_tension(chain, Condition::intact, AnalysisType::dynamic, options);
    EXPECT_NEAR(uls.utilisation, 5950.0 / 5700.0, round_off);
    EXPECT_FALSE(uls.pass());
    // ALS, class 2: 1.00 * 2000 + 1.25 * 1500 = 3875 kN, for damaged and transient alike.
    for (const auto condition : {Condition::damaged, Condition::transient}) {
        const auto als = check_tension(chain, condition, AnalysisType::quasi_static, options);
        EXPECT_NEAR(als.utilisation, 3875.0 / 5700.0, round_off);
    }
    options.consequence_class = 1;
    // ALS, class 1: 2000 + 1.10 * 1500 = 3650 kN.
    EXPECT_NEAR(
        check_tension(chain, Condition::damaged, AnalysisType::dynamic, options).utilisation,
        3650.0 / 5700.0,
        round_off);
}

TEST(Criteria, ApiFactorsFollowConditionAndAnalysisType) {
    AssessmentOptions options;
    options.code = DesignCode::api_rp_2sk;
    struct Expected {
        Condition condition;
        AnalysisType type;
        double factor;
    };
    // API RP 2SK Table 2 as transcribed in criteria.hpp.
    const Expected table[] = {{Condition::intact, AnalysisType::quasi_static, 2.00},
                              {Condition::intact, AnalysisType::dynamic, 1.67},
                              {Condition::damaged, AnalysisType::quasi_static, 1.43},
                              {Condition::damaged, AnalysisType::dynamic, 1.25},
                              {Condition::transient, AnalysisType::quasi_static, 1.18},
                              {Condition::transient, AnalysisType::dynamic, 1.05}};
    for (const auto& e : table) {
        const auto c = check_tension(chain, e.condition, e.type, options);
        ASSERT_TRUE(c.required_factor_of_safety);
        EXPECT_DOUBLE_EQ(*c.required_factor_of_safety, e.factor);
        // Utilisation = required FoS / actual FoS = factor * 3500 / 6000.
        EXPECT_NEAR(c.utilisation, e.factor * 3500.0 / 6000.0, round_off);
        EXPECT_DOUBLE_EQ(c.design_tension, chain.extreme);
    }
    // 2.00 * 3500 / 6000 = 1.167: the intact quasi-static check fails, the dynamic one passes.
    EXPECT_FALSE(
        check_tension(chain, Condition::intact, AnalysisType::quasi_static, options).pass());
    EXPECT_TRUE(check_tension(chain, Condition::intact, AnalysisType::dynamic, options).pass());
}

TEST(Criteria, OverriddenFactorSetsAreTheOnesUsed) {
    AssessmentOptions options;
    options.dnv_class_1.uls = {1.0, 1.0};
    options.dnv_capacity_factor = 1.0;
    // T_d = T_extreme, S_c = MBS.
    EXPECT_NEAR(check_tension(chain, Condition::intact, AnalysisType::dynamic, options).utilisation,
                3500.0 / 6000.0,
                round_off);
}

TEST(Criteria, ALineWithoutStrengthIsRefusedNamingTheCheck) {
    CharacteristicTension none = chain;
    none.breaking_strength = 0.0;
    try {
        (void)api_check(none, api_rp_2sk::intact_dynamic);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().field, "api_check(breaking_strength)");
    }
}

TEST(Criteria, NamesRoundTrip) {
    for (const auto code : {DesignCode::dnv_os_e301, DesignCode::api_rp_2sk})
        EXPECT_EQ(design_code(to_string(code)), code);
    EXPECT_FALSE(design_code("dnv"));
}

} // namespace
} // namespace hawser::assess
