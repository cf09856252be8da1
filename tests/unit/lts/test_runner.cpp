// The long-term simulation runner: results in record order whatever the threads, the store that
// resumes a stopped run without losing or repeating a sea state, and the fingerprint that keeps
// two runs apart.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/analysis/lts.hpp"
#include "hawser/core/error.hpp"
#include "hawser/lts/runner.hpp"
#include "hawser/lts/store.hpp"

namespace hawser::lts {
namespace {

const analysis::Case& runner_semi() {
    static const analysis::Case c = analysis::Case::load(std::filesystem::path(HAWSER_SOURCE_DIR) /
                                                         "examples" / "semi-400m" / "case.toml");
    return c;
}

// A fresh folder per test under the build's temporary directory.
std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("hawser-lts-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::string bytes_of(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `n` sea states of the example: the case's own sea state with the wave height and the current
// speed changed record by record; record 3 carries a 10 m/s current and a 100 m/s wind from
// one side that no mooring holds (it fails: no equilibrium).
std::vector<analysis::LtsRecord> example_records(int n) {
    const env::SeaState unheld =
        runner_semi()
            .with_environment("WA JO 10 14 / 3.3 / / 150 0 WI I 100 10 150 CU 10.0 150 0")
            .sea_state();
    std::vector<analysis::LtsRecord> records;
    for (int k = 1; k <= n; ++k) {
        analysis::LtsRecord r;
        r.number = k;
        r.identification = {2020, 1, 1, 3.0 * k, static_cast<double>(k)};
        r.sea_state = runner_semi().sea_state();
        r.sea_state.current.speed = 0.1 * k;
        if (k == 3) r.sea_state = unheld;
        records.push_back(r);
    }
    return records;
}

// A source over `records` that throws after `stop_after` records (a run stopped part way).
RecordSource source_of(const std::vector<analysis::LtsRecord>& records,
                       int stop_after = std::numeric_limits<int>::max()) {
    auto next = std::make_shared<std::size_t>(0);
    return [&records, next, stop_after]() -> std::optional<analysis::LtsRecord> {
        if (static_cast<int>(*next) >= stop_after) throw std::runtime_error("stopped");
        if (*next >= records.size()) return std::nullopt;
        return records[(*next)++];
    };
}

RunOptions options_in(const std::filesystem::path& dir, int threads) {
    RunOptions o;
    o.response_file = dir / "RES.DAT";
    o.identification_file = dir / "ID_RES.DAT";
    o.json_lines = dir / "res.jsonl";
    o.values_per_record = 5;
    o.threads = threads;
    o.fingerprint = "test run";
    return o;
}

std::vector<analysis::PickItem> runner_picks() {
    const auto& c = runner_semi();
    return analysis::select_picks(analysis::pick_catalogue(c), analysis::default_pick_names(c));
}

TEST(LtsRunner, OneThreadAndTwoWriteTheSameFiles) {
    const auto records = example_records(6);
    const auto picks = runner_picks();
    const auto one = scratch("one");
    const auto two = scratch("two");
    const auto a = run(runner_semi(), source_of(records), picks, {}, options_in(one, 1));
    const auto b = run(runner_semi(), source_of(records), picks, {}, options_in(two, 2));
    EXPECT_EQ(a.records, 6);
    EXPECT_EQ(a.computed, 6);
    EXPECT_EQ(a.failed, 1) << "record 3";
    EXPECT_EQ(a.failures.begin()->second, 1);
    EXPECT_EQ(a.first_failure.begin()->second.first, 3);
    for (const char* file : {"RES.DAT", "ID_RES.DAT", "res.jsonl"})
        EXPECT_EQ(bytes_of(one / file), bytes_of(two / file)) << file;
    // 20 values, 5 per line: 4 lines per sea state; the failed one is there with NaN.
    const std::string res = bytes_of(one / "RES.DAT");
    EXPECT_EQ(std::count(res.begin(), res.end(), '\n'), 6 * 4);
    EXPECT_NE(res.find("NaN"), std::string::npos);
}

TEST(LtsRunner, AStoppedRunResumesWithoutLosingOrRepeatingASeaState) {
    const auto records = example_records(6);
    const auto picks = runner_picks();
    const auto whole = scratch("whole");
    (void)run(runner_semi(), source_of(records), picks, {}, options_in(whole, 2));

    const auto parts = scratch("parts");
    EXPECT_THROW((void)run(runner_semi(), source_of(records, 4), picks, {}, options_in(parts, 2)),
                 std::runtime_error);
    const auto resumed = run(runner_semi(), source_of(records), picks, {}, options_in(parts, 2));
    EXPECT_EQ(resumed.records, 6);
    EXPECT_EQ(resumed.resumed + resumed.computed, 6);
    EXPECT_GE(resumed.resumed, 1) << "the first run stored what it finished";
    for (const char* file : {"RES.DAT", "ID_RES.DAT", "res.jsonl"})
        EXPECT_EQ(bytes_of(whole / file), bytes_of(parts / file)) << file;

    // A third run finds everything stored and computes nothing.
    const auto again = run(runner_semi(), source_of(records), picks, {}, options_in(parts, 2));
    EXPECT_EQ(again.computed, 0);
    EXPECT_EQ(bytes_of(whole / "RES.DAT"), bytes_of(parts / "RES.DAT"));
}

TEST(LtsRunner, AStoreOfAnotherRunIsRefusedUnlessRestarted) {
    const auto records = example_records(2);
    const auto picks = runner_picks();
    const auto dir = scratch("other");
    auto options = options_in(dir, 1);
    (void)run(runner_semi(), source_of(records), picks, {}, options);
    options.fingerprint = "another run";
    EXPECT_THROW((void)run(runner_semi(), source_of(records), picks, {}, options), InputError);
    options.restart = true;
    const auto fresh = run(runner_semi(), source_of(records), picks, {}, options);
    EXPECT_EQ(fresh.computed, 2);
}

TEST(LtsRunner, ValuesPerRecordAreFiveTenOrAHundred) {
    auto options = options_in(scratch("vpr"), 1);
    options.values_per_record = 7;
    const auto records = example_records(1);
    EXPECT_THROW((void)run(runner_semi(), source_of(records), runner_picks(), {}, options),
                 InputError);
}

TEST(LtsStore, KeepsEveryBitOfTheValues) {
    const auto dir = scratch("store");
    StoredSeaState s;
    s.outcome.number = 4;
    s.outcome.values = {1.0 / 3.0, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e300};
    s.outcome.failure = analysis::LtsFailure::line_failed;
    s.outcome.message = "line 7: no solution";
    s.identification = {1, 2, 3, 4, 5};
    {
        ResultStore store(dir / "s.db", "f", false);
        store.put(s);
    }
    const ResultStore store(dir / "s.db", "f", false);
    EXPECT_EQ(store.stored_numbers(), std::vector<int>{4});
    int seen = 0;
    store.for_each([&](const StoredSeaState& r) {
        ++seen;
        EXPECT_EQ(r.outcome.number, 4);
        EXPECT_EQ(r.outcome.failure, analysis::LtsFailure::line_failed);
        EXPECT_EQ(r.outcome.message, s.outcome.message);
        ASSERT_EQ(r.outcome.values.size(), 4u);
        EXPECT_EQ(r.outcome.values[0], 1.0 / 3.0);
        EXPECT_TRUE(std::signbit(r.outcome.values[1]));
        EXPECT_TRUE(std::isnan(r.outcome.values[2]));
        EXPECT_EQ(r.identification[4], 5.0);
    });
    EXPECT_EQ(seen, 1);
}

TEST(LtsStore, DigestTellsInputsApart) {
    EXPECT_EQ(digest("abc"), digest("abc"));
    EXPECT_NE(digest("abc"), digest("abd"));
    EXPECT_EQ(digest("").size(), 16u);
}

} // namespace
} // namespace hawser::lts
