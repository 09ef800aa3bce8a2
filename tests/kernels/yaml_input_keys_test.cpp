#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "privmap/foundation/yaml_input.hpp"

namespace privmap::yaml {
namespace {

// Found by fuzzing (tests/fuzz/regressions/*_loader/complex_key.yaml): a key that is a list or a
// map ("? - a") escaped as yaml-cpp's own exception instead of a located InputError.
TEST(YamlInputKeys, AKeyThatIsNotANameIsALocatedError) {
  const auto root = YamlNode::loadString("name: x\nstudies:\n  ? - name: arm\n  : 1\n", "e.yaml");
  test::expectInputError([&] { root["studies"].allowOnly({"name"}); },
                         {"e.yaml:3: studies: a key must be a name"});
  test::expectInputError([&] { root["studies"].entries(); },
                         {"e.yaml:3: studies: a key must be a name"});
  const auto map_key = YamlNode::loadString("{[1, 2]: 3}\n", "m.yaml");
  test::expectInputError([&] { map_key.allowOnly({"a"}); },
                         {"m.yaml:1: (top level): a key must be a name"});
  EXPECT_EQ(root.entries().size(), 2u);  // names as keys still read
}

}  // namespace
}  // namespace privmap::yaml
