#pragma once
// The rigid-body degrees of freedom of the vessel model (architecture.md "Conventions"): the
// 3-DOF horizontal-plane model {surge, sway, yaw} or all six, with the pose and the rotation of
// vessel points to global axes that every layer shares.
//
// A pose is the 6-vector (X1 north, X2 east, X3 down [m], x4 roll, x5 pitch, x6 heading [rad])
// in global axes, whatever the model. T(pose) turns vessel axes into global axes: 3-DOF
// T = Rz(x6), 6-DOF T = Rz(x6) Ry(x5) Rx(x4). Vectors and matrices of a 3-DOF model are 6-sized
// with their heave, roll and pitch entries zero.

#include <array>
#include <span>
#include <string_view>

#include "hawser/core/vec.hpp"

namespace hawser {

/// Indices of the six rigid-body components (0-based: surge, sway, heave, roll, pitch, yaw).
namespace component {
inline constexpr Eigen::Index surge = 0;
inline constexpr Eigen::Index sway = 1;
inline constexpr Eigen::Index heave = 2;
inline constexpr Eigen::Index roll = 3;
inline constexpr Eigen::Index pitch = 4;
inline constexpr Eigen::Index yaw = 5;
/// "surge", "sway", "heave", "roll", "pitch", "yaw".
inline constexpr std::array<std::string_view, 6> names = {
    "surge", "sway", "heave", "roll", "pitch", "yaw"};
} // namespace component

/// The 3-DOF set I3 = {surge, sway, yaw} (theory.md 2.19).
inline constexpr std::array<Eigen::Index, 3> planar_components = {
    component::surge, component::sway, component::yaw};
/// Heave, roll and pitch: the components a 3-DOF model leaves out.
inline constexpr std::array<Eigen::Index, 3> out_of_plane_components = {
    component::heave, component::roll, component::pitch};
/// All six.
inline constexpr std::array<Eigen::Index, 6> all_components = {0, 1, 2, 3, 4, 5};

/// The 3-DOF horizontal-plane model or the 6-DOF model.
class DofModel {
public:
    /// Surge, sway and yaw; the fairleads keep their initial depth.
    [[nodiscard]] static constexpr DofModel planar() noexcept { return DofModel(false); }
    /// All six rigid-body motions.
    [[nodiscard]] static constexpr DofModel full() noexcept { return DofModel(true); }
    /// planar() or full() as `six_dof` says (for readers of files that carry a flag).
    [[nodiscard]] static constexpr DofModel with_six_dof(bool six_dof) noexcept {
        return DofModel(six_dof);
    }
    constexpr DofModel() noexcept = default; ///< planar

    /// True for the 6-DOF model.
    [[nodiscard]] constexpr bool six() const noexcept { return six_; }
    /// 3 or 6.
    [[nodiscard]] constexpr int size() const noexcept { return six_ ? 6 : 3; }
    /// The model's components in increasing order: {0, 1, 5} or {0, ..., 5}.
    [[nodiscard]] std::span<const Eigen::Index> components() const noexcept {
        if (six_) return all_components;
        return planar_components;
    }
    /// Whether component `i` (0..5) is one of the model's.
    [[nodiscard]] constexpr bool has(Eigen::Index i) const noexcept {
        return six_ || i == component::surge || i == component::sway || i == component::yaw;
    }
    /// "3-DOF" or "6-DOF".
    [[nodiscard]] constexpr std::string_view name() const noexcept {
        return six_ ? "6-DOF" : "3-DOF";
    }

    /// T(pose): vessel axes -> global axes; Rz(x6) in 3-DOF, Rz(x6) Ry(x5) Rx(x4) in 6-DOF.
    [[nodiscard]] Mat3 rotation(const Vec6& pose) const;
    /// d T / d(x4, x5, x6) at `pose` (3-DOF: zero for roll and pitch).
    [[nodiscard]] std::array<Mat3, 3> rotation_rates(const Vec6& pose) const;
    /// The global position of the vessel point `point` (vessel axes) at `pose`: p + T r. In the
    /// 3-DOF model the point keeps its depth below the pose's X3.
    [[nodiscard]] Vec3 to_global(const Vec6& pose, const Vec3& point) const;

    /// Zeroes the components the model leaves out: of a vector, and the rows and columns of a
    /// matrix. Nothing in 6-DOF.
    void restrict(Vec6& vector) const noexcept;
    void restrict(Mat6& matrix) const noexcept;

    friend constexpr bool operator==(DofModel, DofModel) noexcept = default;

private:
    constexpr explicit DofModel(bool six_dof) noexcept : six_(six_dof) {}
    bool six_ = false;
};

/// The angle in (-pi, pi] [rad].
[[nodiscard]] double wrapped_angle(double angle);
/// Going-to direction relative to the vessel x1 axis of the global going-to direction
/// `global_direction`: global_direction - heading, wrapped to (-pi, pi] [rad].
[[nodiscard]] double relative_direction(double global_direction, double heading);
/// A horizontal vector given as (north, east) resolved in vessel axes (x1 forward, x2
/// starboard) at heading `heading` [rad]: (c n + s e, -s n + c e).
[[nodiscard]] Vec2 to_vessel_axes(const Vec2& global, double heading);
/// d/d(heading) of to_vessel_axes(global, heading), written with the local vector: (l2, -l1).
[[nodiscard]] Vec2 to_vessel_axes_rate(const Vec2& local);

/// Rotations about one axis by `angle` [rad] (right-handed, positive clockwise looking along the
/// axis), and their derivatives in the angle.
[[nodiscard]] Mat3 rotation_x(double angle);
[[nodiscard]] Mat3 rotation_y(double angle);
[[nodiscard]] Mat3 rotation_z(double angle);
[[nodiscard]] Mat3 rotation_x_rate(double angle);
[[nodiscard]] Mat3 rotation_y_rate(double angle);
[[nodiscard]] Mat3 rotation_z_rate(double angle);

} // namespace hawser
