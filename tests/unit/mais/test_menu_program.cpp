// The menu program without data: every item of every menu answers (a result, "not available
// yet", or the message that the data are missing) and the menu comes back; the start-up writes
// the report file's head; the WAVE dialogue's values become the environment line; the end of
// input and Terminate give the input system's statuses.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hawser/mais/files.hpp"
#include "hawser/mais/input_system.hpp"
#include "hawser/mais/line_editor.hpp"
#include "hawser/mais/menu_program.hpp"

namespace hawser::mais {
namespace {

/// A session over a string of standard input, writing its report file in a fresh directory.
struct ProgramSession {
    explicit ProgramSession(const std::string& input_text, bool batch = false)
        : in(input_text), terminal(in, screen) {
        directory =
            std::filesystem::temp_directory_path() /
            ("hawser-menu-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
        options.batch = batch;
    }
    ~ProgramSession() { std::filesystem::remove_all(directory); }

    int run() {
        InputSystem input(terminal, screen, files, options);
        MenuProgram program(input, directory);
        const int status = program.run();
        state = program.state();
        return status;
    }
    [[nodiscard]] std::string report() const {
        std::ifstream file(directory / "REPORT.DAT");
        return {std::istreambuf_iterator<char>(file), {}};
    }

    std::filesystem::path directory;
    MemoryFiles files;
    std::istringstream in;
    std::ostringstream screen;
    StreamTerminal terminal;
    InputOptions options;
    SessionState state;
};

constexpr const char* menu_startup = "n\n3\n/\nn\nTest run\nNo data\n";

TEST(MenuProgram, StartUpWritesTheReportHeadAndTerminates) {
    ProgramSession session(std::string(menu_startup) + "99\n");
    EXPECT_EQ(session.run(), exit_status::normal);
    EXPECT_FALSE(session.state.lts);
    EXPECT_EQ(session.state.dof, 3);
    const std::string report = session.report();
    EXPECT_EQ(report.rfind(" hawser ", 0), 0U) << report;
    EXPECT_NE(report.find("Test run"), std::string::npos);
    EXPECT_NE(session.screen.str().find("@HELP"), std::string::npos);
}

TEST(MenuProgram, EveryItemWithoutDataAnswersAndTheMenuComesBack) {
    std::string input = menu_startup;
    // SYSTEM READ: every item (a file name that does not exist where one is asked), Return.
    input += "1\n";
    for (int item = 1; item <= 11; ++item)
        input += std::to_string(item) + "\n" +
                 ((item == 6 || item == 7 || item == 11) ? "missing.file\n" : "");
    input += "0\n";
    // MODIFY SYSTEM: every item but the environment, Return. LINE DATA and SET STATISTICAL
    // PARAMETERS are menus (Return), ATA SYSTEM ON/OFF a question, FIXED FORCE six numbers
    // (Enter keeps each).
    input += "3\n";
    for (int item = 1; item <= 12; ++item) {
        input += std::to_string(item) + "\n";
        if (item == 2 || item == 9) input += "0\n";
        if (item == 7) input += "/\n";
        if (item == 12) input += "/\n/\n/\n/\n/\n/\n";
    }
    input += "0\n";
    // PRINT/DRAW/STORE: every item, Return.
    input += "4\n";
    for (int item = 1; item <= 11; ++item)
        input += std::to_string(item) + "\n";
    input += "0\n";
    // VESSEL RESPONSE: items 1-4, then SINGLE LINE: items 1-2, back to SYSTEM.
    input += "5\n1\n2\n3\n4\n6\n1\n2\n3\n";
    // MOORING SYSTEM COMPUTATION without a mooring system: the message, SYSTEM stays.
    input += "7\n99\n";
    ProgramSession session(input);
    EXPECT_EQ(session.run(), exit_status::normal);
    const std::string screen = session.screen.str();
    EXPECT_NE(screen.find("*** File not found: missing.file ***"), std::string::npos);
    EXPECT_NE(screen.find(program_messages::not_available_yet), std::string::npos);
    EXPECT_NE(screen.find(program_messages::no_mooring), std::string::npos);
    EXPECT_EQ(screen.find("Illegal input"), std::string::npos) << screen;
}

TEST(MenuProgram, PlotFilesAreNamedAfterTheReportFile) {
    EXPECT_EQ(plot_file_stem("REPORT.DAT", 1, "plan"), "REPORT-plot-01-plan");
    EXPECT_EQ(plot_file_stem("out/study.rep", 12, "restoring"), "out/study-plot-12-restoring");
    EXPECT_EQ(plot_file_stem("NOEXT", 100, "x"), "NOEXT-plot-100-x");
}

TEST(MenuProgram, DrawItemsWriteThePlotFilesAndAskAgainOnWrongAnswers) {
    // The projections of the shipped example: a wrong answer at "Include curves ?" and at
    // "Direction of projection plane (deg)" is refused and the question asked again; each
    // drawing writes its data (and, with PLplot, SVG and PNG) and names them on the screen
    // and in the report file.
    std::string input = menu_startup;
    input += "1\n7\nmooring.mim\n0\n";
    input += "4\n4\nmaybe\ny\n5\n400\n90\nn\n0\n99\n";
    ProgramSession session(input);
    std::filesystem::copy_file(std::filesystem::path(HAWSER_MAIS_TEST_DIR) /
                                   "../../examples/semi-400m/mooring.mim",
                               session.directory / "mooring.mim");
    EXPECT_EQ(session.run(), exit_status::normal);
    const std::string screen = session.screen.str();
    EXPECT_NE(screen.find("Illegal input"), std::string::npos) << screen;
    EXPECT_NE(screen.find("*** Value outside allowed range ["), std::string::npos) << screen;
    for (const char* name : {"REPORT-plot-01-plan.json", "REPORT-plot-02-elevation.json"})
        EXPECT_TRUE(std::filesystem::exists(session.directory / name)) << name;
    EXPECT_NE(screen.find("Plot 2 written: "), std::string::npos) << screen;
    EXPECT_NE(session.report().find("Plot 1 written: "), std::string::npos);
    std::ifstream json(session.directory / "REPORT-plot-01-plan.json");
    const std::string text{std::istreambuf_iterator<char>(json), {}};
    // The run identification texts are the figure's identification lines.
    EXPECT_NE(text.find("\"Test run\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"No data\""), std::string::npos) << text;
}

TEST(MenuProgram, WaveDialogueMakesTheEnvironmentLine) {
    ProgramSession session(std::string(menu_startup) +
                           "2\nwave\njo\n5\n7\n/\n/\n/\n/\n200\n0\n0\n99\n");
    EXPECT_EQ(session.run(), exit_status::normal);
    EXPECT_EQ(session.state.environment, "WA JO 5 7 1.25 3.3 0.07 0.09 200 0");
}

TEST(MenuProgram, EndOfInputAndBatchErrors) {
    ProgramSession ended("n\n3\n");
    EXPECT_EQ(ended.run(), exit_status::end_of_input);
    // A missing file in batch is an application error: the program stops with status 1.
    ProgramSession batch(std::string(menu_startup) + "1\n7\nmissing.mim\n0\n99\n", true);
    EXPECT_EQ(batch.run(), exit_status::error);
    EXPECT_NE(batch.screen.str().find("*** File not found: missing.mim ***"), std::string::npos);
}

TEST(MenuProgram, LtsItemsWithoutDataAnswerAndWriteNothing) {
    // LTS mode: SYSTEM READ has items 12 and 13. A missing environment file is the message; a
    // WRITE RESPONSE FILE with nothing picked writes no file (D-154); 7 values per record are
    // refused and asked again.
    std::string input = "y\n3\n/\nn\nLTS\nNo data\n1\n";
    input += "12\nNOSUCH.DAT\n";
    input += "13\n/\n7\n5\n/\n0\n99\n";
    ProgramSession session(input);
    EXPECT_EQ(session.run(), exit_status::normal);
    EXPECT_TRUE(session.state.lts);
    const std::string screen = session.screen.str();
    EXPECT_NE(screen.find("READ ENVIRONMENT FILE"), std::string::npos);
    EXPECT_NE(screen.find("*** File not found: NOSUCH.DAT ***"), std::string::npos);
    EXPECT_NE(screen.find("nothing written"), std::string::npos);
    EXPECT_EQ(session.state.values_per_record, 5);
    EXPECT_EQ(session.state.response_sets, 0);
    EXPECT_FALSE(std::filesystem::exists(session.directory / "RES.DAT"));
    EXPECT_EQ(session.state.environment_file, "NOSUCH.DAT");
}

TEST(MenuProgram, AnEnvironmentFileWithoutAMooringGivesItsRecordsAndTheirEnd) {
    // Without a mooring file a record still becomes the environment; past the last record the
    // end-of-file message (interactive: the session goes on).
    ProgramSession session("y\n3\n/\nn\nLTS\nOne record\n1\n12\nONE.DAT\n0\n12\n/\n0\n99\n");
    {
        std::ofstream file(session.directory / "ONE.DAT");
        file << "1 1 0 0 0 WA JO 6 10 / / / / 200 0\n";
    }
    EXPECT_EQ(session.run(), exit_status::normal);
    const std::string screen = session.screen.str();
    EXPECT_NE(screen.find("ENVIRONMENT RECORD 1 FROM ONE.DAT: T = 1 1 0 0 0"), std::string::npos)
        << screen;
    EXPECT_NE(screen.find("*** End of environment file ONE.DAT ***"), std::string::npos);
    EXPECT_EQ(session.state.environment_record, 1);
}

TEST(MenuProgram, AResponseSetWhoseIdentificationFileFailsLeavesTheResponseFile) {
    // LTS on the shipped example's mooring: a set written to RES.DAT, then a second set whose
    // identification file is a directory: the message, and RES.DAT keeps its first set.
    std::string input = "y\n3\n/\nn\nLTS\nResponse\n1\n7\nmooring.mim\n";
    input += "12\nTWO.DAT\nTIME1 on ENVFIL\n0\n13\n/\n5\n/\n";
    input += "12\n/\nTIME1 on ENVFIL\n0\n13\n/\n5\nsub\n0\n99\n";
    ProgramSession session(input);
    std::filesystem::copy_file(std::filesystem::path(HAWSER_MAIS_TEST_DIR) /
                                   "../../examples/semi-400m/mooring.mim",
                               session.directory / "mooring.mim");
    {
        std::ofstream file(session.directory / "TWO.DAT");
        file << "1 1 0 0 0 WA JO 6 10 / / / / 200 0\n1 2 0 0 0 WA JO 6 10 / / / / 200 0\n";
    }
    std::filesystem::create_directory(session.directory / "sub");
    EXPECT_EQ(session.run(), exit_status::normal);
    const std::string screen = session.screen.str();
    EXPECT_NE(screen.find("*** Response file cannot be written: sub ***"), std::string::npos)
        << screen;
    EXPECT_EQ(session.state.response_sets, 1);
    std::ifstream response(session.directory / "RES.DAT");
    const std::string text{std::istreambuf_iterator<char>(response), {}};
    EXPECT_NE(text.find("1.00000"), std::string::npos) << text;
}

} // namespace
} // namespace hawser::mais
