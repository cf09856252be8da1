#include "hawser/loads/current_load.hpp"

#include <array>
#include <cmath>
#include <span>

#include "hawser/loads/frames.hpp"

namespace hawser::loads {

namespace {

double norm_over(const Vec6& v, std::span<const Eigen::Index> indices) {
    double sum = 0.0;
    for (const Eigen::Index i : indices)
        sum += v(i) * v(i);
    return std::sqrt(sum);
}

/// d(n v_i)/dv_j for n = |v over `set`|: n delta_ij + v_i v_j / n (0 at n = 0, where the product
/// is differentiable with derivative 0).
void add_norm_times_v(const Vec6& velocity,
                      std::span<const Eigen::Index> set,
                      const Vec6& coefficient,
                      Vec6& force,
                      Mat6& jacobian) {
    const double n = norm_over(velocity, set);
    for (const Eigen::Index i : set) {
        force(i) -= coefficient(i) * n * velocity(i);
        if (n == 0.0) continue;
        for (const Eigen::Index j : set) {
            const double d = (i == j ? n : 0.0) + velocity(i) * velocity(j) / n;
            jacobian(i, j) -= coefficient(i) * d;
        }
    }
}

DampingForce original_damping(const vessel::Damping& damping, const Vec6& v) {
    using namespace component;
    DampingForce result;
    const Mat6& L = damping.linear;
    const Vec6& Q = damping.quadratic;
    // (2.29): only these linear terms; the quadratic ones are v_i |v_i| per component.
    result.force(surge) = -(L(surge, surge) * v(surge));
    result.force(sway) = -(L(sway, sway) * v(sway) + L(sway, yaw) * v(yaw));
    result.force(yaw) = -(L(yaw, sway) * v(sway) + L(yaw, yaw) * v(yaw));
    result.d_velocity(surge, surge) = -L(surge, surge);
    result.d_velocity(sway, sway) = -L(sway, sway);
    result.d_velocity(sway, yaw) = -L(sway, yaw);
    result.d_velocity(yaw, sway) = -L(yaw, sway);
    result.d_velocity(yaw, yaw) = -L(yaw, yaw);
    for (const Eigen::Index i : planar_components) {
        result.force(i) -= Q(i) * v(i) * std::abs(v(i));
        result.d_velocity(i, i) -= 2.0 * Q(i) * std::abs(v(i));
    }
    return result;
}

DampingForce extended_damping(const vessel::Damping& damping, const Vec6& v, DofModel dof) {
    const bool six_dof = dof.six();
    using namespace component;
    DampingForce result;
    if (six_dof) {
        result.force = -damping.linear * v;
        result.d_velocity = -damping.linear;
    } else {
        for (const Eigen::Index i : planar_components) {
            for (const Eigen::Index j : planar_components) {
                result.force(i) -= damping.linear(i, j) * v(j);
                result.d_velocity(i, j) = -damping.linear(i, j);
            }
        }
    }
    // (2.31): translational force -C_i |v_t| v_i ...
    const std::array<Eigen::Index, 3> t6 = {surge, sway, heave};
    const std::array<Eigen::Index, 2> t3 = {surge, sway};
    const std::array<Eigen::Index, 3> r6 = {roll, pitch, yaw};
    const std::array<Eigen::Index, 1> r3 = {yaw};
    const std::span<const Eigen::Index> translations =
        six_dof ? std::span<const Eigen::Index>(t6) : std::span<const Eigen::Index>(t3);
    const std::span<const Eigen::Index> rotations =
        six_dof ? std::span<const Eigen::Index>(r6) : std::span<const Eigen::Index>(r3);
    Vec6 translational = Vec6::Zero();
    Mat6 d_translational = Mat6::Zero();
    add_norm_times_v(v, translations, damping.quadratic, translational, d_translational);
    add_norm_times_v(v, rotations, damping.quadratic, result.force, result.d_velocity);
    // ... and its moment r x F_t about the origin added to the rotational components.
    const Vec3& r = damping.point_of_attack;
    const Vec3 F_t = translational.head<3>();
    const Vec3 moment = r.cross(F_t);
    result.force.head<3>() += F_t;
    result.force.tail<3>() += moment;
    result.d_velocity.topRows<3>() += d_translational.topRows<3>();
    for (Eigen::Index j = 0; j < 6; ++j) {
        const Vec3 dF = d_translational.block<3, 1>(0, j);
        result.d_velocity.block<3, 1>(3, j) += r.cross(dF);
    }
    dof.restrict(result.force);
    dof.restrict(result.d_velocity);
    return result;
}

} // namespace

CurrentCoefficients current_coefficients(const vessel::Vessel& vessel) {
    CurrentCoefficients result;
    if (!vessel.current_linear.empty()) result.linear.emplace(vessel.current_linear);
    if (!vessel.current_quadratic.empty()) result.quadratic.emplace(vessel.current_quadratic);
    return result;
}

CurrentForce current_force(const CurrentCoefficients& coefficients,
                           const Vec2& current,
                           const Vec6& pose,
                           const Vec6& velocity) {
    using namespace component;
    CurrentForce result;
    const Vec2 u_c = to_vessel_axes(current, pose(yaw));
    const Vec2 r(u_c.x() - velocity(surge), u_c.y() - velocity(sway));
    const double V = r.norm();
    result.relative_speed = V;
    if (V == 0.0 || coefficients.empty()) return result;
    const double beta = std::atan2(r.y(), r.x());
    result.relative_direction = beta;

    DirectionalSample linear;
    DirectionalSample quadratic;
    if (coefficients.linear) linear = sample(*coefficients.linear, beta);
    if (coefficients.quadratic) quadratic = sample(*coefficients.quadratic, beta);
    result.force = linear.value * V + quadratic.value * V * V;

    // Chain rule through (V, beta) of r = u_c - v: dV/dr = r / V, dbeta/dr = (-r2, r1) / V^2.
    const Vec6 dF_dV = linear.value + 2.0 * V * quadratic.value;
    const Vec6 dF_dbeta = linear.slope * V + quadratic.slope * V * V;
    const Vec2 dV_dr = r / V;
    const Vec2 dbeta_dr = Vec2(-r.y(), r.x()) / (V * V);
    Eigen::Matrix<double, 6, 2> dF_dr;
    dF_dr.col(0) = dF_dV * dV_dr.x() + dF_dbeta * dbeta_dr.x();
    dF_dr.col(1) = dF_dV * dV_dr.y() + dF_dbeta * dbeta_dr.y();
    result.d_velocity.col(surge) = -dF_dr.col(0);
    result.d_velocity.col(sway) = -dF_dr.col(1);
    // The current in vessel axes turns with the heading: du_c/dx6 = (u_c2, -u_c1).
    result.d_pose.col(yaw) = dF_dr * to_vessel_axes_rate(u_c);
    return result;
}

DampingForce damping_force(const vessel::Damping& damping,
                           const Vec6& velocity,
                           DampingModel model,
                           DofModel dof) {
    if (model == DampingModel::original) return original_damping(damping, velocity);
    return extended_damping(damping, velocity, dof);
}

StiffnessForce hydrostatic_force(const Mat3& hydrostatic, const Vec6& pose) {
    StiffnessForce result;
    result.force.segment<3>(component::heave) = -hydrostatic * pose.segment<3>(component::heave);
    result.d_pose.block<3, 3>(component::heave, component::heave) = -hydrostatic;
    return result;
}

} // namespace hawser::loads
