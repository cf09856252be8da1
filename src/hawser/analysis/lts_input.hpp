#pragma once
// The sea states of a long-term simulation from its input file, one at a time in file order: an
// LTS environment file in any form (io/lts_environment_file.hpp; each record's groups applied to
// the sea state the record before left, the first record's to the case's own) or a scatter
// diagram (a `.csv` file, io/scatter_file.hpp; each row by scatter_record). What every front end
// of the long-term simulation reads its records with.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hawser/analysis/case.hpp"
#include "hawser/analysis/lts.hpp"
#include "hawser/io/tokenizer.hpp"

namespace hawser::analysis {

/// The pick answers of a `--pick` option: `answer` split at each ';', the parts that are blank
/// left out ("X_pos Equilibrium; HS on ENVFIL" is two answers).
[[nodiscard]] std::vector<std::string> split_pick_answers(std::string_view answer);

/// The pick answers of a pick file, one a line: blank lines and lines whose first character
/// that is not a blank is an apostrophe (a comment) left out, a carriage return before the line
/// end dropped. InputError at `path` when it cannot be opened.
[[nodiscard]] std::vector<std::string> read_pick_file(const std::filesystem::path& path);

/// A `.csv` file (any case of the extension) is a scatter diagram; anything else an environment
/// file.
[[nodiscard]] bool is_scatter_diagram(const std::filesystem::path& path);

class LtsRecordReader {
public:
    /// Opens `path` for case `c`, which must outlive the reader. `old_form_spectrum`: the wave
    /// spectrum of an old-form environment file ("JO", "PM-2", "DPS", "OH" or a unique prefix);
    /// InputError at "old form spectrum" for another code, and as the readers for a file that
    /// cannot be opened (a scatter diagram is read whole here, so its errors come now).
    LtsRecordReader(const Case& c,
                    const std::filesystem::path& path,
                    std::string_view old_form_spectrum = "JO");
    ~LtsRecordReader();
    LtsRecordReader(LtsRecordReader&&) noexcept;
    LtsRecordReader& operator=(LtsRecordReader&&) noexcept;
    LtsRecordReader(const LtsRecordReader&) = delete;
    LtsRecordReader& operator=(const LtsRecordReader&) = delete;

    /// The next record, nullopt at the end; InputError, located, for a record that does not read.
    [[nodiscard]] std::optional<LtsRecord> next();
    /// The scatter diagram's warnings (probabilities that do not sum to one).
    [[nodiscard]] const std::vector<io::Diagnostic>& warnings() const noexcept;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace hawser::analysis
