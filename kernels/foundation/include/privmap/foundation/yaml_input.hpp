#pragma once
// Reading YAML input files with errors a user can act on.
//
// Every YamlNode knows its file and its dotted field path ("humans[2].pose.xyz"), so any
// complaint comes out as one line: "<file>:<line>: <field>: <what is wrong>".
//
// Loading is strict, once for the whole tree: a file holds one document, a map holds each key
// once (yaml-cpp keeps both entries of a repeated key and lookups see only the first, so a
// second `camera:` would be silently ignored), and every key and string is UTF-8.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "privmap/foundation/number_range.hpp"

namespace privmap::yaml {

class YamlNode {
 public:
  /// Parses a file; throws InputError for a missing, unreadable or malformed file, a second
  /// document, a key repeated in one map, or a key or string that is not UTF-8.
  static YamlNode loadFile(const std::filesystem::path& file);
  /// Parses text, reported as coming from `file_label`.
  static YamlNode loadString(const std::string& text, const std::string& file_label);

  const std::filesystem::path& file() const noexcept { return *file_; }
  const std::string& field() const noexcept { return field_; }
  /// 1-based line of the node in its file (0 when yaml-cpp does not know it).
  int line() const noexcept;

  bool isMap() const noexcept { return node_.IsMap(); }
  bool isSequence() const noexcept { return node_.IsSequence(); }
  bool isNull() const noexcept { return !node_ || node_.IsNull(); }
  bool has(const std::string& key) const;

  /// A required entry of a map.
  YamlNode operator[](const std::string& key) const;
  /// An optional entry of a map (nullopt when absent or null).
  std::optional<YamlNode> optional(const std::string& key) const;
  /// The items of a sequence.
  std::vector<YamlNode> items() const;
  /// The entries of a map, in file order.
  std::vector<std::pair<std::string, YamlNode>> entries() const;

  /// Fails on any key of this map not in `allowed` (and when this is not a map).
  void allowOnly(std::initializer_list<const char*> allowed) const;

  double asDouble() const;  ///< finite numbers only
  /// A number within `range`, else fails naming the limit (privmap/foundation/number_range.hpp).
  double asDoubleIn(const NumberRange& range) const;
  long long asInteger() const;
  bool asBool() const;
  std::string asString() const;
  Eigen::Vector3d asVector3() const;
  /// [x, y, z], each within `range` (a bad one fails at its own item).
  Eigen::Vector3d asVector3In(const NumberRange& range) const;
  std::vector<double> asDoubles() const;
  std::vector<std::string> asStrings() const;

  /// Reads `key` if present, else returns `fallback`.
  double get(const std::string& key, double fallback) const;
  std::string get(const std::string& key, const std::string& fallback) const;

  /// A path named in the file, resolved against the file's folder.
  std::filesystem::path asPath() const;

  /// Throws InputError "<file>:<line>: <field>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  YamlNode(std::shared_ptr<const std::filesystem::path> file, YAML::Node node, std::string field);
  void checkTree() const;
  static void checkMapKeys(const YamlNode& map, std::vector<YamlNode>& pending);
  /// A map key as text; fails on a key that is a list or a map.
  std::string keyName(const YAML::Node& key) const;
  std::shared_ptr<const std::filesystem::path> file_;
  YAML::Node node_;
  std::string field_;
};

}  // namespace privmap::yaml
