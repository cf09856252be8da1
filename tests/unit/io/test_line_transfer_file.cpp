// Line dynamics transfer function file (formats.md 4): the manual's example (4.3) read to known SI
// values, comment lines anywhere, one InputError per rule with its field, line and column, and
// the exact write -> read round trip.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hawser/io/line_transfer_file.hpp"
#include "hawser/io/text.hpp"

#include "support/input_error.hpp"

namespace hawser::io {
namespace {

using test::throws_input_error;

const std::filesystem::path example =
    std::filesystem::path(HAWSER_TEST_DATA_DIR) / "line_transfer" / "manual_example.tf";

std::string example_text() {
    return read_text_file(example);
}

/// `text` with its first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// The first `lines` lines of `text`.
std::string head(const std::string& text, std::size_t lines) {
    std::size_t end = 0;
    for (std::size_t i = 0; i < lines; ++i)
        end = text.find('\n', end) + 1;
    return text.substr(0, end);
}

std::string error_of(const std::string& text) {
    try {
        (void)read_line_transfer_table(text, "t.tf");
    } catch (const InputError& e) {
        return e.describe();
    }
    return "no error";
}

std::vector<double> kN(std::vector<double> values) {
    for (double& v : values)
        v *= 1.0e3;
    return values;
}

TEST(LineTransferFile, ReadsTheManualsExample) {
    const linedyn::LineTransferTable t = read_line_transfer_file(example);
    EXPECT_EQ(t.file, example.string());
    EXPECT_EQ(t.title, "Transfer f. - line dyn. 76 mm chain at depths 150, 300, 450 and 600 m");
    // kN -> N and kN/m -> N/m are multiplications by 1000 of numbers that are integers or
    // the file's own decimals, so the SI values compare exactly.
    EXPECT_EQ(t.tension, kN({400.0, 800.0, 3000.0}));
    EXPECT_EQ(t.deviation, std::vector<double>({3.7}));
    EXPECT_EQ(t.depth, std::vector<double>({150.0, 300.0, 450.0, 600.0}));
    EXPECT_EQ(t.omega, std::vector<double>({0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0}));
    ASSERT_EQ(t.moduli.size(), 3U * 1U * 4U * 8U);
    ASSERT_NO_THROW(linedyn::validate(t));
    const auto curve = [&](std::size_t it, std::size_t id) {
        const auto c = t.curve(it, 0, id);
        return std::vector<double>(c.begin(), c.end());
    };
    EXPECT_EQ(curve(0, 0), kN({9, 9, 9, 10, 11, 14, 21, 31}));   // D1 T1
    EXPECT_EQ(curve(0, 2), kN({5, 5, 6, 15, 10, 21, 35, 50}));   // D3 T1: "15. 10." as printed
    EXPECT_EQ(curve(1, 1), kN({8, 9, 9.5, 10, 12, 14, 23, 32})); // D2 T2
    EXPECT_EQ(curve(2, 0), kN({140, 200, 270, 300, 340, 360, 360, 360})); // D1 T3
    EXPECT_EQ(curve(2, 3), kN({40, 80, 130, 170, 215, 230, 270, 280}));   // D4 T3
    // Between two frequencies of the D1 T3 curve, at its tension and depth: 140 and 200 kN/m.
    EXPECT_DOUBLE_EQ(t.modulus(0.1, 3.0e6, 3.7, 150.0), 170.0e3);
    // The single deviation level makes the motion's standard deviation irrelevant.
    EXPECT_EQ(t.modulus(0.45, 600.0e3, 0.5, 375.0), t.modulus(0.45, 600.0e3, 9.0, 375.0));
}

TEST(LineTransferFile, SkipsCommentsAnywhereAndReadsValuesAcrossLines) {
    const std::string text = "' a comment before the identifier\n"
                             "\n"
                             "rao - line dynamics (lower case)\r\n"
                             "  ' between identifier and title\n"
                             "  title with leading blanks   \n"
                             "2    NT ' count\n"
                             "' before the levels\n"
                             "400.\n"
                             "   ' inside a list\n"
                             "800., 'the rest of the line is a comment\n"
                             "1, St. dev. (m) / with a slash and 2*3 in the annotation\n"
                             "3.7 4.2 5.1\n"
                             "1 ND\n"
                             "+.15E3\n"
                             "3 NF\n"
                             "0 0.5\n"
                             "1D0\n"
                             "---- curves ---- (a label may start with a sign)\n"
                             "D1 T1\n"
                             "' comment between label and values\n"
                             "1 2\n"
                             "3 9 9 9 (the rest of the last line is ignored)\n"
                             "D1 T2\n"
                             "3*4.5\n";
    std::vector<Diagnostic> warnings;
    const linedyn::LineTransferTable t = read_line_transfer_table(text, "c.tf", &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(t.title, "title with leading blanks");
    EXPECT_EQ(t.tension, kN({400.0, 800.0}));
    EXPECT_EQ(t.deviation, std::vector<double>({3.7}));
    EXPECT_EQ(t.depth, std::vector<double>({150.0}));
    EXPECT_EQ(t.omega, std::vector<double>({0.0, 0.5, 1.0}));
    EXPECT_EQ(t.moduli, kN({1, 2, 3, 4.5, 4.5, 4.5}));
}

TEST(LineTransferFile, WarnsAboutTextAfterColumn80AndAfterTheLastCurve) {
    std::string text = example_text();
    text = replaced(text, "400.   800.  3000.", "400.   800.  3000." + std::string(70, ' ') + "x");
    text += "d = d (i), D = D1, S = S1, T = T4\n 1. 2. 3.\n";
    std::vector<Diagnostic> warnings;
    (void)read_line_transfer_table(text, "w.tf", &warnings);
    ASSERT_EQ(warnings.size(), 2U);
    EXPECT_EQ(warnings[0].describe(), "w.tf:4:81: warning: text after column 80 ignored");
    EXPECT_EQ(warnings[1].describe(),
              "w.tf:36:1: warning: 12 curves read; the lines from here on are ignored");
}

TEST(LineTransferFile, ErrorsNameTheFieldLineAndColumn) {
    const std::string ok = example_text();
    EXPECT_EQ(error_of(replaced(ok, "RAO - LINE DYNAMICS", "  RAO LINE DYNAMICS")),
              "t.tf:1:3: error: a line transfer function file must start with 'RAO - LINE' "
              "(case-insensitive), found \"RAO LINE DYNAMICS\"");
    EXPECT_EQ(error_of("' only a comment\n\n"),
              "t.tf:1: error: the file has no data: its first line must start with 'RAO - LINE'");
    EXPECT_EQ(error_of(head(ok, 1)),
              "t.tf:1: error: the file ends where the title line is "
              "expected");
    EXPECT_EQ(error_of(replaced(ok, "3.        Tension", "5.        Tension")),
              "t.tf:3:1: error: field 'NT' (line transfer file, number of tension levels) must be "
              "between 1 and 4, found 5");
    EXPECT_EQ(error_of(replaced(ok, "3.        Tension", "0         Tension")),
              "t.tf:3:1: error: field 'NT' (line transfer file, number of tension levels) must be "
              "between 1 and 4, found 0");
    EXPECT_EQ(error_of(replaced(ok, "3.        Tension", "3.5       Tension")),
              "t.tf:3:1: error: field 'NT' (line transfer file, number of tension levels) expects "
              "an integer, found \"3.5\"");
    EXPECT_EQ(error_of(replaced(ok, "8.        Freq", "9.        Freq")),
              "t.tf:9:1: error: field 'NF' (line transfer file, number of frequencies) must be "
              "between 1 and 8, found 9");
    EXPECT_EQ(error_of(replaced(ok, "4.        Depths", " Four      Depths")),
              "t.tf:7:2: error: field 'ND' (line transfer file, number of depths) expects an "
              "integer, found \"Four\"");
    EXPECT_EQ(error_of(replaced(ok, "400.   800.  3000.", "400.   8x0.  3000.")),
              "t.tf:4:8: error: field 'tension levels' (line transfer file, tension level 2 of 3) "
              "expects a number, found \"8x0.\"");
    EXPECT_EQ(error_of(replaced(ok, "400.   800.  3000.", "400.   300.  3000.")),
              "t.tf:4:8: error: field 'tension levels' (line transfer file, tension level 2 of 3) "
              "must be larger than the previous tension level's 400 kN, found 300");
    EXPECT_EQ(error_of(replaced(ok, "400.   800.  3000.", "Tensions: 400 800 3000")),
              "t.tf:4:1: error: field 'tension levels' (line transfer file, tension level 1 of 3) "
              "expects a number, found \"Tensions:\"");
    EXPECT_EQ(error_of(replaced(ok, "\n3.7\n", "\n-3.7\n")),
              "t.tf:6:1: error: field 'standard deviations' (line transfer file, standard "
              "deviation 1 of 1) must be >= 0 m, found -3.7");
    EXPECT_EQ(error_of(replaced(ok, "150.   300.", "0.     300.")),
              "t.tf:8:1: error: field 'depths' (line transfer file, depth 1 of 4) must be > 0 m, "
              "found 0");
    EXPECT_EQ(error_of(replaced(ok, "400.   800.  3000.", "400.   800. /")),
              "t.tf:4:14: error: field 'tension levels' (line transfer file, tension level 3 of 3) "
              "is missing after the '/' that ends the record (a number is required)");
    EXPECT_EQ(error_of(replaced(ok, "400.   800.  3000.", "400.,,3000.")),
              "t.tf:4:6: error: field 'tension levels' (line transfer file, tension level 2 of 3) "
              "is a null item but has no default (a number is required)");
    EXPECT_EQ(error_of(replaced(ok, "6.   15.   10.", "6.   15.  -10.")),
              "t.tf:17:25: error: field 'curve 3 (T1, S1, D3) value 5' (line transfer file, "
              "curves) must be >= 0 kN/m, found -10");
    EXPECT_EQ(error_of(replaced(ok, " 34.   35.", " 34.   3S.")),
              "t.tf:21:8: error: field 'curve 5 (T2, S1, D1) value 2' (line transfer file, curves) "
              "expects a number, found \"3S.\"");
    EXPECT_EQ(error_of(replaced(ok, "400.   800.", "4e306  800.")),
              "t.tf:4:1: error: field 'tension levels' (line transfer file, tension level 1 of 3) "
              "is out of range in SI (4e+306 kN)");
}

TEST(LineTransferFile, EveryErrorCarriesItsField) {
    const std::string ok = example_text();
    const auto reading = [](std::string text) {
        return [text] { (void)read_line_transfer_table(text, "t.tf"); };
    };
    const auto at = [&](const std::string& from, const std::string& to) {
        return reading(replaced(ok, from, to));
    };
    EXPECT_TRUE(throws_input_error(at("RAO - LINE", "RAO - LIME"), "identifier"));
    EXPECT_TRUE(throws_input_error(reading(head(ok, 1)), "title"));
    EXPECT_TRUE(throws_input_error(at("3.        Tension", "-1        Tension"), "NT"));
    EXPECT_TRUE(throws_input_error(at("1.        St. dev.", "1.5       St. dev."), "NS"));
    EXPECT_TRUE(throws_input_error(at("4.        Depths", ",         Depths"), "ND"));
    EXPECT_TRUE(throws_input_error(at("8.        Freq", "/         Freq"), "NF"));
    EXPECT_TRUE(throws_input_error(
        at("400.   800.  3000.", "400.   800.  800."), "tension levels", "tension level 3 of 3"));
    EXPECT_TRUE(throws_input_error(at("\n3.7\n", "\n3.7x\n"), "standard deviations"));
    EXPECT_TRUE(throws_input_error(
        at("150.   300.   450.   600.", "150.   300.   450.   -600."), "depths", "depth 4 of 4"));
    EXPECT_TRUE(throws_input_error(at(".6   .8   1.", ".6   .8   .8"),
                                   "frequencies",
                                   "must be larger than the previous frequency's 0.8 rad/s"));
    EXPECT_TRUE(throws_input_error(at("340.  360.  360.  360.", "340.  360.  360.  1e306"),
                                   "curve 9 (T3, S1, D1) value 8",
                                   "out of range"));
}

TEST(LineTransferFile, AFileEndingEarlySaysWhatIsMissing) {
    const std::string ok = example_text();
    EXPECT_EQ(error_of(head(ok, 2)),
              "t.tf:2: error: the file ends where NT, the number of tension levels, is expected");
    EXPECT_EQ(error_of(head(ok, 5)),
              "t.tf:5: error: the file ends where standard deviation 1 of 1 is expected");
    EXPECT_EQ(error_of(head(ok, 10)),
              "t.tf:10: error: the file ends where curve 1 (T1, S1, D1) value 1 of 8 is expected");
    EXPECT_EQ(error_of(head(ok, 33)),
              "t.tf:33: error: the file ends where curve 12 (T3, S1, D4) value 1 of 8 is "
              "expected");
    EXPECT_EQ(error_of(head(ok, 34) + " 40. 80.\n"),
              "t.tf:35: error: the file ends where curve 12 (T3, S1, D4) value 3 of 8 is "
              "expected");
    EXPECT_TRUE(throws_input_error([&] { (void)read_line_transfer_table(head(ok, 8), "t.tf"); },
                                   "NF",
                                   "the number of frequencies"));
    EXPECT_TRUE(throws_input_error([&] { (void)read_line_transfer_table(head(ok, 33), "t.tf"); },
                                   "curve 12 (T3, S1, D4) value 1"));
    EXPECT_THROW((void)read_line_transfer_file("/nonexistent/x.tf"), InputError);
}

TEST(LineTransferFile, WriteReadRoundTripIsExact) {
    linedyn::LineTransferTable t = read_line_transfer_file(example);
    // Values of 16-17 significant digits; those in kN are made as the reader makes them, a
    // double in kN times 1000, since only such values have a number in kN to be written as.
    t.tension[0] = (1.0 / 3.0) * 1.0e3;
    t.deviation = {0.1 + 0.2, 3.7, 4.0 / 3.0 + 3.0};
    t.moduli.clear();
    for (std::size_t k = 0; k < 3 * 3 * 4 * 8; ++k)
        t.moduli.push_back((static_cast<double>(k) / 7.0 + 1.0 / 3.0) * 1.0e3);
    t.depth[1] = 323.456789012345678;
    t.omega[7] = 2.0 / 3.0 + 0.5;
    t.title = "round trip: 'quotes' and / slashes are kept";
    const std::string written = write_line_transfer_table(t);
    std::size_t start = 0;
    while (start < written.size()) {
        const std::size_t end = written.find('\n', start);
        EXPECT_LE(end - start, 80U) << written.substr(start, end - start);
        start = end + 1;
    }
    const linedyn::LineTransferTable again = read_line_transfer_table(written, "again.tf");
    EXPECT_EQ(again.title, t.title);
    EXPECT_EQ(again.tension, t.tension);
    EXPECT_EQ(again.deviation, t.deviation);
    EXPECT_EQ(again.depth, t.depth);
    EXPECT_EQ(again.omega, t.omega);
    EXPECT_EQ(again.moduli, t.moduli);
}

TEST(LineTransferFile, TheWriterRefusesWhatTheFileCannotHold) {
    const linedyn::LineTransferTable ok = read_line_transfer_file(example);
    const auto with_title = [&](std::string title) {
        linedyn::LineTransferTable t = ok;
        t.title = std::move(title);
        return [t] { (void)write_line_transfer_table(t); };
    };
    EXPECT_TRUE(throws_input_error(with_title(""), "LineTransferTable::title", "is empty"));
    EXPECT_TRUE(throws_input_error(with_title("two\nlines"), "LineTransferTable::title"));
    EXPECT_TRUE(throws_input_error(with_title(std::string(73, 'x')), "LineTransferTable::title"));
    EXPECT_TRUE(throws_input_error(with_title(" padded"), "LineTransferTable::title"));
    EXPECT_TRUE(throws_input_error(with_title("'comment"), "LineTransferTable::title"));
    linedyn::LineTransferTable negative = ok;
    negative.moduli[3] = -1.0;
    EXPECT_TRUE(throws_input_error([&] { (void)write_line_transfer_table(negative); },
                                   "LineTransferTable::moduli"));
}

} // namespace
} // namespace hawser::io
