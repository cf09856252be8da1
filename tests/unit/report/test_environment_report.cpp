// Presentation of the environment and its spectra: units and keys of the text, CSV and JSON.

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/report/environment_report.hpp"

namespace hawser::report {
namespace {

env::SeaState sea() {
    env::SeaState s;
    s.waves =
        env::Waves{env::Jonswap{.Hs = 10.0, .Tp = 14.0, .direction = units::from_degrees(190.0)},
                   env::Spreading{.exponent = 2.0, .directions = 3}};
    s.wind = env::Wind{.spectrum = env::Davenport{}, .speed = 20.0, .direction = 0.5};
    s.current.speed = 0.8;
    return s;
}

TEST(SpectrumJson, HasTheDocumentedKeysInSi) {
    const auto summary = env::summarise_spectra(sea(), {0.4, 0.5}, {0.01, 0.02});
    const auto j = spectrum_json(summary);
    EXPECT_EQ(j.at("omega").size(), 2u);
    EXPECT_EQ(j.at("f").size(), 2u);
    EXPECT_FALSE(j.contains("swell")); // absent parts are left out
    const auto& waves = j.at("waves");
    for (const char* key : {"S", "m0", "m1", "m2", "Tz", "directions", "weights"})
        EXPECT_TRUE(waves.contains(key)) << key;
    EXPECT_DOUBLE_EQ(waves.at("m0").get<double>(), summary.waves->m0);
    // Three sectors of pi/3 centred on the mean: 130, 190, 250 deg (not wrapped), in rad; the
    // spreading adds pi/3 steps to the mean: rounding of a few operations on 3 rad, 1e-13.
    EXPECT_NEAR(waves.at("directions")[1].get<double>(), units::from_degrees(190.0), 1e-13);
    EXPECT_NEAR(waves.at("directions")[0].get<double>(), units::from_degrees(130.0), 1e-13);
    const auto& wind = j.at("wind");
    EXPECT_DOUBLE_EQ(wind.at("variance").get<double>(), summary.wind->variance);
    EXPECT_EQ(wind.at("S").size(), 2u);
    EXPECT_TRUE(wind.contains("U10"));
}

TEST(SpectrumCsv, HeadersNameTheUnits) {
    const auto csv = spectrum_csv(env::summarise_spectra(sea(), {0.4}, {0.01}));
    EXPECT_EQ(csv.rfind("omega_rad_s,S_waves_m2s_rad\n", 0), 0u) << csv;
    EXPECT_NE(csv.find("\n\nf_hz,S_wind_m2_s\n"), std::string::npos) << csv;
}

TEST(EnvironmentBlock, ListsEveryPartAndSaysWhatIsAbsent) {
    const auto text = environment_block(sea());
    EXPECT_NE(text.find("JONSWAP"), std::string::npos);
    EXPECT_NE(text.find("190.00 deg"), std::string::npos) << text;
    EXPECT_NE(text.find("Davenport"), std::string::npos);
    EXPECT_NE(text.find("Swell ....."), std::string::npos);
    EXPECT_NE(text.find(": none"), std::string::npos) << text;
    EXPECT_NE(text.find("0.80 m/s"), std::string::npos) << text;
}

} // namespace
} // namespace hawser::report
