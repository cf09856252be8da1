#include "hawser/mooring/thrusters.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "hawser/core/dof.hpp"
#include "hawser/core/error.hpp"

namespace hawser::mooring {

namespace {

using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using MatX3 = Eigen::Matrix<double, Eigen::Dynamic, 3>;

constexpr double infinity = std::numeric_limits<double>::infinity();
/// Length scale of the moment row when every ATA thruster sits at the vessel origin [m].
constexpr double fallback_length_scale = 1.0;

void set_vector(ThrusterOutput& out, const Vec2& f, double fallback_direction, double capacity) {
    out.force_vector = f;
    out.force = f.norm();
    out.direction = out.force > 0.0 ? std::atan2(f.y(), f.x()) : wrapped_angle(fallback_direction);
    out.utilisation = capacity > 0.0 ? out.force / capacity : 0.0;
}

bool within(const Vec2& q, double capacity, const AllocationOptions& options) {
    return q.norm() <= capacity * (1.0 + options.capacity_tolerance);
}

/// Largest s >= 0 with |a + s b| <= capacity, given |a| <= capacity (roughly); infinity when b = 0.
/// The root of |b|^2 s^2 + 2 a.b s + |a|^2 - cap^2 = 0 in its cancellation-free form.
double largest_factor(const Vec2& a, const Vec2& b, double capacity) {
    const double bb = b.squaredNorm();
    if (bb == 0.0) return infinity;
    const double ab = a.dot(b);
    const double c = std::min(a.squaredNorm() - capacity * capacity, 0.0);
    const double root = std::sqrt(std::max(ab * ab - bb * c, 0.0));
    return ab > 0.0 ? -c / (ab + root) : (-ab + root) / bb;
}

const char* component_name(Eigen::Index i) {
    static constexpr std::array<const char*, 3> names = {"surge", "sway", "yaw"};
    return names[static_cast<std::size_t>(i)];
}

} // namespace

Vec2 unit_vector(double direction) {
    return {std::cos(direction), std::sin(direction)};
}

Vec3 planar_of(const Vec2& r, const Vec2& f) {
    return {f.x(), f.y(), r.x() * f.y() - r.y() * f.x()};
}

Vec3 planar_resultant(const std::vector<ThrusterOutput>& thrusters) {
    Vec3 sum = Vec3::Zero();
    for (const ThrusterOutput& t : thrusters)
        sum += planar_of(t.position, t.force_vector);
    return sum;
}

ManualThrust manual_thrust(const ThrusterSystem& system) {
    ManualThrust result;
    for (const Thruster& thruster : system.thrusters) {
        if (thruster.control != ThrusterControl::manual) continue;
        ThrusterOutput out;
        out.number = thruster.number;
        out.kind = thruster.kind;
        out.control = thruster.control;
        out.position = thruster.position;
        const double capacity = std::max(thruster.capacity, 0.0);
        double force = thruster.force;
        if (std::abs(force) > capacity) {
            force = std::copysign(capacity, force);
            out.limited = true;
            result.capped = true;
        }
        set_vector(out, force * unit_vector(thruster.direction), thruster.direction, capacity);
        result.thrusters.push_back(out);
    }
    result.resultant = planar_resultant(result.thrusters);
    return result;
}

AtaDemand ata_demand(const ThrusterAssistance& assistance, const Vec6& pose, const Vec6& velocity) {
    using namespace component;
    AtaDemand result;
    const double heading = pose(yaw);
    const double c = std::cos(heading), s = std::sin(heading);
    // Reference point P = origin + R r_P; its error from the target resolved in vessel axes is
    // R^T (origin - target) + r_P: the lever arm is constant in vessel axes.
    const Vec2 origin_error =
        to_vessel_axes(Vec2(pose(surge), pose(sway)) - assistance.target, heading);
    result.error.head<2>() = origin_error + assistance.reference_point;
    result.error(planar::yaw) = wrapped_angle(heading - assistance.target_heading);
    result.velocity = Vec3(velocity(surge), velocity(sway), velocity(yaw));
    result.unmasked = -assistance.position_gain * result.error -
                      assistance.velocity_gain * result.velocity + assistance.constant_force;
    for (Eigen::Index i = 0; i < 3; ++i)
        result.demand(i) = assistance.mask[static_cast<std::size_t>(i)] ? result.unmasked(i) : 0.0;
    // d error / d (X1, X2, x6): rotation of the global error, and the wrap's unit slope.
    result.d_error_d_pose << c, s, origin_error.y(), -s, c, -origin_error.x(), 0.0, 0.0, 1.0;
    return result;
}

std::string_view to_string(AllocationStatus status) noexcept {
    switch (status) {
    case AllocationStatus::unlimited:
        return "unlimited";
    case AllocationStatus::direct:
        return "direct";
    case AllocationStatus::minimum_norm:
        return "minimum_norm";
    case AllocationStatus::least_squares:
        return "least_squares";
    case AllocationStatus::no_demand:
        return "no_demand";
    }
    return "unknown";
}

std::string_view to_string(SaturationStep step) noexcept {
    switch (step) {
    case SaturationStep::none:
        return "none";
    case SaturationStep::force_scaled:
        return "force_scaled";
    case SaturationStep::moment_scaled:
        return "moment_scaled";
    case SaturationStep::common_factor:
        return "common_factor";
    }
    return "unknown";
}

double AllocationResult::max_utilisation() const {
    double u = 0.0;
    for (const ThrusterOutput& thruster : thrusters)
        u = std::max(u, thruster.utilisation);
    return u;
}

AllocationPlan make_allocation_plan(const ThrusterSystem& system,
                                    const std::array<bool, 3>& mask,
                                    const AllocationOptions& options) {
    AllocationPlan plan;
    plan.mask = mask;
    plan.rank_tolerance = options.rank_tolerance;
    Eigen::Index m = 0; // the controlled components
    for (Eigen::Index i = 0; i < 3; ++i) {
        if (mask[static_cast<std::size_t>(i)]) plan.rows[static_cast<std::size_t>(m++)] = i;
    }
    plan.controlled = static_cast<int>(m);

    Eigen::Index n = 0;
    for (const Thruster& thruster : system.thrusters) {
        if (thruster.control != ThrusterControl::automatic) continue;
        AllocationUnit unit;
        unit.number = thruster.number;
        unit.first = n;
        unit.columns = thruster.kind == ThrusterKind::azimuth ? 2 : 1;
        unit.capacity = std::max(thruster.capacity, 0.0);
        unit.direction = thruster.direction;
        unit.axis = unit_vector(thruster.direction);
        plan.units.push_back(unit);
        n += unit.columns;
        // Its output at zero force; allocate_thrust fills in the force.
        ThrusterOutput out;
        out.number = thruster.number;
        out.kind = thruster.kind;
        out.control = thruster.control;
        out.position = thruster.position;
        set_vector(out, Vec2::Zero(), thruster.direction, unit.capacity);
        plan.idle.push_back(out);
    }
    plan.dofs = static_cast<int>(n);

    if (m == 0) {
        plan.status = AllocationStatus::no_demand;
        plan.message = "the control mask controls no component: no ATA force";
        return plan;
    }
    if (plan.units.empty()) {
        plan.status = AllocationStatus::unlimited;
        for (Eigen::Index k = 0; k < m; ++k) {
            const Eigen::Index i = plan.rows[static_cast<std::size_t>(k)];
            plan.AP(i, i) = 1.0;
        }
        plan.message = "no ATA-controlled thruster (ITHRDP = 2): demand delivered without limits";
        return plan;
    }

    // Full allocation matrix (3 x N), column [e1, e2, r1 e2 - r2 e1] per thruster DOF, and the
    // capacities W^1/2 per column.
    Mat3X A(3, n);
    VecX sqrt_w(n);
    double length = 0.0;
    for (std::size_t k = 0; k < plan.units.size(); ++k) {
        const AllocationUnit& unit = plan.units[k];
        const Vec2& r = plan.idle[k].position;
        length = std::max(length, r.norm());
        if (unit.columns == 2) {
            A.col(unit.first) = planar_of(r, Vec2::UnitX());
            A.col(unit.first + 1) = planar_of(r, Vec2::UnitY());
            sqrt_w.segment(unit.first, 2).setConstant(unit.capacity);
        } else {
            A.col(unit.first) = planar_of(r, unit.axis);
            sqrt_w(unit.first) = unit.capacity;
        }
    }
    plan.length_scale = length > 0.0 ? length : fallback_length_scale;
    plan.row_scale(planar::yaw) = 1.0 / plan.length_scale;

    // Controlled rows, the moment row divided by L so that the rank test compares like with like.
    MatX Ac(m, n);
    VecX row_scale(m);
    for (Eigen::Index k = 0; k < m; ++k) {
        const Eigen::Index i = plan.rows[static_cast<std::size_t>(k)];
        Ac.row(k) = A.row(i);
        row_scale(k) = plan.row_scale(i);
    }
    const MatX B = row_scale.asDiagonal() * Ac * sqrt_w.asDiagonal();
    const Eigen::JacobiSVD<MatX> svd(B, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VecX& sigma = svd.singularValues();
    const double sigma_max = sigma.size() > 0 ? sigma(0) : 0.0;
    int rank = 0;
    for (Eigen::Index k = 0; k < sigma.size(); ++k) {
        if (sigma_max > 0.0 && sigma(k) > options.rank_tolerance * sigma_max) ++rank;
    }
    plan.rank = rank;

    // Pc: N x m, T = Pc Fc.
    MatX Pc;
    if (rank == m && n == m) {
        plan.status = AllocationStatus::direct;
        Pc = Ac.partialPivLu().inverse();
    } else {
        plan.status = rank == m ? AllocationStatus::minimum_norm : AllocationStatus::least_squares;
        VecX sigma_inv = VecX::Zero(sigma.size());
        for (Eigen::Index k = 0; k < rank; ++k)
            sigma_inv(k) = 1.0 / sigma(k);
        const MatX B_pinv = svd.matrixV() * sigma_inv.asDiagonal() * svd.matrixU().transpose();
        Pc = sqrt_w.asDiagonal() * B_pinv * row_scale.asDiagonal();
    }
    MatX3 P = MatX3::Zero(n, 3); // N x 3 on the full demand; masked columns zero
    for (Eigen::Index k = 0; k < m; ++k)
        P.col(plan.rows[static_cast<std::size_t>(k)]) = Pc.col(k);
    for (AllocationUnit& unit : plan.units)
        unit.map.topRows(unit.columns) = P.middleRows(unit.first, unit.columns);
    plan.AP = A * P;
    plan.A = std::move(A);
    plan.P = std::move(P);

    std::string controlled;
    for (Eigen::Index k = 0; k < m; ++k) {
        if (k > 0) controlled += '+';
        controlled += component_name(plan.rows[static_cast<std::size_t>(k)]);
    }
    plan.message = fmt::format("{} controlled component(s) ({}), {} thruster DOF(s), rank {}: {}",
                               m,
                               controlled,
                               n,
                               rank,
                               to_string(plan.status));
    return plan;
}

AllocationResult allocate_thrust(const AllocationPlan& plan,
                                 const Vec3& demand,
                                 bool heading_priority,
                                 const AllocationOptions& options) {
    AllocationResult result;
    result.status = plan.status;
    result.controlled = plan.controlled;
    result.dofs = plan.dofs;
    result.rank = plan.rank;
    result.length_scale = plan.length_scale;
    for (Eigen::Index i = 0; i < 3; ++i) {
        if (plan.mask[static_cast<std::size_t>(i)]) result.demand(i) = demand(i);
    }
    result.thrusters = plan.idle;
    if (plan.status == AllocationStatus::no_demand || plan.status == AllocationStatus::unlimited) {
        if (plan.status == AllocationStatus::unlimited) result.delivered = result.demand;
        result.d_delivered_d_demand = plan.AP;
        result.message = plan.message;
        return result;
    }

    const Vec3& F = result.demand;
    const std::vector<AllocationUnit>& units = plan.units;
    if (plan.status == AllocationStatus::least_squares) {
        // |S (A_c T - F_c)| over the controlled rows, before saturation.
        const Vec3 error = plan.AP * F - F;
        Vec3 scaled = Vec3::Zero();
        for (Eigen::Index k = 0; k < plan.controlled; ++k) {
            const Eigen::Index i = plan.rows[static_cast<std::size_t>(k)];
            scaled(i) = plan.row_scale(i) * error(i);
        }
        result.residual = scaled.norm();
    }

    // Saturation (theory.md 2.6.4): T = t T_m + s T_h = P (k .* F) with k = (s, s, t); each
    // unit's force components are map (k .* F). The free factor phi of the active branch (s, t
    // or c) scales the part g of the demand: dT/dphi = P g.
    const auto all_within = [&](const Vec3& f) {
        return std::all_of(units.begin(), units.end(), [&](const AllocationUnit& u) {
            return within(u.map * f, u.capacity, options);
        });
    };
    Vec3 k = Vec3::Ones();
    Vec3 g = Vec3::Zero();
    std::size_t active = units.size();
    if (!all_within(F)) {
        const Vec3 F_h(F(planar::surge), F(planar::sway), 0.0);
        const Vec3 F_m(0.0, 0.0, F(planar::yaw));
        if (heading_priority && all_within(F_m)) {
            // Step 2: keep the moment, the largest feasible s in [0, 1].
            double s = 1.0;
            for (std::size_t j = 0; j < units.size(); ++j) {
                const AllocationUnit& u = units[j];
                const double s_j = largest_factor(u.map * F_m, u.map * F_h, u.capacity);
                if (s_j < s) {
                    s = s_j;
                    active = j;
                }
            }
            s = std::clamp(s, 0.0, 1.0);
            result.saturation = SaturationStep::force_scaled;
            result.s = s;
            k << s, s, 1.0;
            g = F_h;
        } else if (heading_priority) {
            // Step 3: even s = 0 is infeasible; scale the moment, drop F_h.
            double t = 1.0;
            for (std::size_t j = 0; j < units.size(); ++j) {
                const AllocationUnit& u = units[j];
                const double q = (u.map * F_m).norm();
                if (q > 0.0 && u.capacity / q < t) {
                    t = u.capacity / q;
                    active = j;
                }
            }
            result.saturation = SaturationStep::moment_scaled;
            result.s = 0.0;
            result.t = t;
            k << 0.0, 0.0, t;
            g = F_m;
        } else {
            // No heading priority: one common factor keeps the direction of the force vector.
            double c = 1.0;
            for (std::size_t j = 0; j < units.size(); ++j) {
                const AllocationUnit& u = units[j];
                const double q = (u.map * F).norm();
                if (q > 0.0 && u.capacity / q < c) {
                    c = u.capacity / q;
                    active = j;
                }
            }
            result.saturation = SaturationStep::common_factor;
            result.s = c;
            result.t = c;
            k.setConstant(c);
            g = F;
        }
        result.saturated = true;
    }
    const Vec3 kF = k.cwiseProduct(F);

    // d delivered / dF = A dT/dF with dT/dF = P diag(k) + (P g) dphi/dF. The limiting unit's
    // factor follows from |q| = capacity, q = map (k .* F): dphi/dF = -q^T dq/dF / (q^T dq/dphi).
    result.d_delivered_d_demand = plan.AP * k.asDiagonal();
    if (active < units.size()) {
        const AllocationUnit& u = units[active];
        const Vec2 q = u.map * kF;
        const double denominator = q.dot(u.map * g);
        if (denominator != 0.0) {
            const Eigen::RowVector3d rate = -(q.transpose() * u.map * k.asDiagonal()) / denominator;
            result.d_delivered_d_demand += (plan.AP * g) * rate;
        }
    }
    result.delivered = plan.AP * kF;
    for (std::size_t j = 0; j < units.size(); ++j) {
        const AllocationUnit& u = units[j];
        const Vec2 q = u.map * kF;
        const Vec2 f = u.columns == 2 ? q : Vec2(q.x() * u.axis);
        set_vector(result.thrusters[j], f, u.direction, u.capacity);
        result.thrusters[j].limited = j == active;
    }

    // The plan's part of the message, then the demand's: one allocation of the string.
    constexpr std::size_t tail = 96; // room for either addition below
    const bool least_squares = plan.status == AllocationStatus::least_squares;
    result.message.reserve(plan.message.size() + (least_squares ? tail : 0) +
                           (result.saturated ? tail : 0));
    result.message = plan.message;
    auto out = std::back_inserter(result.message);
    if (least_squares) {
        fmt::format_to(
            out,
            " (demand out of reach, residual {:.4g} N with the moment over L = {:.4g} m)",
            result.residual,
            result.length_scale);
    }
    if (result.saturated) {
        fmt::format_to(out,
                       "; saturated ({}): s = {:.6g}, t = {:.6g}, thruster {} limits",
                       to_string(result.saturation),
                       result.s,
                       result.t,
                       active < units.size() ? units[active].number : 0);
    }
    return result;
}

AllocationResult allocate_thrust(const ThrusterSystem& system,
                                 const Vec3& demand,
                                 const std::array<bool, 3>& mask,
                                 bool heading_priority,
                                 const AllocationOptions& options) {
    return allocate_thrust(
        make_allocation_plan(system, mask, options), demand, heading_priority, options);
}

AtaResult automatic_thrust(const ThrusterAssistance& assistance,
                           const ThrusterSystem* thrusters,
                           const Vec6& pose,
                           const Vec6& velocity,
                           const AllocationOptions& options,
                           const AllocationPlan* plan) {
    if (plan != nullptr && plan->mask != assistance.mask) {
        throw invalid_value(
            "automatic_thrust(plan)",
            fmt::format("the allocation plan is for the mask {:d} {:d} {:d}, the ATA's is "
                        "{:d} {:d} {:d}",
                        plan->mask[0],
                        plan->mask[1],
                        plan->mask[2],
                        assistance.mask[0],
                        assistance.mask[1],
                        assistance.mask[2]));
    }
    AtaResult result;
    result.demand = ata_demand(assistance, pose, velocity);
    if (plan != nullptr) {
        result.allocation =
            allocate_thrust(*plan, result.demand.demand, assistance.heading_priority, options);
    } else {
        const ThrusterSystem no_thrusters;
        result.allocation = allocate_thrust(thrusters != nullptr ? *thrusters : no_thrusters,
                                            result.demand.demand,
                                            assistance.mask,
                                            assistance.heading_priority,
                                            options);
    }
    if (thrusters == nullptr && result.allocation.status == AllocationStatus::unlimited) {
        result.allocation.message = "no THRUSTER DATA: demand delivered without limits";
    }
    result.delivered = result.allocation.delivered;
    Mat3 mask = Mat3::Zero();
    for (Eigen::Index i = 0; i < 3; ++i)
        mask(i, i) = assistance.mask[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    const Mat3& D = result.allocation.d_delivered_d_demand;
    const Mat3 d_pose = D * mask * (-assistance.position_gain) * result.demand.d_error_d_pose;
    const Mat3 d_velocity = D * mask * (-assistance.velocity_gain);
    for (Eigen::Index i = 0; i < 3; ++i) {
        for (Eigen::Index j = 0; j < 3; ++j) {
            const Eigen::Index row = planar_components[static_cast<std::size_t>(i)];
            const Eigen::Index col = planar_components[static_cast<std::size_t>(j)];
            result.d_pose(row, col) = d_pose(i, j);
            result.d_velocity(row, col) = d_velocity(i, j);
        }
    }
    result.derivatives_exact = !result.allocation.saturated;
    return result;
}

ThrustForces thrust_forces(const ThrusterSystem* thrusters,
                           const ThrusterAssistance* assistance,
                           const Vec6& pose,
                           const Vec6& velocity,
                           const ThrustOptions& options,
                           const AllocationPlan* plan) {
    ThrustForces result;
    Vec3 planar_force = Vec3::Zero();
    if (thrusters != nullptr) {
        result.manual = manual_thrust(*thrusters);
        planar_force += result.manual.resultant;
    }
    result.ata_active = assistance != nullptr && options.ata_on;
    if (result.ata_active) {
        result.ata =
            automatic_thrust(*assistance, thrusters, pose, velocity, options.allocation, plan);
        planar_force += result.ata.delivered;
        result.d_pose = result.ata.d_pose;
        result.d_velocity = result.ata.d_velocity;
        result.derivatives_exact = result.ata.derivatives_exact;
    }
    for (std::size_t i = 0; i < 3; ++i)
        result.force(planar_components[i]) = planar_force(static_cast<Eigen::Index>(i));
    return result;
}

} // namespace hawser::mooring
