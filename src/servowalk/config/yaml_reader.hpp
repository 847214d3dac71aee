#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace servowalk::config {

// A strict reader over one node of a YAML document. It remembers the file and the dotted key
// path ("feet.left.length") so that every LoadError it throws names both. Every key read is
// marked; rejectUnknownKeys() then fails on the first key of the document nobody read, which
// is how a misspelt key becomes an error instead of a silent default.
class YamlReader {
 public:
  // Parses a file; a missing file or a YAML syntax error is a LoadError naming the file.
  static YamlReader loadFile(const std::string& path);
  // Parses text; `file` is the name used in error messages.
  static YamlReader parse(const std::string& text, const std::string& file);

  // Sets the value at a dotted key path ("a.b.c") to the YAML text `value`, creating the
  // missing maps on the way (the --set mechanism). Must be called before anything is read.
  void override(const std::string& dotted_key, const std::string& value);

  const std::string& file() const { return tracker_->file; }
  // The dotted path of this node in its document ("" for the root).
  const std::string& path() const { return path_; }
  // "file: path" context for an error raised by the caller about this node.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  bool has(const std::string& key) const;
  YamlReader child(const std::string& key) const;
  // Keys of this map, in document order; each is marked as read.
  std::vector<std::string> keys() const;
  // Elements of this sequence.
  std::vector<YamlReader> elements() const;

  double number(const std::string& key, double min, double max) const;
  double numberOr(const std::string& key, double fallback, double min, double max) const;
  int integer(const std::string& key, int min, int max) const;
  bool boolean(const std::string& key) const;
  bool booleanOr(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string stringOr(const std::string& key, const std::string& fallback) const;
  // A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  // A sequence of exactly `size` numbers each within [min, max].
  Eigen::VectorXd vector(const std::string& key, int size, double min, double max) const;
  // This node itself as a number (for elements of a sequence or values of a map).
  double asNumber(double min, double max) const;

  // Throws a LoadError naming the first key of the whole document that was never read.
  void rejectUnknownKeys() const;

 private:
  struct Tracker {
    std::string file;
    YAML::Node root;
    std::set<std::string> read;
  };

  YamlReader(std::shared_ptr<Tracker> tracker, YAML::Node node, std::string path);
  std::string keyPath(const std::string& key) const;
  YAML::Node required(const std::string& key) const;
  void checkUnread(const YAML::Node& node, const std::string& path) const;

  std::shared_ptr<Tracker> tracker_;
  YAML::Node node_;
  std::string path_;
};

}  // namespace servowalk::config
