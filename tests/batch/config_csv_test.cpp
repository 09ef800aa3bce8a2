#include "privmap/cli/config_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  dir_.write("column.csv", "shoulder, elbow\n0.5,  x1\n");
  expectInputError([&] { readConfigurations(dir_ / "column.csv", robot_, arm()); },
                   {"column.csv:2:7: column 'elbow': 'x1' is not a number"});
  dir_.write("empty.csv", "");
  expectInputError([&] { readConfigurations(dir_ / "empty.csv", robot_, arm()); },
                   {"empty.csv", "empty"});
}

TEST_F(ConfigCsv, ValuesOutsideTheGroupsBoundsNameLineColumnAndBounds) {
  // shoulder is limited to [-1.5, 1.5]; the continuous elbow to [-pi, pi].
  dir_.write("far.csv", "shoulder,elbow\n0,0\n1.5,0.25\n1e308,0\n");
  expectInputError([&] { readConfigurations(dir_ / "far.csv", robot_, arm()); },
                   {"far.csv:4:1: column 'shoulder': the value must be within [-1.5, 1.5], found "
                    "1e+308 (the joint's bounds)"});
  dir_.write("elbow.csv", "shoulder,elbow\n0, -3.5\n");
  expectInputError([&] { readConfigurations(dir_ / "elbow.csv", robot_, arm()); },
                   {"elbow.csv:2:4: column 'elbow': the value must be within [-3.14159"});
  dir_.write("inf.csv", "elbow,shoulder\n0,inf\n");
  expectInputError([&] { readConfigurations(dir_ / "inf.csv", robot_, arm()); },
                   {"inf.csv:2:3: column 'shoulder': inf is not a finite number"});
  // The bounds themselves are inside.
  dir_.write("edge.csv", "shoulder,elbow\n-1.5,0\n1.5,0\n");
  EXPECT_EQ(readConfigurations(dir_ / "edge.csv", robot_, arm()).size(), 2u);
}

TEST_F(ConfigCsv, AGroupWithoutBoundsTakesAnyFiniteValue) {
  // Unbounded until a scene gives a workspace: the robot's own base x and y.
  const roadmap::PlanningGroup& mobile = robot_.group("mobile");
  ASSERT_TRUE(std::isinf(mobile.upper[0]));
  dir_.write("base.csv", "base_x,base_y,base_yaw\n250,-300,0.5\n");
  EXPECT_EQ(readConfigurations(dir_ / "base.csv", robot_, mobile)[0][1], -300.0);
  dir_.write("yaw.csv", "base_x,base_y,base_yaw\n0,0,4\n");
  expectInputError([&] { readConfigurations(dir_ / "yaw.csv", robot_, mobile); },
                   {"yaw.csv:2:5: column 'base_yaw': the value must be within"});
}

}  // namespace
}  // namespace privmap::batch
