#include "privmap/foundation/input_error.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "privmap/foundation/yaml_input.hpp"

namespace privmap {
namespace {

TEST(InputError, ControlCharactersFromAFileAreEscapedSoTheMessageStaysOneLine) {
  EXPECT_STREQ(InputError("f.yaml: name 'a\nb\tc\r\x01\x7f'").what(),
               "f.yaml: name 'a\\nb\\tc\\r\\x01\\x7f'");
  EXPECT_STREQ(InputError("f.yaml: name 'caf\xc3\xa9'").what(), "f.yaml: name 'caf\xc3\xa9'");
}

// Found by fuzzing (tests/fuzz/regressions/scene_loader): for a NUL byte in a flow list,
// yaml-cpp's message quotes the character after it, here a newline.
TEST(InputError, MalformedYamlAndQuotedNamesGiveOneLine) {
  const std::string nul_then_newline("groups: [arm\0\nstate: tucked\n", 28);
  test::expectInputError([&] { yaml::YamlNode::loadString(nul_then_newline, "s.yaml"); },
                         {"s.yaml:2: malformed YAML: unknown escape character: \\n"});
  const auto root = yaml::YamlNode::loadString("name: \"two\\nlines\"\n", "s.yaml");
  const std::string name = root["name"].asString();  // with a real newline
  test::expectInputError([&] { root["name"].fail("the name " + name + " is used twice"); },
                         {"s.yaml:1: name: the name two\\nlines is used twice"});
}

}  // namespace
}  // namespace privmap
