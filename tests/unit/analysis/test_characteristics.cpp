// The characteristic analysis of a case's line (analysis/lines.hpp): a line with a make-up
// tabulated by its model, and when a table counts as partial (a finite-element table that
// stopped at a row, its rows solved before it shown beside the failure).

#include <filesystem>

#include <gtest/gtest.h>

#include "hawser/analysis/lines.hpp"

namespace hawser::analysis {
namespace {

std::filesystem::path characteristics_example(const char* name) {
    return std::filesystem::path(HAWSER_SOURCE_DIR) / "examples" / name / "case.toml";
}

TEST(Characteristics, EachLineIsTabulatedByItsOwnModel) {
    const Case semi = Case::load(characteristics_example("semi-400m"));
    const auto catenary = characteristics(semi, 1);
    ASSERT_TRUE(catenary.ok()) << catenary.message;
    EXPECT_EQ(catenary.table.model, line::CharacteristicModel::catenary);
    EXPECT_FALSE(catenary.partial());
    const Case fem = Case::load(characteristics_example("semi-400m-fem"));
    const auto finite = characteristics(fem, 1);
    ASSERT_TRUE(finite.ok()) << finite.message;
    EXPECT_EQ(finite.table.model, line::CharacteristicModel::finite_element);
    EXPECT_FALSE(finite.partial()); // complete: nothing to show beside a failure
}

TEST(Characteristics, OnlyAFiniteElementTableWithRowsIsPartial) {
    CharacteristicAnalysis r;
    r.status = SolveStatus::numerical_failure;
    r.table.model = line::CharacteristicModel::finite_element;
    EXPECT_FALSE(r.partial()); // no level
    r.table.levels.push_back({});
    EXPECT_FALSE(r.partial()); // a level without rows: the first row failed
    r.table.levels.front().rows.push_back({});
    EXPECT_TRUE(r.partial());
    r.table.model = line::CharacteristicModel::catenary; // a catenary level is whole or absent
    EXPECT_FALSE(r.partial());
    r.table.model = line::CharacteristicModel::finite_element;
    r.status = SolveStatus::converged;
    EXPECT_FALSE(r.partial());
}

} // namespace
} // namespace hawser::analysis
