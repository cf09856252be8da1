#include "hawser/lts/runner.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_pipeline.h>

#include "hawser/core/error.hpp"
#include "hawser/io/response_file.hpp"
#include "hawser/lts/store.hpp"
#include "hawser/report/json.hpp"
#include "hawser/report/lts_report.hpp"

namespace hawser::lts {

namespace {

// Sea states in flight per thread: enough to keep every thread busy while the serial stages
// read records and commit results, few enough to keep memory flat.
constexpr int tokens_per_thread = 4;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void check_values_per_record(int n) {
    const auto& allowed = io::response_file::allowed_values_per_record;
    if (std::find(allowed.begin(), allowed.end(), n) == allowed.end())
        throw invalid_value("values per record", fmt::format("expects 5, 10 or 100, found {}", n));
}

// Writes `path` through a temporary file renamed at the end, so a stop while writing never
// leaves half a file under the final name.
class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path path)
        : path_(std::move(path)), temporary_(path_.string() + ".part"), out_(temporary_) {
        if (!out_) throw std::runtime_error(fmt::format("cannot write {}", temporary_.string()));
    }
    std::ofstream& stream() { return out_; }
    void commit() {
        out_.close();
        if (!out_) throw std::runtime_error(fmt::format("cannot write {}", temporary_.string()));
        std::filesystem::rename(temporary_, path_);
    }

private:
    std::filesystem::path path_, temporary_;
    std::ofstream out_;
};

void count(RunSummary& summary, const analysis::LtsOutcome& o) {
    if (o.ok()) return;
    ++summary.failures[o.failure];
    summary.first_failure.try_emplace(o.failure, o.number, o.message);
    if (o.failure != analysis::LtsFailure::method_not_applicable) ++summary.failed;
}

} // namespace

std::filesystem::path store_path(const RunOptions& options) {
    return options.store.empty() ? std::filesystem::path(options.response_file.string() + ".lts.db")
                                 : options.store;
}

RunSummary write_outputs(const analysis::Case& c,
                         const std::filesystem::path& store_file,
                         const std::vector<analysis::PickItem>& picks,
                         const analysis::LtsRequest& request,
                         const RunOptions& options) {
    check_values_per_record(options.values_per_record);
    const ResultStore store(store_file, options.fingerprint, false);
    RunSummary summary;
    summary.store = store_file;
    const bool long_term = request.long_term || request.fatigue;
    std::optional<analysis::LtsAccumulator> sums;
    if (long_term) sums.emplace(c, request, options.long_term);
    const double hindcast_weight =
        1.0 / static_cast<double>(std::max<std::size_t>(1, store.stored_numbers().size()));
    AtomicFile response(options.response_file);
    std::optional<AtomicFile> json;
    if (options.json_lines) {
        json.emplace(*options.json_lines);
        json->stream() << report::lts_json_lines_header(picks).dump() << '\n';
    }
    std::vector<double> in_file_units;
    store.for_each([&](const StoredSeaState& s) {
        ++summary.records;
        count(summary, s.outcome);
        in_file_units.resize(s.outcome.values.size());
        for (std::size_t i = 0; i < s.outcome.values.size(); ++i)
            in_file_units[i] = i < picks.size()
                                   ? io::response_file_unit(s.outcome.values[i], picks[i].file_unit)
                                   : s.outcome.values[i];
        io::write_response_set(response.stream(), in_file_units, options.values_per_record);
        if (sums) sums->add(s.outcome, s.probability.value_or(hindcast_weight));
        if (json)
            json->stream() << report::lts_json_line(s.outcome, s.identification).dump() << '\n';
    });
    response.commit();
    AtomicFile identification(options.identification_file);
    std::vector<std::string> names;
    for (const auto& p : picks)
        names.push_back(p.name);
    io::write_identification_file(identification.stream(), names);
    identification.commit();
    if (json) json->commit();
    if (sums) {
        summary.long_term = sums->result();
        if (options.long_term_file) {
            AtomicFile file(*options.long_term_file);
            file.stream() << report::dump(report::long_term_json(*summary.long_term));
            file.commit();
        }
    }
    return summary;
}

RunSummary run(const analysis::Case& c,
               const RecordSource& source,
               const std::vector<analysis::PickItem>& picks,
               const analysis::LtsRequest& request,
               const RunOptions& options) {
    check_values_per_record(options.values_per_record);
    analysis::validate_lts_request(c, picks, request);
    const auto start = Clock::now();
    const std::filesystem::path store_file = store_path(options);
    int resumed = 0;
    int computed = 0;
    {
        ResultStore store(store_file, options.fingerprint, options.restart);
        const std::vector<int> done = store.stored_numbers();
        const std::unordered_set<int> stored(done.begin(), done.end());
        const int threads =
            options.threads > 0 ? options.threads : tbb::info::default_concurrency();
        const tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                              static_cast<std::size_t>(threads));
        Progress progress;
        progress.total = options.total_records;
        progress.done = static_cast<int>(done.size());

        struct Job {
            analysis::LtsRecord record;
            analysis::LtsOutcome outcome;
        };
        // The sea states in flight live in a ring of one slot per token, and the pipeline
        // passes pointers into it: at most `tokens` items are in the pipeline, and a token is
        // free again only once its item has left the last filter, so slot k % tokens is free
        // when item k enters. Owning objects in flight would be lost when the pipeline is
        // cancelled (a record source that throws), as oneTBB does not destroy them.
        const auto tokens = static_cast<std::size_t>(threads * tokens_per_thread);
        std::vector<Job> slots(tokens);
        std::size_t entered = 0;
        tbb::parallel_pipeline(
            tokens,
            tbb::make_filter<void, Job*>(tbb::filter_mode::serial_in_order,
                                         [&](tbb::flow_control& fc) -> Job* {
                                             for (;;) {
                                                 std::optional<analysis::LtsRecord> r = source();
                                                 if (!r) {
                                                     fc.stop();
                                                     return nullptr;
                                                 }
                                                 if (stored.contains(r->number)) {
                                                     ++resumed;
                                                     continue;
                                                 }
                                                 Job& job = slots[entered++ % tokens];
                                                 job = Job{std::move(*r), {}};
                                                 return &job;
                                             }
                                         }) &
                tbb::make_filter<Job*, Job*>(tbb::filter_mode::parallel,
                                             [&](Job* job) {
                                                 job->outcome = analysis::analyse_sea_state(
                                                     c, job->record, picks, request);
                                                 return job;
                                             }) &
                tbb::make_filter<Job*, void>(tbb::filter_mode::serial_in_order, [&](Job* job) {
                    store.put({job->outcome, job->record.identification, job->record.probability});
                    ++computed;
                    ++progress.done;
                    progress.computed = computed;
                    if (!job->outcome.ok() &&
                        job->outcome.failure != analysis::LtsFailure::method_not_applicable)
                        ++progress.failed;
                    progress.seconds = seconds_since(start);
                    if (options.on_progress) options.on_progress(progress);
                }));
    }
    RunSummary summary = write_outputs(c, store_file, picks, request, options);
    summary.computed = computed;
    summary.resumed = resumed;
    summary.seconds = seconds_since(start);
    return summary;
}

} // namespace hawser::lts
