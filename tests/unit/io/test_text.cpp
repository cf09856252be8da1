// The text helpers every reader shares: blanks, trimming, whole-file reading.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"
#include "hawser/io/text.hpp"

namespace hawser::io {
namespace {

TEST(Text, TrimRemovesTheBlanksOfTheFreeFormatAtBothEnds) {
    EXPECT_EQ(trim(" \t 12 34 \r"), "12 34");
    EXPECT_EQ(trim("\v\f"), "");
    EXPECT_EQ(trim(""), "");
    EXPECT_EQ(trim("x"), "x");
    EXPECT_EQ(trim("\nx"), "\nx"); // a line end is not a blank: lines are split before
}

TEST(Text, ReadsAWholeFileAsItIs) {
    const auto path = std::filesystem::temp_directory_path() / "hawser_test_text.txt";
    {
        std::ofstream out(path, std::ios::binary);
        out << "first\r\nsecond\n"; // CR-LF kept
    }
    EXPECT_EQ(read_text_file(path), "first\r\nsecond\n");
    std::filesystem::remove(path);
}

TEST(Text, AFileThatCannotBeOpenedIsAnInputErrorNamingIt) {
    const auto path = std::filesystem::temp_directory_path() / "hawser-no-such-dir" / "x.mos";
    try {
        (void)read_text_file(path, "MOSSI file");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, path.string());
        EXPECT_EQ(std::string(e.what()), "cannot open the MOSSI file");
        EXPECT_EQ(e.describe(), path.string() + ": error: cannot open the MOSSI file");
    }
    try {
        (void)read_text_file(path);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot open the file");
    }
}

} // namespace
} // namespace hawser::io
