// The menu program's curve and distance items (manual 3.4.1.3, 3.4.4 items 8 and 9; dialogue.md
// 4.1 item 11 and 5.6 items 8 and 9): SYSTEM READ's CURVE DATA, STORE LINE GEOMETRY ON FILE and
// DISTANCE CALCULATIONS, over analysis::distances at the vessel's position (the equilibrium when
// EQUILIBRIUM POSITION moved the vessel there; decisions D-200).

#include <algorithm>
#include <array>
#include <charconv>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "hawser/analysis/distances.hpp"
#include "hawser/core/error.hpp"
#include "hawser/io/mooring_file.hpp"
#include "hawser/mais/menu_helpers.hpp"
#include "hawser/mais/menu_program.hpp"
#include "hawser/mais/prompts.hpp"
#include "hawser/report/distances_report.hpp"

namespace hawser::mais {

namespace {

/// The numbers of a `Line numbers (0 = all)` answer (blanks or commas between them); empty for
/// 0 alone; false when a word is not a whole number in [0, 100].
bool distances_line_numbers(const std::string& text, std::vector<int>& numbers) {
    numbers.clear();
    std::string word;
    bool all = false;
    const auto flush = [&]() {
        if (word.empty()) return true;
        int n = -1;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
        if (ec != std::errc() || end != word.data() + word.size() || n < 0 ||
            n > io::mooring_limits::max_lines)
            return false;
        if (n == 0)
            all = true;
        else if (std::find(numbers.begin(), numbers.end(), n) == numbers.end())
            numbers.push_back(n);
        word.clear();
        return true;
    };
    for (const char ch : text) {
        if (ch == ' ' || ch == ',' || ch == '\t') {
            if (!flush()) return false;
        } else {
            word += ch;
        }
    }
    if (!flush()) return false;
    if (all) numbers.clear();
    return true;
}

/// The answers A, V and H of `Distance type`.
constexpr std::array<mooring::DistanceKind, 3> distance_kinds = {mooring::DistanceKind::absolute,
                                                                 mooring::DistanceKind::vertical,
                                                                 mooring::DistanceKind::horizontal};

} // namespace

const std::vector<mooring::Curve>* MenuProgram::session_curves(const analysis::Case& c) const {
    return curves_read_ ? &curves_ : &c.mooring().curves;
}

void MenuProgram::read_curves() {
    OldNewPrompt block;
    block.heading = "Name of mooring system file";
    block.old_value = state_.curve_file.empty() ? state_.mooring_file : state_.curve_file;
    const std::string name = ask_old_new(input_, block);
    if (!std::filesystem::exists(resolve(name))) {
        input_.application_error("*** File not found: " + name + " ***");
        return;
    }
    std::vector<mooring::Curve> curves;
    if (!run_analysis(input_, [&] { curves = io::read_mooring_file(resolve(name)).curves; }))
        return;
    state_.curve_file = name;
    curves_ = std::move(curves);
    curves_read_ = true;
    input_.print_line(fmt::format("Curve data read: {} curves", curves_.size()));
}

bool MenuProgram::distance_analysis(mooring::DistanceKind kind, analysis::DistanceAnalysis& r) {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return false;
    analysis::DistanceRequest request;
    request.system = system_variant();
    request.at_equilibrium = state_.at_equilibrium;
    request.kind = kind;
    request.curves = session_curves(*c);
    if (!run_analysis(input_, [&] { r = analysis::distances(*c, request); })) return false;
    if (!r.ok()) {
        input_.application_error(program_messages::equilibrium_not_found);
        return false;
    }
    return true;
}

void MenuProgram::store_geometry_item() {
    if (mooring_case() == nullptr) return;
    TextPrompt prompt;
    prompt.lead = "Line numbers (0 = all)";
    prompt.default_value = "0";
    prompt.check = [](const std::string& value) -> std::string {
        std::vector<int> numbers;
        return distances_line_numbers(value, numbers)
                   ? std::string()
                   : std::string("*** Give line numbers (0 = all) ***");
    };
    std::vector<int> lines;
    (void)distances_line_numbers(ask_text(input_, prompt), lines);
    OldNewPrompt block;
    block.heading = "Name of line geometry file";
    block.old_value = state_.geometry_file;
    const std::string name = ask_old_new(input_, block);
    analysis::DistanceAnalysis r;
    if (!distance_analysis(mooring::DistanceKind::absolute, r)) return;
    if (!run_analysis(input_, [&] {
            mooring::MooringSystem file;
            file.curves = analysis::line_geometry_curves(r, lines);
            io::write_mooring_file(file, resolve(name));
            state_.geometry_file = name;
            const std::string line = fmt::format(
                "Line geometry written: {} lines as CURVE DATA to {}", file.curves.size(), name);
            input_.print_line(line);
            to_report(" " + line);
            if (const auto note = report::geometry_file_note(file.curves.size()); !note.empty())
                input_.print_line(note);
        }))
        return;
}

void MenuProgram::distance_item() {
    const analysis::Case* c = mooring_case();
    if (c == nullptr) return;
    const auto* curves = session_curves(*c);
    int largest_line = 0;
    for (const auto& l : c->mooring().lines)
        largest_line = std::max(largest_line, l.number);
    const auto ask_object = [&](const std::string& which, analysis::DistanceObject fallback) {
        analysis::DistanceObject o;
        o.curve = ask_choice(input_,
                             {which + " object, line (L) or curve (C)",
                              {"L", "C"},
                              fallback.curve ? std::size_t{1} : std::size_t{0}}) == 1;
        const int largest = o.curve ? static_cast<int>(curves->size()) : largest_line;
        // The first object may be 0: every pair (decisions D-200).
        const int least = which == "First" ? 0 : 1;
        o.number = ask_integer(input_,
                               "Number of " + std::string(which == "First" ? "first" : "second") +
                                   " object",
                               std::clamp(fallback.number, least, std::max(largest, least)),
                               least,
                               std::max(largest, least));
        return o;
    };
    const auto first = ask_object("First", {false, 1});
    const std::size_t kind_of_all = 0;
    if (first.number == 0) {
        // 0: every pair of lines and each line against each curve (decisions D-200).
        const std::size_t k =
            ask_choice(input_,
                       {"Distance type, absolute, vertical or horizontal (A, V or H)",
                        {"A", "V", "H"},
                        kind_of_all});
        analysis::DistanceAnalysis all;
        if (!distance_analysis(distance_kinds[k], all)) return;
        result_to_file(report::distances_report(all));
        return;
    }
    const auto second = ask_object("Second", {!curves->empty(), 1});
    const std::size_t kind = ask_choice(
        input_,
        {"Distance type, absolute, vertical or horizontal (A, V or H)", {"A", "V", "H"}, 0});
    analysis::DistanceAnalysis r;
    if (!distance_analysis(distance_kinds[kind], r)) return;
    for (const auto& o : {first, second})
        if (analysis::find_geometry(r, o) == nullptr) {
            if (o.curve) {
                input_.application_error(fmt::format("*** No curve {} ***", o.number));
                return;
            }
            const auto it = std::find_if(r.lines.begin(), r.lines.end(), [&](const auto& l) {
                return l.number == o.number;
            });
            input_.application_error(
                it == r.lines.end() ? fmt::format("*** No line {} ***", o.number)
                                    : fmt::format("*** Line {}: {} ***", o.number, it->missing));
            return;
        }
    result_to_file(
        report::distance_pair_block(r, analysis::object_distance(r, first, second, r.kind)));
}

} // namespace hawser::mais
