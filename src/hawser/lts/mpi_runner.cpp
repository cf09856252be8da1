#include "hawser/lts/mpi_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <mpi.h>
#include <oneapi/tbb/concurrent_queue.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/task_arena.h>

#include "hawser/core/error.hpp"
#include "hawser/lts/store.hpp"

namespace hawser::lts {

namespace {

// The messages of a run: a rank asks rank 0 for records (one int: how many it wants), rank 0
// answers with their numbers (none: the run has no more), a rank sends each outcome back.
constexpr int mpi_tag_request = 1;
constexpr int mpi_tag_work = 2;
constexpr int mpi_tag_result = 3;
constexpr int mpi_root = 0;
// Sea states a rank keeps in flight per thread, and asks for more when half are left: the next
// chunk arrives while the rest computes, so no thread waits for rank 0's answer (rank 0's main
// thread answers between two of its own sea states, a few milliseconds each, tens at worst);
// few enough that the last chunks spread over every rank.
constexpr int mpi_in_flight_per_thread = 8;
// The main thread's nap when a poll found nothing to do: short against a sea state (milliseconds)
// so a rank never waits long for work, long enough that polling takes no core.
constexpr auto mpi_poll_nap = std::chrono::milliseconds(1);

using MpiClock = std::chrono::steady_clock;

void mpi_check(int code, const char* what) {
    if (code != MPI_SUCCESS) throw std::runtime_error(fmt::format("MPI: {} failed", what));
}

// An outcome as bytes (this machine's representation: every rank of a job runs the same
// program on the same kind of node).
class OutcomePacker {
public:
    template <class T> void put(const T& v) {
        const auto* p = reinterpret_cast<const unsigned char*>(&v);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    void put_doubles(const std::vector<double>& v) {
        put(static_cast<std::uint64_t>(v.size()));
        const auto* p = reinterpret_cast<const unsigned char*>(v.data());
        bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(double));
    }
    void put_string(const std::string& s) {
        put(static_cast<std::uint64_t>(s.size()));
        bytes_.insert(bytes_.end(), s.begin(), s.end());
    }
    [[nodiscard]] const std::vector<unsigned char>& bytes() const noexcept { return bytes_; }

private:
    std::vector<unsigned char> bytes_;
};

class OutcomeUnpacker {
public:
    explicit OutcomeUnpacker(const std::vector<unsigned char>& bytes) : bytes_(bytes) {}
    template <class T> T get() {
        T v{};
        take(&v, sizeof(T));
        return v;
    }
    std::vector<double> get_doubles() {
        const auto n = get<std::uint64_t>();
        if (n > (bytes_.size() - at_) / sizeof(double)) malformed();
        std::vector<double> v(static_cast<std::size_t>(n));
        take(v.data(), v.size() * sizeof(double));
        return v;
    }
    std::string get_string() {
        const auto n = get<std::uint64_t>();
        if (n > bytes_.size() - at_) malformed();
        std::string s(static_cast<std::size_t>(n), '\0');
        take(s.data(), s.size());
        return s;
    }
    [[nodiscard]] bool finished() const noexcept { return at_ == bytes_.size(); }

private:
    [[noreturn]] static void malformed() {
        throw std::runtime_error("MPI: a malformed sea-state message");
    }
    void take(void* to, std::size_t n) {
        if (n > bytes_.size() - at_) malformed();
        if (n > 0) std::memcpy(to, bytes_.data() + at_, n);
        at_ += n;
    }
    const std::vector<unsigned char>& bytes_;
    std::size_t at_ = 0;
};

std::vector<unsigned char> pack_sea_state(const StoredSeaState& s) {
    OutcomePacker p;
    p.put(static_cast<std::int32_t>(s.outcome.number));
    p.put(static_cast<std::uint8_t>(s.outcome.failure));
    p.put_string(s.outcome.message);
    p.put_doubles(s.outcome.values);
    p.put_doubles(s.outcome.statistics);
    p.put_doubles(s.outcome.damage_rates);
    for (double v : s.identification)
        p.put(v);
    p.put(static_cast<std::uint8_t>(s.probability.has_value() ? 1 : 0));
    p.put(s.probability.value_or(0.0));
    return p.bytes();
}

StoredSeaState unpack_sea_state(const std::vector<unsigned char>& bytes) {
    OutcomeUnpacker u(bytes);
    StoredSeaState s;
    s.outcome.number = u.get<std::int32_t>();
    const auto failure = u.get<std::uint8_t>();
    if (failure > static_cast<std::uint8_t>(analysis::LtsFailure::other))
        throw std::runtime_error("MPI: a sea-state message with an unknown failure");
    s.outcome.failure = static_cast<analysis::LtsFailure>(failure);
    s.outcome.message = u.get_string();
    s.outcome.values = u.get_doubles();
    s.outcome.statistics = u.get_doubles();
    s.outcome.damage_rates = u.get_doubles();
    for (double& v : s.identification)
        v = u.get<double>();
    const bool has_probability = u.get<std::uint8_t>() != 0;
    const double probability = u.get<double>();
    if (has_probability) s.probability = probability;
    if (!u.finished()) throw std::runtime_error("MPI: a sea-state message too long");
    return s;
}

// This rank's sea states on `threads` threads: the main thread, which also calls MPI, analyses
// one sea state at a time between its polls (`run_one`), and `threads` - 1 workers of a TBB
// arena take the others. A main thread that only polled would be one more thread than cores on
// a node of single-thread ranks, taking a share of every core from the analyses.
class SeaStateEngine {
public:
    SeaStateEngine(int threads,
                   const analysis::Case& c,
                   const std::vector<analysis::PickItem>& picks,
                   const analysis::LtsRequest& request)
        : parallelism_(tbb::global_control::max_allowed_parallelism,
                       static_cast<std::size_t>(std::max(threads, 1))),
          case_(c), picks_(picks), request_(request) {
        if (threads > 1) arena_.emplace(threads - 1, 0);
    }
    ~SeaStateEngine() {
        // The workers' tasks refer to this object: leave them nothing to start, then wait for
        // the last one (after an error).
        const analysis::LtsRecord* record = nullptr;
        while (waiting_.try_pop(record)) {
        }
        while (tasks_.load() > 0)
            std::this_thread::sleep_for(mpi_poll_nap);
    }
    SeaStateEngine(const SeaStateEngine&) = delete;
    SeaStateEngine& operator=(const SeaStateEngine&) = delete;
    SeaStateEngine(SeaStateEngine&&) = delete;
    SeaStateEngine& operator=(SeaStateEngine&&) = delete;

    void submit(const analysis::LtsRecord& record) {
        waiting_.push(&record);
        if (!arena_) return;
        ++tasks_;
        // Each task analyses one waiting sea state, if the main thread has not taken it.
        arena_->enqueue([this] {
            run_waiting();
            --tasks_;
        });
    }
    /// Analyses one waiting sea state on the calling (main) thread; false when none waits.
    bool run_one() { return run_waiting(); }
    /// A finished sea state, if any; rethrows a sea state's exception.
    bool next(StoredSeaState& s) {
        {
            const std::lock_guard lock(error_mutex_);
            if (error_) std::rethrow_exception(error_);
        }
        return finished_.try_pop(s);
    }

private:
    bool run_waiting() {
        const analysis::LtsRecord* record = nullptr;
        if (!waiting_.try_pop(record)) return false;
        try {
            StoredSeaState s{analysis::analyse_sea_state(case_, *record, picks_, request_),
                             record->identification,
                             record->probability};
            finished_.push(std::move(s));
        } catch (...) {
            const std::lock_guard lock(error_mutex_);
            if (!error_) error_ = std::current_exception();
        }
        return true;
    }

    tbb::global_control parallelism_;
    std::optional<tbb::task_arena> arena_;
    const analysis::Case& case_;
    const std::vector<analysis::PickItem>& picks_;
    const analysis::LtsRequest& request_;
    tbb::concurrent_queue<const analysis::LtsRecord*> waiting_;
    tbb::concurrent_queue<StoredSeaState> finished_;
    std::atomic<int> tasks_{0};
    std::mutex error_mutex_;
    std::exception_ptr error_;
};

// The records by number.
std::unordered_map<int, const analysis::LtsRecord*>
records_by_number(const std::vector<analysis::LtsRecord>& records) {
    std::unordered_map<int, const analysis::LtsRecord*> by_number;
    by_number.reserve(records.size());
    for (const auto& r : records)
        by_number.emplace(r.number, &r);
    return by_number;
}

const analysis::LtsRecord&
record_of(const std::unordered_map<int, const analysis::LtsRecord*>& by_number, int number) {
    const auto it = by_number.find(number);
    if (it == by_number.end())
        throw std::runtime_error(
            fmt::format("MPI: rank 0 sent record {}, not in the file", number));
    return *it->second;
}

// A rank other than 0: asks for records, analyses them, sends the outcomes back, until rank 0
// has no more and every outcome is sent.
void serve_worker(int threads,
                  const analysis::Case& c,
                  const std::vector<analysis::LtsRecord>& records,
                  const std::vector<analysis::PickItem>& picks,
                  const analysis::LtsRequest& request) {
    const auto by_number = records_by_number(records);
    SeaStateEngine engine(threads, c, picks, request);
    const int in_flight = mpi_in_flight_per_thread * threads;
    int outstanding = 0;
    bool asked = false;
    bool no_more = false;
    std::vector<int> numbers;
    StoredSeaState s;
    for (;;) {
        bool busy = false;
        while (engine.next(s)) {
            const auto bytes = pack_sea_state(s);
            mpi_check(MPI_Send(bytes.data(),
                               static_cast<int>(bytes.size()),
                               MPI_BYTE,
                               mpi_root,
                               mpi_tag_result,
                               MPI_COMM_WORLD),
                      "sending a sea state");
            --outstanding;
            busy = true;
        }
        if (no_more && outstanding == 0) return;
        if (!no_more && !asked && 2 * outstanding <= in_flight) {
            const int want = in_flight - outstanding;
            mpi_check(MPI_Send(&want, 1, MPI_INT, mpi_root, mpi_tag_request, MPI_COMM_WORLD),
                      "asking for records");
            asked = true;
        }
        if (asked) {
            int flag = 0;
            MPI_Status status;
            mpi_check(MPI_Iprobe(mpi_root, mpi_tag_work, MPI_COMM_WORLD, &flag, &status), "probe");
            if (flag != 0) {
                int n = 0;
                mpi_check(MPI_Get_count(&status, MPI_INT, &n), "count");
                numbers.resize(static_cast<std::size_t>(std::max(n, 1)));
                mpi_check(MPI_Recv(numbers.data(),
                                   n,
                                   MPI_INT,
                                   mpi_root,
                                   mpi_tag_work,
                                   MPI_COMM_WORLD,
                                   MPI_STATUS_IGNORE),
                          "receiving records");
                asked = false;
                if (n == 0) no_more = true;
                for (int i = 0; i < n; ++i)
                    engine.submit(record_of(by_number, numbers[static_cast<std::size_t>(i)]));
                outstanding += n;
                busy = true;
            }
        }
        if (engine.run_one()) busy = true;
        if (!busy) std::this_thread::sleep_for(mpi_poll_nap);
    }
}

} // namespace

MpiSession::MpiSession() {
    int provided = 0;
    mpi_check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw std::runtime_error("MPI: the library does not provide MPI_THREAD_FUNNELED");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node = MPI_COMM_NULL;
    if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node) ==
            MPI_SUCCESS &&
        node != MPI_COMM_NULL) {
        MPI_Comm_size(node, &node_size_);
        MPI_Comm_free(&node);
    }
}

MpiSession::~MpiSession() {
    MPI_Finalize();
}

int MpiSession::default_threads() const {
    const int affinity = tbb::info::default_concurrency();
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    const int share = cores > 0 ? cores / std::max(1, node_size_) : affinity;
    return std::max(1, std::min(affinity, share));
}

int MpiSession::broadcast_from_root(int code) const {
    // Non-blocking, tested with naps: a rank that waits here for rank 0 (which still computes
    // its last sea states or writes the files) must not spin on a core rank 0 needs.
    MPI_Request request = MPI_REQUEST_NULL;
    mpi_check(MPI_Ibcast(&code, 1, MPI_INT, mpi_root, MPI_COMM_WORLD, &request), "MPI_Ibcast");
    for (;;) {
        int flag = 0;
        mpi_check(MPI_Test(&request, &flag, MPI_STATUS_IGNORE), "MPI_Test");
        if (flag != 0) return code;
        std::this_thread::sleep_for(mpi_poll_nap);
    }
}

void MpiSession::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::terminate(); // MPI_Abort does not return
}

RunSummary run_mpi(const MpiSession& session,
                   const analysis::Case& c,
                   const std::vector<analysis::LtsRecord>& records,
                   const std::vector<analysis::PickItem>& picks,
                   const analysis::LtsRequest& request,
                   const RunOptions& options) {
    analysis::validate_lts_request(c, picks, request);
    const int threads = options.threads > 0 ? options.threads : session.default_threads();
    const auto start = MpiClock::now();
    const std::filesystem::path store_file = store_path(options);

    // Rank 0 opens the store; the others learn whether it could.
    std::optional<ResultStore> store;
    std::exception_ptr store_error;
    if (session.rank() == mpi_root) {
        try {
            try {
                store.emplace(store_file, options.fingerprint, options.restart);
            } catch (const InputError&) {
                throw;
            } catch (const std::runtime_error& e) {
                // Before any rank started: bad input (a store that cannot be opened), as in
                // `hawser lts` without MPI.
                throw InputError({store_file.string()}, e.what());
            }
        } catch (...) {
            store_error = std::current_exception();
        }
    }
    if (session.broadcast_from_root(store_error ? 1 : 0) != 0) {
        if (store_error) std::rethrow_exception(store_error);
        throw MpiRootFailed("MPI: rank 0 could not open the result store");
    }
    if (session.rank() != mpi_root) {
        serve_worker(threads, c, records, picks, request);
        return {};
    }

    const std::vector<int> done = store->stored_numbers();
    const std::unordered_set<int> stored(done.begin(), done.end());
    std::deque<int> pending;
    int resumed = 0;
    for (const auto& r : records) {
        if (stored.contains(r.number))
            ++resumed;
        else
            pending.push_back(r.number);
    }
    const int to_compute = static_cast<int>(pending.size());
    const auto by_number = records_by_number(records);
    Progress progress;
    progress.total = options.total_records;
    progress.done = static_cast<int>(done.size());
    int committed = 0;
    auto commit = [&](const StoredSeaState& s) {
        store->put(s);
        ++committed;
        ++progress.done;
        progress.computed = committed;
        if (!s.outcome.ok() && s.outcome.failure != analysis::LtsFailure::method_not_applicable)
            ++progress.failed;
        progress.seconds = std::chrono::duration<double>(MpiClock::now() - start).count();
        if (options.on_progress) options.on_progress(progress);
    };
    {
        SeaStateEngine engine(threads, c, picks, request);
        const int in_flight = mpi_in_flight_per_thread * threads;
        int local_outstanding = 0;
        int told_no_more = 0;
        std::vector<int> chunk;
        std::vector<unsigned char> bytes;
        StoredSeaState s;
        auto take = [&](int want) {
            chunk.clear();
            while (want-- > 0 && !pending.empty()) {
                chunk.push_back(pending.front());
                pending.pop_front();
            }
        };
        for (;;) {
            bool busy = false;
            while (engine.next(s)) {
                commit(s);
                --local_outstanding;
                busy = true;
            }
            if (2 * local_outstanding <= in_flight && !pending.empty()) {
                take(in_flight - local_outstanding);
                for (int number : chunk)
                    engine.submit(record_of(by_number, number));
                local_outstanding += static_cast<int>(chunk.size());
                busy = true;
            }
            for (;;) {
                int flag = 0;
                MPI_Status status;
                mpi_check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status),
                          "probe");
                if (flag == 0) break;
                busy = true;
                if (status.MPI_TAG == mpi_tag_request) {
                    int want = 0;
                    mpi_check(MPI_Recv(&want,
                                       1,
                                       MPI_INT,
                                       status.MPI_SOURCE,
                                       mpi_tag_request,
                                       MPI_COMM_WORLD,
                                       MPI_STATUS_IGNORE),
                              "receiving a request");
                    take(want);
                    if (chunk.empty()) ++told_no_more;
                    mpi_check(MPI_Send(chunk.data(),
                                       static_cast<int>(chunk.size()),
                                       MPI_INT,
                                       status.MPI_SOURCE,
                                       mpi_tag_work,
                                       MPI_COMM_WORLD),
                              "sending records");
                } else if (status.MPI_TAG == mpi_tag_result) {
                    int n = 0;
                    mpi_check(MPI_Get_count(&status, MPI_BYTE, &n), "count");
                    bytes.resize(static_cast<std::size_t>(n));
                    mpi_check(MPI_Recv(bytes.data(),
                                       n,
                                       MPI_BYTE,
                                       status.MPI_SOURCE,
                                       mpi_tag_result,
                                       MPI_COMM_WORLD,
                                       MPI_STATUS_IGNORE),
                              "receiving a sea state");
                    commit(unpack_sea_state(bytes));
                } else {
                    throw std::runtime_error(
                        fmt::format("MPI: a message of unknown tag {}", status.MPI_TAG));
                }
            }
            if (committed == to_compute && told_no_more == session.size() - 1) break;
            if (engine.run_one()) busy = true;
            if (!busy) std::this_thread::sleep_for(mpi_poll_nap);
        }
    }
    store.reset();
    RunSummary summary = write_outputs(c, store_file, picks, request, options);
    summary.computed = committed;
    summary.resumed = resumed;
    summary.ranks = session.size();
    summary.threads = threads;
    summary.seconds = std::chrono::duration<double>(MpiClock::now() - start).count();
    return summary;
}

} // namespace hawser::lts
