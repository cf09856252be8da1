// The menu program's shared parts: an analysis error that is not bad input (NotApplicable,
// ConvergenceError) is the menu's message line like an InputError, and the session goes on; a
// bug (InternalError) is not caught.

#include <string>

#include <gtest/gtest.h>

#include "hawser/core/error.hpp"
#include "hawser/mais/menu_helpers.hpp"

#include "mini_program.hpp"

namespace hawser::mais {
namespace {

TEST(MenuHelpers, RunAnalysisReturnsTrueWhenTheCallReturns) {
    testing::MiniSession session("");
    int calls = 0;
    EXPECT_TRUE(run_analysis(session.input, [&] { ++calls; }));
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(session.screen.str(), "");
}

TEST(MenuHelpers, RunAnalysisShowsAnInputErrorWithItsLocation) {
    testing::MiniSession session("");
    EXPECT_FALSE(run_analysis(session.input, [] {
        throw InputError(SourceLocation("moor.mim", 3, 7, "EMOD"), "expects a number");
    }));
    EXPECT_NE(session.screen.str().find("moor.mim:3:7"), std::string::npos) << session.screen.str();
}

TEST(MenuHelpers, RunAnalysisShowsNotApplicableAsTheMessageLine) {
    testing::MiniSession session("");
    EXPECT_FALSE(run_analysis(session.input, [] { throw NotApplicable("line 2: no profile"); }));
    EXPECT_NE(session.screen.str().find("*** "), std::string::npos) << session.screen.str();
    EXPECT_NE(session.screen.str().find("line 2: no profile"), std::string::npos);
}

TEST(MenuHelpers, RunAnalysisShowsConvergenceErrorAsTheMessageLine) {
    testing::MiniSession session("");
    EXPECT_FALSE(run_analysis(session.input, [] {
        throw ConvergenceError("catenary, line 1", 50, 1.0, "not converged");
    }));
    EXPECT_NE(session.screen.str().find("*** "), std::string::npos) << session.screen.str();
}

TEST(MenuHelpers, RunAnalysisLetsABugThrough) {
    testing::MiniSession session("");
    EXPECT_THROW((void)run_analysis(session.input, [] { throw InternalError("broken"); }),
                 InternalError);
}

} // namespace
} // namespace hawser::mais
