#pragma once
// Direction-dependent vessel data on the full circle and in between the tabulated points
// (formats.md 3.5-3.7, theory.md 2.3.1 and 2.5.3):
//   - symmetry expansion: the directions given are mirrored to the full circle by the data's
//     Symmetry, each component multiplied by its mirror sign (s for port/starboard, f for
//     fore/aft, s_i s_j for drift damping);
//   - interpolation, linear in frequency and periodic-linear in direction: motion transfer
//     functions (real and imaginary parts), drift coefficients and drift damping, current and
//     wind coefficients.
// Outside the tabulated frequency range the values at the lowest / highest frequency are held
// (manual B3 for drift coefficients; A-09 for motion transfer functions). theory.md 2.3.1
// proposes zero drift outside the range; hawser follows the manual (docs/user/mossi-file.md).
// All directions are going-to, relative to the vessel x1 axis, in radians.

#include <array>
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "hawser/core/vec.hpp"
#include "hawser/vessel/vessel.hpp"

namespace hawser::vessel {

/// The image a full-circle direction is of a direction given.
enum class Mirror {
    none,           ///< the direction given itself
    port_starboard, ///< beta -> -beta (mirror in the x1-x3 plane)
    fore_aft,       ///< beta -> pi - beta (mirror in the x2-x3 plane)
    both,           ///< beta -> pi + beta (both mirrors)
};

/// Component signs under the port/starboard mirror (formats.md 3.6, s): surge, heave and pitch
/// keep their sign, sway, roll and yaw change it.
inline constexpr std::array<int, dof> port_starboard_signs = {1, -1, 1, -1, 1, -1};
/// Component signs under the fore/aft mirror (formats.md 3.6, f).
inline constexpr std::array<int, dof> fore_aft_signs = {-1, 1, 1, 1, -1, -1};
/// Model components of the rows and columns of a drift damping matrix: surge, sway, yaw.
inline constexpr std::array<int, 3> damping_components = {0, 1, 5};

/// Sign of component `component` (0..5) of the image `mirror`.
[[nodiscard]] int mirror_sign(Mirror mirror, int component);
/// Sign of drift damping B(row, column) (0..2, i.e. surge, sway, yaw) of the image `mirror`:
/// the product of the signs of its two components.
[[nodiscard]] int damping_mirror_sign(Mirror mirror, int row, int column);

/// Directions closer than this on the circle are one direction (a mirror image that falls on a
/// direction given, e.g. 0 and pi under port/starboard symmetry) [rad].
inline constexpr double direction_tolerance = 1e-9;

/// One direction of the full circle.
struct CircleDirection {
    double direction = 0.0; ///< going-to, relative, in [0, 2 pi) [rad]
    std::size_t source = 0; ///< index of the direction given it is an image of
    Mirror mirror = Mirror::none;
};

/// The directions given (any order, any angle) and their mirror images under `symmetry`,
/// normalised to [0, 2 pi) and sorted increasing. An image within direction_tolerance of a
/// direction already present is left out; directions given always win over images, and a
/// repeated direction given keeps its first occurrence.
[[nodiscard]] std::vector<CircleDirection> expand_directions(std::span<const double> directions,
                                                             Symmetry symmetry);

/// The data on the full circle (symmetry none, directions increasing in [0, 2 pi)): the values
/// of the directions given and their mirror images with the mirror signs. Throws InputError at
/// the member ("MotionTransferFunctions::values", "DriftCoefficients::damping", ...) when the
/// tables' sizes do not match their directions and frequencies, or a direction is not finite.
[[nodiscard]] MotionTransferFunctions expand(const MotionTransferFunctions& rao);
[[nodiscard]] DriftCoefficients expand(const DriftCoefficients& drift);
[[nodiscard]] DirectionalCoefficients expand(const DirectionalCoefficients& coefficients);

/// Where `x` falls in a table: value = (1 - weight) * y[lower] + weight * y[upper].
struct Bracket1D {
    std::size_t lower = 0;
    std::size_t upper = 0;
    double weight = 0.0; ///< in [0, 1]
};
/// Linear interpolation on strictly increasing `grid` (at least one point, else InternalError:
/// the interpolators never hold an empty grid), holding the end values outside it.
[[nodiscard]] Bracket1D frequency_bracket(std::span<const double> grid, double omega);
/// Periodic linear interpolation on directions increasing in [0, 2 pi) (at least one): `beta`
/// (any angle) between its neighbours on the circle, across 2 pi -> 0 when needed. An empty
/// `directions` is a bug (InternalError).
[[nodiscard]] Bracket1D direction_bracket(std::span<const double> directions, double beta);

/// Motion transfer functions H_c(omega, beta) [m/m, rad/m].
class MotionInterpolator {
public:
    /// Expands `rao` to the full circle. Throws InputError at the member
    /// ("MotionTransferFunctions::frequencies", "::directions", "::values") for an empty or
    /// inconsistent table or frequencies that do not increase strictly.
    explicit MotionInterpolator(const MotionTransferFunctions& rao);

    /// H of component `component` (0..5) at frequency `omega` [rad/s] and going-to relative
    /// direction `beta` [rad]: real and imaginary parts linear in omega and in beta. A component
    /// outside 0..5 is a bug (InternalError).
    [[nodiscard]] std::complex<double> value(int component, double omega, double beta) const;
    /// All six components.
    [[nodiscard]] std::array<std::complex<double>, dof> values(double omega, double beta) const;
    /// The full-circle table interpolated.
    [[nodiscard]] const MotionTransferFunctions& table() const { return table_; }

private:
    MotionTransferFunctions table_;
};

/// Mean wave-drift coefficients C(omega, beta) [N/m^2, N·m/m^2] and drift damping B(omega, beta).
class DriftInterpolator {
public:
    /// Expands `drift` to the full circle. Throws InputError as MotionInterpolator
    /// ("DriftCoefficients::frequencies", ...).
    explicit DriftInterpolator(const DriftCoefficients& drift);

    /// C at `omega` [rad/s] and `beta` [rad], linear in both (components 3-5 are zero for data
    /// given in 3-DOF form).
    [[nodiscard]] Vec6 coefficients(double omega, double beta) const;
    /// True when the data hold drift damping coefficients.
    [[nodiscard]] bool has_damping() const { return !table_.damping.empty(); }
    /// B at `omega` and `beta` (rows and columns surge, sway, yaw) [N·s/m^3, N·s/m^2, N·s/m];
    /// zero when has_damping() is false.
    [[nodiscard]] Mat3 damping(double omega, double beta) const;
    [[nodiscard]] const DriftCoefficients& table() const { return table_; }

private:
    DriftCoefficients table_;
};

/// Current or wind coefficients against the relative direction (periodic-linear).
class DirectionalInterpolator {
public:
    /// Expands `coefficients` to the full circle. Throws InputError at the member
    /// ("DirectionalCoefficients::directions", "::values") when they are empty or their sizes
    /// differ.
    explicit DirectionalInterpolator(const DirectionalCoefficients& coefficients);

    /// The coefficients at going-to relative direction `beta` [rad].
    [[nodiscard]] Vec6 value(double beta) const;
    [[nodiscard]] const DirectionalCoefficients& table() const { return table_; }

private:
    DirectionalCoefficients table_;
};

} // namespace hawser::vessel
