#pragma once
// The acceptance criteria of a mooring design (docs/user/assess.md): the line-tension checks of
// DNV-OS-E301 (partial safety factors on characteristic tensions, Ch.2 Sec.2) and of API RP 2SK
// (factors of safety on the breaking strength, Sec. 6), with every factor a named constant and
// every set replaceable by the case file's [assessment] table for the edition a user works to.
// Pure functions of tensions and factors; no analysis here.

#include <map>
#include <optional>
#include <string_view>

namespace hawser::assess {

/// The design code a line is checked against.
enum class DesignCode {
    dnv_os_e301, ///< DNV-OS-E301 Position Mooring: partial safety factors (ULS, ALS)
    api_rp_2sk,  ///< API RP 2SK: factors of safety on the minimum breaking strength
};
/// "dnv-os-e301", "api-rp-2sk".
[[nodiscard]] std::string_view to_string(DesignCode code) noexcept;
/// The code of a name as to_string writes it; nullopt for another name.
[[nodiscard]] std::optional<DesignCode> design_code(std::string_view name) noexcept;

/// The condition of the positioning system a check is made in.
enum class Condition {
    intact,    ///< every line intact (DNV ULS)
    damaged,   ///< one line removed, new equilibrium (DNV ALS)
    transient, ///< the motion after one line breaks from the intact equilibrium (DNV ALS)
};
/// "intact", "damaged", "transient".
[[nodiscard]] std::string_view to_string(Condition condition) noexcept;

/// How the line tension was found, which decides API RP 2SK's factor of safety.
enum class AnalysisType {
    quasi_static, ///< the WF tension from the line's static characteristic
    dynamic,      ///< the WF tension from a line-dynamics model (SAM, external transfer function)
};
/// "quasi-static", "dynamic".
[[nodiscard]] std::string_view to_string(AnalysisType type) noexcept;

/// DNV-OS-E301 partial safety factors of one limit state: T_d = gamma_mean T_c,mean +
/// gamma_dyn T_c,dyn.
struct PartialFactors {
    double mean = 1.0;    ///< gamma_mean [-]
    double dynamic = 1.0; ///< gamma_dyn [-]
};

/// The consequence classes of DNV-OS-E301 Ch.2 Sec.2 (class 1: failure unlikely to lead to
/// unacceptable consequences; class 2: it may, e.g. close to other installations).
inline constexpr int least_consequence_class = 1;
inline constexpr int largest_consequence_class = 2;

namespace dnv_os_e301 {
// DNV-OS-E301 (Position Mooring) Ch.2 Sec.2, Table 1 (ULS) and Table 2 (ALS), for a dynamic
// analysis; transcribed from the editions of 2008 to 2013 as quoted in the open literature, not
// from the standard itself: check them against the edition a design is signed off to.
inline constexpr PartialFactors uls_class_1{1.10, 1.50}; ///< ULS, consequence class 1
inline constexpr PartialFactors uls_class_2{1.40, 2.10}; ///< ULS, consequence class 2
inline constexpr PartialFactors als_class_1{1.00, 1.10}; ///< ALS, consequence class 1
inline constexpr PartialFactors als_class_2{1.00, 1.25}; ///< ALS, consequence class 2
/// Ch.2 Sec.2 [2.1]: the characteristic capacity of a line segment S_c = 0.95 S_mbs, the
/// minimum breaking strength of new components taken as the mean minus its scatter.
inline constexpr double capacity_factor = 0.95;
} // namespace dnv_os_e301

namespace api_rp_2sk {
// API RP 2SK (3rd edition, 2005), Table 2 "Line tension limit and factor of safety"; transcribed
// from secondary sources, not from the standard itself: check them against the edition a design
// is signed off to.
inline constexpr double intact_dynamic = 1.67;         ///< intact, dynamic analysis
inline constexpr double intact_quasi_static = 2.00;    ///< intact, quasi-static analysis
inline constexpr double damaged_dynamic = 1.25;        ///< one line broken, dynamic analysis
inline constexpr double damaged_quasi_static = 1.43;   ///< one line broken, quasi-static analysis
inline constexpr double transient_dynamic = 1.05;      ///< transient after a break, dynamic
inline constexpr double transient_quasi_static = 1.18; ///< transient after a break, quasi-static
} // namespace api_rp_2sk

/// DNV-OS-E301's factors of one consequence class: ULS for the intact system, ALS for the
/// damaged and transient conditions.
struct DnvFactorSet {
    PartialFactors uls;
    PartialFactors als;
};

/// API RP 2SK's factors of safety of one analysis type, by condition [-].
struct ApiFactorSet {
    double intact = 1.0;
    double damaged = 1.0;
    double transient = 1.0;
};

/// The factor sets and the checks besides the tension, as the case file's [assessment] gives
/// them (the defaults are the constants above).
struct AssessmentOptions {
    DesignCode code = DesignCode::dnv_os_e301;
    int consequence_class = least_consequence_class;
    DnvFactorSet dnv_class_1{dnv_os_e301::uls_class_1, dnv_os_e301::als_class_1};
    DnvFactorSet dnv_class_2{dnv_os_e301::uls_class_2, dnv_os_e301::als_class_2};
    double dnv_capacity_factor = dnv_os_e301::capacity_factor; ///< S_c / MBS [-]
    ApiFactorSet api_dynamic{
        api_rp_2sk::intact_dynamic, api_rp_2sk::damaged_dynamic, api_rp_2sk::transient_dynamic};
    ApiFactorSet api_quasi_static{api_rp_2sk::intact_quasi_static,
                                  api_rp_2sk::damaged_quasi_static,
                                  api_rp_2sk::transient_quasi_static};
    /// The lines whose anchors may be pulled upwards (suction piles, plate anchors); every other
    /// line's anchor fails when lifted (a drag anchor).
    std::map<int, bool> uplift_allowed;
    /// A slack line (least tension zero) fails the check unless allowed.
    bool slack_allowed = false;
    /// The largest vessel offset allowed in each condition, from the mooring file's position
    /// (the risers' or gangway's limit); absent = not checked [m].
    std::optional<double> allowed_offset_intact;
    std::optional<double> allowed_offset_damaged;
    std::optional<double> allowed_offset_transient;

    [[nodiscard]] const DnvFactorSet& dnv() const noexcept;
    [[nodiscard]] const ApiFactorSet& api(AnalysisType type) const noexcept;
    [[nodiscard]] std::optional<double> allowed_offset(Condition condition) const noexcept;
    [[nodiscard]] bool uplift_allowed_for(int line) const noexcept;
};

/// The characteristic tensions of one line (segment) in one condition.
struct CharacteristicTension {
    double mean = 0.0;              ///< T_c,mean: pretension + mean environmental tension [N]
    double extreme = 0.0;           ///< the extreme tension, static + LF + WF [N]
    double breaking_strength = 0.0; ///< minimum breaking strength of the component [N]
    [[nodiscard]] double dynamic() const noexcept { return extreme - mean; } ///< T_c,dyn [N]
};

/// The tension check of one line (segment).
struct TensionCheck {
    double design_tension = 0.0; ///< DNV: T_d; API: the extreme tension [N]
    double capacity = 0.0;       ///< DNV: S_c; API: MBS / required factor of safety [N]
    /// MBS / extreme tension (either code) [-]; absent for a line without tension.
    std::optional<double> factor_of_safety;
    std::optional<double> required_factor_of_safety; ///< API's factor; absent for DNV [-]
    double utilisation = 0.0;                        ///< design tension / capacity [-]
    [[nodiscard]] bool pass() const noexcept { return utilisation <= 1.0; }
};

/// DNV-OS-E301 Ch.2 Sec.2 [2.2]: T_d = gamma_mean T_c,mean + gamma_dyn T_c,dyn against
/// S_c = capacity_factor MBS. InputError at "dnv_check(breaking_strength)" for a strength
/// that is not positive.
[[nodiscard]] TensionCheck
dnv_check(const CharacteristicTension& t, const PartialFactors& factors, double capacity_factor);
/// API RP 2SK Sec. 6: the extreme tension against MBS / factor of safety. InputError as
/// dnv_check.
[[nodiscard]] TensionCheck api_check(const CharacteristicTension& t, double factor_of_safety);

/// The check of `t` in `condition` under the code and factor sets of `options`, for a tension
/// found by an analysis of type `type`.
[[nodiscard]] TensionCheck check_tension(const CharacteristicTension& t,
                                         Condition condition,
                                         AnalysisType type,
                                         const AssessmentOptions& options);

} // namespace hawser::assess
