// LTS new-form keyword records (formats.md 8.2): the manual's examples read to the values the
// spec states, '/' and missing items take the current values, groups in any order, exact
// read -> write -> read round trips, and one InputError per rule with its field and column.

#include <filesystem>
#include <numbers>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "hawser/io/environment_line.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::io {
namespace {

using env::SeaState;
constexpr double degree = std::numbers::pi / 180.0;
const std::filesystem::path data_dir = std::filesystem::path(HAWSER_TEST_DATA_DIR) / "env";

SeaState
groups(std::string_view text, const SeaState& current = {}, EnvironmentGroups* given = nullptr) {
    EnvironmentLineOptions options;
    options.base_directory = data_dir;
    return read_environment_groups(text, current, {"env.dat", 7, 1}, options, given);
}

EnvironmentRecord record(std::string_view line, const SeaState& current = {}) {
    EnvironmentLineOptions options;
    options.base_directory = data_dir;
    return read_environment_record(line, current, {"env.dat", 7, 1}, options);
}

/// The error of reading `text`: "env.dat:7:<column>: error: <message>".
std::string error_of(std::string_view text, const SeaState& current = {}) {
    try {
        (void)groups(text, current);
    } catch (const InputError& e) {
        return e.describe();
    }
    return "no error";
}

void expect_same(const SeaState& a, const SeaState& b) {
    // The writer's numbers read back to the same doubles: compare exactly.
    ASSERT_EQ(a.waves.has_value(), b.waves.has_value());
    if (a.waves) {
        // A numerical table is directional already: the spreading does not apply to it and
        // stays what it was (the next WA group's '/' takes it).
        if (!std::holds_alternative<env::NumericalSpectrum>(a.waves->spectrum)) {
            EXPECT_EQ(a.waves->spreading.exponent, b.waves->spreading.exponent);
            EXPECT_EQ(a.waves->spreading.directions, b.waves->spreading.directions);
        }
        ASSERT_EQ(a.waves->spectrum.index(), b.waves->spectrum.index());
        std::visit(
            [&](const auto& s) {
                using T = std::decay_t<decltype(s)>;
                const auto& t = std::get<T>(b.waves->spectrum);
                if constexpr (std::is_same_v<T, env::PiersonMoskowitz>) {
                    EXPECT_EQ(s.Hs, t.Hs);
                    EXPECT_EQ(s.Tz, t.Tz);
                    EXPECT_EQ(s.direction, t.direction);
                } else if constexpr (std::is_same_v<T, env::Jonswap>) {
                    EXPECT_EQ(s.Hs, t.Hs);
                    EXPECT_EQ(s.Tp, t.Tp);
                    EXPECT_EQ(s.beta, t.beta);
                    EXPECT_EQ(s.gamma, t.gamma);
                    EXPECT_EQ(s.sigma_a, t.sigma_a);
                    EXPECT_EQ(s.sigma_b, t.sigma_b);
                    EXPECT_EQ(s.direction, t.direction);
                } else if constexpr (std::is_same_v<T, env::Torsethaugen>) {
                    EXPECT_EQ(s.Hs, t.Hs);
                    EXPECT_EQ(s.Tp, t.Tp);
                    EXPECT_EQ(s.direction, t.direction);
                } else if constexpr (std::is_same_v<T, env::OchiHubble>) {
                    for (const auto& [p, q] :
                         {std::pair{s.first, t.first}, std::pair{s.second, t.second}}) {
                        EXPECT_EQ(p.Hs, q.Hs);
                        EXPECT_EQ(p.Tp, q.Tp);
                        EXPECT_EQ(p.lambda, q.lambda);
                        EXPECT_EQ(p.direction, q.direction);
                    }
                } else if constexpr (std::is_same_v<T, env::NumericalSpectrum>) {
                    EXPECT_EQ(s.file, t.file);
                    EXPECT_EQ(s.omega, t.omega);
                    EXPECT_EQ(s.directions, t.directions);
                    EXPECT_EQ(s.density, t.density);
                }
            },
            a.waves->spectrum);
    }
    ASSERT_EQ(a.swell.has_value(), b.swell.has_value());
    if (a.swell) {
        EXPECT_EQ(a.swell->Hs, b.swell->Hs);
        EXPECT_EQ(a.swell->Tp, b.swell->Tp);
        EXPECT_EQ(a.swell->period_spread, b.swell->period_spread);
        EXPECT_EQ(a.swell->direction, b.swell->direction);
    }
    ASSERT_EQ(a.wind.has_value(), b.wind.has_value());
    if (a.wind) {
        EXPECT_EQ(a.wind->spectrum.index(), b.wind->spectrum.index());
        EXPECT_EQ(a.wind->speed, b.wind->speed);
        EXPECT_EQ(a.wind->reference_height, b.wind->reference_height);
        EXPECT_EQ(a.wind->direction, b.wind->direction);
        if (const auto* d = std::get_if<env::Davenport>(&a.wind->spectrum)) {
            EXPECT_EQ(d->surface_drag, std::get<env::Davenport>(b.wind->spectrum).surface_drag);
            EXPECT_EQ(d->scale_length, std::get<env::Davenport>(b.wind->spectrum).scale_length);
        }
        if (const auto* h = std::get_if<env::Harris>(&a.wind->spectrum)) {
            EXPECT_EQ(h->surface_drag, std::get<env::Harris>(b.wind->spectrum).surface_drag);
            EXPECT_EQ(h->scale_length, std::get<env::Harris>(b.wind->spectrum).scale_length);
        }
        if (const auto* c = std::get_if<env::ApiRp2a>(&a.wind->spectrum)) {
            EXPECT_EQ(c->c, std::get<env::ApiRp2a>(b.wind->spectrum).c);
        }
    }
    EXPECT_EQ(a.current.speed, b.current.speed);
    EXPECT_EQ(a.current.direction, b.current.direction);
    ASSERT_EQ(a.current.profile.size(), b.current.profile.size());
    for (std::size_t i = 0; i < a.current.profile.size(); ++i) {
        EXPECT_EQ(a.current.profile[i].depth, b.current.profile[i].depth);
        EXPECT_EQ(a.current.profile[i].speed, b.current.profile[i].speed);
        EXPECT_EQ(a.current.profile[i].direction, b.current.profile[i].direction);
    }
}

// The five example records of formats.md 8.2, each against its "Meaning" column: acceptance
// scenario S-27 of macros.md 13 (the next four tests).
TEST(EnvironmentLine, ManualExampleWithPm2HarrisSwellAndCurrent) {
    const auto r =
        record("2003 4 23 6 30  WA PM-2 7 8 200 3  WI H 22 / 120 / /  SW 2 14 1 90  CU 0.3 180 0");
    EXPECT_EQ(r.identification, (std::array<double, 5>{2003, 4, 23, 6, 30}));
    EXPECT_TRUE(r.given.waves && r.given.wind && r.given.swell && r.given.current);
    const auto& s = r.sea_state;
    ASSERT_TRUE(s.waves);
    const auto& pm = std::get<env::PiersonMoskowitz>(s.waves->spectrum);
    EXPECT_EQ(pm.Hs, 7.0);
    EXPECT_EQ(pm.Tz, 8.0);                   // PM-2 takes Tz
    EXPECT_EQ(pm.direction, 200.0 * degree); // going-to degrees -> radians
    EXPECT_EQ(s.waves->spreading.exponent, 3.0);
    EXPECT_EQ(s.waves->spreading.directions, 11);
    ASSERT_TRUE(s.wind);
    const auto& harris = std::get<env::Harris>(s.wind->spectrum);
    EXPECT_EQ(s.wind->speed, 22.0);
    EXPECT_EQ(s.wind->reference_height, 10.0); // '/': the default height
    EXPECT_EQ(s.wind->direction, 120.0 * degree);
    EXPECT_EQ(harris.surface_drag, 0.0025);
    EXPECT_EQ(harris.scale_length, 1800.0);
    ASSERT_TRUE(s.swell);
    EXPECT_EQ(s.swell->Hs, 2.0);
    EXPECT_EQ(s.swell->Tp, 14.0);
    EXPECT_EQ(s.swell->period_spread, 1.0);
    EXPECT_EQ(s.swell->direction, 90.0 * degree);
    EXPECT_EQ(s.current.speed, 0.3);
    EXPECT_EQ(s.current.direction, 180.0 * degree);
    EXPECT_TRUE(s.current.profile.empty());
}

TEST(EnvironmentLine, ManualExampleWithOchiHubbleSwellFirst) {
    const auto r =
        record("6 30 23 4 2003 SW 1.5 16 1.1 90 WA OH 7 8 1 200 3 12 6 120 / WI I 22 / 120");
    const auto& oh = std::get<env::OchiHubble>(r.sea_state.waves->spectrum);
    EXPECT_EQ(oh.first.Hs, 7.0);
    EXPECT_EQ(oh.first.Tp, 8.0);
    EXPECT_EQ(oh.first.lambda, 1.0);
    EXPECT_EQ(oh.first.direction, 200.0 * degree);
    EXPECT_EQ(r.sea_state.waves->spreading.exponent, 3.0);
    EXPECT_EQ(oh.second.Hs, 12.0);
    EXPECT_EQ(oh.second.Tp, 6.0);
    EXPECT_EQ(oh.second.direction, 120.0 * degree); // 120 is the part-2 direction
    EXPECT_EQ(oh.second.lambda, 1.0);               // and '/' its peakedness
    EXPECT_TRUE(std::holds_alternative<env::Iso19901>(r.sea_state.wind->spectrum));
    EXPECT_EQ(r.sea_state.swell->period_spread, 1.1);
    EXPECT_FALSE(r.given.current);
}

TEST(EnvironmentLine, ManualExampleJonswapWithDefaults) {
    const auto r = record("4 23 2003 6 30 WA JO 10 11 / / / / 190 0");
    const auto& j = std::get<env::Jonswap>(r.sea_state.waves->spectrum);
    EXPECT_EQ(j.Hs, 10.0);
    EXPECT_EQ(j.Tp, 11.0);
    EXPECT_EQ(j.beta, 1.25);
    EXPECT_EQ(j.gamma, 3.3);
    EXPECT_EQ(j.sigma_a, 0.07);
    EXPECT_EQ(j.sigma_b, 0.09);
    EXPECT_EQ(j.direction, 190.0 * degree);
    EXPECT_EQ(r.sea_state.waves->spreading.exponent, 0.0); // long-crested
    EXPECT_FALSE(r.sea_state.wind);
}

TEST(EnvironmentLine, ManualEnvDatRecordsWithIsoWindAtAGivenHeight) {
    const auto first = record("1 1 0 0 0 CU 0.3 180. 0. WA PM-2 6. 7. 220. 0. WI I 16. 12. 200.");
    EXPECT_EQ(first.sea_state.wind->reference_height, 12.0);
    EXPECT_EQ(first.sea_state.wind->direction, 200.0 * degree);
    const auto second =
        record("1 2 0 0 0 CU 0.3 190. 0. WA PM-2 6. 7. 230. 0. WI I 16. 12. 210.", first.sea_state);
    EXPECT_EQ(second.sea_state.current.direction, 190.0 * degree);
    EXPECT_EQ(std::get<env::PiersonMoskowitz>(second.sea_state.waves->spectrum).direction,
              230.0 * degree);
}

TEST(EnvironmentLine, BriefExampleWithoutIdentification) {
    EnvironmentGroups given;
    const SeaState s =
        groups("WA JO 10 11 / / / / 190 0 WI I 22 / 120 CU 0.3 180 0 SW 2 14 1 90", {}, &given);
    EXPECT_TRUE(given.waves && given.wind && given.current && given.swell);
    EXPECT_EQ(std::get<env::Jonswap>(s.waves->spectrum).Tp, 11.0);
    EXPECT_EQ(s.wind->speed, 22.0);
    EXPECT_EQ(s.swell->direction, 90.0 * degree);
}

TEST(EnvironmentLine, SlashAndMissingItemsTakeTheCurrentValues) {
    const SeaState first =
        groups("WA JO 8 12 1.1 2.0 0.06 0.1 45 4 WI D 30 20 90 0.003 1500 SW 2 14 1 90");
    // '/' keeps Hs, a keyword in place of a value and the end of the line keep the rest.
    const SeaState next = groups("WA JO / 9 WI D 25 SW 3", first);
    const auto& j = std::get<env::Jonswap>(next.waves->spectrum);
    EXPECT_EQ(j.Hs, 8.0);
    EXPECT_EQ(j.Tp, 9.0);
    EXPECT_EQ(j.beta, 1.1);
    EXPECT_EQ(j.gamma, 2.0);
    EXPECT_EQ(j.sigma_a, 0.06);
    EXPECT_EQ(j.sigma_b, 0.1);
    EXPECT_EQ(j.direction, 45.0 * degree);
    EXPECT_EQ(next.waves->spreading.exponent, 4.0);
    const auto& d = std::get<env::Davenport>(next.wind->spectrum);
    EXPECT_EQ(next.wind->speed, 25.0);
    EXPECT_EQ(next.wind->reference_height, 20.0);
    EXPECT_EQ(d.surface_drag, 0.003);
    EXPECT_EQ(d.scale_length, 1500.0);
    EXPECT_EQ(next.swell->Hs, 3.0);
    EXPECT_EQ(next.swell->Tp, 14.0);
    // a group not given keeps its settings; changing the wind type keeps the shared kappa
    // but takes the new type's own scale length.
    const SeaState harris = groups("WI H / / / SW / / / 100", next);
    EXPECT_EQ(std::get<env::Harris>(harris.wind->spectrum).surface_drag, 0.003);
    EXPECT_EQ(std::get<env::Harris>(harris.wind->spectrum).scale_length, 1800.0);
    EXPECT_EQ(std::get<env::Jonswap>(harris.waves->spectrum).Tp, 9.0);
    EXPECT_EQ(harris.swell->direction, 100.0 * degree);
    // A new spectrum type takes the shared items (height, period, direction, spreading) and its
    // own initial values for the rest.
    const SeaState oh = groups("WA OH / / / / / 2 15", next);
    const auto& o = std::get<env::OchiHubble>(oh.waves->spectrum);
    EXPECT_EQ(o.first.Hs, 8.0);
    EXPECT_EQ(o.first.Tp, 9.0);
    EXPECT_EQ(o.first.lambda, 1.0);
    EXPECT_EQ(o.second.Hs, 2.0);
    EXPECT_EQ(o.second.Tp, 15.0);
    EXPECT_EQ(o.second.direction, 0.0);
}

TEST(EnvironmentLine, RemovingWavesSwellAndWind) {
    const SeaState full = groups("WA DPS 6 9 10 2 SW 2 14 1 90 WI A 20 10 0 0.05");
    EXPECT_TRUE(std::holds_alternative<env::Torsethaugen>(full.waves->spectrum));
    EXPECT_EQ(std::get<env::ApiRp2a>(full.wind->spectrum).c, 0.05);
    const SeaState calm = groups("WA NONE SW 0 WI / 0", full);
    EXPECT_FALSE(calm.waves);
    EXPECT_FALSE(calm.swell);
    EXPECT_FALSE(calm.wind);
}

TEST(EnvironmentLine, KeywordsAndCodesAreCaseInsensitivePrefixes) {
    const SeaState s =
        groups("wave pm-1 4 30 0 Wind n 12 CURR 0.5 90 2 0 0.5 90 100 0.1 45 swel 1 12");
    EXPECT_EQ(std::get<env::PiersonMoskowitz>(s.waves->spectrum).Tz, std::nullopt);
    EXPECT_TRUE(std::holds_alternative<env::Iso19901>(s.wind->spectrum)); // N = ISO
    ASSERT_EQ(s.current.profile.size(), 2U);
    EXPECT_EQ(s.current.profile[1].depth, 100.0);
    EXPECT_EQ(s.current.profile[1].direction, 45.0 * degree);
    EXPECT_EQ(s.swell->Tp, 12.0);
    EXPECT_TRUE(std::holds_alternative<env::Jonswap>(groups("WA J 3 8").waves->spectrum));
    EXPECT_TRUE(std::holds_alternative<env::Torsethaugen>(groups("WA d 3 8").waves->spectrum));
}

TEST(EnvironmentLine, NumericalSpectrumByFileNameWithSlashes) {
    const SeaState s = groups("WA NUM manual_example.spc WI I 10");
    const auto& table = std::get<env::NumericalSpectrum>(s.waves->spectrum);
    EXPECT_EQ(table.file, "manual_example.spc");
    EXPECT_EQ(table.directions.size(), 3U);
    EXPECT_EQ(s.wind->speed, 10.0);
    // A loader sees the name as written, '/' included, and the next group still follows.
    EnvironmentLineOptions options;
    std::string seen;
    options.load_numerical_spectrum = [&](const std::string& name, const SourceLocation& at) {
        seen = name;
        EXPECT_EQ(at.column, 8U);
        return env::NumericalSpectrum{{0.5, 1.0}, {0.0}, {{1.0, 1.0}}, {}};
    };
    const SeaState t =
        read_environment_groups("WA NUM /data/sea/x.spc SW 1 10", {}, {"env.dat", 3, 1}, options);
    EXPECT_EQ(seen, "/data/sea/x.spc");
    EXPECT_EQ(std::get<env::NumericalSpectrum>(t.waves->spectrum).file, "/data/sea/x.spc");
    EXPECT_EQ(t.swell->Hs, 1.0);
    // '/' keeps the current table.
    const SeaState u = groups("WA NUM / SW 0", s);
    EXPECT_EQ(std::get<env::NumericalSpectrum>(u.waves->spectrum).file, "manual_example.spc");
}

TEST(EnvironmentLine, ANumericalSpectrumTheModelRejectsIsLocatedAtItsName) {
    EnvironmentLineOptions options;
    options.load_numerical_spectrum = [](const std::string&, const SourceLocation&) {
        return env::NumericalSpectrum{{0.5, 0.4}, {0.0}, {{1.0, 1.0}}, {}};
    };
    try {
        (void)read_environment_groups("WA NUM bad.spc", {}, {"env.dat", 3, 1}, options);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "env.dat");
        EXPECT_EQ(e.where().line, 3U);
        EXPECT_EQ(e.where().column, 8U);
        EXPECT_EQ(e.where().field, "NumericalSpectrum::omega"); // kept from the model's check
        EXPECT_EQ(e.describe(),
                  "env.dat:3:8: error: numerical spectrum 'bad.spc': numerical spectrum: "
                  "frequencies must be >= 0 and strictly increasing; frequency 2 is 0.4 rad/s");
    }
}

TEST(EnvironmentLine, WhatTheSyntaxCannotSayIsRefusedByTheWriter) {
    SeaState swell_as_waves;
    swell_as_waves.waves = env::Waves{env::Swell{.Hs = 2.0, .Tp = 12.0}, {}};
    EXPECT_TRUE(test::throws_input_error([&] { (void)write_environment_groups(swell_as_waves); },
                                         "Waves::spectrum"));
    SeaState unnamed;
    unnamed.waves = env::Waves{env::NumericalSpectrum{{0.5, 1.0}, {0.0}, {{1.0, 1.0}}, {}}, {}};
    EXPECT_TRUE(test::throws_input_error([&] { (void)write_environment_groups(unnamed); },
                                         "NumericalSpectrum::file",
                                         "without a file name"));
}

TEST(EnvironmentLine, ReadWriteReadRoundTrips) {
    const char* records[] = {
        "WA JO 10 11 / / / / 190 0 WI I 22 / 120 CU 0.3 180 0 SW 2 14 1 90",
        "WA OH 7 8 1 200 3 12 6 120 / WI D 22.5 33.3 -90 0.0031 1234.5",
        "WA PM-1 4.2 33.3 2.5 WI A 17 45 271.25 0.0125 CU 0.75 12.5 3 0 0.7 10 50 0.4 20 300 0.05 "
        "30",
        "WA PM-2 0.1 7.3 359.9 30 WI H 99 199 -359 0.002 1800 SW 0.5 25.1 3.3 -45",
        "WA DPS 9.5 13.7 0.1 1",
        "WA NUM manual_example.spc",
        "WA NONE SW 0 WI / 0",
    };
    for (const char* text : records) {
        const SeaState first = groups(text);
        const std::string written = write_environment_groups(first);
        const SeaState again = groups(written, SeaState{});
        SCOPED_TRACE(std::string(text) + " -> " + written);
        expect_same(first, again);
        // Written with every item: reading onto another current state gives the same.
        expect_same(first, groups(written, groups(records[2])));
    }
}

TEST(EnvironmentLine, WholeRecordRoundTrip) {
    const auto r = record("2003 4 23 6 30.5  WA PM-2 7 8 200 3  WI H 22 / 120 / /  SW 2 14 1 90");
    const std::string written = write_environment_record(r.identification, r.sea_state);
    EXPECT_EQ(
        written,
        "2003. 4. 23. 6. 30.5 WA PM-2 7. 8. 200. 3. SW 2. 14. 1. 90. WI H 22. 10. 120. 0.0025 "
        "1800. CU 0. 0. 0.");
    const auto again = record(written);
    EXPECT_EQ(again.identification, r.identification);
    expect_same(r.sea_state, again.sea_state);
}

TEST(EnvironmentLine, LongProfilesStayWithin256ColumnsOrWarn) {
    SeaState s;
    for (int i = 0; i < 20; ++i)
        s.current.profile.push_back({10.0 * i + 0.123, 0.123456789, 0.1 * i});
    std::vector<Diagnostic> warnings;
    const std::string written = write_environment_groups(s, &warnings);
    EXPECT_GT(written.size(), environment_limits::record_width);
    ASSERT_EQ(warnings.size(), 1U);
    EXPECT_NE(warnings[0].message.find("longer than 256"), std::string::npos);
    expect_same(s, groups(written)); // hawser reads records of any length
}

TEST(EnvironmentLine, ErrorsNameTheFieldAndTheColumn) {
    EXPECT_EQ(error_of("WA JO 10 1x"),
              "env.dat:7:10: error: field 'Tp' (environment record, group WA JO) expects a "
              "number, found \"1x\"");
    EXPECT_EQ(error_of("WA JO 10 11 XX 3"),
              "env.dat:7:13: error: field 'beta' (environment record, group WA JO) expects a "
              "number, found \"XX\"");
    EXPECT_EQ(error_of("WA QQ 10"),
              "env.dat:7:4: error: field 'spectrum code' (environment record, group WA) expects "
              "PM-1, PM-2, JO, DPS, OH, NUM or NONE, found \"QQ\"");
    EXPECT_EQ(error_of("WA P 10"),
              "env.dat:7:4: error: field 'spectrum code' (environment record, group WA) expects "
              "PM-1, PM-2, JO, DPS, OH, NUM or NONE, found \"P\""); // ambiguous prefix
    EXPECT_EQ(error_of("WA JO 10 11 / / / / 190 0 XY 3"),
              "env.dat:7:27: error: environment record: expected a group keyword (WA, WI, SW or "
              "CU), found \"XY\"");
    EXPECT_EQ(error_of("WA JO 10 45"),
              "env.dat:7:10: error: field 'Tp' (environment record, group WA JO) must be between "
              "0.5 and 40 s when the height is 10 m, found 45");
    EXPECT_EQ(error_of("WA JO 5"),
              "env.dat:7:8: error: field 'Tp' (environment record, group WA JO) is required when "
              "the height is 5 m (its default is 0 s)");
    EXPECT_EQ(error_of("WA JO 5 8 / 0.5"),
              "env.dat:7:13: error: field 'gamma' (environment record, group WA JO) must be "
              "between 1 and 20, found 0.5");
    EXPECT_EQ(error_of("WA JO 5 8 / / / / 400"),
              "env.dat:7:19: error: field 'direction' (environment record, group WA JO) must be "
              "between -360 and 360 deg, found 400");
    EXPECT_EQ(error_of("SW 2 14 14 90"),
              "env.dat:7:9: error: field 'delta T' (environment record, group SW) must be > 0 and "
              "< Tp = 14 s, found 14");
    EXPECT_EQ(error_of("WI X 22"),
              "env.dat:7:4: error: field 'wind type' (environment record, group WI) expects D, H, "
              "I, N or A, found \"X\"");
    EXPECT_EQ(error_of("WI A 22 10 0 0.5"),
              "env.dat:7:14: error: field 'C' (environment record, group WI) must be between 0.01 "
              "and 0.1, found 0.5");
    EXPECT_EQ(error_of("CU 0.3 180 2 50 0.3 0 50 0.1 0"),
              "env.dat:7:23: error: field 'depth 2' (environment record, group CU) must be deeper "
              "than level 1 (50 m), found 50");
    EXPECT_EQ(error_of("CU 0.3 180 2.5"),
              "env.dat:7:12: error: field 'levels' (environment record, group CU) expects an "
              "integer, found \"2.5\"");
    EXPECT_EQ(error_of("WA NONE WA JO 3 8"),
              "env.dat:7:9: error: environment record: group WA is given twice");
    EXPECT_EQ(error_of("W JO 3 8"),
              "env.dat:7:1: error: environment record: expected a group keyword (WA, WI, SW or "
              "CU), found \"W\"");
    EXPECT_EQ(error_of("WA NUM"),
              "env.dat:7:7: error: field 'file' (environment record, group WA NUM) has no "
              "default: no numerical spectrum is defined yet");
}

TEST(EnvironmentLine, IdentificationIsRequired) {
    try {
        (void)record("2003 4 x 6 30 WA NONE");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.describe(),
                  "env.dat:7:8: error: field 'T3' (environment record, identification) expects a "
                  "number, found \"x\"");
    }
    EXPECT_THROW((void)record("2003 4 23 6"), InputError);
}

} // namespace
} // namespace hawser::io
