// Timings of the thrust allocation (docs/performance.md): 8 ATA-controlled thrusters (6 azimuth
// units and 2 fixed bow tunnels, 14 DOFs) of a drill ship, all three components controlled.
// Each benchmark cycles through 8 demands; the time is per allocation. `BM_Allocation8`
// covers the unsaturated case, the heading-priority saturation (step 2 and step 3) and the
// common factor; `BM_Ata8` adds the demand (2.93) and the pose/velocity derivatives. The
// `Planned` variants build the allocation plan once and time only its application.

#include <array>
#include <cmath>
#include <numbers>

#include <benchmark/benchmark.h>

#include "hawser/mooring/thrusters.hpp"

namespace {

using namespace hawser;
using namespace hawser::mooring;

Thruster
unit(int number, double x1, double x2, double direction_deg, ThrusterKind kind, double cap) {
    Thruster t;
    t.number = number;
    t.position = Vec2(x1, x2);
    t.direction = direction_deg * std::numbers::pi / 180.0;
    t.kind = kind;
    t.capacity = cap;
    t.control = ThrusterControl::automatic;
    return t;
}

// 228 m drill ship: six 1.5 MN azimuths, two 0.6 MN bow tunnels.
ThrusterSystem drill_ship() {
    using enum ThrusterKind;
    ThrusterSystem s;
    s.thrusters = {unit(1, 95.0, -8.0, 0.0, azimuth, 1.5e6),
                   unit(2, 95.0, 8.0, 0.0, azimuth, 1.5e6),
                   unit(3, 20.0, -12.0, 0.0, azimuth, 1.5e6),
                   unit(4, 20.0, 12.0, 0.0, azimuth, 1.5e6),
                   unit(5, -100.0, -10.0, 0.0, azimuth, 1.5e6),
                   unit(6, -100.0, 10.0, 0.0, azimuth, 1.5e6),
                   unit(7, 105.0, 0.0, 90.0, fixed, 0.6e6),
                   unit(8, 100.0, 0.0, 90.0, fixed, 0.6e6)};
    return s;
}

// Demands around the compass, up to 1 MN surge, 0.8 MN sway and 30 MN m yaw; scale 1 keeps them
// feasible (s = t = 1), scale 25 saturates every one (20-25 MN against about 10 MN of capacity in
// surge or sway).
std::array<Vec3, 8> demands(double scale) {
    std::array<Vec3, 8> d;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double a = 0.785 * static_cast<double>(k);
        d[k] = scale * Vec3(1.0e6 * std::cos(a), 0.8e6 * std::sin(a), 3.0e7 * std::sin(2.0 * a));
    }
    return d;
}

// `planned`: the plan built once (make_allocation_plan) and applied per demand, as the static
// system does for the equilibrium and transient solvers; otherwise the wrapper plans every call.
void run_allocation(benchmark::State& state, bool planned) {
    const ThrusterSystem system = drill_ship();
    const bool saturate = state.range(0) != 0;
    const bool priority = state.range(1) != 0;
    const auto F = demands(saturate ? 25.0 : 1.0);
    const AllocationPlan plan = make_allocation_plan(system, {true, true, true});
    std::array<int, 4> steps{}; // how many cases end in each SaturationStep
    for (const Vec3& f : F) {   // every case must be in the regime it claims to time
        const auto r = allocate_thrust(system, f, {true, true, true}, priority);
        if (r.status != AllocationStatus::minimum_norm || r.saturated != saturate) {
            state.SkipWithError(r.message.c_str());
            return;
        }
        ++steps[static_cast<std::size_t>(r.saturation)];
    }
    state.counters["force_scaled"] = steps[1];
    state.counters["moment_scaled"] = steps[2];
    state.counters["common_factor"] = steps[3];
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = planned ? allocate_thrust(plan, F[i], priority)
                         : allocate_thrust(system, F[i], {true, true, true}, priority);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % F.size();
    }
}
void BM_Allocation8(benchmark::State& state) {
    run_allocation(state, false);
}
void BM_AllocationPlanned8(benchmark::State& state) {
    run_allocation(state, true);
}
BENCHMARK(BM_Allocation8)
    ->ArgNames({"saturated", "heading_priority"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 0});
BENCHMARK(BM_AllocationPlanned8)
    ->ArgNames({"saturated", "heading_priority"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 0});

void run_ata(benchmark::State& state, bool planned) {
    const ThrusterSystem system = drill_ship();
    ThrusterAssistance ata;
    ata.position_gain.diagonal() << 2.0e5, 2.0e5, 5.0e8;
    ata.velocity_gain.diagonal() << 4.0e6, 4.0e6, 1.0e10;
    ata.heading_priority = true;
    const AllocationPlan plan = make_allocation_plan(system, ata.mask);
    const AllocationPlan* p = planned ? &plan : nullptr;
    const auto offset = static_cast<double>(state.range(0)); // [m]
    std::array<Vec6, 8> poses;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const double a = 0.785 * static_cast<double>(k);
        poses[k] << offset * std::cos(a), offset * std::sin(a), 0.0, 0.0, 0.0, 0.05 * std::sin(a);
    }
    const Vec6 velocity = Vec6::Zero();
    int saturated = 0;
    for (const Vec6& pose : poses)
        saturated += automatic_thrust(ata, &system, pose, velocity).allocation.saturated ? 1 : 0;
    state.counters["saturated"] = saturated;
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = automatic_thrust(ata, &system, poses[i], velocity, {}, p);
        benchmark::DoNotOptimize(r);
        i = (i + 1) % poses.size();
    }
}
void BM_Ata8(benchmark::State& state) {
    run_ata(state, false);
}
void BM_AtaPlanned8(benchmark::State& state) {
    run_ata(state, true);
}
// Offsets of 30 m stay within the capacity, 50 m saturate every case (heading priority on).
BENCHMARK(BM_Ata8)->ArgName("offset_m")->Arg(30)->Arg(50);
BENCHMARK(BM_AtaPlanned8)->ArgName("offset_m")->Arg(30)->Arg(50);

} // namespace
