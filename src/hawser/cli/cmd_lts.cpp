// The long-term simulation (manual 3.8 at scale): `hawser lts case.toml ENVFILE`. Every record of
// the environment file is one sea state of the case, analysed on all cores; the picked values
// go to the response file (RES.DAT) in record order, their names to the identification file
// (ID_RES.DAT). Results are committed to a store beside the response file as they complete, so
// the same command resumes a run that was stopped (docs/user/lts.md).

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include "hawser/analysis/lts.hpp"
#include "hawser/analysis/lts_input.hpp"
#include "hawser/cli/case_system.hpp"
#include "hawser/cli/commands.hpp"
#include "hawser/cli/lts_records.hpp"
#include "hawser/core/error.hpp"
#include "hawser/lts/runner.hpp"
#ifdef HAWSER_HAVE_MPI
#include "hawser/lts/mpi_runner.hpp"
#endif
#include "hawser/lts/store.hpp"
#include "hawser/report/lts_report.hpp"
#include "hawser/report/tables.hpp"

namespace hawser::cli {

namespace {

// The least time between two redraws of the progress bar [s]: a terminal redrawn more often
// costs more than it tells.
constexpr double progress_interval = 0.2;
constexpr int progress_bar_width = 30;
constexpr int seconds_per_minute = 60;

struct LtsArgs {
    std::string case_file;
    std::string environment_file;
    std::vector<std::string> picks;
    std::optional<std::string> pick_file;
    std::string response_file = "RES.DAT";
    std::string identification_file = "ID_RES.DAT";
    std::optional<std::string> json_lines;
    int values_per_record = 10;
    int threads = 0;
    bool restart = false;
    bool list_picks = false;
    bool quiet = false;
    bool ata_off = false;
    std::vector<int> broken;
    std::vector<int> transient_breaks;
    std::string old_form_spectrum = "JO";
    std::optional<std::string> long_term_file;
    double return_period = 100.0;
    bool fatigue = false;
    bool mpi = false;
};

// The exit code main gives an internal error (cli/main.cpp).
constexpr int lts_exit_internal_error = 3;

// The environment variables by which an MPI launcher tells a process it is one rank of a job:
// Open MPI's mpirun, and the PMI-2 and PMIx interfaces of Slurm's srun (and of MPICH's
// launchers). A plain `hawser lts` (or one inside a Slurm allocation without srun) has none.
constexpr std::array<const char*, 3> mpi_launcher_variables = {
    "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"};

bool started_by_mpi_launcher() {
    return std::any_of(mpi_launcher_variables.begin(),
                       mpi_launcher_variables.end(),
                       [](const char* name) { return std::getenv(name) != nullptr; });
}

// The --pick answers (each may hold several separated by ';') and the lines of --pick-file.
std::vector<std::string> pick_answers(const LtsArgs& args, const analysis::Case& c) {
    std::vector<std::string> answers;
    for (const auto& p : args.picks)
        for (auto& a : analysis::split_pick_answers(p))
            answers.push_back(std::move(a));
    if (args.pick_file)
        for (auto& a : analysis::read_pick_file(*args.pick_file))
            answers.push_back(std::move(a));
    return answers.empty() ? analysis::default_pick_names(c) : answers;
}

std::string clock_text(double seconds) {
    const int s = static_cast<int>(seconds + 0.5);
    return fmt::format("{}:{:02d}", s / seconds_per_minute, s % seconds_per_minute);
}

// Done/total, rate, time left and failures on one terminal line, redrawn in place.
void draw_progress(const lts::Progress& p) {
    const double rate = p.seconds > 0.0 ? p.computed / p.seconds : 0.0;
    const double share = p.total > 0 ? static_cast<double>(p.done) / p.total : 0.0;
    const int filled = static_cast<int>(share * progress_bar_width);
    const std::string left =
        rate > 0.0 && p.total > 0 ? clock_text((p.total - p.done) / rate) : std::string("-");
    fmt::print(stderr,
               "\r [{:<{}}] {}/{} sea states  {:.0f}/s  left {}  failed {} ",
               std::string(static_cast<std::size_t>(filled), '#'),
               progress_bar_width,
               p.done,
               p.total,
               rate,
               left,
               p.failed);
}

analysis::LtsRequest lts_request_of(const LtsArgs& args, const analysis::Case& c) {
    analysis::LtsRequest request;
    request.system = system_variant(args.ata_off, args.broken);
    request.transient_breaks = args.transient_breaks;
    // The long-term tensions and the fatigue need the tension spectra of every sea state.
    request.long_term = args.long_term_file.has_value();
    if (c.file().fatigue)
        request.fatigue = *c.file().fatigue;
    else if (args.fatigue)
        request.fatigue.emplace(); // DNV-OS-E301 studless chain, dual narrow-band, DFF 5
    return request;
}

lts::RunOptions lts_options_of(const LtsArgs& args, const LtsRecordFile& records) {
    lts::RunOptions options;
    options.response_file = args.response_file;
    options.identification_file = args.identification_file;
    if (args.json_lines) options.json_lines = *args.json_lines;
    options.values_per_record = args.values_per_record;
    options.threads = args.threads;
    options.restart = args.restart;
    options.total_records = records.count();
    if (args.long_term_file) options.long_term_file = *args.long_term_file;
    options.long_term.return_period_years = args.return_period;
    return options;
}

// The progress bar on a terminal, redrawn at most every progress_interval.
void show_progress_on_terminal(const LtsArgs& args, lts::RunOptions& options, bool& terminal) {
    terminal = !args.quiet && isatty(fileno(stderr)) != 0;
    if (!terminal) return;
    options.on_progress = [last_draw = -progress_interval](const lts::Progress& p) mutable {
        if (p.seconds - last_draw < progress_interval && p.done < p.total) return;
        last_draw = p.seconds;
        draw_progress(p);
    };
}

#ifdef HAWSER_HAVE_MPI
// `hawser lts` as one rank of an MPI job: rank 0 prints (the summary, the errors of the inputs),
// the other ranks print nothing but an error of their own, which ends the job.
int run_lts_mpi(const LtsArgs& args) {
    const lts::MpiSession session;
    const bool root = session.rank() == 0;
    try {
        const auto c = load_case(args.case_file);
        const auto catalogue = analysis::pick_catalogue(c, {.swell = true});
        if (args.list_picks) {
            if (root)
                for (const auto& p : catalogue)
                    fmt::print("{}\n", p.name);
            return 0;
        }
        const auto picks = analysis::select_picks(catalogue, pick_answers(args, c));
        const analysis::LtsRequest request = lts_request_of(args, c);
        const LtsRecordFile records(args.environment_file, c, args.old_form_spectrum);
        if (root)
            for (const auto& w : records.warnings())
                fmt::print(stderr, "{}\n", w.describe());
        // The records are cumulative: each rank reads them all, once, in order.
        std::vector<analysis::LtsRecord> all;
        all.reserve(static_cast<std::size_t>(records.count()));
        const auto source = records.source();
        while (auto r = source())
            all.push_back(std::move(*r));
        lts::RunOptions options = lts_options_of(args, records);
        options.fingerprint = lts::digest(run_identity(c, records, picks, request));
        bool terminal = false;
        if (root) show_progress_on_terminal(args, options, terminal);
        lts::RunSummary summary;
        try {
            summary = lts::run_mpi(session, c, all, picks, request, options);
        } catch (const InputError&) {
            throw;
        } catch (const lts::MpiRootFailed&) {
            throw;
        } catch (const std::exception& e) {
            // After the ranks started: the others wait for this one, so the job ends here.
            fmt::print(stderr, "hawser lts: MPI rank {}: error: {}\n", session.rank(), e.what());
            session.abort(lts_exit_internal_error);
        }
        int code = 0;
        if (root) {
            if (terminal) fmt::print(stderr, "\n");
            fmt::print("{}", lts_summary_text(summary, options, picks.size()));
            if (summary.long_term) fmt::print("\n{}", report::long_term_table(*summary.long_term));
            std::fflush(stdout);
            code = summary.failed > 0 ? 1 : 0;
        }
        return session.broadcast_from_root(code);
    } catch (const InputError&) {
        // Every rank read the same inputs (or rank 0 told them its store failed): rank 0 says
        // it and gives the job its exit status. The other ranks end quietly with 0: a rank that
        // exits non-zero first makes mpirun kill the job, rank 0 with its message unwritten.
        if (root) throw;
        return 0;
    } catch (const lts::MpiRootFailed&) {
        return 0;
    }
}
#endif

int run_lts(const LtsArgs& args) {
    if (args.mpi || started_by_mpi_launcher()) {
#ifdef HAWSER_HAVE_MPI
        return run_lts_mpi(args);
#else
        throw InputError({},
                         "this hawser was built without MPI (HAWSER_MPI=OFF): run it without "
                         "mpirun or srun, or build it with Open MPI (libopenmpi-dev)");
#endif
    }
    const auto c = load_case(args.case_file);
    const auto catalogue = analysis::pick_catalogue(c, {.swell = true});
    if (args.list_picks) {
        for (const auto& p : catalogue)
            fmt::print("{}\n", p.name);
        return 0;
    }
    const auto picks = analysis::select_picks(catalogue, pick_answers(args, c));
    const analysis::LtsRequest request = lts_request_of(args, c);
    LtsRecordFile records(args.environment_file, c, args.old_form_spectrum);
    for (const auto& w : records.warnings())
        fmt::print(stderr, "{}\n", w.describe());
    lts::RunOptions options = lts_options_of(args, records);
    options.fingerprint = lts::digest(run_identity(c, records, picks, request));
    bool terminal = false;
    show_progress_on_terminal(args, options, terminal);
    lts::RunSummary summary;
    try {
        summary = lts::run(c, records.source(), picks, request, options);
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        throw InputError({lts::store_path(options).string()}, e.what());
    }
    if (terminal) fmt::print(stderr, "\n");
    fmt::print("{}", lts_summary_text(summary, options, picks.size()));
    if (summary.long_term) fmt::print("\n{}", report::long_term_table(*summary.long_term));
    return summary.failed > 0 ? 1 : 0;
}

} // namespace

Runner add_lts_command(CLI::App& app) {
    auto args = std::make_shared<LtsArgs>();
    auto* cmd = app.add_subcommand(
        "lts", "long-term simulation: every record of an environment file as one sea state");
    cmd->add_option("case", args->case_file, "case file (case.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("environment",
                    args->environment_file,
                    "LTS environment file (formats: docs/user/lts-files.md)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--pick",
                    args->picks,
                    "pick item(s) to save, as the pick list names them; several separated by ';'; "
                    "a name ending in * picks every item it begins (default: T1..T5, the "
                    "equilibrium X, Y, heading and every line's maximum total tension)");
    cmd->add_option("--pick-file", args->pick_file, "pick items, one per line");
    cmd->add_flag("--list-picks", args->list_picks, "print the pick items of the case and stop");
    cmd->add_option("-o,--output", args->response_file, "response file (default RES.DAT)");
    cmd->add_option("--id", args->identification_file, "identification file (default ID_RES.DAT)");
    cmd->add_option("--values-per-record",
                    args->values_per_record,
                    "values per line of the response file: 5, 10 or 100")
        ->check(CLI::IsMember({5, 10, 100}));
    cmd->add_option("--json-lines", args->json_lines, "also one JSON object per sea state (SI)");
    cmd->add_option("--threads",
                    args->threads,
                    "threads (default: every core; under MPI, of each rank: the node's cores "
                    "shared by its ranks)")
        ->check(CLI::Range(1, 1024));
    cmd->add_flag(
        "--mpi", args->mpi, "run as one rank of an MPI job (the default under mpirun or srun)");
    cmd->add_flag("--restart", args->restart, "empty a result store left by another run");
    cmd->add_flag("-q,--quiet", args->quiet, "no progress bar");
    cmd->add_option("--break", args->transient_breaks, "line(s) breaking for the transient picks")
        ->delimiter(',');
    cmd->add_option("--old-form-spectrum",
                    args->old_form_spectrum,
                    "wave spectrum of an old-form (12-number) file: JO, PM-2, DPS or OH");
    cmd->add_option("--long-term",
                    args->long_term_file,
                    "also each line's long-term fairlead tension (and the fatigue) to this JSON "
                    "file");
    cmd->add_option("--return-period", args->return_period, "years of the long-term tension (100)")
        ->check(CLI::Range(1.0e-3, 1.0e6));
    cmd->add_flag("--fatigue",
                  args->fatigue,
                  "also the fatigue of every segment (DNV-OS-E301 studless chain unless the case "
                  "file's [fatigue] says otherwise)");
    cmd->add_flag("--ata-off", args->ata_off, "switch the automatic thruster assistance off");
    cmd->add_option("--broken", args->broken, "line number(s) broken for the whole run")
        ->delimiter(',');
    return [args] { return run_lts(*args); };
}

} // namespace hawser::cli
