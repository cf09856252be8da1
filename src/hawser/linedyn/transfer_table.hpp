#pragma once
// External motion-to-dynamic-tension transfer functions of a line (formats.md 4, manual
// Appendix C; WF tension method 3 of manual 2.6.3): the table of |H(omega)| curves over a grid
// of tension levels, standard deviations of the top motion and water depths, its multilinear
// interpolation with the ends held, and the WF dynamic-tension statistics of a line whose
// fairlead moves with a given spectrum (docs/theory/line-dynamics.md, "External transfer
// functions"). Decisions: D-65 (limits and domains), D-67 (clamping and the statistics).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace hawser::linedyn {

/// Largest number of levels of each axis: those of the file of Appendix C (formats.md 4.2), so
/// that every table hawser holds can be written to that file (D-65). Each axis has at least one
/// level; a single level makes the modulus independent of that axis.
namespace transfer_limits {
inline constexpr std::size_t max_tension_levels = 4;   ///< NT
inline constexpr std::size_t max_deviation_levels = 4; ///< NS
inline constexpr std::size_t max_depths = 4;           ///< ND
inline constexpr std::size_t max_frequencies = 8;      ///< NF
} // namespace transfer_limits

/// The transfer function table of one line type (chain and wire need separate tables). SI.
struct LineTransferTable {
    /// the file's title line (the writer needs one line of 1 to 72 characters, D-65)
    std::string title;
    std::vector<double> tension; ///< tension levels T, strictly increasing, >= 0 [N]
    /// standard deviations S of the top motion along the line, strictly increasing, >= 0 [m]
    std::vector<double> deviation;
    std::vector<double> depth; ///< water depths D, strictly increasing, > 0 [m]
    std::vector<double> omega; ///< frequencies, strictly increasing, >= 0 [rad/s]
    /// |H| from top motion along the line to dynamic tension, finite and >= 0 [N/m]; the value at
    /// (tension[it], deviation[is], depth[id], omega[k]) is moduli[index(it, is, id, k)]: the
    /// frequency varies fastest, then the depth, the deviation and the tension (the file's curve
    /// order, A-10).
    std::vector<double> moduli;
    std::string file; ///< the file it was read from, as named in the input ("" = none)

    /// Position of one value in `moduli`. The indices must be below the axis sizes.
    [[nodiscard]] std::size_t
    index(std::size_t it, std::size_t is, std::size_t id, std::size_t k) const;
    /// The curve |H(omega_k)|, k = 0..NF-1, of one (tension, deviation, depth) node [N/m].
    [[nodiscard]] std::span<const double>
    curve(std::size_t it, std::size_t is, std::size_t id) const;

    /// |H| at a frequency [rad/s], tension [N], top-motion standard deviation [m] and water depth
    /// [m] [N/m]: linear in each of the four axes between its levels, and the end level's value
    /// outside them (formats.md 4.2). Throws InputError at "LineTransferTable::modulus(omega)"
    /// (or tension, deviation, depth) for an argument that is not finite; the table must have
    /// passed validate().
    [[nodiscard]] double
    modulus(double omega, double tension, double deviation, double depth) const;
};

/// Throws InputError located at the member ("LineTransferTable::tension", ...) for a table that
/// breaks a rule: 1..4 tension levels, deviations and depths and 1..8 frequencies
/// (transfer_limits), finite values in their domains, each axis strictly increasing, and
/// NT * NS * ND * NF moduli, each finite and >= 0.
void validate(const LineTransferTable& table);

/// The WF dynamic tension of a line from the external transfer functions (manual 2.6.3, method 3;
/// eq. 2.83 with |H| from the table).
struct WfTensionStatistics {
    double sigma_motion = 0.0;       ///< sigma_xt = sqrt(int S_xt domega), top motion [m]
    double sigma_tension = 0.0;      ///< sigma_TD = sqrt(int |H|^2 S_xt domega) [N]
    double sigma_tension_rate = 0.0; ///< sigma_TD' = sqrt(int omega^2 |H|^2 S_xt domega) [N/s]
    /// The axes on which the line stood outside the table and the value was held at the end
    /// level ("tension 5.2e+06 N above the table's largest level 3e+06 N: held at it"); none for an
    /// axis with a single level, which the table says does not matter (D-67).
    std::vector<std::string> warnings;
};

/// The statistics of the WF dynamic tension of a line whose fairlead moves along the line with
/// the one-sided spectrum `motion_spectrum` = S_xt(omega_i) [m^2 s/rad] on the increasing grid
/// `omega` [rad/s] (uniform or not), at the mean tension `mean_tension` of the WF base position [N]
/// in water of depth `water_depth` [m]. The table is entered at (omega, mean_tension, sigma_xt,
/// water_depth); every integral is the trapezoid rule on the grid given. Throws InputError at
/// "wf_tension_statistics(omega)" (fewer than 2 points, not finite, negative or not strictly
/// increasing), "wf_tension_statistics(motion_spectrum)" (another size, not finite or negative),
/// "wf_tension_statistics(mean_tension)" (not finite or negative),
/// "wf_tension_statistics(water_depth)" (not finite or not positive), and as validate for the
/// table.
[[nodiscard]] WfTensionStatistics wf_tension_statistics(const LineTransferTable& table,
                                                        std::span<const double> omega,
                                                        std::span<const double> motion_spectrum,
                                                        double mean_tension,
                                                        double water_depth);

} // namespace hawser::linedyn
