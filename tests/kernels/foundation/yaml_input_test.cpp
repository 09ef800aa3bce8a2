// Strict YAML loading: one document, each key once per map, UTF-8 text, located errors.

#include "privmap/foundation/yaml_input.hpp"

#include <gtest/gtest.h>

#include "../../test_support.hpp"

namespace privmap::yaml {
namespace {

using test::expectInputError;

void refuse(const std::string& text, std::initializer_list<std::string> fragments) {
  expectInputError([&] { YamlNode::loadString(text, "f.yaml"); }, fragments);
}

TEST(YamlInput, DuplicateKeyAnywhereIsAnErrorNamingBothLines) {
  refuse("name: a\ncamera: {range: 2}\nfov: 3\ncamera: {range: 9}\n",
         {"f.yaml:4: camera: duplicate key 'camera' (first at line 2)"});
  refuse("humans:\n  - name: a\n    pose: {xyz: [0, 0, 0], xyz: [1, 1, 1]}\n",
         {"f.yaml:3: humans[0].pose.xyz: duplicate key 'xyz' (first at line 3)"});
  refuse("a:\n  b:\n    c: 1\n    d: 2\n    c: 3\n", {"f.yaml:5: a.b.c: duplicate key 'c'"});
  // The same key in two different maps is fine, and so is an alias of a map.
  const YamlNode ok =
      YamlNode::loadString("x: &shared {k: 1}\ny: *shared\nlist: [{k: 1}, {k: 2}]\n", "f.yaml");
  EXPECT_EQ(ok["y"]["k"].asInteger(), 1);
}

TEST(YamlInput, SecondDocumentIsAnErrorAtItsSeparator) {
  refuse("a: 1\n---\nb: 2\n", {"f.yaml:2: (top level): a second YAML document starts here"});
  refuse("---\na: 1\n# notes\n---\n", {"f.yaml:4:", "second YAML document"});
  // One document, with its optional start and end markers, is fine.
  EXPECT_EQ(YamlNode::loadString("---\na: 1\n...\n", "f.yaml")["a"].asInteger(), 1);
  EXPECT_TRUE(YamlNode::loadString("", "f.yaml").isNull());
}

// yaml-cpp 0.7 reads a text that starts with ',' as endless empty documents (found by the
// scene fuzzer: LoadAll ran out of memory); it is malformed, and refused at once.
TEST(YamlInput, TextTheParserCannotReadOnIsMalformedNotEndless) {
  refuse(",#", {"f.yaml:1: malformed YAML: unexpected text at column 1"});
  refuse("# notes\n  , a: 1\n", {"f.yaml:2: malformed YAML", "column 3"});
}

TEST(YamlInput, TextThatIsNotUtf8IsAnErrorWithItsLine) {
  refuse("a: 1\nname: caf\xe9\n", {"f.yaml:2: name: the value is not valid UTF-8", "0xe9"});
  refuse("list:\n  - ok\n  - \"\xff\"\n", {"f.yaml:3: list[1]:", "not valid UTF-8"});
  refuse("a: 1\nk\xe9y: 2\n", {"f.yaml:2: (top level): a key is not valid UTF-8"});
  EXPECT_EQ(YamlNode::loadString("name: caf\xc3\xa9\n", "f.yaml")["name"].asString(),
            "caf\xc3\xa9");
}

TEST(YamlInput, BoundedNumbersNameTheirLimit) {
  const YamlNode root = YamlNode::loadString("a: 1e308\nb: 2.5\nc: 0\n", "f.yaml");
  EXPECT_EQ(root["b"].asDoubleIn(closedRange(-1000, 1000, "m")), 2.5);
  expectInputError([&] { root["a"].asDoubleIn(closedRange(-1000, 1000, "m")); },
                   {"f.yaml:1: a: must be within [-1000, 1000] m, found 1e+308"});
  expectInputError([&] { root["c"].asDoubleIn(positiveUpTo(100, "m")); },
                   {"f.yaml:3: c: must be greater than 0 and at most 100 m, found 0"});
  EXPECT_EQ(root["c"].line(), 3);
}

TEST(YamlInput, EveryShippedYamlFileIsStrict) {
  std::size_t files = 0;
  for (const char* folder : {"scenes", "experiments", "tests/data"})
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(test::sourceDir() / folder))
      if (entry.path().extension() == ".yaml") {
        EXPECT_NO_THROW(YamlNode::loadFile(entry.path())) << entry.path();
        ++files;
      }
  EXPECT_GE(files, 10u);
}

}  // namespace
}  // namespace privmap::yaml
