#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace servowalk::app {

// Text that is not the JSON this reader accepts; the message names the line and column.
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A strict reader of one JSON document (RFC 8259), for reading fields of a run's summary.json
// back by key path. It parses the whole text and rejects anything else: trailing commas,
// comments, single quotes, leading zeros, duplicate keys, unescaped control characters, text
// after the value, nesting deeper than 64. One extension: the numbers `nan`, `-nan`, `inf` and
// `-inf`, which is how the project's summary writer (printf "%.9g") prints a non-finite double.
class SummaryReader {
 public:
  // Throws JsonError.
  static SummaryReader parse(const std::string& text);
  // Throws JsonError naming the file (also when it cannot be read).
  static SummaryReader loadFile(const std::string& path);

  // The value at a dotted key path ("mission.steps") through objects. nullopt when a key on
  // the path is absent, when the path crosses a null, or when the value is null; a value of
  // another type (or a path through a non-object) throws JsonError naming the path.
  std::optional<double> number(const std::string& path) const;
  std::optional<bool> boolean(const std::string& path) const;
  std::optional<std::string> string(const std::string& path) const;
  // Whether the path leads to a value (null included).
  bool has(const std::string& path) const;

  struct Value;  // one parsed JSON value (defined in summary_reader.cpp)

 private:
  explicit SummaryReader(std::shared_ptr<const Value> root) : root_(std::move(root)) {}
  // The value at `path`; nullptr when absent or behind a null.
  const Value* find(const std::string& path) const;

  std::shared_ptr<const Value> root_;
};

}  // namespace servowalk::app
