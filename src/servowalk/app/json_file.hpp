#pragma once

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace servowalk::app {

// A JSON file that cannot be read or is not strictly valid JSON, or a field of another type
// than asked for; the message is one line naming the file.
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `value` as a JSON number, or null when it is NaN or infinite: JSON (RFC 8259) has no
// non-finite numbers, and every reader the outputs are meant for (Python's json in strict mode,
// jq) rejects the `NaN` or `nan` a printf-style writer would emit.
[[nodiscard]] nlohmann::ordered_json finiteOrNull(double value);
[[nodiscard]] nlohmann::ordered_json finiteOrNull(const std::optional<double>& value);

// `document` as the app's JSON files hold it: keys in insertion order, indented by two spaces,
// doubles printed with the shortest text that reads back as the same double, bytes that are not
// UTF-8 replaced by U+FFFD (so the text is always valid JSON), and a final newline.
[[nodiscard]] std::string jsonText(const nlohmann::ordered_json& document);

// One JSON document parsed strictly (RFC 8259: no comments, no trailing commas, no NaN or
// Infinity, nothing after the value), whose fields are read back by dotted key path.
class JsonDocument {
 public:
  // Throws JsonError naming `source` (a file name, for the messages) and the line and column.
  static JsonDocument parse(const std::string& text, const std::string& source);
  // Throws JsonError naming the file (also when it cannot be read).
  static JsonDocument loadFile(const std::string& path);

  // The value at a dotted key path ("mission.steps") through objects. nullopt when a key on
  // the path is absent, when the path crosses a null, or when the value is null; a value of
  // another type (or a path through a non-object) throws JsonError naming the file and path.
  [[nodiscard]] std::optional<double> number(const std::string& path) const;
  [[nodiscard]] std::optional<bool> boolean(const std::string& path) const;
  [[nodiscard]] std::optional<std::string> string(const std::string& path) const;
  // Whether the path leads to a value (null included).
  [[nodiscard]] bool has(const std::string& path) const;

 private:
  JsonDocument(std::shared_ptr<const nlohmann::json> root, std::string source)
      : root_(std::move(root)), source_(std::move(source)) {}
  // The value at `path`; nullptr when absent or behind a null.
  const nlohmann::json* find(const std::string& path) const;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;

  std::shared_ptr<const nlohmann::json> root_;
  std::string source_;
};

}  // namespace servowalk::app
