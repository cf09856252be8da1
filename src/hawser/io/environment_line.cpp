#include "hawser/io/environment_line.hpp"

#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "hawser/core/units.hpp"
#include "hawser/io/item_splitter.hpp"
#include "hawser/io/numerical_spectrum.hpp"

namespace hawser::io {

namespace {

using namespace environment_limits;

enum class EnvironmentGroup { waves, wind, swell, current };

/// How the groups are written (the two-letter forms of the manual's examples).
constexpr std::array<std::string_view, 4> group_codes = {"WA", "WI", "SW", "CU"};
/// Keywords and codes are at least this long to count as a keyword (LE-2).
constexpr std::size_t min_keyword_letters = 2;

std::string_view code_of(EnvironmentGroup group) {
    return group_codes[static_cast<std::size_t>(group)];
}

char upper(char c) {
    return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (upper(a[i]) != upper(b[i])) return false;
    }
    return true;
}

bool is_prefix_ignoring_case(std::string_view prefix, std::string_view word) {
    return prefix.size() <= word.size() &&
           equals_ignoring_case(prefix, word.substr(0, prefix.size()));
}

std::optional<EnvironmentGroup> keyword_of(const Token& token) {
    if (token.null || token.text.size() < min_keyword_letters) return std::nullopt;
    std::optional<EnvironmentGroup> found;
    for (std::size_t i = 0; i < environment_keywords.size(); ++i) {
        if (!is_prefix_ignoring_case(token.text, environment_keywords[i])) continue;
        if (found) return std::nullopt; // not unique
        found = static_cast<EnvironmentGroup>(i);
    }
    return found;
}

/// An exact code, or the unique code it is a prefix of (LE-2); nullopt otherwise.
template <std::size_t N>
std::optional<std::size_t> match_code(std::string_view text,
                                      const std::array<std::string_view, N>& codes) {
    for (std::size_t i = 0; i < N; ++i) {
        if (equals_ignoring_case(text, codes[i])) return i;
    }
    std::optional<std::size_t> found;
    for (std::size_t i = 0; i < N; ++i) {
        if (!is_prefix_ignoring_case(text, codes[i])) continue;
        if (found) return std::nullopt;
        found = i;
    }
    return found;
}

template <std::size_t N> std::string list_of(const std::array<std::string_view, N>& codes) {
    std::string text;
    for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) text += i + 1 == N ? " or " : ", ";
        text += codes[i];
    }
    return text;
}

/// A value read for a field: the number (file units) and where it stood.
struct Value {
    double value = 0.0;
    std::size_t index = 0; ///< item index (where it would stand when defaulted)
    bool given = false;    ///< false: the default was taken
};

/// The items of one record, read group by group.
class Items {
public:
    Items(Record record, std::string_view line, SourceLocation at, std::size_t first)
        : record_(std::move(record)), line_(line), at_(std::move(at)), next_(first) {}

    [[nodiscard]] bool done() const { return next_ >= record_.size(); }
    [[nodiscard]] const Token& peek() const { return record_.items[next_]; }
    [[nodiscard]] std::size_t position() const { return next_; }
    void consume() { ++next_; }
    /// LE-4: the group ends at the end of the record or where a keyword stands.
    [[nodiscard]] bool group_ended() const { return done() || keyword_of(peek()).has_value(); }
    void set_label(std::string label) { record_.label = std::move(label); }
    [[nodiscard]] const Record& record() const { return record_; }

    /// A real; `fallback` (file units) for '/', a missing item or a keyword in its place.
    Value real(std::string_view field, double fallback) {
        if (group_ended()) return {fallback, next_, false};
        const std::size_t index = next_++;
        if (record_.items[index].null) return {fallback, index, false};
        return {read_real(record_, index, field), index, true};
    }

    Value integer(std::string_view field, int fallback) {
        if (group_ended()) return {static_cast<double>(fallback), next_, false};
        const std::size_t index = next_++;
        if (record_.items[index].null) return {static_cast<double>(fallback), index, false};
        return {static_cast<double>(read_int(record_, index, field)), index, true};
    }

    /// A code word, or nullopt for a default ('/', missing, keyword).
    std::optional<std::pair<std::string_view, std::size_t>> word(std::string_view field) {
        if (group_ended()) return std::nullopt;
        const std::size_t index = next_++;
        if (record_.items[index].null) return std::nullopt;
        return std::pair{read_word(record_, index, field), index};
    }

    /// A file name as written ('/' inside it allowed); nullopt for a default.
    std::optional<std::pair<std::string, std::size_t>> file_name() {
        if (group_ended()) return std::nullopt;
        const std::size_t index = next_;
        const Token& token = record_.items[index];
        const std::string_view raw = raw_item(line_, at_, token);
        if (raw == "/") {
            ++next_;
            return std::nullopt;
        }
        const std::size_t end_column = token.at.column + raw.size();
        while (next_ < record_.size() && record_.items[next_].at.column < end_column)
            ++next_;
        return std::pair{std::string(raw), index};
    }

    [[nodiscard]] InputError
    error(std::size_t index, std::string_view field, std::string_view what) const {
        return field_error(record_, index, field, what);
    }

private:
    Record record_;
    std::string_view line_;
    SourceLocation at_;
    std::size_t next_ = 0;
};

// Checks of the values read (dialogue.md 5.3 ranges).

void check_range(const Items& items,
                 const Value& v,
                 std::string_view field,
                 double lower,
                 double upper,
                 std::string_view unit) {
    if (!v.given || (v.value >= lower && v.value <= upper)) return;
    throw items.error(
        v.index,
        field,
        fmt::format("must be between {} and {}{}, found {}", lower, upper, unit, v.value));
}

void check_positive(const Items& items, const Value& v, std::string_view field) {
    if (!v.given || v.value > 0.0) return;
    throw items.error(v.index, field, fmt::format("must be positive, found {}", v.value));
}

double height(Items& items, std::string_view field, double fallback) {
    const Value v = items.real(field, fallback);
    check_range(items, v, field, 0.0, max_wave_height, " m");
    return v.value;
}

/// A period: within [0.5, 40] s when the height is positive, and > 0 then even as a default.
double period(Items& items, std::string_view field, double fallback, double Hs) {
    const Value v = items.real(field, fallback);
    if (Hs > 0.0 && !(v.value >= min_period && v.value <= max_period)) {
        const std::string what =
            v.given ? fmt::format("must be between {} and {} s when the height is {} m, found {}",
                                  min_period,
                                  max_period,
                                  Hs,
                                  v.value)
                    : fmt::format(
                          "is required when the height is {} m (its default is {} s)", Hs, v.value);
        throw items.error(v.index, field, what);
    }
    check_range(items, v, field, 0.0, max_period, " s");
    return v.value;
}

/// A direction in degrees, returned in radians; the default is kept exactly (no round trip
/// through degrees).
double direction(Items& items, std::string_view field, double fallback_radians) {
    const Value v = items.real(field, units::to_degrees(fallback_radians));
    if (!v.given) return fallback_radians;
    check_range(items, v, field, -max_direction, max_direction, " deg");
    return units::from_degrees(v.value);
}

double bounded(Items& items, std::string_view field, double fallback, double lower, double upper) {
    const Value v = items.real(field, fallback);
    check_range(items, v, field, lower, upper, "");
    return v.value;
}

// Defaults: the values the dialogue would show (LE-3), taken from the current state when it has
// the same quantity, else the dialogue's initial values.

struct WaveDefaults {
    std::string_view code = "NONE";
    double Hs = 0.0, Tp = 0.0, Tz = 0.0, direction = 0.0;
    double beta = env::spectrum_defaults::jonswap_beta;
    double gamma = env::spectrum_defaults::jonswap_gamma;
    double sigma_a = env::spectrum_defaults::jonswap_sigma_a;
    double sigma_b = env::spectrum_defaults::jonswap_sigma_b;
    double lambda1 = env::spectrum_defaults::ochi_hubble_lambda;
    double Hs2 = 0.0, Tp2 = 0.0, direction2 = 0.0;
    double lambda2 = env::spectrum_defaults::ochi_hubble_lambda;
    env::Spreading spreading;
    env::Torsethaugen torsethaugen; ///< keeps variant, normalisation and g of a current DPS
    const env::NumericalSpectrum* numerical = nullptr;
};

WaveDefaults wave_defaults(const env::SeaState& current) {
    WaveDefaults d;
    if (!current.waves) return d;
    d.spreading = current.waves->spreading;
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, env::PiersonMoskowitz>) {
                d.code = s.Tz ? "PM-2" : "PM-1";
                d.Hs = s.Hs;
                d.Tz = s.Tz.value_or(0.0);
                d.direction = s.direction;
            } else if constexpr (std::is_same_v<T, env::Jonswap>) {
                d.code = "JO";
                d.Hs = s.Hs;
                d.Tp = s.Tp;
                d.direction = s.direction;
                d.beta = s.beta;
                d.gamma = s.gamma;
                d.sigma_a = s.sigma_a;
                d.sigma_b = s.sigma_b;
            } else if constexpr (std::is_same_v<T, env::Torsethaugen>) {
                d.code = "DPS";
                d.Hs = s.Hs;
                d.Tp = s.Tp;
                d.direction = s.direction;
                d.torsethaugen = s;
            } else if constexpr (std::is_same_v<T, env::OchiHubble>) {
                d.code = "OH";
                d.Hs = s.first.Hs;
                d.Tp = s.first.Tp;
                d.lambda1 = s.first.lambda;
                d.direction = s.first.direction;
                d.Hs2 = s.second.Hs;
                d.Tp2 = s.second.Tp;
                d.lambda2 = s.second.lambda;
                d.direction2 = s.second.direction;
            } else if constexpr (std::is_same_v<T, env::Swell>) {
                d.Hs = s.Hs;
                d.Tp = s.Tp;
                d.direction = s.direction;
            } else {
                d.code = "NUM";
                d.numerical = &s;
            }
        },
        current.waves->spectrum);
    return d;
}

double spreading_exponent(Items& items, double fallback) {
    return bounded(items, "spreading exponent", fallback, 0.0, max_spreading_exponent);
}

env::NumericalSpectrum load_numerical(const std::string& name,
                                      const SourceLocation& at,
                                      const EnvironmentLineOptions& options) {
    env::NumericalSpectrum spectrum;
    if (options.load_numerical_spectrum) {
        spectrum = options.load_numerical_spectrum(name, at);
        try {
            env::validate(env::WaveSpectrum{spectrum});
        } catch (const InputError& e) {
            throw located(e, at, fmt::format("numerical spectrum '{}'", name));
        }
    } else {
        const std::filesystem::path path(name);
        spectrum =
            read_numerical_spectrum_file(path.is_absolute() ? path : options.base_directory / path);
    }
    spectrum.file = name;
    return spectrum;
}

std::optional<env::Waves>
read_waves(Items& items, const env::SeaState& current, const EnvironmentLineOptions& options) {
    const WaveDefaults d = wave_defaults(current);
    items.set_label(fmt::format("{}, group WA", options.label));
    std::string_view code = d.code;
    if (const auto word = items.word("spectrum code")) {
        const auto match = match_code(word->first, wave_spectrum_codes);
        if (!match) {
            throw items.error(
                word->second,
                "spectrum code",
                fmt::format("expects {}, found \"{}\"", list_of(wave_spectrum_codes), word->first));
        }
        code = wave_spectrum_codes[*match];
    }
    items.set_label(fmt::format("{}, group WA {}", options.label, code));
    env::Spreading spreading = d.spreading;
    if (code == "NONE") return std::nullopt;
    if (code == "NUM") {
        const auto name = items.file_name();
        if (!name) {
            if (!d.numerical) {
                throw items.error(items.position(),
                                  "file",
                                  "has no default: no numerical spectrum is defined yet");
            }
            return env::Waves{*d.numerical, spreading};
        }
        const SourceLocation at = items.record().location(name->second);
        return env::Waves{load_numerical(name->first, at, options), spreading};
    }
    if (code == "PM-1") {
        const double Hs = height(items, "Hs", d.Hs);
        const double dir = direction(items, "direction", d.direction);
        spreading.exponent = spreading_exponent(items, spreading.exponent);
        return env::Waves{env::PiersonMoskowitz{Hs, std::nullopt, dir}, spreading};
    }
    if (code == "PM-2") {
        const double Hs = height(items, "Hs", d.Hs);
        const double Tz = period(items, "Tz", d.Tz, Hs);
        const double dir = direction(items, "direction", d.direction);
        spreading.exponent = spreading_exponent(items, spreading.exponent);
        return env::Waves{env::PiersonMoskowitz{Hs, Tz, dir}, spreading};
    }
    if (code == "JO") {
        env::Jonswap j;
        j.Hs = height(items, "Hs", d.Hs);
        j.Tp = period(items, "Tp", d.Tp, j.Hs);
        j.beta = bounded(items, "beta", d.beta, min_beta, max_beta);
        j.gamma = bounded(items, "gamma", d.gamma, min_gamma, max_gamma);
        j.sigma_a = bounded(items, "sigma A", d.sigma_a, min_sigma, max_sigma);
        j.sigma_b = bounded(items, "sigma B", d.sigma_b, min_sigma, max_sigma);
        j.direction = direction(items, "direction", d.direction);
        spreading.exponent = spreading_exponent(items, spreading.exponent);
        return env::Waves{j, spreading};
    }
    if (code == "DPS") {
        env::Torsethaugen t = d.torsethaugen;
        t.Hs = height(items, "Hs", d.Hs);
        t.Tp = period(items, "Tp", d.Tp, t.Hs);
        t.direction = direction(items, "direction", d.direction);
        spreading.exponent = spreading_exponent(items, spreading.exponent);
        return env::Waves{t, spreading};
    }
    // OH, item order of A-13: part 1 Hs, Tp, lambda, direction, spreading; part 2 Hs, Tp,
    // direction, lambda.
    env::OchiHubble oh;
    oh.first.Hs = height(items, "Hs1", d.Hs);
    oh.first.Tp = period(items, "Tp1", d.Tp, oh.first.Hs);
    oh.first.lambda = bounded(items, "lambda1", d.lambda1, min_lambda, max_lambda);
    oh.first.direction = direction(items, "direction 1", d.direction);
    spreading.exponent = spreading_exponent(items, spreading.exponent);
    oh.second.Hs = height(items, "Hs2", d.Hs2);
    oh.second.Tp = period(items, "Tp2", d.Tp2, oh.second.Hs);
    oh.second.direction = direction(items, "direction 2", d.direction2);
    oh.second.lambda = bounded(items, "lambda2", d.lambda2, min_lambda, max_lambda);
    return env::Waves{oh, spreading};
}

std::optional<env::Swell>
read_swell(Items& items, const env::SeaState& current, const EnvironmentLineOptions& options) {
    items.set_label(fmt::format("{}, group SW", options.label));
    const env::Swell d = current.swell.value_or(env::Swell{});
    env::Swell s;
    s.Hs = height(items, "Hs", d.Hs);
    s.Tp = period(items, "Tp", d.Tp, s.Hs);
    const Value spread = items.real("delta T", d.period_spread);
    if (s.Hs > 0.0 && !(spread.value > 0.0 && spread.value < s.Tp)) {
        throw items.error(spread.index,
                          "delta T",
                          fmt::format("must be > 0 and < Tp = {} s, found {}{}",
                                      s.Tp,
                                      spread.value,
                                      spread.given ? "" : " (the default)"));
    }
    s.period_spread = spread.value;
    s.direction = direction(items, "direction", d.direction);
    if (s.Hs == 0.0) return std::nullopt; // Hs = 0 removes the swell
    return s;
}

constexpr std::array<std::string_view, 5> wind_codes = {"D", "H", "I", "N", "A"};

std::optional<env::Wind>
read_wind(Items& items, const env::SeaState& current, const EnvironmentLineOptions& options) {
    items.set_label(fmt::format("{}, group WI", options.label));
    const env::Wind d = current.wind.value_or(env::Wind{});
    env::Wind w;
    w.spectrum = d.spectrum;
    if (const auto word = items.word("wind type")) {
        const auto match = match_code(word->first, wind_codes);
        if (!match) {
            throw items.error(
                word->second,
                "wind type",
                fmt::format("expects {}, found \"{}\"", list_of(wind_codes), word->first));
        }
        switch (*match) {
        case 0:
            w.spectrum = env::Davenport{};
            break;
        case 1:
            w.spectrum = env::Harris{};
            break;
        case 4:
            w.spectrum = env::ApiRp2a{};
            break;
        default:
            w.spectrum = env::Iso19901{};
            break;
        }
        // Parameters of the same type are kept as the defaults; kappa is shared by D and H.
        if (w.spectrum.index() == d.spectrum.index()) w.spectrum = d.spectrum;
    }
    w.speed = bounded(items, "speed", d.speed, 0.0, max_wind_speed);
    w.reference_height =
        bounded(items, "reference height", d.reference_height, min_wind_height, max_wind_height);
    w.direction = direction(items, "direction", d.direction);
    auto shared_kappa = [&](double fallback) {
        if (const auto* dav = std::get_if<env::Davenport>(&d.spectrum)) return dav->surface_drag;
        if (const auto* har = std::get_if<env::Harris>(&d.spectrum)) return har->surface_drag;
        return fallback;
    };
    auto kappa_and_length = [&](auto& s) {
        const Value kappa = items.real("kappa", shared_kappa(s.surface_drag));
        check_positive(items, kappa, "kappa");
        const Value length = items.real("L", s.scale_length);
        check_positive(items, length, "L");
        s.surface_drag = kappa.value;
        s.scale_length = length.value;
    };
    if (auto* dav = std::get_if<env::Davenport>(&w.spectrum)) kappa_and_length(*dav);
    if (auto* har = std::get_if<env::Harris>(&w.spectrum)) kappa_and_length(*har);
    if (auto* api = std::get_if<env::ApiRp2a>(&w.spectrum))
        api->c = bounded(items, "C", api->c, min_api_c, max_api_c);
    if (w.speed == 0.0) return std::nullopt; // speed 0 removes the wind
    return w;
}

env::Current
read_current(Items& items, const env::SeaState& current, const EnvironmentLineOptions& options) {
    items.set_label(fmt::format("{}, group CU", options.label));
    const env::Current& d = current.current;
    env::Current c;
    c.speed = bounded(items, "speed", d.speed, 0.0, max_current_speed);
    c.direction = direction(items, "direction", d.direction);
    const Value levels = items.integer("levels", static_cast<int>(d.profile.size()));
    check_range(items, levels, "levels", 0.0, max_current_levels, "");
    const auto count = static_cast<std::size_t>(levels.value);
    for (std::size_t i = 0; i < count; ++i) {
        const env::CurrentLevel fallback =
            i < d.profile.size() ? d.profile[i] : env::CurrentLevel{};
        const std::string depth_field = fmt::format("depth {}", i + 1);
        const Value depth = items.real(depth_field, fallback.depth);
        if (depth.value < 0.0 || (i > 0 && !(depth.value > c.profile.back().depth))) {
            throw items.error(depth.index,
                              depth_field,
                              i == 0 ? fmt::format("must be >= 0 m, found {}", depth.value)
                                     : fmt::format("must be deeper than level {} ({} m), found "
                                                   "{}{}",
                                                   i,
                                                   c.profile.back().depth,
                                                   depth.value,
                                                   depth.given ? "" : " (the default)"));
        }
        env::CurrentLevel level;
        level.depth = depth.value;
        level.speed =
            bounded(items, fmt::format("speed {}", i + 1), fallback.speed, 0.0, max_current_speed);
        level.direction = direction(items, fmt::format("direction {}", i + 1), fallback.direction);
        c.profile.push_back(level);
    }
    return c;
}

env::SeaState read_groups(Items& items,
                          const env::SeaState& current,
                          const EnvironmentLineOptions& options,
                          EnvironmentGroups* given) {
    env::SeaState sea = current;
    EnvironmentGroups found;
    while (!items.done()) {
        const Token& token = items.peek();
        const auto group = keyword_of(token);
        if (!group) {
            throw InputError(token.at,
                             fmt::format("{}: expected a group keyword (WA, WI, SW or CU), "
                                         "found \"{}\"",
                                         options.label,
                                         token.text));
        }
        bool* seen = nullptr;
        switch (*group) {
        case EnvironmentGroup::waves:
            seen = &found.waves;
            break;
        case EnvironmentGroup::wind:
            seen = &found.wind;
            break;
        case EnvironmentGroup::swell:
            seen = &found.swell;
            break;
        case EnvironmentGroup::current:
            seen = &found.current;
            break;
        }
        if (*seen) {
            throw InputError(
                token.at,
                fmt::format("{}: group {} is given twice", options.label, code_of(*group)));
        }
        *seen = true;
        items.consume();
        switch (*group) {
        case EnvironmentGroup::waves:
            sea.waves = read_waves(items, current, options);
            break;
        case EnvironmentGroup::wind:
            sea.wind = read_wind(items, current, options);
            break;
        case EnvironmentGroup::swell:
            sea.swell = read_swell(items, current, options);
            break;
        case EnvironmentGroup::current:
            sea.current = read_current(items, current, options);
            break;
        }
    }
    try {
        env::validate(sea);
    } catch (const InputError& e) {
        throw located(e, items.record().at, options.label);
    }
    if (given) *given = found;
    return sea;
}

// Writing.

/// The items of a record in both number forms; the readable one is used when it fits.
class LineWriter {
public:
    LineWriter& word(std::string_view text) {
        items_.push_back({std::string(text), std::string(text)});
        return *this;
    }
    LineWriter& real(double value, double unit = 1.0) {
        const RealText text = format_real(value, unit);
        items_.push_back({text.readable, text.compact});
        return *this;
    }
    LineWriter& direction(double radians) { return real(radians, units::degree); }

    [[nodiscard]] std::string str(std::vector<Diagnostic>* warnings) const {
        std::string line = join(false);
        if (line.size() <= record_width) return line;
        line = join(true);
        if (line.size() > record_width && warnings) {
            Diagnostic warning;
            warning.message =
                fmt::format("environment record of {} characters is longer than {} (LE-1)",
                            line.size(),
                            record_width);
            warnings->push_back(std::move(warning));
        }
        return line;
    }

private:
    [[nodiscard]] std::string join(bool compact) const {
        std::string line;
        for (const auto& [readable, short_form] : items_) {
            if (!line.empty()) line += ' ';
            line += compact ? short_form : readable;
        }
        return line;
    }
    std::vector<std::pair<std::string, std::string>> items_;
};

void write_waves(LineWriter& out, const std::optional<env::Waves>& waves) {
    out.word("WA");
    if (!waves) {
        out.word("NONE");
        return;
    }
    const double n = waves->spreading.exponent;
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, env::PiersonMoskowitz>) {
                if (s.Tz) {
                    out.word("PM-2").real(s.Hs).real(*s.Tz);
                } else {
                    out.word("PM-1").real(s.Hs);
                }
                out.direction(s.direction).real(n);
            } else if constexpr (std::is_same_v<T, env::Jonswap>) {
                out.word("JO").real(s.Hs).real(s.Tp).real(s.beta).real(s.gamma);
                out.real(s.sigma_a).real(s.sigma_b).direction(s.direction).real(n);
            } else if constexpr (std::is_same_v<T, env::Torsethaugen>) {
                out.word("DPS").real(s.Hs).real(s.Tp).direction(s.direction).real(n);
            } else if constexpr (std::is_same_v<T, env::OchiHubble>) {
                out.word("OH").real(s.first.Hs).real(s.first.Tp).real(s.first.lambda);
                out.direction(s.first.direction).real(n);
                out.real(s.second.Hs).real(s.second.Tp).direction(s.second.direction);
                out.real(s.second.lambda);
            } else if constexpr (std::is_same_v<T, env::Swell>) {
                throw invalid_value(
                    "Waves::spectrum",
                    "a swell as the wave spectrum has no WA code; give it as the SW group");
            } else {
                if (s.file.empty()) {
                    throw invalid_value(
                        "NumericalSpectrum::file",
                        "a numerical spectrum without a file name cannot be written as WA NUM");
                }
                out.word("NUM").word(s.file);
            }
        },
        waves->spectrum);
}

void write_swell(LineWriter& out, const std::optional<env::Swell>& swell) {
    out.word("SW");
    if (!swell) {
        out.real(0.0);
        return;
    }
    out.real(swell->Hs).real(swell->Tp).real(swell->period_spread).direction(swell->direction);
}

void write_wind(LineWriter& out, const std::optional<env::Wind>& wind) {
    out.word("WI");
    if (!wind) {
        out.word("I").real(0.0);
        return;
    }
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, env::Davenport>) out.word("D");
            if constexpr (std::is_same_v<T, env::Harris>) out.word("H");
            if constexpr (std::is_same_v<T, env::ApiRp2a>) out.word("A");
            if constexpr (std::is_same_v<T, env::Iso19901>) out.word("I");
        },
        wind->spectrum);
    out.real(wind->speed).real(wind->reference_height).direction(wind->direction);
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, env::Davenport> || std::is_same_v<T, env::Harris>) {
                out.real(s.surface_drag).real(s.scale_length);
            } else if constexpr (std::is_same_v<T, env::ApiRp2a>) {
                out.real(s.c);
            }
        },
        wind->spectrum);
}

void write_current(LineWriter& out, const env::Current& current) {
    out.word("CU").real(current.speed).direction(current.direction);
    out.real(static_cast<double>(current.profile.size()));
    for (const auto& level : current.profile)
        out.real(level.depth).real(level.speed).direction(level.direction);
}

void write_groups(LineWriter& out, const env::SeaState& sea_state) {
    write_waves(out, sea_state.waves);
    write_swell(out, sea_state.swell);
    write_wind(out, sea_state.wind);
    write_current(out, sea_state.current);
}

} // namespace

env::SeaState read_environment_groups(std::string_view text,
                                      const env::SeaState& current,
                                      const SourceLocation& at,
                                      const EnvironmentLineOptions& options,
                                      EnvironmentGroups* given) {
    Items items(split_items(text, at), text, at, 0);
    return read_groups(items, current, options, given);
}

EnvironmentRecord read_environment_record(std::string_view line,
                                          const env::SeaState& current,
                                          const SourceLocation& at,
                                          const EnvironmentLineOptions& options) {
    Record record = split_items(line, at);
    record.label = fmt::format("{}, identification", options.label);
    EnvironmentRecord result;
    for (std::size_t i = 0; i < identification_items; ++i)
        result.identification[i] = read_real(record, i, fmt::format("T{}", i + 1));
    Items items(std::move(record), line, at, identification_items);
    result.sea_state = read_groups(items, current, options, &result.given);
    return result;
}

std::string write_environment_groups(const env::SeaState& sea_state,
                                     std::vector<Diagnostic>* warnings) {
    LineWriter out;
    write_groups(out, sea_state);
    return out.str(warnings);
}

std::string write_environment_record(
    const std::array<double, environment_limits::identification_items>& identification,
    const env::SeaState& sea_state,
    std::vector<Diagnostic>* warnings) {
    LineWriter out;
    for (const double value : identification)
        out.real(value);
    write_groups(out, sea_state);
    return out.str(warnings);
}

} // namespace hawser::io
