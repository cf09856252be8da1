// MIMOSA free format (formats.md section 1): one test or more per rule FF-1..FF-12 and WP, the
// field readers' messages, and the writing helpers (exact round trip, 80 columns).

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "hawser/core/units.hpp"
#include "hawser/io/tokenizer.hpp"

#include "support/close.hpp"
#include "support/input_error.hpp"

namespace hawser::io {
namespace {

Record tokens(std::string_view line) {
    return tokenize_record(line, "test.mim", 7);
}

std::vector<std::string> texts(const Record& record) {
    std::vector<std::string> out;
    for (const auto& t : record.items)
        out.push_back(t.null ? "<null>" : std::string(t.text));
    return out;
}

using Strings = std::vector<std::string>;

// FF-1 -----------------------------------------------------------------------------------------

TEST(FreeFormat, OnlyTheFirst80ColumnsAreRead) {
    const std::string line = std::string(78, ' ') + "12" + "34";
    EXPECT_EQ(texts(tokens(line)), Strings{"12"});
}

TEST(FreeFormat, TextAfterColumn80GivesAWarningNamingTheLine) {
    const std::string text = "1 2\n" + std::string(80, ' ') + "x\n" + "3\n" + std::string(85, ' ');
    FreeFormatReader in(text, "deck.mim");
    ASSERT_TRUE(in.next_record());
    // Line 2 is blank in its first 80 columns: skipped, but the ignored text is reported.
    const auto third = in.next_record();
    ASSERT_TRUE(third);
    EXPECT_EQ(third->at.line, 3u);
    EXPECT_FALSE(in.next_record());
    ASSERT_EQ(in.warnings().size(), 1u);
    EXPECT_EQ(in.warnings()[0].at.line, 2u);
    EXPECT_EQ(in.warnings()[0].at.column, 81u);
    EXPECT_EQ(in.warnings()[0].describe(), "deck.mim:2:81: warning: text after column 80 ignored");
}

// FF-2, FF-3 -----------------------------------------------------------------------------------

TEST(FreeFormat, CommaOrBlanksSeparateItems) {
    EXPECT_EQ(texts(tokens("1,2 3   4")), (Strings{"1", "2", "3", "4"}));
    EXPECT_EQ(texts(tokens("1 , 2")),
              (Strings{"1", "2"})); // a comma between blanks is one separator
    EXPECT_EQ(texts(tokens("1\t2\t\t3")), (Strings{"1", "2", "3"})); // tabs are blanks
}

TEST(FreeFormat, CrLfLineEndsAreAccepted) {
    FreeFormatReader in("1 2\r\n3\r\n", "deck.mim");
    const auto first = in.next_record();
    ASSERT_TRUE(first);
    EXPECT_EQ(texts(*first), (Strings{"1", "2"}));
    const auto second = in.next_record();
    ASSERT_TRUE(second);
    EXPECT_EQ(texts(*second), Strings{"3"});
}

TEST(FreeFormat, EveryTokenKnowsFileLineAndColumn) {
    const Record r = tokens("   12.5,  -3   x");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r.items[0].at.file, "test.mim");
    EXPECT_EQ(r.items[0].at.line, 7u);
    EXPECT_EQ(r.items[0].at.column, 4u);
    EXPECT_EQ(r.items[1].at.column, 11u);
    EXPECT_EQ(r.items[2].at.column, 16u);
    EXPECT_EQ(r.at.column, 4u);
    EXPECT_EQ(r.end_column, 17u); // a missing fourth item is reported just after "x"
    EXPECT_EQ(r.location(3).column, 17u);
}

// FF-4, FF-5 -----------------------------------------------------------------------------------

TEST(FreeFormat, CommentAndBlankLinesAreSkipped) {
    FreeFormatReader in("' a comment\n\n   \t\n   ' indented comment\n5\n", "deck.mim");
    const auto record = in.next_record();
    ASSERT_TRUE(record);
    EXPECT_EQ(record->at.line, 5u);
    EXPECT_EQ(texts(*record), Strings{"5"});
    EXPECT_FALSE(in.peek());
    EXPECT_TRUE(in.warnings().empty());
}

TEST(FreeFormat, ApostropheEndsTheDataOfALine) {
    EXPECT_EQ(texts(tokens("1 2 ' 3 4")), (Strings{"1", "2"}));
    EXPECT_EQ(texts(tokens("1 2' 3")), (Strings{"1", "2"}));
}

TEST(FreeFormat, PeekDoesNotConsume) {
    FreeFormatReader in("' c\n1\n2\n", "deck.mim");
    const auto a = in.peek();
    const auto b = in.peek();
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->number, 2u);
    EXPECT_EQ(b->number, 2u);
    in.skip();
    ASSERT_TRUE(in.peek());
    EXPECT_EQ(in.peek()->number, 3u);
}

// FF-6 -----------------------------------------------------------------------------------------

TEST(FreeFormat, NumbersOfTheManual) {
    // formats.md FF-6: all of these mean 3800.
    for (const char* text : {"0.38E4",
                             "0.3800E4",
                             "0.38E04",
                             "0.038E05",
                             "0.38E+04",
                             "38.00E+02",
                             "0.0038E+06",
                             "38000E-01",
                             "3800",
                             "3800.",
                             "0.38e4"}) {
        const auto value = parse_number(text);
        ASSERT_TRUE(value) << text;
        // Decimal inputs with different exponents may differ in the last bit.
        EXPECT_TRUE(test::is_close(*value, 3800.0, 1e-15, 0.0)) << text;
    }
}

TEST(FreeFormat, DExponentsLeadingAndTrailingPoints) {
    EXPECT_EQ(parse_number("0.38D4"), 3800.0);
    EXPECT_EQ(parse_number("0.38d4"), 3800.0);
    EXPECT_EQ(parse_number(".5"), 0.5);
    EXPECT_EQ(parse_number("-.5"), -0.5);
    EXPECT_EQ(parse_number("5."), 5.0);
    EXPECT_EQ(parse_number("+5"), 5.0);
    EXPECT_EQ(parse_number("5.E1"), 50.0);
}

TEST(FreeFormat, GarbageIsNotANumber) {
    for (const char* text : {"7.5e9x",
                             "1.2.3",
                             "E5",
                             "1e",
                             "1e+",
                             ".",
                             "+",
                             "-",
                             "1e5.0",
                             "inf",
                             "nan",
                             "0x10",
                             "1,5",
                             "--5",
                             "1 5",
                             "",
                             "abc",
                             "5e",
                             "1_000"}) {
        EXPECT_FALSE(parse_number(text)) << text;
    }
}

TEST(FreeFormat, NumbersOutOfRangeAreRejected) {
    EXPECT_FALSE(parse_number("1e999"));
    EXPECT_FALSE(parse_number("-1e999"));
    EXPECT_FALSE(parse_number("1e-999"));
    Record r = tokens("1e999");
    r.label = "TEST";
    try {
        (void)read_real(r, 0, "X");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "field 'X' (TEST) expects a number, found \"1e999\" (out of range)");
    }
}

// FF-7 -----------------------------------------------------------------------------------------

TEST(FreeFormat, IntegersMayBeWrittenAsIntegralReals) {
    const Record r = tokens("3 3. 3.0E0 30E-1 -2 3.0000001");
    EXPECT_EQ(read_int(r, 0, "A"), 3);
    EXPECT_EQ(read_int(r, 1, "B"), 3);
    EXPECT_EQ(read_int(r, 2, "C"), 3);
    EXPECT_EQ(read_int(r, 3, "D"), 3);
    EXPECT_EQ(read_int(r, 4, "E"), -2);
    EXPECT_EQ(read_int(r, 5, "F"), 3); // within the 1e-6 tolerance of FF-7
}

TEST(FreeFormat, NonIntegralRealForAnIntegerIsAnError) {
    Record r = tokens("2.5 3.00001 1e12");
    r.label = "LINE DATA, line record";
    try {
        (void)read_int(r, 0, "ILINE");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "field 'ILINE' (LINE DATA, line record) expects an integer, found \"2.5\"");
        EXPECT_EQ(e.where().column, 1u);
    }
    EXPECT_THROW((void)read_int(r, 1, "LICHAR"), InputError);
    try {
        (void)read_int(r, 2, "INILIN");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("(out of range)"), std::string::npos);
    }
}

// FF-8 -----------------------------------------------------------------------------------------

TEST(FreeFormat, DoubleCommaIsANullItemThatTakesItsDefault) {
    const Record r = tokens("1,,3");
    EXPECT_EQ(texts(r), (Strings{"1", "<null>", "3"}));
    EXPECT_EQ(read_real_or(r, 1, "B", 42.0), 42.0);
    EXPECT_EQ(read_real(r, 2, "C"), 3.0);
    EXPECT_EQ(texts(tokens(",2")), (Strings{"<null>", "2"}));         // leading comma
    EXPECT_EQ(texts(tokens("1, ,3")), (Strings{"1", "<null>", "3"})); // blanks between commas
    EXPECT_EQ(texts(tokens("1,")), (Strings{"1"}));   // a trailing comma adds nothing
    EXPECT_EQ(tokens("1,,3").items[1].at.column, 3u); // the null stands at its comma
}

TEST(FreeFormat, SlashEndsTheRecordAndTheRestTakesDefaults) {
    const Record r = tokens("1 2 / 3 4");
    EXPECT_EQ(texts(r), (Strings{"1", "2"}));
    EXPECT_TRUE(r.ended_by_slash);
    EXPECT_EQ(read_real_or(r, 2, "C", 7.0), 7.0);
    EXPECT_EQ(texts(tokens("1 2/")), (Strings{"1", "2"}));
    EXPECT_TRUE(tokens("/").items.empty());
}

TEST(FreeFormat, OmittedTrailingItemsTakeDefaults) {
    const Record r = tokens("1 2");
    EXPECT_EQ(read_int_or(r, 2, "C", 1), 1);
    EXPECT_EQ(read_optional_real(r, 2, "C"), std::nullopt);
    EXPECT_EQ(read_optional_int(r, 5, "F"), std::nullopt);
}

TEST(FreeFormat, OmittedItemWithoutDefaultIsAnErrorAtTheEndOfTheRecord) {
    Record r = tokens("45.");
    r.label = "LINE DATA 1, initialisation record";
    try {
        (void)read_real(r, 1, "TENS");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "field 'TENS' (LINE DATA 1, initialisation record) is missing (a number is "
                     "required)");
        EXPECT_EQ(e.where().line, 7u);
        EXPECT_EQ(e.where().column, 4u);
    }
    Record n = tokens("45.,,");
    n.label = "L";
    try {
        (void)read_real(n, 1, "TENS");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "field 'TENS' (L) is a null item but has no default (a number is required)");
        EXPECT_EQ(e.where().column, 5u);
    }
    Record s = tokens("45. /");
    s.label = "L";
    try {
        (void)read_real(s, 1, "TENS");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("after the '/'"), std::string::npos);
    }
}

// FF-9 -----------------------------------------------------------------------------------------

TEST(FreeFormat, RepeatCounts) {
    EXPECT_EQ(texts(tokens("3*0. 1")), (Strings{"0.", "0.", "0.", "1"}));
    EXPECT_EQ(texts(tokens("1 2* 4")), (Strings{"1", "<null>", "<null>", "4"}));
    EXPECT_THROW((void)tokens("0*5"), InputError);
    EXPECT_THROW((void)tokens("81*5"), InputError);
    EXPECT_THROW((void)tokens("99999999999999999999*5"), InputError);
    EXPECT_EQ(texts(tokens("*5")), Strings{"*5"}); // not a repeat: an item that is not a number
}

// FF-10 ----------------------------------------------------------------------------------------

TEST(FreeFormat, WordsStartWithALetter) {
    Record r = tokens("12 GLOBAL 3x");
    r.label = "CURVE DATA 1, node count record";
    EXPECT_EQ(read_word(r, 1, "CHCOOR"), "GLOBAL");
    try {
        (void)read_word(r, 2, "CHCOOR");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expects a word starting with a letter, found \"3x\""),
                  std::string::npos);
    }
}

// FF-11 ----------------------------------------------------------------------------------------

TEST(FreeFormat, TextRecordsKeepApostrophesAndAreCutTo72Characters) {
    EXPECT_EQ(text_record_value("  Turret FPSO, 2 lines ' not a comment   "),
              "Turret FPSO, 2 lines ' not a comment");
    const std::string long_text(75, 'a');
    EXPECT_EQ(text_record_value(long_text), std::string(72, 'a'));
    const std::string deck = "' c\n  Semi / 4 lines\n" + long_text + "\n";
    FreeFormatReader in(deck, "deck.mim");
    const auto first = in.next_text();
    ASSERT_TRUE(first);
    EXPECT_EQ(first->text, "Semi / 4 lines"); // '/' is not special in a text record
    EXPECT_EQ(first->at.line, 2u);
    EXPECT_EQ(first->at.column, 3u);
    ASSERT_TRUE(in.next_text());
    ASSERT_EQ(in.warnings().size(), 1u); // the three characters after column 72
    EXPECT_EQ(in.warnings()[0].at.column, 73u);
}

// FF-12 and WP ---------------------------------------------------------------------------------

constexpr std::array<std::string_view, 8> groups = {"VESSEL POSITION",
                                                    "LINE DATA",
                                                    "LINE CHARACTERISTICS DATA",
                                                    "BUOY DATA",
                                                    "CURVE DATA",
                                                    "THRUSTER DATA",
                                                    "AUTOMATIC THRUSTER ASSISTANCE DATA",
                                                    "END"};

std::vector<std::size_t> match(std::string_view given) {
    return match_identifier(given, groups);
}

TEST(WordPrefix, ExamplesOfTheSpec) {
    using V = std::vector<std::size_t>;
    EXPECT_EQ(match("LINE"), (V{1, 2})); // ambiguous
    EXPECT_EQ(match("LINE C"), V{2});
    EXPECT_EQ(match("L CHAR"), V{2});
    EXPECT_EQ(match("LINE D"), V{1});
    EXPECT_EQ(match("T"), V{5});
    EXPECT_EQ(match("A"), V{6});
    EXPECT_EQ(match("line   data"), V{1}); // case and runs of blanks do not matter
    EXPECT_EQ(match("\tVessel\tPos "), V{0});
    EXPECT_EQ(match("END"), V{7});
    EXPECT_EQ(match("LINE DATA X"), V{}); // more words than the identifier
    EXPECT_EQ(match("LINES"), V{});       // a word longer than the identifier's
    EXPECT_EQ(match("DATA"), V{});
    EXPECT_EQ(match(""), V{});
}

TEST(WordPrefix, MacroExamples) {
    // macros.md 4.2, lead text "Sign. height (m)".
    const std::string_view target = "Sign. height (m)";
    EXPECT_TRUE(word_prefix_match("Sig   hei", target));
    EXPECT_TRUE(word_prefix_match("Sign height", target));
    EXPECT_TRUE(word_prefix_match("S", target));
    EXPECT_TRUE(word_prefix_match("sign. HEIGHT", target));
    EXPECT_FALSE(word_prefix_match("Significant wave height (m)", target));
    EXPECT_FALSE(word_prefix_match("Sign. wave height (m)", target));
    EXPECT_FALSE(word_prefix_match("height (m)", target));
    EXPECT_FALSE(word_prefix_match("Sign. height (m) x", target));
}

TEST(WordPrefix, IdentifierTextDropsCommentsAndBlanks) {
    EXPECT_EQ(identifier_text("  LINE DATA   ' line 3 "), "LINE DATA");
    EXPECT_TRUE(starts_with_letter("  LINE"));
    EXPECT_FALSE(starts_with_letter("  1 LINE"));
    EXPECT_FALSE(starts_with_letter(""));
}

// Field errors ---------------------------------------------------------------------------------

TEST(FieldReaders, MessageNamesFieldRecordAndFoundText) {
    // formats.md 11, style.md E2: the message of the brief, at line 42, column 21.
    Record r =
        tokenize_record("   3     0.084      7.5e9x 2. 1.35 0.87 2.4 1.15", "mooring.mim", 42);
    r.label = "LINE CHARACTERISTICS DATA 2, segment line B of segment 3";
    try {
        (void)read_real(r, 2, "EMOD");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.describe(),
                  "mooring.mim:42:21: error: field 'EMOD' (LINE CHARACTERISTICS DATA 2, segment "
                  "line B of segment 3) expects a number, found \"7.5e9x\"");
    }
}

// Writing --------------------------------------------------------------------------------------

double read_back(const std::string& text, double unit) {
    return *parse_number(text) * unit;
}

TEST(FormatReal, ReadableAndCompactForms) {
    EXPECT_EQ(format_real(900.0).readable, "900.");
    EXPECT_EQ(format_real(900.0).compact, "900");
    EXPECT_EQ(format_real(0.084).readable, "0.084");
    EXPECT_EQ(format_real(0.084).compact, ".084");
    EXPECT_EQ(format_real(6e10, units::kN_per_m2).readable, "6E7");
    EXPECT_EQ(format_real(-2.5e-5).readable, "-2.5E-5");
    EXPECT_EQ(format_real(0.0).readable, "0.");
    EXPECT_EQ(format_real(1350.0, units::kN_per_m).readable, "1.35");
    EXPECT_EQ(format_real(1e-6).compact, "1E-6");
    EXPECT_EQ(format_real(120000.0).compact, "12E4");
    EXPECT_EQ(format_real(45.0 * units::degree, units::degree).readable, "45.");
}

TEST(FormatReal, ReadsBackToTheSameDoubleAfterTheUnitConversion) {
    const std::array<double, 6> unit_list = {
        1.0, units::kN, units::degree, units::tonne, units::kN_per_m2, units::kN_per_m};
    const std::array<double, 12> file_values = {
        0.1, 0.3, 1.35, -80.0, 6e7, 1e-300, 1e300, 123.456, 0.87, 7.5e9, -0.02, 359.99};
    for (const double unit : unit_list) {
        for (const double v : file_values) {
            const double si = v * unit;
            if (!std::isfinite(si)) continue;
            const RealText t = format_real(si, unit);
            EXPECT_TRUE(t.exact);
            EXPECT_EQ(read_back(t.readable, unit), si) << t.readable;
            EXPECT_EQ(read_back(t.compact, unit), si) << t.compact;
            EXPECT_LE(t.compact.size(), t.readable.size());
        }
    }
    // A value computed in SI (not from a file) still reads back exactly.
    const double computed = std::numbers::pi / 7.0;
    EXPECT_EQ(read_back(format_real(computed, units::degree).readable, units::degree), computed);
}

TEST(FormatReal, NonFiniteValuesCannotBeWritten) {
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)format_real(std::numeric_limits<double>::quiet_NaN()); },
        "format_real(value)",
        "cannot write the non-finite value nan"));
    EXPECT_TRUE(test::throws_input_error(
        [] { (void)format_real(std::numeric_limits<double>::infinity()); }, "format_real(value)"));
}

TEST(RecordWriter, ANumberThatCannotBeWrittenNamesItsField) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    RecordWriter writer;
    writer.integer(3).real(1.0).real(nan);
    constexpr std::array<std::string_view, 3> names = {"ILINE", "XFAIR", "YFAIR"};
    EXPECT_TRUE(test::throws_input_error(
        [&] { (void)writer.str(nullptr, names); }, "YFAIR", "YFAIR: cannot write the non-finite"));
    EXPECT_TRUE(test::throws_input_error([&] { (void)writer.str(); }, "item 3", "item 3: cannot"));
}

TEST(RecordWriter, ItemsSeparatedByOneBlank) {
    EXPECT_EQ(
        RecordWriter().integer(1).real(0.084).real(6e10, units::kN_per_m2).word("GLOBAL").str(),
        "1 0.084 6E7 GLOBAL");
}

TEST(RecordWriter, LongRecordsUseCompactFormsAndNeverExceed80Columns) {
    RecordWriter exact_fit;
    for (int i = 0; i < 8; ++i)
        exact_fit.real(0.12345678);
    bool exact = false;
    const std::string line = exact_fit.str(&exact);
    EXPECT_LE(line.size(), free_format::line_width);
    EXPECT_TRUE(exact);
    EXPECT_EQ(line.substr(0, 10), ".12345678 ");

    RecordWriter too_long;
    for (int i = 0; i < 8; ++i)
        too_long.real(std::numbers::pi * (i + 1));
    const std::string shortened = too_long.str(&exact);
    EXPECT_LE(shortened.size(), free_format::line_width);
    EXPECT_FALSE(exact); // 8 x 17 digits cannot fit: reported, not hidden
    const Record r = tokenize_record(shortened, "w", 1);
    ASSERT_EQ(r.size(), 8u);
    // Shortened to at most 9 significant digits here; the value is kept to that precision.
    EXPECT_TRUE(test::is_close(read_real(r, 7, "X"), 8.0 * std::numbers::pi, 1e-8, 0.0));
}

} // namespace
} // namespace hawser::io
