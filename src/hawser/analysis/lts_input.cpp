#include "hawser/analysis/lts_input.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "hawser/core/error.hpp"
#include "hawser/io/lts_environment_file.hpp"
#include "hawser/io/scatter_file.hpp"

namespace hawser::analysis {

struct LtsRecordReader::State {
    const Case* c = nullptr;
    // An environment file: its reader and the sea state the last record left.
    std::optional<io::EnvironmentFile> file;
    env::SeaState current;
    // A scatter diagram: its rows and the next one.
    std::vector<io::ScatterRow> rows;
    std::size_t next_row = 0;
    std::vector<io::Diagnostic> warnings;
};

bool is_scatter_diagram(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& ch : extension)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return extension == ".csv";
}

LtsRecordReader::LtsRecordReader(const Case& c,
                                 const std::filesystem::path& path,
                                 std::string_view old_form_spectrum)
    : state_(std::make_unique<State>()) {
    state_->c = &c;
    if (is_scatter_diagram(path)) {
        auto diagram = io::read_scatter_file(path);
        state_->rows = std::move(diagram.rows);
        state_->warnings = std::move(diagram.warnings);
        return;
    }
    const auto spectrum = io::old_form_spectrum_from_code(old_form_spectrum);
    if (!spectrum)
        throw invalid_value(
            "old form spectrum",
            fmt::format("expects JO, PM-2, DPS or OH, found \"{}\"", old_form_spectrum));
    io::EnvironmentFileOptions options;
    options.old_form_spectrum = *spectrum;
    state_->file.emplace(io::EnvironmentFile::open(path, options));
    state_->current = c.sea_state();
}

LtsRecordReader::~LtsRecordReader() = default;
LtsRecordReader::LtsRecordReader(LtsRecordReader&&) noexcept = default;
LtsRecordReader& LtsRecordReader::operator=(LtsRecordReader&&) noexcept = default;

std::optional<LtsRecord> LtsRecordReader::next() {
    State& s = *state_;
    if (!s.file) {
        if (s.next_row >= s.rows.size()) return std::nullopt;
        const std::size_t k = s.next_row++;
        return scatter_record(*s.c, s.rows[k], static_cast<int>(k) + 1);
    }
    auto r = s.file->next(s.current);
    if (!r) return std::nullopt;
    s.current = r->record.sea_state;
    LtsRecord out;
    out.number = r->number;
    std::copy(r->record.identification.begin(),
              r->record.identification.end(),
              out.identification.begin());
    out.sea_state = std::move(r->record.sea_state);
    return out;
}

const std::vector<io::Diagnostic>& LtsRecordReader::warnings() const noexcept {
    return state_->warnings;
}

std::vector<std::string> split_pick_answers(std::string_view answer) {
    std::vector<std::string> answers;
    std::size_t from = 0;
    for (;;) {
        const std::size_t to = answer.find(';', from);
        const std::string_view part =
            answer.substr(from, to == std::string_view::npos ? std::string_view::npos : to - from);
        if (part.find_first_not_of(" \t") != std::string_view::npos) answers.emplace_back(part);
        if (to == std::string_view::npos) break;
        from = to + 1;
    }
    return answers;
}

std::vector<std::string> read_pick_file(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(SourceLocation(path.string()), "cannot open the pick file");
    std::vector<std::string> answers;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '\'') continue;
        answers.push_back(line);
    }
    return answers;
}

} // namespace hawser::analysis
