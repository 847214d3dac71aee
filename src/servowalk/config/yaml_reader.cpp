#include "servowalk/config/yaml_reader.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "servowalk/config/load_error.hpp"
#include "servowalk/config/text_file.hpp"

namespace servowalk::config {

namespace {

std::string joinPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string describe(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Throws for a key given twice in one map (yaml-cpp keeps both and finds the first), in `node`
// or under it.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (!keys.insert(key).second) {
        throw LoadError(file, joinPath(path, key), "key given twice");
      }
      rejectDuplicateKeys(entry.second, joinPath(path, key), file);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      rejectDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", file);
    }
  }
}

}  // namespace

YamlReader::YamlReader(std::shared_ptr<Tracker> tracker, YAML::Node node, std::string path)
    : tracker_(std::move(tracker)), node_(std::move(node)), path_(std::move(path)) {}

YamlReader YamlReader::loadFile(const std::string& path) {
  return parse(readTextFile(path), path);
}

YamlReader YamlReader::parse(const std::string& text, const std::string& file) {
  auto tracker = std::make_shared<Tracker>();
  tracker->file = file;
  try {
    tracker->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw LoadError(file, "line " + std::to_string(e.mark.line + 1), e.msg);
  }
  if (!tracker->root.IsMap()) {
    throw LoadError(file, "", "the document must be a map of keys");
  }
  rejectDuplicateKeys(tracker->root, "", file);
  YAML::Node root = tracker->root;
  return {std::move(tracker), root, ""};
}

void YamlReader::override(const std::string& dotted_key, const std::string& value) {
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw LoadError(file(), dotted_key, "override value does not parse: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream stream(dotted_key);
  for (std::string part; std::getline(stream, part, '.');) {
    if (part.empty()) {
      throw LoadError(file(), dotted_key, "empty key in override");
    }
    parts.push_back(part);
  }
  if (parts.empty()) {
    throw LoadError(file(), dotted_key, "empty override key");
  }
  // yaml-cpp nodes are handles: rebinding a local Node with `=` would overwrite the value it
  // refers to, so the walk keeps a vector of handles, one per level.
  std::vector<YAML::Node> chain{node_};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsMap()) {
      throw LoadError(file(), dotted_key, "'" + parts[i] + "' is not a map");
    }
    if (!next.IsDefined()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = parsed;
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  throw LoadError(file(), key.empty() ? path_ : keyPath(key), what);
}

std::string YamlReader::keyPath(const std::string& key) const {
  return joinPath(path_, key);
}

bool YamlReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlReader::required(const std::string& key) const {
  if (!node_.IsMap()) {
    fail("", "must be a map");
  }
  YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull()) {
    fail(key, "missing required key");
  }
  tracker_->read.insert(keyPath(key));
  return value;
}

YamlReader YamlReader::child(const std::string& key) const {
  return {tracker_, required(key), keyPath(key)};
}

std::vector<std::string> YamlReader::keys() const {
  if (!node_.IsMap()) {
    fail("", "must be a map");
  }
  std::vector<std::string> out;
  for (const auto& entry : node_) {
    out.push_back(entry.first.as<std::string>());
    tracker_->read.insert(keyPath(out.back()));
  }
  return out;
}

std::vector<YamlReader> YamlReader::elements() const {
  if (!node_.IsSequence()) {
    fail("", "must be a sequence");
  }
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    std::string element_path = path_ + "[" + std::to_string(i) + "]";
    tracker_->read.insert(element_path);
    out.push_back(YamlReader(tracker_, node_[i], element_path));
  }
  return out;
}

double YamlReader::asNumber(double min, double max) const {
  double value = 0.0;
  try {
    if (!node_.IsScalar()) {
      fail("", "must be a number");
    }
    value = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("", "must be a number (got '" + node_.Scalar() + "')");
  }
  if (!std::isfinite(value) || value < min || value > max) {
    fail("", "must be within [" + describe(min) + ", " + describe(max) + "] (got " +
                 describe(value) + ")");
  }
  return value;
}

double YamlReader::number(const std::string& key, double min, double max) const {
  return child(key).asNumber(min, max);
}

double YamlReader::numberOr(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? number(key, min, max) : fallback;
}

int YamlReader::integer(const std::string& key, int min, int max) const {
  const double value = number(key, min, max);
  if (value != std::floor(value)) {
    fail(key, "must be an integer (got " + describe(value) + ")");
  }
  return static_cast<int>(value);
}

bool YamlReader::boolean(const std::string& key) const {
  YAML::Node value = required(key);
  try {
    return value.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "must be true or false (got '" + value.Scalar() + "')");
  }
}

bool YamlReader::booleanOr(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

std::string YamlReader::string(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsScalar()) {
    fail(key, "must be a string");
  }
  return value.Scalar();
}

std::string YamlReader::stringOr(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string YamlReader::choice(const std::string& key,
                               const std::vector<std::string>& choices) const {
  std::string value = string(key);
  std::string listed;
  for (const auto& c : choices) {
    if (c == value) {
      return value;
    }
    listed += (listed.empty() ? "" : ", ") + c;
  }
  fail(key, "must be one of " + listed + " (got '" + value + "')");
}

Eigen::VectorXd YamlReader::vector(const std::string& key, int size, double min, double max) const {
  YamlReader list = child(key);
  std::vector<YamlReader> items = list.elements();
  if (static_cast<int>(items.size()) != size) {
    fail(key, "must be a list of " + std::to_string(size) + " numbers (got " +
                  std::to_string(items.size()) + ")");
  }
  Eigen::VectorXd out(size);
  for (int i = 0; i < size; ++i) {
    out[i] = items[i].asNumber(min, max);
  }
  return out;
}

void YamlReader::checkUnread(const YAML::Node& node, const std::string& path) const {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key_path = joinPath(path, entry.first.as<std::string>());
      if (tracker_->read.count(key_path) == 0) {
        throw LoadError(file(), key_path, "unknown key");
      }
      checkUnread(entry.second, key_path);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      if (tracker_->read.count(element_path) != 0) {
        checkUnread(node[i], element_path);
      }
    }
  }
}

void YamlReader::rejectUnknownKeys() const {
  checkUnread(node_, path_);
}

}  // namespace servowalk::config
