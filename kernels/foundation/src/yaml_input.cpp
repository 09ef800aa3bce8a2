#include "privmap/foundation/yaml_input.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/utf8_text.hpp"

namespace privmap::yaml {

namespace {

std::string describeFile(const std::filesystem::path& file) { return file.string(); }

std::string childField(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// Where each document of a stream starts; nothing else of the events is needed.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// The start of the first two documents of `text` (fewer if it has fewer). Not YAML::LoadAll:
/// on some malformed text (one starting with ',') yaml-cpp 0.7's parser reports an empty
/// document forever without reading on, and LoadAll collects them until memory runs out.
std::vector<YAML::Mark> firstDocumentStarts(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts documents;
  while (documents.starts.size() < 2 && parser.HandleNextDocument(documents)) {
  }
  return documents.starts;
}

}  // namespace

/// Walks the whole tree once (iteratively, and each aliased container once, so neither deep
/// nesting nor alias bombs make it costly): every key unique in its map, every scalar UTF-8.
void YamlNode::checkTree() const {
  std::vector<YamlNode> pending{*this};
  std::set<std::size_t> visited;  // container positions: an alias shares its anchor's mark
  while (!pending.empty()) {
    const YamlNode node = std::move(pending.back());
    pending.pop_back();
    if (node.node_.IsScalar()) {
      if (const std::string problem = utf8Problem(node.node_.Scalar()); !problem.empty())
        node.fail("the value " + problem);
      continue;
    }
    if (!node.node_.IsMap() && !node.node_.IsSequence()) continue;
    if (!visited.insert(static_cast<std::size_t>(node.node_.Mark().pos)).second) continue;
    if (node.node_.IsSequence()) {
      const std::vector<YamlNode> children = node.items();
      pending.insert(pending.end(), children.rbegin(), children.rend());
      continue;
    }
    checkMapKeys(node, pending);
  }
}

void YamlNode::checkMapKeys(const YamlNode& map, std::vector<YamlNode>& pending) {
  std::unordered_map<std::string, int> first_line;
  std::vector<YamlNode> children;
  for (const auto& kv : map.node_) {
    if (!kv.first.IsScalar()) {
      children.push_back(YamlNode(map.file_, kv.second, map.field_));
      continue;
    }
    const std::string& key = kv.first.Scalar();
    const YamlNode key_node(map.file_, kv.first, map.field_);
    if (const std::string problem = utf8Problem(key); !problem.empty())
      key_node.fail("a key " + problem);
    const YamlNode named(map.file_, kv.first, childField(map.field_, key));
    const auto [it, inserted] = first_line.emplace(key, named.line());
    if (!inserted)
      named.fail("duplicate key '" + key + "' (first at line " + std::to_string(it->second) + ")");
    children.push_back(YamlNode(map.file_, kv.second, childField(map.field_, key)));
  }
  pending.insert(pending.end(), children.rbegin(), children.rend());
}

YamlNode::YamlNode(std::shared_ptr<const std::filesystem::path> file, YAML::Node node,
                   std::string field)
    : file_(std::move(file)), node_(std::move(node)), field_(std::move(field)) {}

YamlNode YamlNode::loadFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(describeFile(file) + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(describeFile(file) + ": cannot read the file");
  return loadString(text.str(), file.string());
}

YamlNode YamlNode::loadString(const std::string& text, const std::string& file_label) {
  auto file = std::make_shared<const std::filesystem::path>(file_label);
  std::vector<YAML::Mark> starts;
  YAML::Node document;
  try {
    starts = firstDocumentStarts(text);
    if (!starts.empty()) document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_label + ":" + std::to_string(e.mark.line + 1) +
                     ": malformed YAML: " + e.msg);
  }
  if (starts.size() > 1) {
    const YAML::Mark& second = starts[1];
    const std::string where = file_label + ":" + std::to_string(second.line + 1);
    if (second.pos >= 0 && text.compare(static_cast<std::size_t>(second.pos), 3, "---") == 0)
      throw InputError(where +
                       ": (top level): a second YAML document starts here (a privmap file holds "
                       "one document: remove the '---' and what follows it, or merge the two)");
    // No separator: the parser stopped reading the document there (or, see
    // firstDocumentStarts, never started).
    throw InputError(where + ": malformed YAML: unexpected text at column " +
                     std::to_string(second.column + 1));
  }
  YamlNode root(file, document, "");
  root.checkTree();
  return root;
}

int YamlNode::line() const noexcept {
  return node_ && node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0;
}

void YamlNode::fail(const std::string& message) const {
  std::string where = describeFile(*file_);
  if (line() > 0) where += ":" + std::to_string(line());
  throw InputError(where + ": " + (field_.empty() ? std::string("(top level)") : field_) + ": " +
                   message);
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with the field '" + key + "'");
  const YAML::Node child = node_[key];
  const std::string child_field = field_.empty() ? key : field_ + "." + key;
  if (!child || child.IsNull()) fail("missing required field '" + key + "'");
  return YamlNode(file_, child, child_field);
}

std::optional<YamlNode> YamlNode::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<YamlNode> YamlNode::items() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.push_back(YamlNode(file_, node_[i], field_ + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (!node_.IsMap()) fail("expected a map");
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const auto& kv : node_) {
    const std::string key = keyName(kv.first);
    out.emplace_back(key, YamlNode(file_, kv.second, field_.empty() ? key : field_ + "." + key));
  }
  return out;
}

std::string YamlNode::keyName(const YAML::Node& key) const {
  // YAML allows any node as a key ("? [a, b]: 1"); privmap's maps are keyed by names.
  if (!key.IsScalar())
    YamlNode(file_, key, field_).fail("a key must be a name (found a list, a map or nothing)");
  return key.Scalar();
}

void YamlNode::allowOnly(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map");
  for (const auto& kv : node_) {
    const std::string key = keyName(kv.first);
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* k) { return key == k; });
    if (!known) {
      std::string list;
      for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
      YamlNode(file_, kv.first, field_.empty() ? key : field_ + "." + key)
          .fail("unknown field (expected one of: " + list + ")");
    }
  }
}

double YamlNode::asDouble() const {
  double value = 0.0;
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, value)) fail("expected a number");
  if (!std::isfinite(value)) fail("expected a finite number, found '" + node_.Scalar() + "'");
  return value;
}

double YamlNode::asDoubleIn(const NumberRange& range) const {
  const double value = asDouble();
  if (const std::string problem = rangeProblem(value, range); !problem.empty()) fail(problem);
  return value;
}

long long YamlNode::asInteger() const {
  long long value = 0;
  if (!node_.IsScalar() || !YAML::convert<long long>::decode(node_, value))
    fail("expected a whole number");
  return value;
}

bool YamlNode::asBool() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value))
    fail("expected true or false");
  return value;
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> YamlNode::asDoubles() const {
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.asDouble());
  return out;
}

std::vector<std::string> YamlNode::asStrings() const {
  std::vector<std::string> out;
  for (const auto& item : items()) out.push_back(item.asString());
  return out;
}

Eigen::Vector3d YamlNode::asVector3() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return asVector3In(closedRange(-kInf, kInf));
}

Eigen::Vector3d YamlNode::asVector3In(const NumberRange& range) const {
  const std::vector<YamlNode> v = items();
  if (v.size() != 3) fail("expected 3 numbers [x, y, z], found " + std::to_string(v.size()));
  return {v[0].asDoubleIn(range), v[1].asDoubleIn(range), v[2].asDoubleIn(range)};
}

double YamlNode::get(const std::string& key, double fallback) const {
  const auto child = optional(key);
  return child ? child->asDouble() : fallback;
}

std::string YamlNode::get(const std::string& key, const std::string& fallback) const {
  const auto child = optional(key);
  return child ? child->asString() : fallback;
}

std::filesystem::path YamlNode::asPath() const {
  const std::filesystem::path p(asString());
  if (p.is_absolute()) return p;
  return (file_->parent_path() / p).lexically_normal();
}

}  // namespace privmap::yaml
