#include "hawser/analysis/lts.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <type_traits>
#include <variant>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hawser/analysis/motion.hpp"
#include "hawser/analysis/statics.hpp"
#include "hawser/analysis/tension.hpp"
#include "hawser/assess/headings.hpp"
#include "hawser/core/constants.hpp"
#include "hawser/core/error.hpp"
#include "hawser/mooring/positioning.hpp"

namespace hawser::analysis {

namespace {

constexpr double missing = std::numeric_limits<double>::quiet_NaN();
// An item's unit in the response file (the unit its name gives, converted at the io/ boundary,
// io::response_file_units) and in SI.
struct PickUnit {
    const char* file;
    const char* si;
};
constexpr PickUnit unit_none{"", ""};
constexpr PickUnit unit_metre{"m", "m"};
constexpr PickUnit unit_second{"s", "s"};
constexpr PickUnit unit_speed{"m/s", "m/s"};
constexpr PickUnit unit_acceleration{"m/s2", "m/s2"};
constexpr PickUnit unit_degree{"deg", "rad"};
constexpr PickUnit unit_kilonewton{"kN", "N"};
constexpr PickUnit unit_kilonewton_metre{"kNm", "N m"};

/// An item of the menu program's pick list `list`.
PickItem item(PickList list,
              std::string name,
              PickNeed need,
              PickUnit unit,
              std::function<double(const SeaStateAnalyses&)> value) {
    return {std::move(name), need, unit.file, unit.si, std::move(value), list};
}

// The record's sea state in the terms of the old-form record (formats.md 8.1).
template <typename Spectrum>
concept HasHs = requires(const Spectrum& s) {
    s.Hs;
};
template <typename Spectrum>
concept HasTp = requires(const Spectrum& s) {
    s.Tp;
};
template <typename Spectrum>
concept HasDirection = requires(const Spectrum& s) {
    s.direction;
};

double wave_height(const env::SeaState& s) {
    if (!s.waves) return 0.0;
    return std::visit(
        [](const auto& w) -> double {
            using W = std::decay_t<decltype(w)>;
            if constexpr (std::is_same_v<W, env::OchiHubble>)
                return std::hypot(w.first.Hs, w.second.Hs);
            else if constexpr (HasHs<W>)
                return w.Hs;
            else
                return missing;
        },
        s.waves->spectrum);
}

double wave_period(const env::SeaState& s) {
    if (!s.waves) return 0.0;
    return std::visit(
        [](const auto& w) -> double {
            using W = std::decay_t<decltype(w)>;
            if constexpr (std::is_same_v<W, env::PiersonMoskowitz>)
                return w.Hs > 0.0 ? env::peak_period(w) : 0.0;
            else if constexpr (std::is_same_v<W, env::OchiHubble>)
                return w.first.Tp;
            else if constexpr (HasTp<W>)
                return w.Tp;
            else
                return missing;
        },
        s.waves->spectrum);
}

double wave_direction(const env::SeaState& s) {
    if (!s.waves) return 0.0;
    return std::visit(
        [](const auto& w) -> double {
            using W = std::decay_t<decltype(w)>;
            if constexpr (std::is_same_v<W, env::OchiHubble>)
                return w.first.direction;
            else if constexpr (HasDirection<W>)
                return w.direction;
            else
                return missing;
        },
        s.waves->spectrum);
}

const env::SeaState& sea(const SeaStateAnalyses& a) {
    return a.record->sea_state;
}

void add_record_items(std::vector<PickItem>& items, const PickCatalogueOptions& options) {
    for (std::size_t k = 0; k < lts_identification_items; ++k)
        items.push_back(
            item(PickList::record,
                 fmt::format("TIME{} on ENVFIL", k + 1),
                 PickNeed::none,
                 unit_none,
                 [k](const SeaStateAnalyses& a) { return a.record->identification[k]; }));
    items.push_back(
        item(PickList::record, "HS on ENVFIL", PickNeed::none, unit_metre, [](const auto& a) {
            return wave_height(sea(a));
        }));
    items.push_back(
        item(PickList::record, "TP on ENVFIL", PickNeed::none, unit_second, [](const auto& a) {
            return wave_period(sea(a));
        }));
    items.push_back(
        item(PickList::record, "WAVDIR on ENVFIL", PickNeed::none, unit_degree, [](const auto& a) {
            return wave_direction(sea(a));
        }));
    items.push_back(
        item(PickList::record, "WINVEL on ENVFIL", PickNeed::none, unit_speed, [](const auto& a) {
            return sea(a).wind ? sea(a).wind->speed : 0.0;
        }));
    items.push_back(
        item(PickList::record, "WINDIR on ENVFIL", PickNeed::none, unit_degree, [](const auto& a) {
            return sea(a).wind ? sea(a).wind->direction : 0.0;
        }));
    items.push_back(
        item(PickList::record, "CURVEL on ENVFIL", PickNeed::none, unit_speed, [](const auto& a) {
            return sea(a).current.speed;
        }));
    items.push_back(
        item(PickList::record, "CURDIR on ENVFIL", PickNeed::none, unit_degree, [](const auto& a) {
            return sea(a).current.direction;
        }));
    if (!options.swell) return;
    items.push_back(
        item(PickList::record, "SWELL HS on ENVFIL", PickNeed::none, unit_metre, [](const auto& a) {
            return sea(a).swell ? sea(a).swell->Hs : 0.0;
        }));
    items.push_back(item(
        PickList::record, "SWELL TP on ENVFIL", PickNeed::none, unit_second, [](const auto& a) {
            return sea(a).swell ? sea(a).swell->Tp : 0.0;
        }));
    items.push_back(item(
        PickList::record, "SWELL DIR on ENVFIL", PickNeed::none, unit_degree, [](const auto& a) {
            return sea(a).swell ? sea(a).swell->direction : 0.0;
        }));
}

// The line of number `n` in the initial mooring force, or null.
const mooring::LineForce* initial_line(const SeaStateAnalyses& a, int n) {
    if (!a.initial) return nullptr;
    for (const auto& l : a.initial->lines)
        if (l.number == n && l.intact && l.solution.ok()) return &l;
    return nullptr;
}

void add_initialisation_items(std::vector<PickItem>& items, const std::vector<int>& lines) {
    for (int n : lines) {
        items.push_back(item(PickList::initialisation,
                             fmt::format("Pretension, kN, line {}", n),
                             PickNeed::lines,
                             unit_kilonewton,
                             [n](const auto& a) {
                                 const auto* l = initial_line(a, n);
                                 return l ? l->solution.fairlead_tension : missing;
                             }));
        items.push_back(item(PickList::initialisation,
                             fmt::format("Hor. distance to anchor, m, line {}", n),
                             PickNeed::lines,
                             unit_metre,
                             [n](const auto& a) {
                                 const auto* l = initial_line(a, n);
                                 return l ? l->solution.horizontal_distance : missing;
                             }));
        // Named apart from the tension table's "Safety factor, line n" (decisions D-122).
        items.push_back(item(PickList::initialisation,
                             fmt::format("Initial safety factor, line {}", n),
                             PickNeed::lines,
                             unit_none,
                             [n](const auto& a) {
                                 const auto* l = initial_line(a, n);
                                 return l && l->safety_factor ? *l->safety_factor : missing;
                             }));
    }
}

const mooring::Equilibrium* found(const SeaStateAnalyses& a) {
    return a.equilibrium && a.equilibrium->ok() ? a.equilibrium : nullptr;
}

double pose_value(const SeaStateAnalyses& a, int component) {
    const auto* e = found(a);
    return e ? e->solution.pose[component] : missing;
}

// The environment's force at the equilibrium: the four sources of the external-forces table.
Vec6 environmental_force(const loads::EnvironmentForces& f) {
    Vec6 total = Vec6::Zero();
    for (const auto* s : {&f.wind, &f.current, &f.wave_drift, &f.fixed})
        if (s->present) total += s->force;
    return total;
}

// Global direction towards which the horizontal force `f` (vessel axes) acts at `heading`.
double global_direction(const Vec6& f, double heading) {
    if (f[0] == 0.0 && f[1] == 0.0) return 0.0;
    const double d = std::remainder(heading + std::atan2(f[1], f[0]), constants::full_circle);
    return d < 0.0 ? d + constants::full_circle : d;
}

// The point `p` (vessel axes) in global axes at the pose (the horizontal-plane rotation: the
// reference point of 3.4.3.8 is a horizontal position).
Vec2 global_point(const Vec6& pose, const Vec3& p) {
    const double c = std::cos(pose[5]), s = std::sin(pose[5]);
    return {pose[0] + c * p[0] - s * p[1], pose[1] + s * p[0] + c * p[1]};
}

void add_equilibrium_items(std::vector<PickItem>& items, DofModel dof, bool reference_point) {
    const auto position = [&](std::string name, int component, PickUnit unit) {
        items.push_back(item(PickList::equilibrium_position,
                             std::move(name),
                             PickNeed::equilibrium,
                             unit,
                             [component](const auto& a) { return pose_value(a, component); }));
    };
    position("X_pos Equilibrium", 0, unit_metre);
    position("Y_pos Equilibrium", 1, unit_metre);
    position("YAW      Equilibrium", 5, unit_degree);
    if (dof.six()) {
        position("Z_pos Equilibrium", 2, unit_metre);
        position("ROLL     Equilibrium", 3, unit_degree);
        position("PITCH    Equilibrium", 4, unit_degree);
    }
    items.push_back(item(PickList::equilibrium_position,
                         "Offset Equilibrium, m",
                         PickNeed::equilibrium,
                         unit_metre,
                         [](const auto& a) {
                             const auto* e = found(a);
                             return e ? e->offset_distance : missing;
                         }));
    items.push_back(item(PickList::equilibrium_position,
                         "Offset direction Equilibrium, deg",
                         PickNeed::equilibrium,
                         unit_degree,
                         [](const auto& a) {
                             const auto* e = found(a);
                             return e ? e->offset_direction : missing;
                         }));
    if (reference_point)
        for (int k : {0, 1})
            items.push_back(
                item(PickList::equilibrium_position,
                     k == 0 ? "X_pos Ref. point Equilibrium" : "Y_pos Ref. point Equilibrium",
                     PickNeed::equilibrium,
                     unit_metre,
                     [k](const auto& a) {
                         const auto* e = found(a);
                         if (!e || !a.reference_point) return missing;
                         return global_point(e->solution.pose, *a.reference_point)[k];
                     }));

    items.push_back(item(PickList::equilibrium_forces,
                         "Total environmental force,     kN",
                         PickNeed::equilibrium,
                         unit_kilonewton,
                         [](const auto& a) {
                             const auto* e = found(a);
                             if (!e) return missing;
                             const Vec6 f = environmental_force(e->forces.environment);
                             return std::hypot(f[0], f[1]);
                         }));
    items.push_back(item(PickList::equilibrium_forces,
                         "Environmental force direction, deg",
                         PickNeed::equilibrium,
                         unit_degree,
                         [](const auto& a) {
                             const auto* e = found(a);
                             if (!e) return missing;
                             return global_direction(environmental_force(e->forces.environment),
                                                     e->solution.pose[5]);
                         }));
    items.push_back(item(PickList::equilibrium_forces,
                         "Total yaw moment, kNm",
                         PickNeed::equilibrium,
                         unit_kilonewton_metre,
                         [](const auto& a) {
                             const auto* e = found(a);
                             return e ? environmental_force(e->forces.environment)[5] : missing;
                         }));
    using Source = loads::SourceForce loads::EnvironmentForces::*;
    const std::array<std::pair<const char*, Source>, 3> sources = {
        std::pair{"Wind", &loads::EnvironmentForces::wind},
        std::pair{"Current", &loads::EnvironmentForces::current},
        std::pair{"Wave drift", &loads::EnvironmentForces::wave_drift}};
    for (const auto& [label, member] : sources)
        for (const auto& [what, component, unit] :
             {std::tuple{"force surge, kN", 0, unit_kilonewton},
              std::tuple{"force sway, kN", 1, unit_kilonewton},
              std::tuple{"moment yaw, kNm", 5, unit_kilonewton_metre}}) {
            const Source source = member;
            const int index = component;
            items.push_back(item(PickList::equilibrium_forces,
                                 fmt::format("{} {}", label, what),
                                 PickNeed::equilibrium,
                                 unit,
                                 [source, index](const auto& a) {
                                     const auto* e = found(a);
                                     if (!e) return missing;
                                     const auto& f = e->forces.environment.*source;
                                     return f.present ? f.force[index] : 0.0;
                                 }));
        }
}

const tension::LineTension* line_tension(const SeaStateAnalyses& a, int n) {
    if (!a.tension) return nullptr;
    for (const auto& t : a.tension->lines)
        if (t.line == n && t.ok()) return &t;
    return nullptr;
}

std::optional<double> table_safety_factor(const tension::LineTension& t) {
    return t.least_segment_safety_factor ? t.least_segment_safety_factor : t.safety_factor;
}

// The line of the largest (or least) `key` over the lines that have it; {value, line}.
template <typename Key>
std::pair<double, double> extreme_line(const SeaStateAnalyses& a, Key key, bool largest) {
    if (!a.tension) return {missing, missing};
    std::optional<double> best;
    int line = 0;
    for (const auto& t : a.tension->lines) {
        if (!t.ok()) continue;
        const std::optional<double> v = key(t);
        if (!v) continue;
        if (!best || (largest ? *v > *best : *v < *best)) {
            best = v;
            line = t.line;
        }
    }
    if (!best) return {missing, missing};
    return {*best, static_cast<double>(line)};
}

void add_tension_items(std::vector<PickItem>& items, const std::vector<int>& lines) {
    using Row = double tension::TensionRow::*;
    const std::array<std::pair<const char*, Row>, 7> columns = {
        std::pair{"Static tension, kN", &tension::TensionRow::static_tension},
        std::pair{"StD LF tension, kN", &tension::TensionRow::lf_sdev},
        std::pair{"Max LF tension, kN", &tension::TensionRow::lf_extreme},
        std::pair{"WF base tension, kN", &tension::TensionRow::wf_base},
        std::pair{"StD WF tension, kN", &tension::TensionRow::wf_sdev},
        std::pair{"Max WF tension, kN", &tension::TensionRow::wf_extreme},
        std::pair{"Max total tension, kN", &tension::TensionRow::total}};
    for (int n : lines) {
        for (const auto& [label, member] : columns) {
            const Row column = member;
            items.push_back(item(PickList::maximum_tension,
                                 fmt::format("{}, line {}", label, n),
                                 PickNeed::tension,
                                 unit_kilonewton,
                                 [n, column](const auto& a) {
                                     const auto* t = line_tension(a, n);
                                     return t ? t->max.*column : missing;
                                 }));
        }
        items.push_back(item(PickList::maximum_tension,
                             fmt::format("Safety factor, line {}", n),
                             PickNeed::tension,
                             unit_none,
                             [n](const auto& a) {
                                 const auto* t = line_tension(a, n);
                                 const auto f = t ? table_safety_factor(*t) : std::nullopt;
                                 return f ? *f : missing;
                             }));
        items.push_back(item(PickList::maximum_tension,
                             fmt::format("Max total anchor load, kN, line {}", n),
                             PickNeed::tension,
                             unit_kilonewton,
                             [n](const auto& a) {
                                 const auto* t = line_tension(a, n);
                                 return t ? t->anchor.max.total : missing;
                             }));
    }
    const auto max_total = [](const tension::LineTension& t) -> std::optional<double> {
        return t.max.total;
    };
    const auto min_total = [](const tension::LineTension& t) -> std::optional<double> {
        return t.min.total;
    };
    items.push_back(
        item(PickList::maximum_tension,
             "Largest max total tension, kN",
             PickNeed::tension,
             unit_kilonewton,
             [max_total](const auto& a) { return extreme_line(a, max_total, true).first; }));
    items.push_back(
        item(PickList::maximum_tension,
             "Line with largest max total tension",
             PickNeed::tension,
             unit_none,
             [max_total](const auto& a) { return extreme_line(a, max_total, true).second; }));
    items.push_back(
        item(PickList::maximum_tension,
             "Smallest safety factor",
             PickNeed::tension,
             unit_none,
             [](const auto& a) { return extreme_line(a, table_safety_factor, false).first; }));
    items.push_back(
        item(PickList::maximum_tension,
             "Line with smallest safety factor",
             PickNeed::tension,
             unit_none,
             [](const auto& a) { return extreme_line(a, table_safety_factor, false).second; }));
    for (int n : lines)
        items.push_back(item(PickList::minimum_tension,
                             fmt::format("Min total tension, kN, line {}", n),
                             PickNeed::tension,
                             unit_kilonewton,
                             [n](const auto& a) {
                                 const auto* t = line_tension(a, n);
                                 return t ? t->min.total : missing;
                             }));
    items.push_back(
        item(PickList::minimum_tension,
             "Smallest min total tension, kN",
             PickNeed::tension,
             unit_kilonewton,
             [min_total](const auto& a) { return extreme_line(a, min_total, false).first; }));
    items.push_back(
        item(PickList::minimum_tension,
             "Line with smallest min total tension",
             PickNeed::tension,
             unit_none,
             [min_total](const auto& a) { return extreme_line(a, min_total, false).second; }));
}

void add_transient_items(std::vector<PickItem>& items) {
    using Extreme = mooring::TransientExtreme mooring::TransientResult::*;
    const auto add = [&](const char* name, Extreme extreme, PickUnit unit, int part) {
        items.push_back(item(
            PickList::transient, name, PickNeed::transient, unit, [extreme, part](const auto& a) {
                if (!a.transient || !a.transient->ok()) return missing;
                const auto& x = a.transient->*extreme;
                return part == 0 ? x.value : part == 1 ? static_cast<double>(x.line) : x.time;
            }));
    };
    add("Max tension during transient, kN",
        &mooring::TransientResult::max_tension,
        unit_kilonewton,
        0);
    add("Line with max tension during transient",
        &mooring::TransientResult::max_tension,
        unit_none,
        1);
    add("Time of max tension, s", &mooring::TransientResult::max_tension, unit_second, 2);
    add("Min safety factor during transient",
        &mooring::TransientResult::min_safety_factor,
        unit_none,
        0);
    add("Line with min safety factor during transient",
        &mooring::TransientResult::min_safety_factor,
        unit_none,
        1);
    add("Time of min safety factor, s",
        &mooring::TransientResult::min_safety_factor,
        unit_second,
        2);
}

constexpr std::array<const char*, 6> mode_names = {
    "Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
constexpr int first_rotation = 3;

double optional_or_missing(const std::optional<double>& v) {
    return v ? *v : missing;
}

void add_motion_items(std::vector<PickItem>& items, DofModel dof) {
    for (int m = 0; m < static_cast<int>(mode_names.size()); ++m) {
        const PickUnit unit = m >= first_rotation ? unit_degree : unit_metre;
        const auto wf = [m](const SeaStateAnalyses& a) -> const response::WfResponseStatistics* {
            if (!a.motion || !a.motion->components[m].wf) return nullptr;
            return &*a.motion->components[m].wf;
        };
        const std::string mode = mode_names[m];
        items.push_back(item(
            PickList::vessel_motion, mode + " WF StD", PickNeed::motion, unit, [wf](const auto& a) {
                const auto* s = wf(a);
                return s ? s->position.sigma : missing;
            }));
        items.push_back(item(PickList::vessel_motion,
                             mode + " WF Sign.",
                             PickNeed::motion,
                             unit,
                             [wf](const auto& a) {
                                 const auto* s = wf(a);
                                 return s ? s->position.significant : missing;
                             }));
        items.push_back(item(
            PickList::vessel_motion, mode + " WF Max", PickNeed::motion, unit, [wf](const auto& a) {
                const auto* s = wf(a);
                return s ? s->position.extreme.value : missing;
            }));
        items.push_back(item(PickList::vessel_motion,
                             mode + " WF Tz, s",
                             PickNeed::motion,
                             unit_second,
                             [wf](const auto& a) {
                                 const auto* s = wf(a);
                                 return s ? optional_or_missing(s->position.zero_crossing_period)
                                          : missing;
                             }));
    }
    for (int m = 0; m < static_cast<int>(mode_names.size()); ++m) {
        if (!dof.six() && (m == 2 || m == 3 || m == 4)) continue;
        const PickUnit unit = m >= first_rotation ? unit_degree : unit_metre;
        const auto lf = [m](const SeaStateAnalyses& a) -> const response::LfResponseStatistics* {
            if (!a.motion || !a.motion->components[m].lf) return nullptr;
            return &*a.motion->components[m].lf;
        };
        const std::string mode = mode_names[m];
        items.push_back(item(
            PickList::vessel_motion, mode + " LF StD", PickNeed::motion, unit, [lf](const auto& a) {
                const auto* s = lf(a);
                return s ? s->sigma : missing;
            }));
        items.push_back(item(PickList::vessel_motion,
                             mode + " LF Sign.",
                             PickNeed::motion,
                             unit,
                             [lf](const auto& a) {
                                 const auto* s = lf(a);
                                 return s ? s->significant : missing;
                             }));
        items.push_back(item(
            PickList::vessel_motion, mode + " LF Max", PickNeed::motion, unit, [lf](const auto& a) {
                const auto* s = lf(a);
                return s ? s->max : missing;
            }));
        items.push_back(item(PickList::vessel_motion,
                             mode + " LF Tz, s",
                             PickNeed::motion,
                             unit_second,
                             [lf](const auto& a) {
                                 const auto* s = lf(a);
                                 return s ? optional_or_missing(s->zero_crossing_period) : missing;
                             }));
        items.push_back(item(
            PickList::vessel_motion, mode + " Tot Max", PickNeed::motion, unit, [m](const auto& a) {
                return a.motion ? optional_or_missing(a.motion->components[m].total_max) : missing;
            }));
    }
    constexpr std::array<const char*, 3> axes = {"surge", "sway", "heave"};
    for (int k = 0; k < static_cast<int>(axes.size()); ++k) {
        const auto force =
            [k](const SeaStateAnalyses& a) -> const response::SpecificForceStatistics* {
            if (!a.motion || !a.motion->specific_force) return nullptr;
            return &(*a.motion->specific_force)[k];
        };
        items.push_back(item(PickList::specific_force,
                             fmt::format("Spec. force {} StD, m/s2", axes[k]),
                             PickNeed::motion,
                             unit_acceleration,
                             [force](const auto& a) {
                                 const auto* s = force(a);
                                 return s ? s->sigma : missing;
                             }));
        items.push_back(item(PickList::specific_force,
                             fmt::format("Spec. force {} Max, m/s2", axes[k]),
                             PickNeed::motion,
                             unit_acceleration,
                             [force](const auto& a) {
                                 const auto* s = force(a);
                                 return s ? s->extreme.value : missing;
                             }));
    }
}

void add_static_force_items(std::vector<PickItem>& items, DofModel dof) {
    struct Component {
        const char* name;
        int index;
        PickUnit unit;
    };
    std::vector<Component> components = {{"force surge, kN", 0, unit_kilonewton},
                                         {"force sway, kN", 1, unit_kilonewton}};
    if (dof.six())
        components.insert(components.end(),
                          {{"force heave, kN", 2, unit_kilonewton},
                           {"moment roll, kNm", 3, unit_kilonewton_metre},
                           {"moment pitch, kNm", 4, unit_kilonewton_metre}});
    components.push_back({"moment yaw, kNm", 5, unit_kilonewton_metre});
    for (const auto& c : components) {
        const int index = c.index;
        items.push_back(item(PickList::mooring_force,
                             fmt::format("Mooring {}", c.name),
                             PickNeed::equilibrium,
                             c.unit,
                             [index](const auto& a) {
                                 const auto* e = found(a);
                                 return e ? e->forces.mooring.force[index] : missing;
                             }));
    }
    for (const auto& c : components) {
        if (c.index != 0 && c.index != 1 && c.index != 5) continue;
        const int index = c.index;
        items.push_back(item(PickList::thruster_force,
                             fmt::format("Thruster {}", c.name),
                             PickNeed::equilibrium,
                             c.unit,
                             [index](const auto& a) {
                                 const auto* e = found(a);
                                 return e ? e->forces.thrust.force[index] : missing;
                             }));
    }
}

std::vector<int> line_numbers(const Case& c) {
    std::vector<int> numbers;
    for (const auto& l : c.mooring().lines)
        numbers.push_back(l.number);
    return numbers;
}

// An answer or a name as compared: lower case, runs of blanks as one, no blanks at the ends.
std::string normalised(std::string_view text) {
    std::string out;
    bool blank = false;
    for (char ch : text) {
        if (ch == ' ' || ch == '\t') {
            blank = !out.empty();
            continue;
        }
        if (blank) out += ' ';
        blank = false;
        out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    return out;
}

// The most an analysis of the sea state must give besides a transient (which runs apart: its
// equilibrium is the intact one, before the lines break).
PickNeed needed(std::span<const PickItem> picks) {
    PickNeed need = PickNeed::none;
    for (const auto& p : picks)
        if (p.need != PickNeed::transient) need = std::max(need, p.need);
    return need;
}

bool needs(std::span<const PickItem> picks, PickNeed what) {
    return std::any_of(
        picks.begin(), picks.end(), [what](const auto& p) { return p.need == what; });
}

} // namespace

std::vector<PickItem> pick_catalogue(const Case& c, const PickCatalogueOptions& options) {
    std::vector<PickItem> items;
    const std::vector<int> lines = line_numbers(c);
    add_record_items(items, options);
    add_initialisation_items(items, lines);
    add_equilibrium_items(items, c.dof(), options.reference_point || default_reference_point(c));
    add_tension_items(items, lines);
    add_transient_items(items);
    add_motion_items(items, c.dof());
    add_static_force_items(items, c.dof());
    return items;
}

std::vector<PickItem> pick_list(std::span<const PickItem> catalogue, PickList list) {
    std::vector<PickItem> items;
    for (const auto& item : catalogue)
        if (item.list == list) items.push_back(item);
    return items;
}

std::vector<double> evaluate_picks(std::span<const PickItem> picks, const SeaStateAnalyses& a) {
    std::vector<double> values;
    values.reserve(picks.size());
    for (const auto& p : picks)
        values.push_back(p.value(a));
    return values;
}

mooring::MooringForce initial_mooring_force(const Case& c, const SystemVariant& system) {
    const SystemRef variant(c, system);
    return mooring::mooring_force(variant->lines, variant->initial_pose, variant->positioning);
}

std::vector<PickItem> select_picks(std::span<const PickItem> catalogue,
                                   std::span<const std::string> answers) {
    std::vector<std::string> names;
    names.reserve(catalogue.size());
    for (const auto& item : catalogue)
        names.push_back(normalised(item.name));
    std::vector<PickItem> picks;
    for (const auto& answer : answers) {
        std::string wanted = normalised(answer);
        const bool all = !wanted.empty() && wanted.back() == '*';
        if (all) wanted = normalised(wanted.substr(0, wanted.size() - 1));
        std::vector<std::size_t> matches;
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (!all && names[i] == wanted) {
                matches = {i};
                break;
            }
            if (names[i].starts_with(wanted)) matches.push_back(i);
        }
        if (matches.empty() || wanted.empty())
            throw invalid_value("pick",
                                fmt::format("no pick item is named \"{}\" (hawser lts --list-picks "
                                            "shows them)",
                                            answer));
        if (matches.size() > 1 && !all) {
            std::vector<std::string> candidates;
            for (std::size_t i : matches)
                candidates.push_back(catalogue[i].name);
            throw invalid_value("pick",
                                fmt::format("\"{}\" begins {} items: {}; give more of the name, or "
                                            "end it with * for all of them",
                                            answer,
                                            matches.size(),
                                            fmt::join(candidates, " | ")));
        }
        for (std::size_t i : matches)
            picks.push_back(catalogue[i]);
    }
    return picks;
}

std::vector<std::string> default_pick_names(const Case& c) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < lts_identification_items; ++k)
        names.push_back(fmt::format("TIME{} on ENVFIL", k + 1));
    names.insert(names.end(), {"X_pos Equilibrium", "Y_pos Equilibrium", "YAW      Equilibrium"});
    for (int n : line_numbers(c))
        names.push_back(fmt::format("Max total tension, kN, line {}", n));
    return names;
}

std::string_view to_string(LtsFailure failure) noexcept {
    switch (failure) {
    case LtsFailure::none:
        return "none";
    case LtsFailure::invalid_sea_state:
        return "sea state outside the models' domain";
    case LtsFailure::no_equilibrium:
        return "no equilibrium";
    case LtsFailure::lf_not_converged:
        return "LF motion not converged";
    case LtsFailure::line_failed:
        return "a line does not solve";
    case LtsFailure::transient_failed:
        return "transient stopped";
    case LtsFailure::method_not_applicable:
        return "tension method not applicable";
    case LtsFailure::other:
        return "other";
    }
    return "other";
}

void validate_lts_request(const Case& c,
                          std::span<const PickItem> picks,
                          const LtsRequest& request) {
    const PickNeed need = needed(picks);
    if (need >= PickNeed::lines && !c.has_positioning())
        (void)c.positioning(); // throws, naming the line
    if ((need == PickNeed::motion || need == PickNeed::tension ||
         needs(picks, PickNeed::transient)) &&
        !c.vessel())
        throw invalid_value("vessel",
                            "the picks need the vessel motion or a transient, and the case has no "
                            "vessel file");
    if (needs(picks, PickNeed::transient) && request.transient_breaks.empty())
        throw invalid_value("transient",
                            "a transient item is picked: give the lines that break (--break N)");
    (void)system_for(c, request.system); // InputError for a broken line that does not exist
    const auto lines = line_numbers(c);
    for (int n : request.transient_breaks)
        if (std::find(lines.begin(), lines.end(), n) == lines.end())
            throw invalid_value(
                "transient",
                fmt::format("line {} does not exist (lines {})", n, fmt::join(lines, ", ")));
}

namespace {

// The failure of an analysis that stopped, from what it reached.
LtsFailure
failure_of(const mooring::Equilibrium& e, const response::MotionResult* motion, bool lines_failed) {
    if (!e.ok()) return LtsFailure::no_equilibrium;
    if (motion && motion->lf && motion->lf->status != SolveStatus::converged)
        return LtsFailure::lf_not_converged;
    if (lines_failed) return LtsFailure::line_failed;
    return LtsFailure::other;
}

std::string not_applicable_message(const tension::TensionResult& t) {
    std::vector<std::string> parts;
    for (const auto& line : t.lines)
        if (line.not_applicable)
            parts.push_back(fmt::format("line {}: {}", line.line, *line.not_applicable));
    return parts.empty() ? std::string{}
                         : fmt::format("WF tension quasi-static for {}", fmt::join(parts, "; "));
}

// The waves of `waves` with significant height `hs` and peak period `tp`, in the same spectrum
// type where Hs and Tp describe it, else JONSWAP with MIMOSA's defaults (and the same spreading).
env::Waves
waves_with(const std::optional<env::Waves>& waves, double hs, double tp, double heading) {
    env::Waves out;
    if (waves) out.spreading = waves->spreading;
    const auto same =
        waves ? env::with_height_and_period(waves->spectrum, hs, tp, heading) : std::nullopt;
    out.spectrum =
        same ? *same : env::WaveSpectrum(env::Jonswap{.Hs = hs, .Tp = tp, .direction = heading});
    return out;
}

} // namespace

namespace {

// The fairlead tension statistics and the segments' damage rates of one sea state, in the order
// of lts_layout; NaN where the tensions (or a line's spectra) are missing.
void add_statistics(LtsOutcome& out,
                    const Case& c,
                    const tension::TensionResult* tensions,
                    const LtsRequest& request) {
    const LtsLayout layout = lts_layout(c);
    if (request.long_term) {
        out.statistics.assign(layout.lines.size() * lts_statistics_per_line, missing);
        for (std::size_t i = 0; tensions && i < layout.lines.size(); ++i) {
            const auto* t = [&]() -> const tension::LineTension* {
                for (const auto& l : tensions->lines)
                    if (l.line == layout.lines[i] && l.ok() && l.spectra) return &l;
                return nullptr;
            }();
            if (!t) continue;
            const auto& m = t->spectra->fairlead;
            const double m0 = m.lf.m0 + m.wf.m0;
            const double m2 = m.lf.m2 + m.wf.m2;
            out.statistics[i * lts_statistics_per_line] = t->max.static_tension;
            out.statistics[i * lts_statistics_per_line + 1] = std::sqrt(m0);
            out.statistics[i * lts_statistics_per_line + 2] =
                m2 > 0.0 ? constants::full_circle * std::sqrt(m0 / m2) : missing;
        }
    }
    if (request.fatigue) {
        out.damage_rates.assign(layout.segments.size(), missing);
        if (!tensions) return;
        for (const auto& line : fatigue::damage_rates(*tensions, *request.fatigue)) {
            if (!line.ok()) continue;
            for (const auto& s : line.segments) {
                const auto at = std::find(layout.segments.begin(),
                                          layout.segments.end(),
                                          std::pair{line.line, s.segment});
                if (at != layout.segments.end())
                    out.damage_rates[static_cast<std::size_t>(at - layout.segments.begin())] =
                        s.damage.rate;
            }
        }
    }
}

} // namespace

LtsRecord scatter_record(const Case& c, const io::ScatterRow& row, int number) {
    constexpr double deg = 180.0 / std::numbers::pi;
    env::SeaState s = c.sea_state();
    const double reference = assess::reference_direction(s).value_or(row.heading);
    s.waves = waves_with(s.waves, row.hs, row.tp, reference);
    s = assess::rotated(std::move(s), row.heading - reference);
    if (row.wind_speed) {
        if (!s.wind) s.wind = env::Wind{.direction = row.heading};
        s.wind->speed = *row.wind_speed;
    }
    if (row.current_speed) {
        if (s.current.speed > 0.0) {
            const double scale = *row.current_speed / s.current.speed;
            for (auto& level : s.current.profile)
                level.speed *= scale;
        } else {
            s.current.direction = row.heading;
        }
        s.current.speed = *row.current_speed;
    }
    LtsRecord r;
    r.number = number;
    r.identification = {
        static_cast<double>(number), row.hs, row.tp, row.heading * deg, row.probability};
    r.sea_state = std::move(s);
    r.probability = row.probability;
    return r;
}

namespace {

// The number of segments of line `number` (0 for a direct-table line).
int line_segments(const Case& c, int number) {
    for (const auto& l : c.mooring().lines) {
        if (l.number != number) continue;
        const auto* characteristic = c.mooring().find_characteristic(l.characteristic);
        return characteristic ? static_cast<int>(characteristic->segments.size()) : 0;
    }
    return 0;
}

} // namespace

LtsLayout lts_layout(const Case& c) {
    LtsLayout layout;
    for (const auto& l : c.mooring().lines) {
        layout.lines.push_back(l.number);
        const int segments = line_segments(c, l.number);
        for (int s = 1; s <= segments; ++s)
            layout.segments.emplace_back(l.number, s);
    }
    return layout;
}

LtsOutcome analyse_sea_state(const Case& c,
                             const LtsRecord& record,
                             std::span<const PickItem> picks,
                             const LtsRequest& request) {
    LtsOutcome out;
    out.number = record.number;
    SeaStateAnalyses a;
    a.record = &record;
    a.dof = c.dof();
    a.reference_point = default_reference_point(c);

    std::optional<mooring::MooringForce> initial;
    std::optional<EquilibriumAnalysis> equilibrium_result;
    std::optional<MotionAnalysis> motion_result;
    std::optional<TensionAnalysis> tension_result;
    std::optional<TransientAnalysis> transient_result;
    const PickNeed need = request.long_term || request.fatigue ? PickNeed::tension : needed(picks);
    try {
        if (needs(picks, PickNeed::lines)) {
            initial = initial_mooring_force(c, request.system);
            a.initial = &*initial;
        }
        if (need >= PickNeed::equilibrium || needs(picks, PickNeed::transient)) {
            env::validate(record.sea_state);
            const mooring::SeaStateLoads loads = c.loads_for(record.sea_state);
            if (need == PickNeed::tension) {
                TensionRequest t{request.system, {}, {}};
                if (request.long_term || request.fatigue) {
                    t.tension = c.file().tension_options;
                    t.tension->spectra = true;
                }
                tension_result = tension(c, loads, t);
                a.equilibrium = &tension_result->equilibrium;
                a.motion = &tension_result->motion;
                a.tension = &tension_result->tension;
                if (!tension_result->ok()) {
                    out.failure = failure_of(tension_result->equilibrium,
                                             &tension_result->motion,
                                             tension_result->tension.failed_lines > 0);
                    out.message = tension_result->message;
                } else if (auto note = not_applicable_message(tension_result->tension);
                           !note.empty()) {
                    out.failure = LtsFailure::method_not_applicable;
                    out.message = std::move(note);
                }
            } else if (need == PickNeed::motion) {
                motion_result = motion(c, loads, {request.system, {}});
                a.equilibrium = &motion_result->equilibrium;
                a.motion = &motion_result->motion;
                if (!motion_result->ok()) {
                    out.failure = failure_of(motion_result->equilibrium, a.motion, false);
                    out.message = motion_result->message;
                }
            } else if (need == PickNeed::equilibrium) {
                equilibrium_result = equilibrium(c, loads, {request.system, {}, {}});
                a.equilibrium = &equilibrium_result->equilibrium;
                if (!equilibrium_result->ok()) {
                    out.failure = LtsFailure::no_equilibrium;
                    out.message = equilibrium_result->message;
                }
            }
            if (needs(picks, PickNeed::transient)) {
                TransientRequest t;
                t.system = request.system;
                t.transient.broken_lines = request.transient_breaks;
                t.tension_with_motion = false;
                transient_result = transient(c, loads, t);
                a.transient = &transient_result->transient;
                if (!a.equilibrium) a.equilibrium = &transient_result->intact;
                // A transient that stops is a failure; a WF method note gives way to it.
                if (!transient_result->ok() && (out.failure == LtsFailure::none ||
                                                out.failure == LtsFailure::method_not_applicable)) {
                    out.failure = transient_result->intact.ok() ? LtsFailure::transient_failed
                                                                : LtsFailure::no_equilibrium;
                    out.message = transient_result->message;
                }
            }
        }
    } catch (const InputError& e) {
        out.failure = LtsFailure::invalid_sea_state;
        out.message = e.what();
    } catch (const ConvergenceError& e) {
        out.failure = LtsFailure::line_failed;
        out.message = e.what();
    } catch (const std::exception& e) {
        // Whatever else stops one sea state is recorded with it: the run goes on.
        out.failure = LtsFailure::other;
        out.message = e.what();
    }

    out.values = evaluate_picks(picks, a);
    if (request.long_term || request.fatigue) add_statistics(out, c, a.tension, request);
    return out;
}

} // namespace hawser::analysis
