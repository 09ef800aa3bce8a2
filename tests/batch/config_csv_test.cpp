#include "privmap/cli/config_csv.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"

namespace privmap::batch {
namespace {

using test::expectInputError;

class ConfigCsv : public ::testing::Test {
 protected:
  roadmap::RobotModel robot_ = roadmap::RobotModel::load(test::testData() / "two_link.yaml");
  const roadmap::PlanningGroup& arm() const { return robot_.group("arm"); }
  test::TempDir dir_;
};

TEST_F(ConfigCsv, ReadsRowsInGroupOrderWhateverTheColumnOrder) {
  dir_.write("c.csv", "elbow,shoulder\n0.5,0.25\n# a comment\n\n-1,1e-3\n");
  const auto rows = readConfigurations(dir_ / "c.csv", robot_, arm());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(rows[1], (std::vector<double>{1e-3, -1.0}));
}

TEST_F(ConfigCsv, BadFilesNameTheLineAndColumn) {
  expectInputError([&] { readConfigurations(dir_ / "none.csv", robot_, arm()); },
                   {"none.csv", "cannot read"});
  dir_.write("unknown.csv", "shoulder,knee\n0,0\n");
  expectInputError([&] { readConfigurations(dir_ / "unknown.csv", robot_, arm()); },
                   {"unknown.csv:1", "'knee'", "not a joint of group 'arm'"});
  dir_.write("missing.csv", "shoulder\n0\n");
  expectInputError([&] { readConfigurations(dir_ / "missing.csv", robot_, arm()); },
                   {"missing.csv:1", "'elbow'", "missing"});
  dir_.write("twice.csv", "shoulder,elbow,shoulder\n0,0,0\n");
  expectInputError([&] { readConfigurations(dir_ / "twice.csv", robot_, arm()); },
                   {"twice.csv:1", "twice"});
  dir_.write("count.csv", "shoulder,elbow\n0,0\n0.1\n");
  expectInputError([&] { readConfigurations(dir_ / "count.csv", robot_, arm()); },
                   {"count.csv:3", "expected 2 values, found 1"});
  dir_.write("nan.csv", "shoulder,elbow\n0,nan\n");
  expectInputError([&] { readConfigurations(dir_ / "nan.csv", robot_, arm()); },
                   {"nan.csv:2", "column 'elbow'", "not a finite number"});
  dir_.write("text.csv", "shoulder,elbow\n0,abc\n");
  expectInputError([&] { readConfigurations(dir_ / "text.csv", robot_, arm()); },
                   {"text.csv:2", "column 'elbow'", "'abc' is not a number"});
  dir_.write("empty.csv", "");
  expectInputError([&] { readConfigurations(dir_ / "empty.csv", robot_, arm()); },
                   {"empty.csv", "empty"});
}

}  // namespace
}  // namespace privmap::batch
